// Engine speed: one physics step of the coffee run with its mind, and one sonar ring.
#include "edi/engine/level_loader.hpp"
#include "edi/engine/sonar.hpp"
#include "edi/engine/world.hpp"
#include "support/test_world.hpp"

#include <benchmark/benchmark.h>

using namespace edi;
using namespace edi::engine;

static void BM_WorldStep_CoffeeRun(benchmark::State& state) {
  const Level L = load_level(test::source_path("levels/coffee_run.json")).level;
  World w(L, {1, true});
  for (auto _ : state) w.step();
  state.counters["real_time_factor"] = benchmark::Counter(kPhysicsDt * static_cast<double>(state.iterations()),
                                                          benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WorldStep_CoffeeRun);

static void BM_SonarRing16(benchmark::State& state) {
  const Level L = load_level(test::source_path("levels/coffee_run.json")).level;
  World w(L, {1, false});
  auto& sonar = w.sonars.get(w.robot());
  b2Body* body = w.bodies.get(w.robot()).body;
  for (auto _ : state) benchmark::DoNotOptimize(fire_sonar_ring(w, sonar, body, 0.25));
}
BENCHMARK(BM_SonarRing16);



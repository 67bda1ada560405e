// How the cost of a physics step (with Edi's mind) grows with the number of people and with
// the floor's size (issue 8 §6), and the large floor's real-time factor: 60 x 40 m, 100
// people walking, 20 carts. Floors are generated here, as levels through the loader.
#include "edi/engine/world.hpp"
#include "support/scale_level.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>

using namespace edi;
using namespace edi::engine;

namespace {
void run(benchmark::State& state, const Level& L) {
  World w(L, {1, true});
  for (auto _ : state) w.step();
  state.counters["real_time_factor"] =
      benchmark::Counter(kPhysicsDt_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["people"] = static_cast<double>(L.people.size());
}
}  // namespace

// The large floor of issue 8: 60 x 40 m, 100 people, 20 carts (target: 100x real time).
static void BM_LargeFloor(benchmark::State& state) { run(state, test::scale_floor(60, 40, 100, 20)); }
BENCHMARK(BM_LargeFloor);

// People on the 60 x 40 m floor: 10, 100, 1000.
static void BM_ScalePeople(benchmark::State& state) {
  run(state, test::scale_floor(60, 40, static_cast<int>(state.range(0)), 20));
}
BENCHMARK(BM_ScalePeople)->Arg(10)->Arg(100)->Arg(1000);

// Floor size with 100 people: 20 x 15, 60 x 40, 120 x 80 m.
static void BM_ScaleFloor(benchmark::State& state) {
  const double w = static_cast<double>(state.range(0));
  run(state, test::scale_floor(w, w * 2 / 3, 100, 20));
}
BENCHMARK(BM_ScaleFloor)->Arg(21)->Arg(60)->Arg(120);

// Engine speed: one physics step of the coffee run with its mind, and one sonar ring.
#include "edi/behaviors/fuzzy_mind.hpp"
#include "edi/engine/level_loader.hpp"
#include "edi/engine/prior_map.hpp"
#include "edi/engine/sonar.hpp"
#include "edi/engine/world.hpp"
#include "support/test_world.hpp"

#include <box2d/box2d.h>

#include <benchmark/benchmark.h>

using namespace edi;
using namespace edi::engine;

namespace {
// A mind factory that builds the fuzzy mind and keeps a pointer to it, so that a benchmark
// can read its parts without casting the world's Mind.
auto keeping(const behaviors::FuzzyMind*& kept) {
  return [&kept](const edi::MindSetup& setup) -> std::unique_ptr<edi::Mind> {
    auto mind = std::make_unique<behaviors::FuzzyMind>(setup);
    kept = mind.get();
    return mind;
  };
}
}  // namespace

namespace {
// Physics steps of the coffee run, as many as the benchmark asks, and their real-time factor.
void coffee_run_steps(benchmark::State& state, bool with_mind) {
  const Level L = load_level(test::source_path("levels/coffee_run.json")).level;
  World w(L, {1, with_mind});
  for (auto _ : state) w.step();
  state.counters["real_time_factor"] =
      benchmark::Counter(kPhysicsDt_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
}  // namespace

static void BM_WorldStep_CoffeeRun(benchmark::State& state) { coffee_run_steps(state, true); }
BENCHMARK(BM_WorldStep_CoffeeRun);

// The coffee office's world alone (issue 26): no mind, so the robot stands where the level
// puts it while the people walk, the doors keep their times and the 16 sonars fire at the
// level's rate. What every episode pays before its mind thinks.
static void BM_WorldOnly_CoffeeRun(benchmark::State& state) { coffee_run_steps(state, false); }
BENCHMARK(BM_WorldOnly_CoffeeRun);

static void BM_SonarRing16(benchmark::State& state) {
  const Level L = load_level(test::source_path("levels/coffee_run.json")).level;
  World w(L, {1, false});
  auto& sonar = w.sonars.get(w.robot());
  b2Body* body = w.bodies.get(w.robot()).body;
  for (auto _ : state) benchmark::DoNotOptimize(fire_sonar_ring(w, sonar, body, 0.25));
}
BENCHMARK(BM_SonarRing16);

// One whole control cycle of Edi's fuzzy mind in a corridor: memory, grid, features,
// anchoring, six predicates of context, blending and the velocity layer.
static void BM_FuzzyMindCycle_Corridor(benchmark::State& state) {
  const Level L = load_level(test::source_path("levels/corridor_follow.json")).level;
  World w(L, {1, true});
  for (int i = 0; i < 10 * 60; ++i) w.step();  // 10 s in: memories full, corridor anchored
  const edi::Perception p = w.minds.at(0).last_perception;
  behaviors::FuzzyMind mind(build_mind_setup(L, 1));
  for (auto _ : state) benchmark::DoNotOptimize(mind.step(p));
}
BENCHMARK(BM_FuzzyMindCycle_Corridor);

// Wall fitting (features.cpp: the Hough vote, the refits with the echoes put back on the
// wall) on the coffee run's trail of side echoes 40 s in, in the corridor: the mind's
// costliest part, once per control cycle.
static void BM_ExtractFeatures_CoffeeRun(benchmark::State& state) {
  const Level L = load_level(test::source_path("levels/coffee_run.json")).level;
  const behaviors::FuzzyMind* fuzzy = nullptr;
  World w(L, {1, true, keeping(fuzzy)});
  for (int i = 0; i < 40 * 60; ++i) w.step();
  const behaviors::FuzzyMind& mind = *fuzzy;
  behaviors::FeatureDef def;
  def.cone_rad = L.robot.sonar.cone_rad;
  const auto& trail = mind.trail();
  for (auto _ : state)
    benchmark::DoNotOptimize(behaviors::extract_features(trail.points(), def, &trail.beams(), &trail.origins()));
  state.counters["echoes"] = static_cast<double>(trail.points().size());
  state.counters["walls"] = static_cast<double>(mind.percepts()->walls.size());
}
BENCHMARK(BM_ExtractFeatures_CoffeeRun);

// The same fit as the mind makes it, with the vote kept from the cycles before (WallVote):
// only the few new echoes of a cycle vote, so what is left is the search for walls among
// the counts and the refits (here the trail stands still: none are new).
static void BM_ExtractFeatures_CoffeeRun_KeptVote(benchmark::State& state) {
  const Level L = load_level(test::source_path("levels/coffee_run.json")).level;
  const behaviors::FuzzyMind* fuzzy = nullptr;
  World w(L, {1, true, keeping(fuzzy)});
  for (int i = 0; i < 40 * 60; ++i) w.step();
  const behaviors::FuzzyMind& mind = *fuzzy;
  behaviors::WallVote vote(behaviors::FeatureDef{.cone_rad = L.robot.sonar.cone_rad});
  const auto& trail = mind.trail();
  for (auto _ : state) benchmark::DoNotOptimize(behaviors::extract_features(trail, vote));
  state.counters["echoes"] = static_cast<double>(trail.points().size());
}
BENCHMARK(BM_ExtractFeatures_CoffeeRun_KeptVote);

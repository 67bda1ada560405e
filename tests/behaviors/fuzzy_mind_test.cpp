// The fuzzy mind end to end, and the paper-figure levels.
#include "edi/behaviors/fuzzy_mind.hpp"
#include "edi/engine/episode.hpp"
#include "edi/engine/level_loader.hpp"
#include "support/test_world.hpp"

#include <catch2/catch.hpp>

using namespace edi;
using namespace edi::behaviors;

namespace {
engine::EpisodeResult run(const std::string& level, std::uint64_t seed, engine::EpisodeOptions opt = {}) {
  opt.seed = seed;
  return engine::run_episode(engine::load_level(test::source_path("levels/" + level)).level, opt);
}
const engine::Check& check(const engine::EpisodeResult& r, const std::string& name) {
  for (const auto& c : r.checks)
    if (c.name == name) return c;
  FAIL("no check " << name);
  throw;
}
}  // namespace

TEST_CASE("mind: without a plan in the level, the planner makes one", "[mind]") {
  MindSetup s;
  s.task.kind = TaskSpec::Kind::wander;
  CHECK(FuzzyMind(s).plan_text() == "IF 1 THEN KEEP-OFF\n");
  s.map.places.push_back({"A", PlaceKind::room, {0, 0, 5, 5}, 0});
  s.task.kind = TaskSpec::Kind::go_to;
  s.task.place = "A";
  s.belief.pose = {1, 1, 0};
  const FuzzyMind m(s);
  CHECK_THAT(m.plan_text(), Catch::StartsWith("IF obstacle THEN KEEP-OFF\n"));
  CHECK_THAT(m.plan_text(), Catch::Contains("THEN REACH(A)"));
  CHECK_THAT(m.plan_text(), Catch::Contains("(reached(A)) THEN STILL"));
}

TEST_CASE("mind: a plan naming an unknown behavior or place is a rule error with its line", "[mind]") {
  MindSetup s;
  s.map.places.push_back({"A", PlaceKind::room, {0, 0, 5, 5}, 0});
  s.task.kind = TaskSpec::Kind::go_to;
  s.task.place = "A";
  s.task.plan_file = "p.plan";
  s.task.plan_text = "IF obstacle THEN KEEP-OFF\nIF NOT obstacle THEN DANCE(A)\n";
  try {
    FuzzyMind m(s);
    FAIL("built");
  } catch (const RuleError& e) {
    CHECK(e.line() == 2);
    CHECK_THAT(e.what(), Catch::Contains("found behavior 'DANCE(A)'"));
  }
  s.task.plan_text = "IF NOT obstacle THEN REACH(Nowhere)\n";
  CHECK_THROWS_AS(FuzzyMind(s), RuleError);
  s.task.plan_text = "IF nearby(A) THEN REACH(A)\n";
  CHECK_THROWS_WITH(FuzzyMind(s), Catch::Contains("unknown predicate 'nearby(A)'"));
}

TEST_CASE("levels: corridor_follow (Fig. 5) passes, and only thanks to anchoring", "[levels][mind]") {
  double anchored_error = 0;
  for (std::uint64_t seed : {1, 2, 3}) {
    const auto r = run("corridor_follow.json", seed);
    INFO("seed " << seed);
    CHECK(r.passed);
    if (seed == 1) anchored_error = *check(r, "max_centerline_error_m").value;
  }
  // The same run with the descriptor left where the 0.5 m-off map put it, and the pose by
  // dead reckoning alone (self-localization against the same wrong map would put the robot
  // in the map's frame, which makes up for the corridor's offset as anchoring does).
  engine::EpisodeOptions blind;
  blind.mind_factory = [](const MindSetup& s) {
    FuzzyMindDef def;
    def.anchoring.enabled = false;
    MindSetup dead_reckoning = s;
    dead_reckoning.localization.kind = LocalizationSpec::Kind::none;
    return std::make_unique<FuzzyMind>(dead_reckoning, def);
  };
  const auto r = run("corridor_follow.json", 1, blind);
  CHECK_FALSE(check(r, "max_centerline_error_m").passed);
  CHECK(*check(r, "max_centerline_error_m").value > 3 * anchored_error);
}

TEST_CASE("levels: wander (Fig. 6): KEEP-OFF alone, 300 s, no collisions, 40 m, smooth", "[levels][mind]") {
  const auto r = run("wander.json", 1);
  CHECK(r.passed);
  CHECK(check(r, "min_distance_m").passed);
  CHECK(check(r, "max_rms_jerk_mps3").passed);
}

TEST_CASE("levels: door_offset (Fig. 8): through a door 0.4 m off its map position", "[levels][mind]") {
  for (std::uint64_t seed : {1, 2}) {
    const auto r = run("door_offset.json", seed);
    INFO("seed " << seed);
    CHECK(r.passed);
    CHECK(check(r, "max_collisions").passed);
  }
}

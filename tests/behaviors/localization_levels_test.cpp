// Self-localization end to end: localize_door (Fig. 13), localize_ignorance, wet_corridor.
#include "edi/behaviors/fuzzy_mind.hpp"
#include "edi/engine/episode.hpp"
#include "edi/engine/level_loader.hpp"
#include "edi/engine/level_transform.hpp"
#include "edi/engine/trace.hpp"
#include "support/test_world.hpp"

#include <catch2/catch.hpp>

#include <fstream>

using namespace edi;

namespace {
engine::Level level(const std::string& name) { return engine::load_level(test::source_path("levels/" + name)).level; }
double metric(const engine::EpisodeResult& r, const char* key) { return r.metrics.value(key, -1.0); }
}  // namespace

TEST_CASE("levels: localize_door (Fig. 13): a side door narrows X, seeds 1-10", "[levels][localization]") {
  const auto lvl = level("localize_door.json");
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    engine::Trace trace;
    engine::EpisodeOptions opt;
    opt.seed = seed;
    opt.observer = [&](const engine::World& w) { trace.observe(w); };
    const auto r = engine::run_episode(lvl, opt);
    INFO("seed " << seed);
    CHECK(r.passed);
    // H's extent along the corridor 2 m before Door-A (x = 9) and 1 m past it.
    double before = -1, after = -1;
    for (const auto& row : trace.rows()) {
      if (before < 0 && row.truth.x_m >= 7.0) before = row.location.half_x_m;
      if (after < 0 && row.truth.x_m >= 10.0) after = row.location.half_x_m;
    }
    REQUIRE(before > 0);
    REQUIRE(after > 0);
    CHECK(after < 0.6 * before);
    // The trace's h_truth: the true pose is in H's core at the end, and the column is written.
    CHECK(trace.rows().back().truth_possibility >= 0.5);
    CHECK(trace.csv().find(",h_reliability,h_truth,") != std::string::npos);
  }
}

TEST_CASE("levels: localize_ignorance: from the vacuous location to the true pose, seeds 1-10",
          "[levels][localization]") {
  const auto lvl = level("localize_ignorance.json");
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const auto r = engine::run_episode(lvl, {seed, {}, {}});
    INFO("seed " << seed);
    CHECK(r.passed);
    CHECK(metric(r, "converged_s") > 0);
    CHECK(metric(r, "converged_s") < 120);
  }
}

TEST_CASE("levels: localize_ignorance mirrored and turned is localized as often as drawn",
          "[levels][localization][symmetry]") {
  // The mind has no preferred direction of the floor: from ignorance, in a room seen in a
  // mirror or from another side, H ends at the true pose as in the drawn one.
  std::ifstream in(test::source_path("levels/localize_ignorance.json"));
  const auto doc = nlohmann::ordered_json::parse(in);
  const std::string dir = test::source_path("levels");
  for (const auto t : {engine::LevelTransform::mirror_x, engine::LevelTransform::mirror_y,
                       engine::LevelTransform::rotate_90, engine::LevelTransform::rotate_180}) {
    const auto lvl = engine::load_level_text(engine::transform_level(doc, t, dir, dir).dump(), dir + "/t.json").level;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const auto r = engine::run_episode(lvl, {seed, {}, {}});
      INFO(lvl.name << " seed " << seed);
      CHECK(r.passed);
      CHECK(metric(r, "converged_s") > 0);
    }
  }
}

TEST_CASE("levels: wet_corridor: dead reckoning drifts, the fuzzy location does not, seeds 1-10",
          "[levels][localization]") {
  const auto lvl = level("wet_corridor.json");
  engine::EpisodeOptions dead;
  dead.mind_factory = [](const edi::MindSetup& s) {
    edi::MindSetup d = s;
    d.localization.kind = edi::LocalizationSpec::Kind::none;
    return std::make_unique<behaviors::FuzzyMind>(d);
  };
  int dead_failed = 0;
  double dead_error = 0, loc_error = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const auto r = engine::run_episode(lvl, {seed, {}, {}});
    INFO("seed " << seed);
    CHECK(r.passed);
    loc_error += metric(r, "position_error_final_m");
    dead.seed = seed;
    const auto d = engine::run_episode(lvl, dead);
    dead_failed += d.passed ? 0 : 1;
    dead_error += metric(d, "position_error_final_m");
  }
  // The same robot by dead reckoning alone misses on most seeds, by far more on average.
  CHECK(dead_failed >= 7);
  CHECK(dead_error > 5 * loc_error);
}

// Plans made by the planner, run end to end: room5 (Figs. 9-10) and closed_door
// (replanning). These levels carry no plan: what the robot does comes from the schemas.
#include "edi/engine/episode.hpp"
#include "edi/engine/level_loader.hpp"
#include "edi/engine/trace.hpp"
#include "support/test_world.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace edi;

namespace {
engine::Level level(const std::string& name) { return engine::load_level(test::source_path("levels/" + name)).level; }

struct Run {
  engine::EpisodeResult result;
  engine::Trace trace;
};
Run run(const engine::Level& lvl, std::uint64_t seed) {
  Run r;
  engine::EpisodeOptions opt;
  opt.seed = seed;
  opt.observer = [&](const engine::World& w) { r.trace.observe(w); };
  r.result = engine::run_episode(lvl, opt);
  return r;
}
bool has_event(const engine::EpisodeResult& r, const std::string& what) {
  return std::any_of(r.events.begin(), r.events.end(), [&](const engine::Event& e) { return e.what == what; });
}
// The first row at or after `from` where `pred` holds, or -1.
template <class P>
long first(const engine::Trace& t, long from, P pred) {
  for (long i = std::max(0L, from); i < static_cast<long>(t.rows().size()); ++i)
    if (pred(static_cast<std::size_t>(i))) return i;
  return -1;
}
// Corr-1's stretch where boxes hide its left wall from the side sonars (level room5.json:
// the boxes stand from y = 5.45 to 9.1). The forward side beams point 25 deg ahead of
// abeam, and their cones' leading edges 37.5 deg: from a robot 1.7 m off the left wall
// (keeping right of the lane the boxes leave) they reach box-1 1.3 m before it, y = 4.15.
bool beside_boxes(const engine::Trace::Row& r) {
  return r.truth.x_m > 11.6 && r.truth.x_m < 14 && r.truth.y_m > 4.0 && r.truth.y_m < 10.5;
}
}  // namespace

TEST_CASE("levels: room5 (Figs. 9-10) passes for seeds 1-10 with the planner's plan", "[levels][planner]") {
  const auto lvl = level("room5.json");
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const auto r = engine::run_episode(lvl, {seed, {}, {}});
    INFO("seed " << seed);
    CHECK(r.passed);
  }
}

TEST_CASE("levels: room5's activation trace has the events of Fig. 10", "[levels][planner]") {
  const auto r = run(level("room5.json"), 1);
  REQUIRE(r.result.passed);
  const auto& t = r.trace;
  const auto follow2 = t.series("FOLLOW(Corr-2)"), follow1 = t.series("FOLLOW(Corr-1)"),
             cross = t.series("CROSS(Door-5)");
  const auto sense2 = t.series("SENSE(Corr-2)"), sense1 = t.series("SENSE(Corr-1)"), find = t.series("FIND(Door-5)");
  const auto reach = t.series("REACH(Room-5)");
  REQUIRE_FALSE(find.empty());
  // (a) FOLLOW(Corr-2) in charge first; every perceptual behavior active at the start.
  CHECK(follow2[1] > 0.9);
  CHECK(sense2[1] > 0.9);
  CHECK(sense1[1] > 0.9);
  CHECK(find[1] > 0.9);
  // (b) SENSE(Corr-2) drops once Corr-2 is anchored, in the first seconds.
  const long b = first(t, 0, [&](std::size_t i) { return sense2[i] < 0.1; });
  CHECK(b >= 0);
  CHECK(b < 100);
  // (c) later FOLLOW(Corr-1) takes over, and (d) SENSE(Corr-1) drops once in Corr-1.
  const long c = first(t, b, [&](std::size_t i) { return follow1[i] > 0.9; });
  REQUIRE(c > b);
  const long d = first(t, c, [&](std::size_t i) { return sense1[i] < 0.1; });
  REQUIRE(d > c);
  // (e) it comes back while the boxes hide the left wall, and only there.
  const long e = first(t, d, [&](std::size_t i) { return sense1[i] > 0.5; });
  REQUIRE(e > d);
  CHECK(beside_boxes(t.rows()[static_cast<std::size_t>(e)]));
  // (g) the side sonars find Door-5: FIND drops and CROSS engages, then REACH inside.
  const long g = first(t, e, [&](std::size_t i) { return find[i] < 0.1; });
  REQUIRE(g > e);
  const long h = first(t, g - 5, [&](std::size_t i) { return cross[i] > 0.5; });
  CHECK(h >= g - 5);
  CHECK(first(t, h, [&](std::size_t i) { return reach[i] > 0.5; }) > h);
}

TEST_CASE("levels: room5's SENSE(Corr-1) comes back because of the boxes", "[levels][planner]") {
  // The same run with the boxes taken away: Corr-1 stays anchored all along.
  auto lvl = level("room5.json");
  std::erase_if(lvl.furniture, [](const engine::ObstacleDef& f) { return f.id.rfind("box", 0) == 0 || f.id == "bin"; });
  const auto r = run(lvl, 1);
  CHECK(r.result.passed);
  const auto sense1 = r.trace.series("SENSE(Corr-1)");
  const long d = first(r.trace, 0, [&](std::size_t i) { return r.trace.rows()[i].truth.y_m > 3.4 && sense1[i] < 0.1; });
  REQUIRE(d >= 0);
  double back = 0;
  for (std::size_t i = static_cast<std::size_t>(d); i < sense1.size(); ++i)
    if (beside_boxes(r.trace.rows()[i])) back = std::max(back, sense1[i]);
  CHECK(back < 0.2);
}

TEST_CASE("levels: closed_door: the door is found closed, the robot replans round and arrives, seeds 1-10",
          "[levels][planner]") {
  const auto lvl = level("closed_door.json");
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const auto r = engine::run_episode(lvl, {seed, {}, {}});
    INFO("seed " << seed);
    CHECK(r.passed);
    // Found out either way the executive can: seen as a wall, or stuck in front of it.
    CHECK((has_event(r, "door Door-Near seen closed") || has_event(r, "no progress for 60 s at Door-Near")));
    CHECK(has_event(r, "replan via Door-Far"));
  }
}

TEST_CASE("levels: coffee_run undisturbed, seeds 1-3: round the closed main door to the coffee, no stall starting home",
          "[levels][planner]") {
  // The level as drawn, without its per-seed disturbances (those are measured by edi batch).
  const auto lvl = engine::as_drawn(level("coffee_run.json"));
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    INFO("seed " << seed);
    const auto r = engine::run_episode(lvl, {seed, {}, {}});
    CHECK(has_event(r, "door Door-Main seen closed"));
    CHECK(has_event(r, "replan via Door-Library, Door-Side"));
    REQUIRE(has_event(r, "coffee loaded"));
    // The leg home starts at its first step, not at the STILL that held the robot at the
    // bar: no "no progress" a minute after the pour.
    double loaded = -1;
    for (const auto& e : r.events)
      if (e.what == "coffee loaded") loaded = e.t_s;
    for (const auto& e : r.events) {
      INFO(e.t_s << " " << e.what);
      CHECK_FALSE((e.what.rfind("no progress", 0) == 0 && e.t_s > loaded && e.t_s < loaded + 65));
    }
  }
}

TEST_CASE(
    "levels: coffee_run with the map's Bar and Desk half a metre out and more: served after looking about, delivered "
    "where it started",
    "[levels][planner]") {
  // As drawn, but the map puts the Bar 0.7 m short of the real one (toward the side door
  // the robot comes from) and the Desk 0.48 m short, on the side it is come to from: standing on the map's spots, the
  // robot is off both. The cup's load cell says the pour did not come; the robot stands
  // further on. It started on the Desk, so it goes back to where it stood, not to the map's.
  auto lvl = engine::as_drawn(level("coffee_run.json"));
  for (auto& p : lvl.places) {
    if (p.id == "Bar") p.map.offset = {-0.7, 0.0};
    if (p.id == "Desk") p.map.offset = {-0.48, 0.0};
  }
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    INFO("seed " << seed);
    const auto r = engine::run_episode(lvl, {seed, {}, {}});
    CHECK(std::any_of(r.events.begin(), r.events.end(),
                      [](const engine::Event& e) { return e.what.rfind("not served at Bar: trying", 0) == 0; }));
    CHECK(has_event(r, "coffee loaded"));
    CHECK(has_event(r, "delivered to Desk"));
    CHECK(r.passed);
  }
}

TEST_CASE("levels: t_junction: from one corridor into another that abuts it, to a room off the branch, seeds 1-5",
          "[levels][planner]") {
  // The corridors meet edge to edge: nothing overlaps, and the plan turns across the
  // junction (FOLLOW to it, REACH into the branch, FOLLOW along it to the door).
  const auto lvl = engine::load_level(test::source_path("levels/t_junction.json")).level;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto r = engine::run_episode(lvl, {seed, {}, {}});
    INFO("seed " << seed);
    CHECK(r.passed);
  }
}

// Episodes: the task monitor and the pass checks.
#include "edi/engine/episode.hpp"
#include "edi/engine/level_loader.hpp"
#include "support/test_world.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace edi;
using namespace edi::engine;

namespace {
const Check* find_check(const EpisodeResult& r, const std::string& name) {
  for (const auto& c : r.checks)
    if (c.name == name) return &c;
  return nullptr;
}
std::string with_task(std::string j, const std::string& task, const std::string& pass) {
  const auto t = j.find(R"("task")");
  j.replace(t, j.find('}', t) + 1 - t, task + (pass.empty() ? "" : ", " + pass));
  return j;
}
}  // namespace

TEST_CASE("episode: wander runs for its duration and scores collisions and distance", "[episode]") {
  const Level L =
      test::level_from_json(with_task(test::room_json(8, 6, 2, 3, 0), R"("task": {"kind": "wander", "duration_s": 20})",
                                      R"("pass": {"min_distance_m": 100})"));
  const EpisodeResult r = run_episode(L, {1, {}});
  CHECK(r.sim_time_s == Approx(20.0).margin(1e-9));
  REQUIRE(find_check(r, "min_distance_m"));
  CHECK_FALSE(find_check(r, "min_distance_m")->passed);  // nobody drives 100 m in 20 s
  CHECK(*find_check(r, "min_distance_m")->value > 2.0);
  CHECK(find_check(r, "max_collisions")->passed);
  CHECK_FALSE(r.passed);
}

TEST_CASE("episode: goto ends when the robot is inside the place and stopped", "[episode]") {
  // The robot starts stopped inside the target; the wanderer then drives off, so the
  // monitor must catch the very first stopped step.
  std::string j =
      test::room_json(8, 6, 2, 3, 0, "", R"("places": [{"id": "Here", "kind": "spot", "rect": [1, 2, 3, 4]}])");
  const Level L = test::level_from_json(with_task(j, R"("task": {"kind": "goto", "place": "Here"})", ""));
  const EpisodeResult r = run_episode(L, {1, {}});
  CHECK(r.passed);
  CHECK(r.sim_time_s < 0.1);
  REQUIRE_FALSE(r.events.empty());
  CHECK(r.events.back().what == "arrived at Here");
}

TEST_CASE("episode: a goto that is never reached fails on the time limit", "[episode]") {
  std::string j =
      test::room_json(8, 6, 2, 3, 0, "", R"("places": [{"id": "Far", "kind": "spot", "rect": [7, 5, 7.8, 5.8]}])");
  const Level L = test::level_from_json(
      with_task(j, R"("task": {"kind": "goto", "place": "Far"})", R"("pass": {"time_limit_s": 5})"));
  const EpisodeResult r = run_episode(L, {1, {}});
  CHECK_FALSE(r.passed);
  CHECK(r.sim_time_s == Approx(5.0).margin(1e-9));
  CHECK_FALSE(find_check(r, "time_limit_s")->value.has_value());
}

TEST_CASE("episode: episode.json has the documented keys", "[episode]") {
  const Level L = test::level_from_json(
      with_task(test::room_json(8, 6, 2, 3, 0), R"("task": {"kind": "wander", "duration_s": 2})", ""));
  const auto j = to_json(run_episode(L, {5, {}}));
  for (const char* key : {"level", "seed", "passed", "checks", "sim_time_s", "wall_time_s", "events", "metrics"})
    CHECK(j.contains(key));
  CHECK(j["seed"] == 5);
  CHECK(j["checks"][0].contains("limit"));
  CHECK(j["metrics"].contains("path_length_m"));
}

TEST_CASE("episode: a fetch reports smoothness, slosh, the coffee's temperature and the time in each phase",
          "[episode]") {
  // The coffee run as drawn (no per-seed disturbances), on the first of seeds 1-6 where the
  // coffee comes home (the metrics, not the pass rate, are what this tests).
  const Level L = as_drawn(load_level(test::source_path("levels/coffee_run.json")).level);
  EpisodeResult r;
  bool delivered = false;
  for (std::uint64_t seed = 1; seed <= 6 && !delivered; ++seed) {
    r = run_episode(L, {seed, {}});
    delivered =
        std::any_of(r.events.begin(), r.events.end(), [](const Event& e) { return e.what.rfind("delivered", 0) == 0; });
  }
  REQUIRE(delivered);
  const auto& m = r.metrics;
  REQUIRE(m.contains("phase_s"));
  const double to_pickup = m["phase_s"]["to_pickup"], handoff = m["phase_s"]["handoff"],
               to_deliver = m["phase_s"]["to_deliver"];
  CHECK(handoff == Approx(L.task.spec.handoff_s).margin(0.2));  // the pour, once
  CHECK(to_pickup > 60);
  CHECK(to_deliver > 60);
  CHECK(to_pickup + handoff + to_deliver == Approx(r.sim_time_s).margin(0.2));
  // Newton cooling over the carrying time: T = Ta + (T0 - Ta) exp(-t / tau).
  const auto& c = L.task.coffee;
  const double expect = c.ambient_c + (c.poured_c - c.ambient_c) * std::exp(-to_deliver / c.cooling_tau_s);
  CHECK(double(m["coffee_at_delivery_c"]) == Approx(expect).margin(0.3));
  CHECK(double(m["max_slosh_fraction"]) > 0.0);
  // A spill is the wave past the freeboard: the fraction passes 1 exactly when coffee was lost.
  CHECK((double(m["max_slosh_fraction"]) >= 1.0) == (double(m["spilled_ml"]) > 0.0));
  CHECK(double(m["ldlj"]) < 0);
  CHECK(double(m["path_irregularity_rad_per_m"]) > 0);
}

TEST_CASE("episode: stepping to each control cycle from outside is run_episode's episode", "[episode][determinism]") {
  const Level L = load_level(test::source_path("levels/closed_door.json")).level;
  EpisodeOptions opt;
  opt.seed = 2;
  const EpisodeResult whole = run_episode(L, opt);
  Episode e(L, opt);
  int cycles = 0;
  std::size_t readings = 0;
  while (e.advance_to_control()) {
    readings += e.world().perception_of(e.world().robot()).sonar.size();
    e.finish_control_step();
    ++cycles;
  }
  const EpisodeResult outside = e.result();
  CHECK(outside.metrics["state_hash"] == whole.metrics["state_hash"]);
  CHECK(outside.passed == whole.passed);
  CHECK(outside.sim_time_s == whole.sim_time_s);
  CHECK(cycles == static_cast<int>(std::floor(whole.sim_time_s * 10 + 1e-6)));
  CHECK(readings > 0);
  CHECK_FALSE(e.step());  // over: nothing more happens
}

TEST_CASE("episode: the task's target place follows the fetch's phases", "[episode]") {
  const Level L = load_level(test::source_path("levels/coffee_run.json")).level;
  EpisodeOptions opt;
  opt.seed = 1;
  Episode e(L, opt);
  CHECK(e.target_place() == L.task.spec.pickup);
  bool saw_deliver = false;
  while (e.step())
    if (e.target_place() == L.task.spec.deliver) saw_deliver = true;
  if (e.result().passed) CHECK(e.task_done());
  CHECK(saw_deliver == e.result().metrics["coffee_loaded"].get<bool>());
}

namespace {
// A mind that says, at its first cycle, that both doors of the level are closed.
class SaysDoorsClosed final : public edi::Mind {
public:
  edi::Command step(const edi::Perception&) override {
    using K = edi::MindEvent::Kind;
    if (view_.events.empty())
      view_.events = {{K::door_seen_closed, {"Open-door"}, {}}, {K::door_seen_closed, {"Shut-door"}, {}}};
    return {};
  }
  [[nodiscard]] const edi::MindView& view() const override { return view_; }
  [[nodiscard]] std::string name() const override { return "says-doors-closed"; }

private:
  edi::MindView view_;
};
}  // namespace

TEST_CASE("episode: a door the mind sees closed while it stands open is counted as a wrong belief", "[episode]") {
  const Level L = test::level_from_json(R"({"format": "edi-level/1", "name": "two_doors", "size": [10, 6],
    "walls": [{"points": [[0, 0], [10, 0], [10, 6], [0, 6]], "closed": true}, {"points": [[5, 0], [5, 6]]}],
    "places": [{"id": "A", "kind": "room", "rect": [0, 0, 5, 6]}, {"id": "B", "kind": "room", "rect": [5, 0, 10, 6]}],
    "doors": [{"id": "Open-door", "at": [5, 1.5], "width": 0.9},
              {"id": "Shut-door", "at": [5, 4.5], "width": 0.9, "state": "closed"}],
    "robot": {"at": [2, 3]}, "task": {"kind": "wander", "duration_s": 2}})");
  EpisodeOptions opt;
  opt.mind_factory = [](const edi::MindSetup&) { return std::make_unique<SaysDoorsClosed>(); };
  const EpisodeResult r = run_episode(L, opt);
  CHECK(r.metrics["doors_seen_closed_open"] == 1);  // the open one; the shut one was right
  // The log holds the mind's events as their sentences, each with its kind's name.
  const auto j = to_json(r);
  int seen = 0;
  for (const auto& e : j["events"])
    if (e["kind"] == "door_seen_closed") {
      CHECK((e["what"] == "door Open-door seen closed" || e["what"] == "door Shut-door seen closed"));
      ++seen;
    }
  CHECK(seen == 2);
}

// The fetch's phases, driven by the load cell: to the pickup, the wait, home, the hand-over.
#include "edi/behaviors/fetch_sequencer.hpp"

#include <catch2/catch.hpp>

using namespace edi;
using namespace edi::behaviors;

TEST_CASE("fetch: stopped at the pickup it waits, the cup full it delivers, the coffee not taken it stands elsewhere",
          "[mind][fetch]") {
  MindSetup s;
  s.map.size = {10, 5};
  s.map.places.push_back({"Room", PlaceKind::room, {0, 0, 10, 5}, 0});
  s.map.places.push_back({"Bar", PlaceKind::spot, {1, 2, 1.6, 2.6}, 0});
  s.map.places.push_back({"Desk", PlaceKind::spot, {8, 2, 8.6, 2.6}, 0});
  s.task.kind = TaskSpec::Kind::fetch;
  s.task.pickup = "Bar";
  s.task.deliver = "Desk";
  s.task.handoff_s = 5;
  Descriptors descriptors(s.map);
  const PathGrid paths(s.map, 0.25);
  std::vector<MindEvent> events;
  std::string at = "Bar";
  Perception p;
  p.cup_full = false;
  FetchSequencer fetch(s.task);
  auto cycle = [&] {
    p.time_s += 0.1;
    return fetch.update({p,
                         {1.3, 2.3, 0},
                         [&](const std::string& place) { return place == at ? 1.0 : 0.0; },
                         descriptors,
                         paths,
                         events});
  };
  CHECK(cycle() == FetchSequencer::Change::none);
  CHECK(cycle() == FetchSequencer::Change::none);
  CHECK(fetch.phase() == FetchPhase::fetching);
  CHECK(cycle() == FetchSequencer::Change::none);  // stopped three cycles: waiting for the pour
  CHECK(fetch.phase() == FetchPhase::waiting);
  p.cup_full = true;
  CHECK(cycle() == FetchSequencer::Change::served);
  CHECK(fetch.delivering());
  // At the delivery, stopped, the cup still heavy 2 s on: not there. The spot moves.
  at = "Desk";
  const Vec2 desk = descriptors.place("Desk")->rect.center();
  FetchSequencer::Change change = FetchSequencer::Change::none;
  for (int k = 0; k < 30 && change == FetchSequencer::Change::none; ++k) change = cycle();
  CHECK(change == FetchSequencer::Change::spot_moved);
  REQUIRE(events.size() == 1);
  CHECK(events[0].kind == MindEvent::Kind::not_taken);
  CHECK(events[0].ids == std::vector<std::string>{"Desk"});
  CHECK((descriptors.place("Desk")->rect.center() - desk).norm() == Approx(0.35).margin(1e-9));
  // A goto task has no phases beyond fetching.
  TaskSpec go = s.task;
  go.kind = TaskSpec::Kind::go_to;
  FetchSequencer none(go);
  for (int k = 0; k < 10; ++k)
    CHECK(none.update({p, {1.3, 2.3, 0}, [](const std::string&) { return 1.0; }, descriptors, paths, events}) ==
          FetchSequencer::Change::none);
  CHECK(none.phase() == FetchPhase::fetching);
}

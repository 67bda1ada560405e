// A mind's events are data; their sentences are made in one place (describe).
#include "edi/core/mind_event.hpp"

#include <catch2/catch.hpp>

#include <set>
#include <string>

using namespace edi;
using K = MindEvent::Kind;

TEST_CASE("events: every kind of mind event reads as its sentence, and its kind's name is stable", "[core][events]") {
  CHECK(describe({K::no_place, {"Bar"}, {}}) == "no plan: the map has no place 'Bar'");
  CHECK(describe({K::no_way, {"Desk", "reached(Desk)"}, {}}) ==
        "no plan: 'Desk' cannot be reached over the doors the map believes open (goal reached(Desk))");
  CHECK(describe({K::replan, {}, {}}) == "replan");
  CHECK(describe({K::replan, {"D1", "D5"}, {}}) == "replan via D1, D5");
  CHECK(describe({K::uncovered, {}, {}}) == "no rule of the plan holds here");
  CHECK(describe({K::door_seen_closed, {"Door-Main"}, {}}) == "door Door-Main seen closed");
  CHECK(describe({K::no_opening, {"D3"}, {}}) == "no opening found for D3 along its wall");
  CHECK(describe({K::no_progress, {}, {60}}) == "no progress for 60 s");
  CHECK(describe({K::no_progress, {"D2"}, {60}}) == "no progress for 60 s at D2");
  CHECK(describe({K::not_served, {"Bar"}, {34.6}}) == "not served at Bar: trying 35 cm from where it was believed");
  CHECK(describe({K::not_taken, {"Desk"}, {70}}) == "not taken at Desk: trying 70 cm from where it was believed");
  CHECK(describe({K::stalled, {}, {}}) == "stalled: turning on the spot to the free way");
  // The names episode.json carries: one per kind, none the same.
  std::set<std::string> names;
  for (const K k : {K::no_place, K::no_way, K::replan, K::uncovered, K::door_seen_closed, K::no_opening, K::no_progress,
                    K::not_served, K::not_taken, K::stalled})
    names.insert(std::string(kind_name(k)));
  CHECK(names.size() == 10);
  CHECK(kind_name(K::door_seen_closed) == "door_seen_closed");
}

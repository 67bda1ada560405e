// The coffee: cooling, the first slosh mode, and spills.
#include "edi/engine/cup.hpp"
#include "support/test_world.hpp"

#include <box2d/box2d.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace edi;
using namespace edi::engine;

namespace {
Level cup_level() {
  std::string j = test::room_json(20, 6, 3, 3, 0, "",
                                  R"("places": [{"id": "A", "kind": "spot", "rect": [2, 2, 4, 4]},
                                                {"id": "B", "kind": "spot", "rect": [15, 2, 17, 4]}])");
  const auto t = j.find(R"("task")");
  j.replace(t, j.find('}', t) + 1 - t, R"("task": {"kind": "fetch", "pickup": "A", "deliver": "B"})");
  return test::level_from_json(j);
}
void fill(World& w) {
  auto& cup = w.cups.get(w.robot());
  cup.filled = true;
  cup.filled_at_s = w.time_s();
  cup.temperature_c = cup.def.poured_c;
}
}  // namespace

TEST_CASE("cup: the first slosh mode of a 4 cm cup filled 8 cm is about 3.4 Hz", "[cup]") {
  CoffeeDef c;
  CHECK(slosh_omega(c) / (2 * std::numbers::pi) == Approx(3.4).margin(0.1));
}

TEST_CASE("cup: coffee cools by Newton's law from the pour", "[cup]") {
  World w(cup_level(), {1, false});
  fill(w);
  test::drive_for(w, 600, 0, 0);
  const auto& cup = w.cups.get(w.robot());
  CHECK(cup.temperature_c == Approx(21 + 64 * std::exp(-600.0 / 1200)).margin(0.05));
  CHECK(cup.spilled_ml == 0.0);
}

TEST_CASE("cup: driving within the velocity layer's limits does not spill", "[cup]") {
  World w(cup_level(), {1, false});
  fill(w);
  test::drive_for(w, 5, 0.6, 0);
  test::drive_for(w, 3, 0.0, 0);
  const auto& cup = w.cups.get(w.robot());
  CHECK(cup.max_wave_m > 0.001);
  CHECK(cup.max_wave_m < cup.def.freeboard_m);
  CHECK(cup.spilled_ml == 0.0);
}

TEST_CASE("cup: a sudden stop spills and logs the spill", "[cup]") {
  World w(cup_level(), {1, false});
  fill(w);
  test::drive_for(w, 3, 0.6, 0);
  // Stop dead in one step, as in a crash.
  w.bodies.get(w.robot()).body->SetLinearVelocity({0, 0});
  test::drive_for(w, 2, 0, 0);
  const auto& cup = w.cups.get(w.robot());
  CHECK(cup.spilled_ml > 0.0);
  REQUIRE_FALSE(w.events().empty());
  CHECK(w.events().front().what.rfind("spill", 0) == 0);
}

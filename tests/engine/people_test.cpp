// People: walkers follow their waypoints and yield to the robot; standing people sway.
#include "support/test_world.hpp"

#include <box2d/box2d.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace edi;
using namespace edi::engine;

namespace {
Vec2 person_position(const World& w, std::size_t i) {
  const auto* b = w.bodies.get(w.walkers.owner(i)).body;
  return {b->GetPosition().x, b->GetPosition().y};
}
}  // namespace

TEST_CASE("people: a walker waits for a robot standing in its way instead of walking into it", "[people]") {
  // A 3 m wide corridor; Edi stands in the middle of the walker's path.
  World w(
      test::level_from_json(test::room_json(
          20, 3, 10, 1.5, 180, "", R"("people": [{"at": [2, 1.5], "path": [[2, 1.5], [18, 1.5]], "loop": false}])")),
      {1, false});
  double min_clearance = INFINITY;
  for (int i = 0; i < 10 * 60; ++i) {  // it walks the 7 m in 6 s, and has waited 4 s
    w.step();
    min_clearance = std::min(min_clearance, (person_position(w, 0) - w.robot_pose().position()).norm() - 0.5);
  }
  CHECK(w.scoring().collisions == 0);
  CHECK(min_clearance > 0.3);
  CHECK(person_position(w, 0).x() < 10);
  CHECK(person_position(w, 0).x() > 8);  // it did come close, then waited
  CHECK(w.walkers.at(0).yield_factor == Approx(0.0).margin(0.05));
}

TEST_CASE("people: a walker the robot blocks for long turns back, and comes again once the way is clear", "[people]") {
  // A corridor 1.4 m wide: no way past Edi, who stands on the walker's way at x = 10,
  // facing along it. People do not wait for ever: after a few seconds the walker goes back
  // to where it came from, waits there, and comes again. Edi, waiting for it in turn, is not
  // left standing with it. Once Edi has driven on past the path's end, the walker walks it
  // to the end.
  World w(
      test::level_from_json(test::room_json(
          20, 1.4, 10, 0.7, 0, "", R"("people": [{"at": [2, 0.7], "path": [[2, 0.7], [12, 0.7]], "loop": false}])")),
      {1, false});
  double min_clearance = INFINITY, closest_x = 0, back_to_x = INFINITY, then_again_x = 0;
  for (int i = 0; i < 30 * 60; ++i) {
    w.step();
    const Vec2 p = person_position(w, 0);
    min_clearance = std::min(min_clearance, (p - w.robot_pose().position()).norm() - 0.5);
    closest_x = std::max(closest_x, p.x());
    if (closest_x > 8) back_to_x = std::min(back_to_x, p.x());
    if (back_to_x < 3) then_again_x = std::max(then_again_x, p.x());
  }
  CHECK(w.scoring().collisions == 0);
  CHECK(min_clearance > 0.3);
  CHECK(closest_x > 8);     // it came close,
  CHECK(back_to_x < 3);     // turned back to where it came from,
  CHECK(then_again_x > 6);  // and came again
  CHECK_FALSE(w.walkers.at(0).finished);
  test::drive_for(w, 8, 0.6, 0);  // Edi drives on, off the end of the walker's path
  test::drive_for(w, 20, 0, 0);
  CHECK(w.walkers.at(0).finished);
  CHECK(w.scoring().collisions == 0);
}

TEST_CASE("people: a walker meeting the robot steps aside, away from it, and passes", "[people]") {
  // A corridor 2 m wide (the room's walls); the walker comes down its middle, Edi stands
  // 0.55 m off it, close to the wall on the walker's left. Walking on down the middle, the
  // walker would pass 0.05 m from Edi (and it waited for Edi, still "ahead", to move). It
  // steps to its right, away from Edi, passes with room to spare, and walks on to its
  // path's end. Mirrored (Edi to the walker's right), it steps left.
  for (const double side : {1.0, -1.0}) {
    INFO("Edi on the walker's " << (side > 0 ? "left" : "right"));
    const double ey = 1.0 + side * 0.55;
    World w(test::level_from_json(test::room_json(
                20, 2, 10, ey, 180, "",
                R"("people": [{"at": [2, 1], "path": [[2, 1], [18, 1]], "loop": false, "speed_mps": 0.8}])")),
            {1, false});
    double min_clearance = INFINITY, most_aside = 0;
    for (int i = 0; i < 30 * 60; ++i) {
      w.step();
      const Vec2 p = person_position(w, 0);
      min_clearance = std::min(min_clearance, (p - w.robot_pose().position()).norm() - 0.5);
      most_aside = std::max(most_aside, -side * (p.y() - 1.0));
    }
    CHECK(w.scoring().collisions == 0);
    CHECK(min_clearance > 0.15);
    CHECK(most_aside > 0.15);  // away from Edi
    CHECK(w.walkers.at(0).finished);
  }
}

TEST_CASE("people: a walker whose way is clear walks its path to the end", "[people]") {
  World w(test::level_from_json(test::room_json(
              20, 4, 10, 0.6, 0, "",
              R"("people": [{"at": [2, 3], "path": [[2, 3], [18, 3]], "loop": false, "speed_mps": 1.0}])")),
          {1, false});
  test::drive_for(w, 20, 0, 0);
  CHECK(person_position(w, 0).x() == Approx(18).margin(0.15));
  CHECK(w.walkers.at(0).finished);
  CHECK(w.scoring().min_clearance_people_m > 1.5);
}

TEST_CASE("people: a walker pauses at its waypoints and loops", "[people]") {
  World w(test::level_from_json(test::room_json(
              20, 4, 10, 0.6, 0, "",
              R"("people": [{"at": [4, 3], "path": [[4, 3], [8, 3]], "speed_mps": 1.0, "pause_s": 3}])")),
          {1, false});
  test::drive_for(w, 3.0, 0, 0);  // arrives at (4, 3) at once, pauses 3 s
  CHECK(person_position(w, 0).x() < 4.2);
  test::drive_for(w, 6.0, 0, 0);  // walks to 8 (about 4 s), pauses
  CHECK(person_position(w, 0).x() == Approx(8).margin(0.2));
  test::drive_for(w, 7.0, 0, 0);  // and back toward 4
  CHECK(person_position(w, 0).x() < 5.5);
}

TEST_CASE("people: a standing person sways within sway_m of where they stand", "[people]") {
  World w(test::level_from_json(test::room_json(10, 6, 2, 1, 0, "", R"("people": [{"at": [5, 3], "sway_m": 0.1}])")),
          {3, false});
  double max_off = 0;
  for (int i = 0; i < 30 * 60; ++i) {
    w.step();
    max_off = std::max(max_off, (person_position(w, 0) - Vec2(5, 3)).norm());
  }
  CHECK(max_off > 0.03);
  CHECK(max_off < 0.1 * std::hypot(1.0, 0.6) + 0.02);
}

TEST_CASE("people: a standing person's sway has no preferred direction of the floor", "[people]") {
  // Away from walls, over seeds, a person sways as much along the floor's x as along its y
  // (a seeded axis); by a wall, along the wall, whichever way the wall runs. Swaying along
  // x for everyone, a corridor drawn along y had its people sway across it, into the
  // robot's way, and the coffee run turned a quarter turn failed more often for passing
  // one of them too close.
  double along_x = 0, along_y = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    World w(test::level_from_json(test::room_json(10, 6, 2, 1, 0, "", R"("people": [{"at": [5, 3], "sway_m": 0.1}])")),
            {seed, false});
    for (int i = 0; i < 20 * 60; ++i) {
      w.step();
      const Vec2 d = person_position(w, 0) - Vec2(5, 3);
      along_x += d.x() * d.x();
      along_y += d.y() * d.y();
    }
  }
  CHECK(along_x / along_y > 0.7);
  CHECK(along_x / along_y < 1.4);
}

TEST_CASE("people: a person standing by a wall sways along it", "[people]") {
  // Beside a wall along y (x = 0.5 m from the room's west wall), the sway is along y.
  for (const std::uint64_t seed : {1, 2, 3}) {
    World w(
        test::level_from_json(test::room_json(6, 10, 4, 1, 0, "", R"("people": [{"at": [0.6, 5], "sway_m": 0.1}])")),
        {seed, false});
    double along = 0, across = 0;
    for (int i = 0; i < 20 * 60; ++i) {
      w.step();
      const Vec2 d = person_position(w, 0) - Vec2(0.6, 5);
      across += d.x() * d.x();
      along += d.y() * d.y();
    }
    CHECK(along > 2 * across);
  }
}

TEST_CASE("people: a walker keeps clear of a robot closing in on it from the side", "[people]") {
  // A room 10 m by 4 m; a walker goes along y = 2 at 0.6 m/s while Edi, 1.1 m to the side
  // of its way, drives across it at 0.2 m/s. Edi starts at one of several moments, so that
  // it comes up beside the walker (not ahead of it, where the walker yields) at some of them.
  // The walker moves off, and nobody is touched.
  for (int delay_s = 0; delay_s <= 8; ++delay_s) {
    INFO("Edi starts after " << delay_s << " s");
    World w(test::level_from_json(test::room_json(
                10, 4, 5, 0.9, 90, "",
                R"("people": [{"at": [1, 2], "path": [[1, 2], [9, 2]], "loop": false, "speed_mps": 0.6}])")),
            {1, false});
    test::drive_for(w, delay_s, 0, 0);
    test::drive_for(w, 8, 0.2, 0);
    CHECK(w.scoring().collisions == 0);
  }
}

TEST_CASE(
    "people: a person touching nothing steps off the solver exactly as Box2D steps it, and is back in it "
    "before it touches",
    "[people]") {
  // A room with all that a person meets: a wall one stands by and sways along, a wall
  // another walks into at its path's end, a person walked into, and Edi driven into a cart
  // and across a walker's way. Stepped with people off the solver while they touch nothing,
  // and with every person in Box2D's solver throughout: the same state, bit for bit, at
  // every step, and the same collisions; and the people were off the solver for most of the
  // steps and back in it, touching, for some.
  const std::string people = R"("people": [
      {"id": "by-wall", "at": [0.5, 3], "sway_m": 0.15},
      {"id": "into-wall", "at": [3, 5], "path": [[3, 5], [3, 5.95]], "speed_mps": 0.8, "start_s": 1},
      {"id": "crosser", "at": [6, 1], "path": [[6, 1], [6, 5]], "speed_mps": 1.2, "loop": true},
      {"id": "standing", "at": [8.5, 3], "sway_m": 0.05},
      {"id": "into-person", "at": [8.5, 0.6], "path": [[8.5, 0.6], [8.5, 3]], "speed_mps": 0.7, "start_s": 2}],
    "carts": [{"id": "cart", "center": [4.5, 3.2], "size": [0.9, 0.5], "mass_kg": 40}])";
  const Level L = test::level_from_json(test::room_json(10, 6, 2, 3.2, 0, "", people));
  World off(L, {1, false}), on(L, {1, false, {}, false});
  int steps_off = 0, steps_touching = 0;
  const auto walkers = off.walkers.size();
  for (int i = 0; i < 20 * 60; ++i) {
    // Edi drives east, pushing the cart, across the crosser's way.
    for (World* w : {&off, &on}) w->command_robot({i < 12 * 60 ? 0.4 : 0.0, 0.0});
    off.step();
    on.step();
    REQUIRE(off.state_hash() == on.state_hash());
    for (std::size_t k = 0; k < walkers; ++k) {
      const b2Body* b = off.bodies.get(off.walkers.owner(k)).body;
      steps_off += !b->IsEnabled();
      for (const b2ContactEdge* c = b->IsEnabled() ? b->GetContactList() : nullptr; c; c = c->next)
        if (c->contact->IsTouching()) {
          ++steps_touching;
          break;
        }
    }
  }
  CHECK(off.scoring().collisions == on.scoring().collisions);
  CHECK(off.scoring().collisions > 0);  // (Edi pushed the cart)
  CHECK(steps_off > 20 * 60 * static_cast<int>(walkers) / 4);
  CHECK(steps_touching > 60);
}

TEST_CASE("people: a standing person's sway turns its phase on as the sine of the time would", "[people]") {
  // The sway's phase is turned on by one step's angle each step rather than worked out from
  // the time by two sines; an hour on, it is where the sines put it.
  World w(test::level_from_json(test::room_json(10, 6, 2, 1, 0, "", R"("people": [{"at": [5, 3], "sway_m": 0.1}])")),
          {1, false});
  for (int i = 0; i < 3600 * 60; ++i) w.step();
  const WalkerComp& p = w.walkers.at(0);
  // (The phase the sway last used: that of the step before the last.)
  const double ph = 2.0 * M_PI * p.sway_freq_hz * (w.time_s() - kPhysicsDt_s) + p.sway_phase_rad;
  CHECK(p.sway_phase.x() == Approx(std::cos(ph)).margin(1e-9));
  CHECK(p.sway_phase.y() == Approx(std::sin(ph)).margin(1e-9));
  CHECK(p.sway_phase2.y() == Approx(std::sin(1.7 * ph + 1.0)).margin(1e-9));
  CHECK(p.sway_phase.norm() == Approx(1.0).margin(1e-12));
}

TEST_CASE("people: a door closing on a person off the solver puts them back in it", "[people]") {
  // A room split at x = 5 by a wall with a door that closes at 2 s, as a walker steps
  // through it: the leaf comes down on a person off the solver, whose gap to the static
  // shapes was measured with the door open. The same state, bit for bit, as with everyone in
  // Box2D's solver throughout, and the walker is pushed off the leaf as Box2D pushes.
  std::string j = test::room_json(10, 6, 2, 1, 0, "",
                                  R"("places": [{"id": "West", "kind": "room", "rect": [0, 0, 5, 6]},
                                                {"id": "East", "kind": "room", "rect": [5, 0, 10, 6]}],
                                     "doors": [{"id": "D", "at": [5, 3], "width": 1.2,
                                                "events": [{"at_s": 2, "state": "closed"}]}],
                                     "people": [{"id": "through", "at": [3.6, 3], "path": [[3.6, 3], [8, 3]],
                                                 "speed_mps": 0.7, "loop": false}])");
  j.insert(j.find("\"closed\": true}") + 15, R"(, {"points": [[5, 0], [5, 6]]})");
  const Level L = test::level_from_json(j);
  World off(L, {1, false}), on(L, {1, false, {}, false});
  const b2Body* walker = off.bodies.get(off.walkers.owner(0)).body;
  bool off_before = false, on_after = false;
  for (int i = 0; i < 4 * 60; ++i) {
    off.step();
    on.step();
    REQUIRE(off.state_hash() == on.state_hash());
    if (off.time_s() < 1.9) off_before = off_before || !walker->IsEnabled();
    if (off.time_s() > 2.0 && off.time_s() < 2.2) on_after = on_after || walker->IsEnabled();
  }
  CHECK(off_before);
  CHECK(on_after);
}

TEST_CASE("people: in a crowd of more than 64 moving bodies people stay in Box2D's solver", "[people]") {
  // Each person off the solver is looked at against every moving body each step, which in
  // a crowd costs more than the solver it saves: beyond 64 moving bodies, nobody leaves it.
  const auto crowd = [](int n) {
    std::string people = R"("people": [)";
    for (int k = 0; k < n; ++k)
      people += (k ? ", " : "") + std::string(R"({"at": [)") + std::to_string(2 + 1.5 * (k % 10)) + ", " +
                std::to_string(4 + 1.5 * (k / 10)) + R"(], "sway_m": 0.05})";
    return test::level_from_json(test::room_json(20, 16, 1, 1, 0, "", people + "]"));
  };
  const auto off_solver = [](const Level& L) {
    World w(L, {1, false});
    for (int i = 0; i < 10; ++i) w.step();
    int off = 0;
    for (std::size_t k = 0; k < w.walkers.size(); ++k) off += !w.bodies.get(w.walkers.owner(k)).body->IsEnabled();
    return off;
  };
  CHECK(off_solver(crowd(60)) == 60);  // (61 moving bodies with the robot)
  CHECK(off_solver(crowd(70)) == 0);
}

// Building the world from a level: walls with door gaps, carts with floor friction.
#include "edi/engine/level_geometry.hpp"
#include "edi/engine/level_loader.hpp"
#include "support/test_world.hpp"

#include <box2d/box2d.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace edi;
using namespace edi::engine;

TEST_CASE("world: each door's gap is cut out of the wall under it", "[world]") {
  // One straight 10 m wall with two 1 m doors: three solid pieces, 8 m of wall in all.
  std::string j = test::room_json(
      12, 6, 2, 3, 0, "", R"("doors": [{"id": "A", "at": [3, 6], "width": 1}, {"id": "B", "at": [8, 6], "width": 1}])");
  const Level L = test::level_from_json(j);
  const auto pieces = cut_walls(L, [](const DoorDef&) { return true; });
  int on_top = 0;
  double length = 0;
  for (const auto& p : pieces)
    if (std::abs(p.a.y() - 6) < 1e-9 && std::abs(p.b.y() - 6) < 1e-9) {
      ++on_top;
      length += (p.b - p.a).norm();
    }
  CHECK(on_top == 3);
  CHECK(length == Approx(12 - 2 + 0.15).margin(1e-9));  // corners lengthened by half the thickness each
}

TEST_CASE("world: a cart pushed by the robot moves a little and stops when let go", "[world][cart]") {
  World w(test::level_from_json(
              test::room_json(12, 6, 2, 3, 0, "", R"("carts": [{"id": "c", "center": [3.0, 3], "size": [0.5, 0.9]}])")),
          {1, false});
  const auto* cart = w.bodies.get(w.carts.owner(0)).body;
  test::drive_for(w, 3, 0.3, 0);
  const double pushed = cart->GetPosition().x - 3.0;
  CHECK(w.scoring().collisions >= 1);
  CHECK(pushed > 0.05);  // it gives way...
  CHECK(pushed < 0.9);   // ...but it is heavy: the robot could have gone 0.9 m
  test::drive_for(w, 0.5, -0.2, 0);
  test::drive_for(w, 2, 0, 0);
  const double rest = cart->GetPosition().x;
  test::drive_for(w, 2, 0, 0);
  CHECK(cart->GetPosition().x == Approx(rest).margin(1e-4));
  CHECK(cart->GetLinearVelocity().Length() < 1e-3);
}

TEST_CASE("world: a second robot is an obstacle the first one's sonar sees, with its own noise", "[world][robots]") {
  const Level L = test::level_from_json(test::room_json(12, 6, 2, 3, 0));
  World w(L, {1, false});
  const Entity other = w.add_robot({4, 3}, std::numbers::pi, nullptr);  // 2 m ahead, facing back
  CHECK(other != w.robot());
  CHECK(w.sonars.size() == 2);
  CHECK(w.minds.find(other) == nullptr);
  test::drive_for(w, 0.5, 0, 0);
  // Each one's front transducer sees the other, 2 m centre to centre, less two radii.
  const auto front = [&](Entity e) {
    for (const auto& r : w.sonars.get(e).latest)
      if (std::abs(r.angle_rad) < 0.2) return r.range_m;
    return -1.0;
  };
  const double gap = 2.0 - 2 * L.robot.radius_m;
  CHECK(front(w.robot()) == Approx(gap).margin(0.1));
  CHECK(front(other) == Approx(gap).margin(0.1));
  CHECK(front(w.robot()) != front(other));  // two noise streams, not one
  // Driven into each other, they collide: the level's robot scores it.
  w.drives.get(other).command = {0.3, 0};
  test::drive_for(w, 5, 0.3, 0);
  CHECK(w.scoring().collisions >= 1);
  const double apart = (w.robot_pose().position() -
                        Vec2{w.bodies.get(other).body->GetPosition().x, w.bodies.get(other).body->GetPosition().y})
                           .norm();
  CHECK(apart > 2 * L.robot.radius_m - 0.02);
}

TEST_CASE("world: Box2D's step timers are Edi's free stand-ins (engine/src/box2d_timer.cpp), so its profile reads zero",
          "[world]") {
  // With libbox2d's own timer each step's profile holds the milliseconds it took (more than
  // zero: a step with a robot and its walls takes microseconds).
  World w(test::level_from_json(test::room_json(6, 6, 2, 3, 0)), {1, false});
  for (int i = 0; i < 10; ++i) w.step();
  CHECK(w.physics().GetProfile().step == 0.0f);
}

TEST_CASE("world: stepping in halves is the same episode as step()", "[world][determinism]") {
  // A loop that answers for the mind from outside (edi.Env) steps the world as
  // step_sense(), mind_system() when due, step_act(): the same world, bit for bit.
  const Level L = load_level(test::source_path("levels/room5.json")).level;
  World whole(L, {4, true});
  World halves(L, {4, true});
  for (int i = 0; i < 1200; ++i) {
    whole.step();
    if (halves.step_sense()) {
      const auto seen = halves.perception_of(halves.robot());
      mind_system(halves);
      CHECK(halves.minds.get(halves.robot()).last_perception.sonar.size() == seen.sonar.size());
    }
    halves.step_act();
  }
  CHECK(whole.state_hash() == halves.state_hash());
  CHECK(whole.robot_pose().x_m == halves.robot_pose().x_m);
}

TEST_CASE("world: continuous collision is on only while a body could cross the thinnest shape in a step",
          "[world][physics]") {
  // A room split by a wall 2 cm thin, the robot (0.5 m across) 3 m before it.
  std::string j = test::room_json(12, 6, 3, 3, 0);
  j.insert(j.find("\"closed\": true}") + 15, R"(, {"points": [[6, 0.5], [6, 5.5]], "thickness": 0.02})");
  World w(test::level_from_json(j), {1, false});
  b2Body* robot = w.bodies.get(w.robot()).body;
  for (int i = 0; i < 30; ++i) w.step();
  // At rest nothing needs it: no time-of-impact searches.
  CHECK_FALSE(w.physics().GetContinuousPhysics());
  CHECK_FALSE(robot->IsBullet());
  // Thrown at the wall at 40 m/s (0.67 m a step, more than the robot and the wall together):
  // stepped without continuous collision it would pass through the wall between two steps.
  bool continuous = true, bullet = true;
  for (int i = 0; i < 20; ++i) {
    if (robot->GetPosition().x < 5.0) robot->SetLinearVelocity({40.0f, 0.0f});
    w.step();
    if (i == 0) continuous = w.physics().GetContinuousPhysics(), bullet = robot->IsBullet();
  }
  CHECK(continuous);
  CHECK(bullet);
  CHECK(robot->GetPosition().x < 6.0 - 0.25 + 0.02);  // stopped by the wall's near face
  CHECK(w.scoring().collisions >= 1);
}

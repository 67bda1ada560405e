#pragma once
// The components of the office world. Each lives in a Pool of the World.

#include "edi/core/mind.hpp"
#include "edi/engine/level.hpp"
#include "edi/engine/rng.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

class b2Body;
class b2Joint;

namespace edi::engine {

enum class BodyKind { wall, door, furniture, cart, person, robot };

/// Whether a body of this kind moves (a dynamic body): carts, people, robots.
[[nodiscard]] constexpr bool moves(BodyKind k) {
  return k == BodyKind::cart || k == BodyKind::person || k == BodyKind::robot;
}

[[nodiscard]] const char* to_string(BodyKind k);

/// A Box2D body owned by the world.
struct BodyComp {
  b2Body* body = nullptr;
  BodyKind kind = BodyKind::wall;
  std::string id;  ///< the level's id, or "" for walls
  // Worked out the first time they are needed (-1: not yet), as its shapes never change:
  double reach_m = -1.0;         ///< the radius round its origin that holds all its shapes
  double corner_reach_m = -1.0;  ///< how far its polygons' corners lie from its origin, the farthest
};

/// One of a body's shapes as it lies in the world now, in the engine's own types (what
/// render draws): a circle, or a convex polygon of up to 8 corners (Box2D's limit).
struct BodyShape {
  bool circle = false;
  Vec2 center{0, 0};      ///< a circle's centre
  double radius_m = 0.0;  ///< a circle's radius
  std::array<Vec2, 8> corners{};
  int corner_count = 0;  ///< a polygon's corners, counter-clockwise
};

/// Every shape of the body, world frame, into `out` (cleared first; reused by callers that
/// draw every frame).
void body_shapes(const BodyComp& body, std::vector<BodyShape>& out);
/// Whether the body takes part in the world now: a door's leaf is out of it while the door
/// is open.
[[nodiscard]] bool body_solid(const BodyComp& body);

/// The sonar ring and its pending readings.
struct SonarComp {
  SonarDef def;
  Rng rng;
  double next_fire_s = 0.0;
  std::vector<edi::SonarReading> pending;  ///< fired since the mind last read them
  std::vector<edi::SonarReading> latest;   ///< the last full ring, for rendering
  int rays_per_cone = 6;
  /// Worked out at the first firing (fire_sonar_ring): each transducer's mount, and its
  /// rays' directions (rays_per_cone each, transducer after transducer), robot frame.
  std::vector<Vec2> mounts, ray_dirs;
  double mounts_radius_m = 0.0;  ///< the robot's radius the mounts were placed at
  double cos_specular = 0.0;
};

/// Differential drive: the velocity layer between the mind's command and the wheels.
struct DriveComp {
  double half_track_m = 0.16;  ///< wheel distance from the axle's centre
  double max_speed_mps = 0.6;
  double max_turn_rps = 1.745;
  double max_accel_mps2 = 0.8;       ///< speed ramp
  double max_turn_accel_rps2 = 3.5;  ///< turn-rate ramp
  edi::Command command;              ///< what the mind asked for
  double speed_mps = 0.0;            ///< ramped set point
  double turn_rps = 0.0;
  double wheel_left_mps = 0.0;  ///< wheel surface speeds (what encoders measure)
  double wheel_right_mps = 0.0;
};

/// Wheel encoders, integrated between control cycles, with noise on each increment.
struct OdometryComp {
  OdometryDef def;
  Rng rng;
  double travel_left_m = 0.0;  ///< since the last control cycle
  double travel_right_m = 0.0;
  double last_wheel_left_mps = 0.0;  ///< wheel speeds during the previous step
  double last_wheel_right_mps = 0.0;
  Pose2 pose;                        ///< pure dead-reckoned pose, for metrics
  edi::OdometryIncrement increment;  ///< the last control cycle's, robot frame
};

/// The robot's mind, hosted as a component.
struct MindComp {
  std::unique_ptr<edi::Mind> mind;
  edi::Perception last_perception;  ///< what it was given last cycle (for rendering)
  std::size_t events_logged = 0;    ///< the mind's events already in the world's log
};

/// A person who walks a path or stands and sways.
struct WalkerComp {
  PersonDef def;
  std::size_t next_waypoint = 0;
  int direction = 1;  ///< for non-looping paths walked back and forth
  double pause_until_s = 0.0;
  double sway_phase_rad = 0.0;
  double sway_freq_hz = 0.2;
  double sway_axis_rad = 0.0;  ///< the direction of the sway's long axis (seeded: no direction of the floor preferred)
  Vec2 sway_axis{1, 0};        ///< ... as a unit vector (set with it: the sway's every step uses it)
  // The sway's two phases at step sway_step, as unit vectors turned by one step's angle a
  // step (people.cpp, advance_sway), and those turns.
  Vec2 sway_phase{1, 0}, sway_phase2{1, 0}, sway_turn{1, 0}, sway_turn2{1, 0};
  std::int64_t sway_step = -1;
  double yield_factor = 1.0;      ///< 1 walking freely, 0 waiting for the robot
  double waiting_since_s = -1.0;  ///< when it began to wait for the robot (-1: not waiting)
  bool turned_back = false;       ///< walking back to the waypoint it came from, its way blocked
  bool finished = false;
  // Off Box2D's solver while nothing solid is within reach (people_system).
  double static_gap_m = -1.0;          ///< the gap to the nearest static shape, measured at gap_at (-1: to measure)
  Vec2 gap_at{0, 0};                   ///< ... where it was measured
  std::uint64_t gap_epoch = 0;         ///< ... and in which arrangement of the static shapes
  std::int64_t measure_from_step = 0;  ///< a gap too small to leave the solver is measured again from this step
};

struct DoorComp {
  DoorDef def;
  DoorState state = DoorState::open;
  std::size_t next_event = 0;
};

struct CartComp {
  CartDef def;
  b2Joint* friction = nullptr;
};

struct ZoneComp {
  ZoneDef def;
};

/// The coffee cup on Edi's head: Newton cooling and a first-mode slosh oscillator.
struct CupComp {
  CoffeeDef def;
  bool filled = false;  ///< what the load cell reads: the coffee on board
  bool taken = false;   ///< delivered, and taken off
  double filled_at_s = 0.0;
  double temperature_c = 0.0;
  Vec2 slosh_m{0, 0};  ///< pendulum displacement (equivalent), meters
  Vec2 slosh_vel_mps{0, 0};
  double wave_m = 0.0;  ///< current wave height at the wall
  double max_wave_m = 0.0;
  double spilled_ml = 0.0;
  bool spilling = false;
  double spill_peak_m = 0.0;  ///< highest wave of the spill under way
  Vec2 last_velocity{0, 0};   ///< the robot's, one step ago
};

}  // namespace edi::engine

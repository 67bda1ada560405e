#pragma once
// The simulated office: a Box2D world (zero gravity, top-down) plus the entity pools, and
// the fixed-order systems that advance it by one physics step. Box2D's types stay inside
// the engine: this header only names them, and what render draws comes from
// body_shapes() in the engine's own types.

#include "edi/engine/components.hpp"
#include "edi/engine/ecs.hpp"
#include "edi/engine/level.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

class b2World;
class b2Body;

namespace edi::engine {

class SonarScene;

inline constexpr double kPhysicsDt_s = 1.0 / 60.0;                 ///< fixed physics step, s
inline constexpr int kStepsPerControl = 6;                         ///< control cycle every 6 steps: 10 Hz
inline constexpr double kGravity_mps2 = 9.81;                      ///< for wheel normal forces, m/s^2
inline constexpr double kFloorFriction = ZoneDef::kFloorFriction;  ///< friction off any zone

/// A line of the episode's log: when, what kind (a stable name: the world's own, such as
/// "door_closed" or "spill", or a mind event's kind_name), and the sentence.
struct Event {
  double t_s = 0.0;
  std::string what;
  std::string kind;
};

/// Ground-truth scores the mind never sees.
struct Scoring {
  int collisions = 0;
  double min_clearance_people_m = INFINITY;
  std::string closest_person;  ///< who, and when, for a level author chasing a near miss
  double closest_person_at_s = 0.0;
  double path_length_m = 0.0;
  Vec2 last_position{0, 0};
  /// Times the mind said a door was closed ("door D seen closed") while it stood open: a
  /// belief the world contradicts, counted for the suite (mind_system).
  int doors_seen_closed_open = 0;
};

struct WorldDef {
  std::uint64_t seed = 1;
  /// Host a mind built from the level. Tests that drive the robot by hand turn this off.
  bool with_mind = true;
  /// Builds the mind; empty means the registry's default mind (default_mind_type: `fuzzy` in
  /// every program that links edi_behaviors). Tests and comparisons plug in others.
  std::function<std::unique_ptr<edi::Mind>(const edi::MindSetup&)> mind_factory = {};
  /// Step a person touching nothing outside Box2D's solver, as Box2D would (people.cpp). The
  /// same episode either way; a test turns it off to show that.
  bool people_off_solver = true;
};

class World {
public:
  World(const Level& level, WorldDef def);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Advances by one fixed physics step, running: doors and people, physics, sensors,
  /// the mind (every kStepsPerControl steps), actuators.
  void step();
  /// step() in its two halves, for a mind that answers from outside the step (a Python
  /// loop): step_sense() runs doors, people, physics and the sensors and says whether a
  /// control cycle is due; then, when it is, mind_system(); then step_act() runs the
  /// actuators, the cup and scoring. step() is exactly step_sense(), mind_system() when
  /// due, step_act(): pinned by "world: stepping in halves is the same episode as step()"
  /// (tests/engine/world_test.cpp).
  bool step_sense();
  void step_act();
  /// What the robot's mind will be given at this control cycle, without consuming it.
  [[nodiscard]] edi::Perception perception_of(Entity robot) const;

  [[nodiscard]] double time_s() const { return static_cast<double>(steps_) * kPhysicsDt_s; }
  [[nodiscard]] std::int64_t steps() const { return steps_; }
  [[nodiscard]] const Level& level() const { return level_; }
  [[nodiscard]] std::uint64_t seed() const { return seed_; }
  [[nodiscard]] const WorldDef& def() const { return def_; }
  [[nodiscard]] Entity robot() const { return robot_; }
  [[nodiscard]] Pose2 robot_pose() const;
  [[nodiscard]] Vec2 robot_position() const;
  [[nodiscard]] Vec2 robot_velocity() const;
  [[nodiscard]] double robot_turn_rate() const;
  /// Floor friction at a point (zones override the default, last zone wins).
  [[nodiscard]] double friction_at(const Vec2& p) const;
  /// The door with this level id, or nullptr.
  [[nodiscard]] DoorComp* door(const std::string& id);

  /// Another robot as the level defines it (body, sonar, drive, odometry), at `at`, run by
  /// `mind` (none: it stands still unless driven). Its random streams are its own. The
  /// scores, the cup and robot() stay the level's robot's; the others are obstacles to it
  /// and it to them (many-robot arenas, the side-by-side with Enki).
  Entity add_robot(const Vec2& at, double heading_rad, std::unique_ptr<edi::Mind> mind);

  /// Drives the robot directly, bypassing the mind (tests and tools).
  void command_robot(const edi::Command& cmd);
  void log(std::string kind, std::string what) { events_.push_back({time_s(), std::move(what), std::move(kind)}); }

  [[nodiscard]] const std::vector<Event>& events() const { return events_; }
  [[nodiscard]] const Scoring& scoring() const { return scoring_; }
  Scoring& scoring() { return scoring_; }
  [[nodiscard]] b2World& physics() { return *physics_; }
  [[nodiscard]] const b2World& physics() const { return *physics_; }
  /// What the sonar casts against (engine/src/sonar_scene.hpp): built with the world.
  [[nodiscard]] SonarScene& sonar_scene() { return *sonar_scene_; }

  /// Counts the changes of the static shapes (a door's leaf coming or going): what was
  /// measured against them in an older arrangement is measured again.
  [[nodiscard]] std::uint64_t static_epoch() const { return static_epoch_; }
  void static_changed() { ++static_epoch_; }

  /// A hash of every body's exact state, for determinism tests.
  [[nodiscard]] std::uint64_t state_hash() const;

  EntityRegistry entities;
  Pool<BodyComp> bodies;
  Pool<SonarComp> sonars;
  Pool<DriveComp> drives;
  Pool<OdometryComp> odometries;
  Pool<MindComp> minds;
  Pool<WalkerComp> walkers;
  Pool<DoorComp> doors;
  Pool<CartComp> carts;
  Pool<ZoneComp> zones;
  Pool<CupComp> cups;
  /// The task's phase in words ("carrying the coffee to Office"), for the pictures' HUD: set
  /// by the episode's task monitor; empty where no episode runs a task.
  std::string task_phase;

private:
  class ContactListener;
  void build();
  void choose_continuous();
  b2Body* create_body(Entity e, bool dynamic, const Vec2& at, double angle_rad, BodyKind kind, const std::string& id);
  Entity add_static_piece(const Vec2& a, const Vec2& b, double thickness, BodyKind kind, const std::string& id);
  Entity spawn_robot(const Vec2& at, double heading_rad, std::unique_ptr<edi::Mind> mind, const std::string& streams);

  Level level_;
  std::uint64_t seed_;
  WorldDef def_;
  std::unique_ptr<b2World> physics_;
  std::unique_ptr<ContactListener> contacts_;
  std::unique_ptr<SonarScene> sonar_scene_;
  b2Body* ground_ = nullptr;
  Entity robot_;
  int extra_robots_ = 0;
  std::int64_t steps_ = 0;
  std::uint64_t static_epoch_ = 0;
  double thinnest_m_ = INFINITY;  ///< the thinnest shape in the world (choose_continuous)
  int thinnest_bodies_ = -1;      ///< ... when it held this many bodies (-1: not worked out)
  std::vector<Event> events_;
  Scoring scoring_;
};

// The systems, in the order World::step runs them.
void door_system(World& w);
void people_system(World& w);
void sonar_system(World& w);
void odometry_system(World& w);
void mind_system(World& w);
void drive_system(World& w);
void cup_system(World& w);
void scoring_system(World& w);

}  // namespace edi::engine

#pragma once
// The level, as loaded from an `edi-level/1` file (levels/level.schema.json).
// File units are meters, seconds and degrees; everything here is already in radians.
// The members' initializers are the format's defaults, the one C++ table of them: the
// parser (level_parse.cpp) keeps them where a key is absent, and the schema's `default`
// keys are held against them by "level format: the schema's defaults are the values a
// level without those keys gets" (tests/engine/level_loader_test.cpp). Defaults that
// depend on another key (a zone's friction on its kind, a task's duration on its kind,
// furniture absent from the map) are named constants here.
//
// Which parts are whose: the true world (walls, doors, furniture, carts, people, zones,
// the robot's body, sonar and odometry) is the World's; the map notes, map_noise,
// robot.belief, robot.localization and task.spec go to the mind, through the prior map
// and MindSetup (prior_map.hpp); pass and task.coffee are scoring's and the cup's.

#include "edi/core/geometry.hpp"
#include "edi/core/mind_setup.hpp"

#include <optional>
#include <string>
#include <vector>

namespace edi::engine {

using edi::DoorState;
using edi::PlaceKind;

/// What the robot's prior map says about one object (the per-object `map` key).
struct MapNote {
  bool known = true;
  Vec2 offset{0, 0};               ///< placed wrong by this much in the map
  double rotate_rad = 0.0;         ///< extension: rotated about the object's centre in the map
  std::optional<DoorState> state;  ///< doors: what the map believes
  bool position_unknown = false;   ///< doors: the map knows it exists, not where
};

struct WallDef {
  std::vector<Vec2> points;
  bool closed = false;
  double thickness_m = 0.15;
  MapNote map;
  std::string pointer;  ///< JSON Pointer of this wall in the file, for messages
};

struct PlaceDef {
  std::string id;
  PlaceKind kind = PlaceKind::room;
  Rect rect;
  MapNote map;
};

struct DoorEvent {
  double at_s = 0;
  DoorState state = DoorState::open;
};

struct DoorDef {
  std::string id;
  Vec2 at;
  double width_m = 0.9;
  DoorState state = DoorState::open;
  std::vector<DoorEvent> events;
  std::vector<std::string> connects;  ///< given, or derived by the loader
  MapNote map;
  // Filled by the loader: the wall the door sits in.
  int wall_index = -1;
  int segment_index = -1;
  double wall_angle_rad = 0.0;
  double wall_thickness_m = 0.15;
};

struct ObstacleDef {
  std::string id;
  bool circle = false;
  Vec2 center;
  Vec2 size{1, 1};
  double radius_m = 0.5;
  double angle_rad = 0.0;
  MapNote map;
};

struct CartDef {
  std::string id;
  Vec2 center;
  Vec2 size{0.9, 0.5};
  double angle_rad = 0.0;
  double mass_kg = 40.0;
};

struct PersonDef {
  std::string id;
  Vec2 at;
  double radius_m = 0.25;
  std::vector<Vec2> path;
  double speed_mps = 1.2;
  bool loop = true;
  double pause_s = 0.0;
  double start_s = 0.0;
  double sway_m = 0.0;
};

struct ZoneDef {
  std::string kind = "wet";
  Rect rect;
  double friction = kWetFriction;
  static constexpr double kWetFriction = 0.15;   ///< a wet zone's friction, unless it says
  static constexpr double kFloorFriction = 0.8;  ///< any other zone's: the floor's own
};

struct Transducer {
  double beam_rad = 0.0;   ///< beam axis, robot frame
  double mount_rad = 0.0;  ///< where on the body's rim it sits, robot frame
};

struct SonarDef {
  std::vector<Transducer> transducers;
  double range_m = 5.0;
  double min_range_m = 0.15;
  double cone_rad = deg_to_rad(25.0);  ///< full cone width
  double noise_m = 0.01;
  double noise_rel = 0.01;
  double specular_rad = deg_to_rad(60.0);
  double rate_hz = 10.0;
};

struct OdometryDef {
  double noise_rel = 0.01;
  double heading_noise_rad_per_m = deg_to_rad(0.5);
};

struct RobotDef {
  Vec2 at;
  double heading_rad = 0.0;
  double radius_m = 0.25;
  double max_speed_mps = 0.6;
  double max_turn_rps = deg_to_rad(100.0);
  SonarDef sonar;
  OdometryDef odometry;
  edi::Belief belief;  ///< pose is the true start unless the level says otherwise
  edi::LocalizationSpec localization;
};

struct MapNoiseDef {
  double position_noise_m = 0.0;
  double heading_noise_rad = 0.0;
  double max_offset_m = 0.0;  ///< from `disturbances.map_m`: each feature off by up to this, uniformly
};

/// `disturbances`: per-seed variation of the world, each a bound on how far things move
/// (uniformly, from where the level puts them). Applied by the World from the episode's
/// seed (stream "disturbances"), so a batch over seeds is a batch over worlds.
struct DisturbanceDef {
  double people_m = 0.0;  ///< each person's start and each waypoint of its path
  double carts_m = 0.0;   ///< each cart's centre
  double zones_m = 0.0;   ///< each edge of each zone, in or out
  [[nodiscard]] bool any() const { return people_m > 0 || carts_m > 0 || zones_m > 0; }
};

struct CoffeeDef {
  double poured_c = 85;
  double ambient_c = 21;
  double cooling_tau_s = 1200;
  double cup_radius_m = 0.04;
  double fill_m = 0.08;
  double freeboard_m = 0.008;
};

struct TaskDef {
  edi::TaskSpec spec;
  CoffeeDef coffee;
  // The format's defaults for what `spec` holds (TaskSpec is the mind's type, with none).
  static constexpr double kHandoff_s = 5.0;
  static constexpr double kDuration_s = 300.0;          ///< wander
  static constexpr double kLocalizeDuration_s = 120.0;  ///< localize
};

struct PassDef {
  double time_limit_s = 900;
  int max_collisions = 0;
  double min_clearance_people_m = 0.1;
  bool no_spill = true;
  double min_coffee_c = 60;
  double min_distance_m = 0;
  std::optional<double> max_position_error_m;
  std::optional<double> max_mean_position_error_m;
  std::optional<double> max_centerline_error_m;
  std::optional<double> max_rms_jerk_mps3;  ///< extension: smooth motion
};

struct Level {
  std::string file;  ///< where it was loaded from
  std::string name, title, description;
  unsigned long long seed = 1;
  Vec2 size{10, 10};
  std::vector<WallDef> walls;
  std::vector<PlaceDef> places;
  std::vector<DoorDef> doors;
  std::vector<ObstacleDef> furniture;
  std::vector<CartDef> carts;
  std::vector<PersonDef> people;
  std::vector<ZoneDef> zones;
  RobotDef robot;
  MapNoiseDef map_noise;
  DisturbanceDef disturbances;
  TaskDef task;
  PassDef pass;

  [[nodiscard]] const PlaceDef* place(const std::string& id) const {
    for (const auto& p : places)
      if (p.id == id) return &p;
    return nullptr;
  }
};

/// The world of episode `seed`: the level with its disturbances drawn (the level itself when
/// it has none). A body is moved only to free floor; when 20 draws find none, it stays.
[[nodiscard]] Level disturbed(const Level& level, std::uint64_t seed);

/// The level as drawn: without its per-seed disturbances (`edi run/batch --as-drawn`).
[[nodiscard]] inline Level as_drawn(Level level) {
  level.disturbances = {};
  level.map_noise.max_offset_m = 0;
  return level;
}

/// The default Pioneer ring: +-10, +-30, +-50, +-90 deg in front, 180 deg minus each behind.
/// The two side beams of each array sit 20 deg toward their array on the rim.
[[nodiscard]] std::vector<Transducer> ring16();

}  // namespace edi::engine

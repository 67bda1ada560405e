#pragma once
// The robot's prior knowledge: its map of the office (often wrong), its own body, its
// initial belief about where it is, and its task. Built once by the engine from the level.

#include "edi/behaviors/geometry.hpp"

#include <optional>
#include <string>
#include <vector>

namespace edi::behaviors {

struct MapWall {
  Vec2 a, b;                 ///< segment end points, meters
  double thickness_m = 0.15;
};

enum class PlaceKind { room, corridor, spot };

struct MapPlace {
  std::string id;
  PlaceKind kind = PlaceKind::room;
  Rect rect;              ///< as drawn, about its centre
  double angle_rad = 0;   ///< how far the map has it rotated about that centre
};

enum class DoorState { open, closed };

struct MapDoor {
  std::string id;
  Vec2 at;                        ///< believed centre (meaningless if !position_known)
  double width_m = 0.9;
  double wall_angle_rad = 0.0;    ///< direction of the wall the door sits in
  DoorState state = DoorState::open;
  bool position_known = true;     ///< false: the map knows the door exists, not where
  Vec2 wall_a{0, 0}, wall_b{0, 0};  ///< the stretch of wall the door is on, as mapped
  std::vector<std::string> connects;
};

struct MapObstacle {
  std::string id;
  bool circle = false;
  Vec2 center;
  Vec2 size;            ///< box width, height (meters)
  double radius_m = 0;  ///< circle radius
  double angle_rad = 0;
};

struct PriorMap {
  Vec2 size{0, 0};  ///< floor size, meters
  std::vector<MapWall> walls;
  std::vector<MapPlace> places;
  std::vector<MapDoor> doors;
  std::vector<MapObstacle> furniture;

  [[nodiscard]] const MapPlace* place(const std::string& id) const {
    for (const auto& p : places)
      if (p.id == id) return &p;
    return nullptr;
  }
};

/// The robot's initial fuzzy location as the level states it.
struct Belief {
  enum class Kind { exact, ignorance, uncertain } kind = Kind::exact;
  Pose2 pose;                 ///< centre of the belief (exact: the start pose as believed)
  double sigma_x_m = 0.0;     ///< half-widths of the uncertainty, for Kind::uncertain
  double sigma_y_m = 0.0;
  double sigma_theta_rad = 0.0;
};

/// The robot's own body, as far as the mind knows it.
struct BodySpec {
  double radius_m = 0.25;
  double max_speed_mps = 0.6;
  double max_turn_rps = 1.745;
};

struct TaskSpec {
  enum class Kind { go_to, fetch, wander, localize } kind = Kind::wander;
  std::string place;     ///< go_to target
  std::string pickup;    ///< fetch
  std::string deliver;   ///< fetch
  double handoff_s = 0;  ///< fetch: how long to wait at the pickup
  double duration_s = 0; ///< wander, localize
  std::vector<Vec2> route;  ///< localize (optional)
  std::string plan_file;    ///< a hand-written plan (context rules), if the level gives one
  std::string plan_text;
};

/// How the robot localizes itself (a level chooses; see localization.hpp). Off unless a
/// level asks, for now: in the shipped levels the grid still loses itself now and then to
/// door percepts from the side-echo trail (see the README), and dead reckoning with
/// anchoring passes them.
struct LocalizationSpec {
  enum class Kind { grid, triangular, none } kind = Kind::none;
  double cell_m = 0.2;
  double map_uncertainty_m = 0.1;  ///< how far the map's features may be off, as the level declares its noise
};

/// Everything the mind is given once, at the start of an episode.
struct MindSetup {
  PriorMap map;
  Belief belief;
  BodySpec body;
  TaskSpec task;
  LocalizationSpec localization;
};

}  // namespace edi::behaviors

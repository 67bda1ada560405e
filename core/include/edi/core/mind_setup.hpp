#pragma once
// The robot's prior knowledge: its map of the office (often wrong), its own body, its
// initial belief about where it is, and its task. Built once by the engine from the level.

#include "edi/core/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace edi {

struct MapWall {
  Vec2 a, b;  ///< segment end points, meters
  double thickness_m = 0.15;
};

enum class PlaceKind { room, corridor, spot };

struct MapPlace {
  std::string id;
  PlaceKind kind = PlaceKind::room;
  Rect rect;             ///< as drawn, about its centre
  double angle_rad = 0;  ///< how far the map has it rotated about that centre
};

enum class DoorState { open, closed };

struct MapDoor {
  std::string id;
  Vec2 at;  ///< believed centre (meaningless if !position_known)
  double width_m = 0.9;
  double wall_angle_rad = 0.0;  ///< direction of the wall the door sits in
  DoorState state = DoorState::open;
  bool position_known = true;       ///< false: the map knows the door exists, not where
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

/// Where along its wall a door can be: the opening's width about the map's place, or, for a
/// door the map does not place, the part of its wall the areas it joins share (less half an
/// opening at each end).
[[nodiscard]] inline std::pair<Vec2, Vec2> door_stretch(const PriorMap& map, const MapDoor& d) {
  const Vec2 dir{std::cos(d.wall_angle_rad), std::sin(d.wall_angle_rad)};
  double lo = -d.width_m / 2, hi = d.width_m / 2;
  if (!d.position_known) {
    lo = std::min(dir.dot(d.wall_a - d.at), dir.dot(d.wall_b - d.at));
    hi = std::max(dir.dot(d.wall_a - d.at), dir.dot(d.wall_b - d.at));
    for (const auto& id : d.connects)
      if (const auto* p = map.place(id)) {
        double a = 1e9, b = -1e9;
        for (const Vec2& c : {Vec2(p->rect.x0, p->rect.y0), Vec2(p->rect.x1, p->rect.y0), Vec2(p->rect.x0, p->rect.y1),
                              Vec2(p->rect.x1, p->rect.y1)}) {
          a = std::min(a, dir.dot(c - d.at));
          b = std::max(b, dir.dot(c - d.at));
        }
        lo = std::max(lo, a);
        hi = std::min(hi, b);
      }
    lo += d.width_m / 2;
    hi -= d.width_m / 2;
    if (hi < lo) lo = hi = (lo + hi) / 2;
  }
  return {d.at + lo * dir, d.at + hi * dir};
}

/// Where a door lies on its wall. The map puts door and wall each a little off on their own:
/// the door is taken where it projects onto the nearest map wall of its direction (within a
/// metre; else where the map puts it). `thickness`, when given, gets that wall's thickness.
[[nodiscard]] inline Vec2 door_on_wall(const PriorMap& map, const MapDoor& d, double* thickness = nullptr) {
  Vec2 at = d.at;
  double best = 1.0;
  for (const auto& w : map.walls) {
    const Vec2 u = w.b - w.a;
    if (u.norm() < 1e-6 ||
        std::abs(std::remainder(std::atan2(u.y(), u.x()) - d.wall_angle_rad, std::numbers::pi)) > 0.2)
      continue;
    const double dist = distance_to_segment(d.at, w.a, w.b);
    if (dist < best) {
      best = dist;
      if (thickness) *thickness = w.thickness_m;
      const Vec2 un = u.normalized();
      at = w.a + un * un.dot(d.at - w.a);
    }
  }
  return at;
}

/// The robot's initial fuzzy location as the level states it.
struct Belief {
  enum class Kind { exact, ignorance, uncertain } kind = Kind::exact;
  Pose2 pose;              ///< centre of the belief (exact: the start pose as believed)
  double sigma_x_m = 0.0;  ///< half-widths of the uncertainty, for Kind::uncertain
  double sigma_y_m = 0.0;
  double sigma_theta_rad = 0.0;
};

/// Where a sonar transducer sits on the body, robot frame (x forward, y left): the same
/// values a SonarReading from it carries.
struct SonarMount {
  double x_m = 0.0, y_m = 0.0;
  double angle_rad = 0.0;  ///< beam axis
};

/// The robot's own body, as far as the mind knows it.
struct BodySpec {
  double radius_m = 0.25;
  double max_speed_mps = 0.6;
  double max_turn_rps = 1.745;
  double sonar_cone_rad = 0.436;   ///< the sonars' full cone width: the robot knows its own sensors
  std::vector<SonarMount> sonars;  ///< its transducers, in the order the ring fires them
  double sonar_range_m = 5.0;      ///< their maximum range
};

struct TaskSpec {
  enum class Kind { go_to, fetch, wander, localize } kind = Kind::wander;
  std::string place;        ///< go_to target
  std::string pickup;       ///< fetch
  std::string deliver;      ///< fetch
  double handoff_s = 0;     ///< fetch: how long to wait at the pickup
  double duration_s = 0;    ///< wander, localize
  std::vector<Vec2> route;  ///< localize (optional)
  std::string plan_file;    ///< a hand-written plan (context rules), if the level gives one
  std::string plan_text;
};

/// How the robot localizes itself (a level chooses; see localization.hpp).
struct LocalizationSpec {
  enum class Kind { grid, triangular, none } kind = Kind::grid;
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

}  // namespace edi

#pragma once
// Where the prior map says the robot can be: a grid of the floor with the map's walls and
// furniture grown by the robot's radius, doors believed open cut through the walls. REACH
// heads for the next corner of the shortest way on it (A*, 8-connected, shortened to its
// visible corners, kept off the map's obstacles where there is room) instead of straight
// at a target behind a desk. What the sonars found near by, away from the map's walls (the
// real desk where the map has it 0.3 m off, a table the map does not know), is gone round
// too; what is close, moving or in a doorway is KEEP-OFF's business, as ever.

#include "edi/core/mind_setup.hpp"

#include <vector>

namespace edi::behaviors {

class PathGrid {
public:
  /// Furniture is grown by `furniture_margin_m` more than walls: the map may have it off
  /// (walls the robot follows and localizes on; a desk's corner it only passes).
  PathGrid(const PriorMap& map, double radius_m, double cell_m = 0.1, double furniture_margin_m = 0.0);

  [[nodiscard]] bool free(const Vec2& p) const;
  /// The shortest way from `from` to `to` as corners (the last one is `to`, or the free
  /// cell nearest to it within half a metre when `to` is not free), or nothing when the map
  /// has no way (then the caller heads straight for `to`).
  [[nodiscard]] std::vector<Vec2> path(const Vec2& from, const Vec2& to) const;
  /// The same, round what the sonars found as well: `sensed` points (a desk's corner where
  /// the map has the desk 0.3 m off, a table the map does not know), each grown by the
  /// robot's radius and the margin. Points near a wall of the map are left out: a wall and
  /// its jambs are the map's, and a doorway narrowed by the cones' smear would close.
  [[nodiscard]] std::vector<Vec2> path(const Vec2& from, const Vec2& to, const std::vector<Vec2>& sensed) const;
  /// Nothing in the way on the straight segment, and at least `min_clearance_m` from the
  /// grown obstacles all along it.
  [[nodiscard]] bool clear(const Vec2& a, const Vec2& b, double min_clearance_m = 0) const;
  /// How far the robot's centre at `p` is from the grown obstacles, capped at kComfort_m.
  [[nodiscard]] double clearance(const Vec2& p) const;

  /// Beyond this distance from the grown obstacles a way is as good as open floor.
  static constexpr double kComfort_m = 0.5;
  /// Sensed points this near a map wall's face are taken for that wall: the map's error and
  /// the estimate's together.
  static constexpr double kNearWall_m = 0.5;

private:
  [[nodiscard]] int cell(const Vec2& p) const;
  [[nodiscard]] Vec2 center(int k) const;
  [[nodiscard]] int nearest_free(int k, const std::vector<char>& blocked) const;
  [[nodiscard]] bool clear(const Vec2& a, const Vec2& b, double min_clearance_m,
                           const std::vector<char>& blocked) const;
  [[nodiscard]] std::vector<Vec2> search(const Vec2& from, const Vec2& to, const std::vector<char>& blocked) const;
  void clearance_field();
  double cell_m_;
  int nx_ = 0, ny_ = 0;
  double grow_m_ = 0;  ///< the robot's radius and the margin: what an obstacle is grown by
  std::vector<char> blocked_;
  std::vector<char> near_wall_;  ///< within kNearWall_m of a wall of the map (sensed points there are the map's)
  std::vector<double> clearance_;
};

}  // namespace edi::behaviors

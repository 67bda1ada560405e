#pragma once
// Features perceived in the sensing memory, in the robot frame: wall segments (lines
// fitted to the echoes by a Hough vote refined by least squares), corridors (two
// parallel walls with the robot between them) and door openings (gaps in a wall).

#include "edi/behaviors/geometry.hpp"

#include <deque>
#include <optional>
#include <vector>

namespace edi::behaviors {

struct WallPercept {
  Vec2 a{0, 0}, b{0, 0};  ///< extent of the inliers along the line, robot frame
  double angle_rad = 0;   ///< direction of the line, in [0, pi)
  double rho_m = 0;       ///< the line is {p : p . (cos(angle + pi/2), sin(angle + pi/2)) = rho}
  int support = 0;        ///< inlier echoes
  std::vector<double> along;  ///< inlier positions along the line, sorted (for gaps)
};

struct CorridorPercept {
  double axis_rad = 0;    ///< corridor direction in the robot frame, in (-pi/2, pi/2]
  double offset_m = 0;    ///< signed distance of the centerline: positive on the robot's left
  double width_m = 0;
  int support = 0;
};

struct DoorPercept {
  Vec2 center;            ///< robot frame
  double wall_angle_rad = 0;
  double width_m = 0;
};

struct Percepts {
  std::vector<WallPercept> walls;
  std::optional<CorridorPercept> corridor;
  std::vector<DoorPercept> doors;
};

struct FeatureDef {
  double max_range_m = 4.5;       ///< echoes farther than this are not fitted
  double inlier_m = 0.08;         ///< distance from a line that counts as on it
  int min_support = 10;           ///< echoes a wall needs
  double min_length_m = 1.0;
  int max_walls = 4;
  double parallel_rad = 0.17;     ///< 10 deg
  double min_corridor_m = 1.0, max_corridor_m = 4.0;
  double min_door_m = 0.45, max_door_m = 1.6;  // a cone shaves ~0.2 m off each side of a gap seen from 1 m
  double through_m = 0.3;         ///< how far past the wall a beam must reach to show an opening
  double cone_rad = 0.436;        ///< the sonar's full cone width (25 deg)
  double max_incidence_rad = 0.79;  ///< 45 deg: echoes of beams more askew to a wall are not fitted to it
};

/// `beams`, when given, are the sonar beams behind the echoes (SensingMemory::beams): then
/// a gap is an opening only if a beam went through it, so a stretch of wall the robot did
/// not look at while it turned, or one a passer-by hid, is not taken for a door.
/// `origins`, when given, are where each point's transducer was (SensingMemory::origins).
/// A cone meets a wall it looks at askew first at its edge nearest the wall's normal, and
/// the echo is put on the axis at that range: nearer than the wall, the more so the more
/// askew. With the origins known, each echo is put back on the wall a line fit implies
/// before the line is refitted, so a robot turning before a wall does not see it bent
/// toward itself, nor one it drives along diagonally nearer than it is.
[[nodiscard]] Percepts extract_features(const std::deque<Vec2>& points, const FeatureDef& def = {}, const std::deque<Segment>* beams = nullptr,
                                        const std::deque<Vec2>* origins = nullptr);

}  // namespace edi::behaviors

#pragma once
// Features perceived in the sensing memory, in the robot frame: wall segments (lines
// fitted to the echoes by a Hough vote refined by least squares), corridors (two
// parallel walls with the robot between them) and door openings (gaps in a wall).

#include "edi/behaviors/sensing_memory.hpp"
#include "edi/core/geometry.hpp"

#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <utility>
#include <vector>

namespace edi::behaviors {

struct WallPercept {
  Vec2 a{0, 0}, b{0, 0};      ///< extent of the inliers along the line, robot frame
  double angle_rad = 0;       ///< direction of the line, in [0, pi)
  double rho_m = 0;           ///< the line is {p : p . (cos(angle + pi/2), sin(angle + pi/2)) = rho}
  int support = 0;            ///< inlier echoes
  std::vector<double> along;  ///< inlier positions along the line, sorted (for gaps)
};

struct CorridorPercept {
  double axis_rad = 0;  ///< corridor direction in the robot frame, in (-pi/2, pi/2]
  double offset_m = 0;  ///< signed distance of the centerline: positive on the robot's left
  double width_m = 0;
  int support = 0;
};

struct DoorPercept {
  Vec2 center;  ///< robot frame
  double wall_angle_rad = 0;
  double width_m = 0;
};

struct Percepts {
  std::vector<WallPercept> walls;
  std::optional<CorridorPercept> corridor;
  std::vector<DoorPercept> doors;
};

struct FeatureDef {
  double max_range_m = 4.5;  ///< echoes farther than this are not fitted
  double inlier_m = 0.08;    ///< distance from a line that counts as on it
  int min_support = 10;      ///< echoes a wall needs
  double min_length_m = 1.0;
  int max_walls = 4;
  double parallel_rad = 0.17;  ///< 10 deg
  double min_corridor_m = 1.0, max_corridor_m = 4.0;
  double min_door_m = 0.45, max_door_m = 1.6;  // a cone shaves ~0.2 m off each side of a gap seen from 1 m
  double through_m = 0.3;                      ///< how far past the wall a beam must reach to show an opening
  double cone_rad = 0.436;                     ///< the sonar's full cone width (25 deg)
  double max_incidence_rad = 0.79;             ///< 45 deg: echoes of beams more askew to a wall are not fitted to it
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
[[nodiscard]] Percepts extract_features(const std::deque<Vec2>& points, const FeatureDef& def = {},
                                        const std::deque<Segment>* beams = nullptr,
                                        const std::deque<Vec2>* origins = nullptr);

/// The Hough vote behind the wall fit, kept from one control cycle to the next over a
/// sensing memory: only the echoes new in the memory, and those that came within or went
/// beyond `max_range_m` of the robot, change the counts. The vote is taken in a frame fixed
/// where the robot was (its anchor), taken again once the robot has gone a metre from
/// there; the line a cell stands for is brought into the robot frame. The anchor's heading
/// is the map's axis when the caller gives it (the vote's angles then fall on the map's
/// walls, as a vote in the robot frame's angles falls on the walls the robot runs along),
/// else the robot's heading where it was taken.
class WallVote {
public:
  static constexpr int kThetaBins = 90;  ///< 2 degrees
  static constexpr double kRhoBin_m = 0.05;
  static constexpr double kReanchor_m = 1.0;
  static constexpr double kAxisSlack_rad = 0.25 * std::numbers::pi / 180;  ///< taken again past this off the axis

  struct Echo {
    Vec2 at{0, 0};    ///< in the memory's fixed frame (SensingMemory::pose)
    bool in = false;  ///< within max_range_m of the robot: it votes
    /// Its cell at each angle, as an index into counts(): theta * rho_bins() + rho, or
    /// past the grid's last cell when off the grid.
    std::array<std::int32_t, kThetaBins> cell{};
  };

  explicit WallVote(const FeatureDef& def = {});
  /// Brings the vote up to the memory (extract_features does this): echoes the memory let
  /// go out, its new ones in, and each echo's vote as it is now within range or not.
  /// `axis_rad`: the direction of the map's x axis in the memory's frame, if known.
  void update(const SensingMemory& trail, std::optional<double> axis_rad = std::nullopt);
  /// A vote over `points` alone, in their frame (no memory): what a one-off fit uses. At
  /// most 32,767 of them (counts are 16 bits wide: the scans for the fullest cell take eight
  /// at a time); more throw std::length_error, as a memory that can hold more does.
  void assign(const std::vector<Vec2>& points);

  [[nodiscard]] const FeatureDef& def() const { return def_; }
  [[nodiscard]] const std::deque<Echo>& echoes() const { return echoes_; }
  /// [theta][rho] votes of the echoes within range, and then one more count for those off
  /// the grid.
  [[nodiscard]] const std::vector<std::int16_t>& counts() const { return count_; }
  [[nodiscard]] int rho_bins() const { return rho_bins_; }
  [[nodiscard]] double extent_m() const { return extent_m_; }
  /// The robot's pose in the anchor's frame.
  [[nodiscard]] const Pose2& robot() const { return robot_; }
  /// The line of cell (theta, rho) in the robot frame: its normal's angle, in [0, pi), and
  /// its distance along that normal, {p : p . (cos a, sin a) = rho}.
  [[nodiscard]] std::pair<double, double> line(int theta, int rho) const;

private:
  void place(Echo& e) const;
  void cast(const Echo& e, int by);
  void reanchor(const Pose2& at);

  FeatureDef def_;
  double extent_m_;
  int rho_bins_;
  std::deque<Echo> echoes_;  ///< aligned with the memory's points, oldest first
  std::vector<std::int16_t> count_;
  std::uint64_t seen_ = 0;  ///< SensingMemory::added() at the last update
  bool anchored_ = false;
  Pose2 anchor_, robot_;
};

/// The same fit over a sensing memory, with a vote kept across cycles (updated here): the
/// memory's points, beams and origins, as above.
[[nodiscard]] Percepts extract_features(const SensingMemory& trail, WallVote& vote,
                                        std::optional<double> axis_rad = std::nullopt);

}  // namespace edi::behaviors

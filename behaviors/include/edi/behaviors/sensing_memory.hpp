#pragma once
// The sensing memory: the most recent sonar echoes as points in the robot frame, carried
// along by odometry each cycle (the paper keeps the last 50 for KEEP-OFF; perception keeps
// a longer trail to fit walls to).

#include "edi/core/geometry.hpp"
#include "edi/core/perception.hpp"

#include <cstdint>
#include <deque>

namespace edi::behaviors {

class SensingMemory {
public:
  /// Keeps echoes from beams whose axis is within [min_beam, max_beam] of straight ahead
  /// (absolute angle, radians): all of them by default, the side beams for wall fitting.
  explicit SensingMemory(std::size_t capacity, double min_beam_rad = 0.0, double max_beam_rad = 4.0)
      : capacity_(capacity), min_beam_(min_beam_rad), max_beam_(max_beam_rad) {}

  /// Moves every point by the inverse of the robot's motion, then adds the new echoes.
  void update(const Perception& p);
  [[nodiscard]] const std::deque<Vec2>& points() const { return points_; }
  /// The same beams as segments from the transducer to the echo, or to the sonar's range
  /// when nothing echoed: where the sonar has seen through (an opening is seen open only
  /// when a beam went through it, not because nothing was sensed there).
  [[nodiscard]] const std::deque<Segment>& beams() const { return beams_; }
  /// Where the transducer was when each point was sensed (robot frame, aligned with
  /// points()): the beam's axis and range, for fitting walls to what a cone really saw.
  [[nodiscard]] const std::deque<Vec2>& origins() const { return origins_; }
  [[nodiscard]] std::size_t capacity() const { return capacity_; }
  /// Echoes kept since the memory began (points() holds the last of them): how many are new
  /// since a reader last looked.
  [[nodiscard]] std::uint64_t added() const { return added_; }
  /// The robot's pose in a frame fixed where the memory began, from the same odometry that
  /// carries the points: a point p of points() is at compose(pose(), p) in that frame, for
  /// as long as it is kept.
  [[nodiscard]] const Pose2& pose() const { return pose_; }

private:
  std::size_t capacity_;
  double min_beam_, max_beam_;
  std::uint64_t added_ = 0;
  Pose2 pose_;
  std::deque<Vec2> points_;  ///< oldest first, robot frame
  std::deque<Segment> beams_;
  std::deque<Vec2> origins_;
};

/// A robot-centred occupancy grid built from the sonar, in the odometry frame: each echo
/// raises its cell, the beam before it lowers the cells it crosses, and everything fades.
class OccupancyGrid {
public:
  struct Def {
    double cell_m = 0.1;
    int cells = 100;  ///< the grid is cells x cells (10 m square by default)
    double hit = 0.35, miss = 0.08, decay = 0.01;
    /// The sonar's full cone width. Nothing in the cone was nearer than the echo: the misses
    /// go along rays 0.35 of the cone's width either side of the axis as well as along it.
    /// 0: along the axis only.
    double cone_rad = 0.0;
  };
  OccupancyGrid();
  explicit OccupancyGrid(Def def);

  /// `pose` is the robot's odometry pose; readings are in the robot frame.
  void update(const Pose2& pose, const std::vector<SonarReading>& readings);
  /// Occupancy in [0, 1] at an odometry-frame point (0 off the grid).
  [[nodiscard]] double at(const Vec2& p) const;
  /// The occupied cells (above `threshold`) as odometry-frame points.
  [[nodiscard]] std::vector<Vec2> occupied(double threshold = 0.5) const;
  [[nodiscard]] const Def& def() const { return def_; }
  [[nodiscard]] Vec2 origin() const { return origin_; }  ///< odometry-frame corner of cell (0, 0)
  [[nodiscard]] const std::vector<float>& cells() const { return cells_; }

private:
  void recenter(const Vec2& center);
  [[nodiscard]] long index(const Vec2& p) const;
  float* cell(const Vec2& p);
  Def def_;
  Vec2 origin_{0, 0};
  std::vector<float> cells_;
};

}  // namespace edi::behaviors

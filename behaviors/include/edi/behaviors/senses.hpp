#pragma once
// What the mind makes of its sonars each cycle, before it decides anything: the recent
// echoes (KEEP-OFF's sensing memory, carried along by odometry), the side echoes walls are
// fitted to, the walls and doors they show (paper §3-5), the local occupancy grid, and the
// clearances in four sectors.

#include "edi/behaviors/features.hpp"
#include "edi/behaviors/fuzzy_behaviors.hpp"
#include "edi/behaviors/sensing_memory.hpp"
#include "edi/core/mind_setup.hpp"
#include "edi/core/perception.hpp"

namespace edi::behaviors {

class Senses {
public:
  /// `recent_points`: KEEP-OFF's memory; `trail_points`: the side echoes kept for fitting.
  Senses(const BodySpec& body, std::size_t recent_points, std::size_t trail_points);
  /// The new echoes and the odometry into the memories, and the walls and doors they show;
  /// `mind_heading_rad`: the heading the mind believes (the wall vote's angles are laid on
  /// the map's walls).
  void take(const Perception& p, double mind_heading_rad);
  /// The grid and the sectors, at the pose the mind now believes.
  void place(const Pose2& pose, const std::vector<SonarReading>& sonar);

  [[nodiscard]] const SensingMemory& recent() const { return recent_; }
  /// The side echoes walls are fitted to (extract_features' input).
  [[nodiscard]] const SensingMemory& trail() const { return trail_; }
  [[nodiscard]] const OccupancyGrid& grid() const { return grid_; }
  [[nodiscard]] const Percepts& percepts() const { return percepts_; }
  [[nodiscard]] const Sectors& sectors() const { return sectors_; }

private:
  double radius_m_;
  SensingMemory recent_, trail_;
  OccupancyGrid grid_;
  WallVote wall_vote_;  ///< wall fitting (for this robot's sonar cone), its vote kept across cycles
  Percepts percepts_;
  Sectors sectors_;
};

}  // namespace edi::behaviors

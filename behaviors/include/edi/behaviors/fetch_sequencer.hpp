#pragma once
// The fetch's phases (paper §4's coffee task): to the pickup, the wait for the pour, to the
// delivery. The cup's load cell says whether the pour came and whether the coffee was taken;
// when it did not, the robot is not where it believes (the map's spot may be out by the
// map's uncertainty, and the estimate too) and it stands elsewhere about the spot, on two
// rings. Pinned by "mind: at the pickup, the load cell says whether the pour came, and not
// served the robot stands elsewhere" and "mind: at the delivery, the load cell says whether
// the coffee was taken, and not taken the robot stands elsewhere" (tests/behaviors/fuzzy_mind_test.cpp).

#include "edi/behaviors/descriptors.hpp"
#include "edi/behaviors/path_grid.hpp"
#include "edi/core/mind.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace edi::behaviors {

enum class FetchPhase { fetching, waiting, delivering };

class FetchSequencer {
public:
  explicit FetchSequencer(const TaskSpec& task);

  /// What a cycle changed that the executive must know: a spot moved (watch for progress
  /// afresh), or the coffee served (the leg home begins).
  enum class Change { none, spot_moved, served };
  struct Inputs {
    const Perception& perception;
    Pose2 pose;                                         ///< the pose the mind acts on
    std::function<double(const std::string&)> reached;  ///< the plan's reached(X)
    Descriptors& descriptors;                           ///< where spots are moved to
    const PathGrid& paths;                              ///< which spots are free
    std::vector<MindEvent>& events;
  };
  Change update(const Inputs& in);
  [[nodiscard]] FetchPhase phase() const { return phase_; }
  /// The coffee on board: the leg home, and the velocity layer's gentler ramp.
  [[nodiscard]] bool delivering() const { return phase_ == FetchPhase::delivering; }

private:
  // Not served where the map puts the pickup (the cup's load cell stayed light), or the
  // coffee not taken where it puts the delivery (the cell stayed heavy): stand a little
  // further on, then round about, until it is.
  struct SpotSearch {
    int tries = 0;
    Vec2 base{0, 0}, dir{1, 0};  ///< the spot as first believed, and the way it was approached
  };
  /// Starts a search about `place` as now believed, approached from where the robot is.
  static void begin_search(SpotSearch& search, const std::string& place, const Inputs& in);
  /// The spot the robot tries next, about the one first believed; nothing once all are tried.
  [[nodiscard]] static std::optional<Vec2> next_spot(SpotSearch& search, const PathGrid& paths);
  /// Moves `place` to the search's next spot, saying `why`; false once every spot is tried.
  static bool stand_elsewhere(SpotSearch& search, const std::string& place, MindEvent::Kind why, const Inputs& in);

  bool fetch_;
  std::string pickup_, deliver_;
  double handoff_s_;
  FetchPhase phase_ = FetchPhase::fetching;
  double wait_started_s_ = 0.0;
  int still_cycles_ = 0;
  SpotSearch pickup_search_, deliver_search_;
  double handing_since_s_ = -1.0;  ///< stood at the delivery since (-1: not standing there)
};

}  // namespace edi::behaviors

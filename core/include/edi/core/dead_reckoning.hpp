#pragma once
// Integrates odometry increments into a pose in the map frame.

#include "edi/core/geometry.hpp"
#include "edi/core/perception.hpp"

namespace edi {

class DeadReckoning {
public:
  explicit DeadReckoning(Pose2 start = {}) : pose_(start) {}
  void apply(const OdometryIncrement& d) { pose_ = compose(pose_, {d.dx_m, d.dy_m, d.dtheta_rad}); }
  [[nodiscard]] const Pose2& pose() const { return pose_; }
  /// A correction from elsewhere (self-localization): integrate on from there.
  void reset(const Pose2& p) { pose_ = p; }

private:
  Pose2 pose_;
};

}  // namespace edi

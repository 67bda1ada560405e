#pragma once
// What crosses the boundary between the world and the mind, and nothing else:
// a Perception goes in every control cycle, a Command comes out.

#include <optional>
#include <vector>

namespace edi {

/// One sonar transducer's reading. The geometry is the mount in the robot frame.
struct SonarReading {
  double mount_x_m = 0.0;    ///< transducer position, robot frame (x forward)
  double mount_y_m = 0.0;    ///< transducer position, robot frame (y left)
  double angle_rad = 0.0;    ///< beam axis, robot frame
  double range_m = 0.0;      ///< measured range; equals max_range_m when no echo came back
  double max_range_m = 5.0;  ///< the sensor's maximum range
  double time_s = 0.0;       ///< when the ping was taken (sim time)

  [[nodiscard]] bool has_echo() const { return range_m < max_range_m; }
};

/// The odometry increment since the previous control cycle, in the robot frame of the
/// previous cycle: what the wheel encoders say the robot did, slip included as an error.
struct OdometryIncrement {
  double dx_m = 0.0;
  double dy_m = 0.0;
  double dtheta_rad = 0.0;
};

/// Everything the mind gets each control cycle (10 Hz).
struct Perception {
  double time_s = 0.0;
  std::vector<SonarReading> sonar;  ///< readings fired since the previous cycle
  OdometryIncrement odometry;
  /// The load cell under the cup on the robot's head: whether it holds coffee. Empty for a
  /// robot that carries no cup (then the mind trusts the clock at the pickup).
  std::optional<bool> cup_full;
};

/// What the mind asks of the robot's velocity layer. The engine enforces speed and
/// acceleration limits on top of it.
struct Command {
  double speed_mps = 0.0;  ///< forward speed
  double turn_rps = 0.0;   ///< turn rate, positive counter-clockwise
};

}  // namespace edi

// Wheel encoders: integrate the wheels' own rotation (not the body's motion), and at each
// control cycle turn it into a noisy pose increment.
#include "edi/engine/world.hpp"

#include <cmath>

namespace edi::engine {

void odometry_system(World& w) {
  for (std::size_t i = 0; i < w.odometries.size(); ++i) {
    OdometryComp& o = w.odometries.at(i);
    const DriveComp& d = w.drives.get(w.odometries.owner(i));
    // The motors ramp the wheels continuously over a step: integrate the trapezoid.
    o.travel_left_m += 0.5 * (o.last_wheel_left_mps + d.wheel_left_mps) * kPhysicsDt_s;
    o.travel_right_m += 0.5 * (o.last_wheel_right_mps + d.wheel_right_mps) * kPhysicsDt_s;
    o.last_wheel_left_mps = d.wheel_left_mps;
    o.last_wheel_right_mps = d.wheel_right_mps;
    if (w.steps() % kStepsPerControl != 0) continue;

    const double l = o.travel_left_m * (1.0 + o.rng.normal(0.0, o.def.noise_rel));
    const double r = o.travel_right_m * (1.0 + o.rng.normal(0.0, o.def.noise_rel));
    o.travel_left_m = o.travel_right_m = 0.0;
    const double dist = (l + r) / 2.0;
    // Heading noise grows as a random walk with distance: sigma = k * sqrt(|d| * 1 m).
    const double dtheta =
        (r - l) / (2.0 * d.half_track_m) + o.rng.normal(0.0, o.def.heading_noise_rad_per_m * std::sqrt(std::abs(dist)));
    o.increment = {dist * std::cos(dtheta / 2), dist * std::sin(dtheta / 2), dtheta};
    o.pose = compose(o.pose, {o.increment.dx_m, o.increment.dy_m, o.increment.dtheta_rad});
  }
}

}  // namespace edi::engine

#pragma once
// The sonar model: several rays across each beam cone; the reading is the nearest echo
// whose incidence angle is within `specular_deg` (a steeper one bounces away and is lost);
// no echo reads the maximum range. Noise is a constant plus a part proportional to range.

#include "edi/engine/world.hpp"

namespace edi::engine {

/// The true range along one ray from `origin` in direction `angle_rad` (world frame), or
/// nothing if the nearest surface is beyond `range_m` or too oblique. `self` is ignored.
struct RayEcho {
  bool hit = false;   ///< a surface within range
  bool echo = false;  ///< ... and its echo came back
  double range_m = 0.0;
  double incidence_rad = 0.0;
};
[[nodiscard]] RayEcho cast_sonar_ray(const b2World& physics, const Vec2& origin, double angle_rad, double range_m,
                                     double specular_rad, const b2Body* self);

/// Fires every transducer once at the robot's current pose and returns the readings
/// (robot frame), noise included. The rays are cast against the world's SonarScene, not
/// through Box2D (cast_sonar_ray is that reference): to well under the noise the same.
[[nodiscard]] std::vector<edi::SonarReading> fire_sonar_ring(World& w, SonarComp& sonar, b2Body* robot_body,
                                                             double radius_m);
/// The same into `out` (cleared first), so that a ring reuses the last one's storage.
void fire_sonar_ring(World& w, SonarComp& sonar, b2Body* robot_body, double radius_m,
                     std::vector<edi::SonarReading>& out);

}  // namespace edi::engine

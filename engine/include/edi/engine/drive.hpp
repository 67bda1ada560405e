#pragma once
// The wheels' contact forces of a differential drive (drive_system, drive.cpp).

#include "edi/core/geometry.hpp"

namespace edi::engine {

/// The rigid body's mass, inertia about its centre, heading (unit vector) and half track.
struct DriveBody {
  double mass_kg, inertia_kgm2;
  Vec2 forward;
  double half_track_m;
};

/// The forces at the two wheel contacts, left (half_track_m to the left of the centre) then
/// right, that change the contacts' velocities by `want_left`, `want_right` in one step of
/// `dt_s`, each force moving both contacts. Two contacts on one rigid body have four
/// constraints for three degrees of freedom, so this is the least-squares solution of least
/// norm: pinned by "drive: the wheel forces are the least-squares, least-norm solution of
/// the contacts' equations" (tests/engine/drive_test.cpp).
struct ContactForces {
  Vec2 left, right;
};
[[nodiscard]] ContactForces contact_forces(const DriveBody& body, const Vec2& want_left, const Vec2& want_right,
                                           double dt_s);

}  // namespace edi::engine

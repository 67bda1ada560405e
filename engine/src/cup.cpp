// The coffee: Newton cooling from the pour, and the first sloshing mode of a cylindrical
// cup as a damped oscillator driven by the cup's planar acceleration. The wave height at
// the wall is R/g times the oscillator's restoring acceleration; past the freeboard, it
// spills.
#include "edi/engine/cup.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace edi::engine {
namespace {
constexpr double kSloshDamping = 0.03;  // damping ratio of the first mode
constexpr int kSubsteps = 4;            // the mode is ~3.4 Hz; keep omega*dt small
}  // namespace

double slosh_omega(const CoffeeDef& c) {
  const double k = 1.841 / c.cup_radius_m;
  return std::sqrt(kGravity_mps2 * k * std::tanh(k * c.fill_m));
}

void cup_system(World& w) {
  for (std::size_t i = 0; i < w.cups.size(); ++i) {
    CupComp& c = w.cups.at(i);
    const Vec2 v = w.robot_velocity();
    const Vec2 accel = (v - c.last_velocity) / kPhysicsDt_s;
    c.last_velocity = v;
    if (!c.filled) continue;

    c.temperature_c = c.def.ambient_c + (c.def.poured_c - c.def.ambient_c) *
                                            std::exp(-(w.time_s() - c.filled_at_s) / c.def.cooling_tau_s);
    const double om = slosh_omega(c.def);
    const double h = kPhysicsDt_s / kSubsteps;
    for (int k = 0; k < kSubsteps; ++k) {  // semi-implicit Euler
      const Vec2 a = -om * om * c.slosh_m - 2.0 * kSloshDamping * om * c.slosh_vel_mps - accel;
      c.slosh_vel_mps += h * a;
      c.slosh_m += h * c.slosh_vel_mps;
    }
    c.wave_m = c.def.cup_radius_m / kGravity_mps2 * om * om * c.slosh_m.norm();
    c.max_wave_m = std::max(c.max_wave_m, c.wave_m);
    if (c.wave_m > c.def.freeboard_m) {
      c.spilling = true;
      c.spill_peak_m = std::max(c.spill_peak_m, c.wave_m);
    } else if (c.spilling) {
      // The wedge above the rim leaves the cup: half a disc's area times the excess height.
      const double ml =
          0.5 * std::numbers::pi * c.def.cup_radius_m * c.def.cup_radius_m * (c.spill_peak_m - c.def.freeboard_m) * 1e6;
      c.spilled_ml += ml;
      c.spilling = false;
      c.spill_peak_m = 0.0;
      char buf[64];
      std::snprintf(buf, sizeof buf, "spill %.1f ml", ml);
      w.log("spill", buf);
    }
  }
}

}  // namespace edi::engine

#pragma once
// Whether the mind follows its fuzzy location H (FuzzyMind::localize). A jump is not drift:
// since H last agreed with dead reckoning, the pose may be off by as much as H was wide
// then, half a metre, and a tenth of the way run since (in heading: H's width then, 20 deg
// and 2 deg a metre), no more. An H whose core lies further off has jumped (a door percept
// took an H spread along a corridor with both its headings to the corridor's far end,
// turned round), and is not followed. When it stays there for kAccepted cycles, one of the
// two is wrong. A pose that H itself picked out of ignorance is no better than H now: H is
// believed, at once. A pose carried from a known start by dead reckoning is H's word
// against the odometer's, and H that settles on a look-alike room stays there as surely as
// on the right one: H is made again round dead reckoning, as wide as it may have drifted.
// If the robot was carried, percepts fit nowhere there, H starts again from ignorance and
// settles where the robot is, the same place as before: an H that stays jumped to where it
// was when it was made again has found that place twice, and is believed. Pinned by "mind:
// a settled robot does not follow H's jump to the far end of the corridor, turned round"
// (tests/behaviors/jump_gate_test.cpp).

#include "edi/core/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace edi::behaviors {

class JumpGate {
public:
  static constexpr int kAccepted = 150;      ///< cycles (15 s) of a jumped H in a row: believed
  static constexpr double kUnbounded = 1e8;  ///< a start this wide (metres or radians) is no start at all
  enum class Verdict {
    follow,  ///< H agrees: correct dead reckoning by it
    hold,    ///< H has jumped: go on by dead reckoning
    reset,   ///< H has stayed jumped, and the pose was H's own pick: take H
    remake,  ///< H has stayed jumped from a known start: make H again round dead reckoning
  };

  /// The first estimate: as wide as the belief (from ignorance, any H is followed until it
  /// first agrees). Not widened again when H starts again from ignorance: dead reckoning
  /// has not been shown wrong by that, H has.
  void start(double spread_m, double half_theta_rad) {
    if (started_) return;
    started_ = true;
    from_ignorance_ = spread_m >= kUnbounded;
    spread_m_ = spread_m;
    half_theta_rad_ = half_theta_rad;
  }
  void ran(double metres) { run_m_ += metres; }
  /// The bounds of the last judgement: how far dead reckoning may have drifted.
  [[nodiscard]] double last_bound_m() const { return last_bound_m_; }
  [[nodiscard]] double last_bound_rad() const { return last_bound_rad_; }
  /// H's core point nearest the dead-reckoned pose `at` (heading `theta`), and H's estimate:
  /// follow it (it agrees), hold (it jumped), or, when it has stayed jumped long, reset to
  /// it or make it again (Verdict).
  Verdict judge(const Vec2& at, double theta, const Vec2& core, double h_theta, double h_half_theta,
                double h_spread_m) {
    const double bound_m = spread_m_ + 0.5 + 0.1 * run_m_;
    const double bound_rad = half_theta_rad_ + deg_to_rad(20.0 + 2.0 * run_m_);
    const double turn_off = std::abs(wrap_angle(h_theta - theta)) - h_half_theta;
    const bool jumped = (core - at).norm() > bound_m || turn_off > bound_rad;
    last_bound_m_ = bound_m;
    last_bound_rad_ = bound_rad;
    if (jumped && ++disagreed_ < kAccepted) return Verdict::hold;
    disagreed_ = 0;
    run_m_ = 0.0;
    spread_m_ = h_spread_m;
    half_theta_rad_ = h_half_theta;
    if (!jumped) return Verdict::follow;
    if (from_ignorance_ || (remade_ && (core - remade_from_).norm() < bound_m)) {
      remade_ = false;
      return Verdict::reset;
    }
    remade_ = true;
    remade_from_ = core;
    return Verdict::remake;
  }

private:
  bool started_ = false;
  bool from_ignorance_ = false;                       ///< the first estimate was no estimate: the pose is H's pick
  double spread_m_ = 0.0, half_theta_rad_ = 0.0;      ///< how wide H was when it last agreed
  double run_m_ = 0.0;                                ///< how far the robot has run since
  double last_bound_m_ = 0.0, last_bound_rad_ = 0.0;  ///< the last judgement's bounds
  bool remade_ = false;                               ///< H has been made again round dead reckoning ...
  Vec2 remade_from_{0.0, 0.0};                        ///< ... when it had jumped to here
  int disagreed_ = 0;                                 ///< cycles in a row H has been jumped
};

}  // namespace edi::behaviors

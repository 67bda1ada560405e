#pragma once
// A crisp reactive baseline (Braitenberg-style, as Stage's wander example): drive forward,
// slow down as the front closes in, turn toward the freer side. It is what Edi runs until
// the fuzzy behaviors replace it, and it stays as a baseline to compare them against.

#include "edi/core/dead_reckoning.hpp"
#include "edi/core/mind.hpp"

namespace edi::behaviors {

struct ReactiveWandererDef {
  double cruise_fraction = 0.6;        ///< cruise speed as a fraction of the body's max speed
  double stop_range_m = 0.35;          ///< front clearance (from the body's edge) at which to stop
  double slow_range_m = 1.5;           ///< front clearance below which to slow and turn
  double front_half_angle_rad = 0.75;  ///< sonars within this angle of ahead count as front
};

class ReactiveWanderer final : public Mind {
public:
  ReactiveWanderer(const MindSetup& setup, ReactiveWandererDef def = {});
  Command step(const Perception& perception) override;
  [[nodiscard]] const MindView& view() const override { return view_; }
  [[nodiscard]] std::string name() const override { return "reactive-wanderer"; }

private:
  ReactiveWandererDef def_;
  BodySpec body_;
  DeadReckoning odometry_;
  MindView view_;
  int turn_sign_ = 0;  ///< escape direction kept while the front stays blocked
};

}  // namespace edi::behaviors

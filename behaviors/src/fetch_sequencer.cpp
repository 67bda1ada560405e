#include "edi/behaviors/fetch_sequencer.hpp"

#include <cmath>
#include <numbers>

namespace edi::behaviors {
namespace {

constexpr double kHandoffMargin_s = 1.0;  // wait this much past handoff_s before leaving, or trying elsewhere
constexpr double kTakeWait_s = 2.0;       // stopped at the delivery this long with the coffee on: not there

}  // namespace

FetchSequencer::FetchSequencer(const TaskSpec& task)
    : fetch_(task.kind == TaskSpec::Kind::fetch),
      pickup_(task.pickup),
      deliver_(task.deliver),
      handoff_s_(task.handoff_s) {}

FetchSequencer::Change FetchSequencer::update(const Inputs& in) {
  if (!fetch_) return Change::none;
  const Perception& p = in.perception;
  const double moved = std::hypot(p.odometry.dx_m, p.odometry.dy_m);
  // On the spot and below 0.1 m/s is stopped enough to wait: a robot braking to a dead stop
  // facing a counter is turned off the spot by KEEP-OFF first (which is off while waiting).
  still_cycles_ = (moved < 0.01 && std::abs(p.odometry.dtheta_rad) < 0.02) ? still_cycles_ + 1 : 0;
  if (phase_ == FetchPhase::fetching && in.reached(pickup_) > 0.5 && still_cycles_ >= 3) {
    phase_ = FetchPhase::waiting;
    wait_started_s_ = p.time_s;
    if (pickup_search_.tries == 0) begin_search(pickup_search_, pickup_, in);
    return Change::none;
  }
  if (phase_ == FetchPhase::delivering) {
    // At the delivery, stopped, the coffee is taken: the load cell goes light. Still heavy a
    // while on, the robot is not where it believes: the map's spot may be out by the map's
    // uncertainty, and the estimate too, as at the pickup. Without a load cell nothing says,
    // and it stays.
    if (!p.cup_full || !*p.cup_full || in.reached(deliver_) <= 0.5 || still_cycles_ < 3) {
      handing_since_s_ = -1.0;
      return Change::none;
    }
    if (handing_since_s_ < 0) {
      handing_since_s_ = p.time_s;
      if (deliver_search_.tries == 0) begin_search(deliver_search_, deliver_, in);
    }
    if (p.time_s - handing_since_s_ < kTakeWait_s) return Change::none;
    handing_since_s_ = -1.0;
    // (All tried: stay, it may yet be taken.)
    return stand_elsewhere(deliver_search_, deliver_, MindEvent::Kind::not_taken, in) ? Change::spot_moved
                                                                                      : Change::none;
  }
  if (phase_ != FetchPhase::waiting) return Change::none;
  const double waited = p.time_s - wait_started_s_;
  // With a load cell, the coffee is there when the cup says so; without, after the pour's time.
  const bool served = p.cup_full ? *p.cup_full : waited >= handoff_s_ + kHandoffMargin_s;
  if (!served && waited >= handoff_s_ + kHandoffMargin_s) {
    // The pour should have come by now: not served here; stand elsewhere about the spot and
    // wait again. (Every spot about it tried: wait on here, the pour may yet come.)
    if (!stand_elsewhere(pickup_search_, pickup_, MindEvent::Kind::not_served, in)) return Change::none;
    phase_ = FetchPhase::fetching;
    return Change::spot_moved;
  }
  if (!served) return Change::none;
  phase_ = FetchPhase::delivering;
  return Change::served;
}

void FetchSequencer::begin_search(SpotSearch& search, const std::string& place, const Inputs& in) {
  const auto* spot = in.descriptors.place(place);
  if (!spot) return;
  search.base = spot->rect.center();
  // REACH stops short of the centre, on the side it came from: that way, further on.
  const Vec2 d = search.base - in.pose.position();
  search.dir = d.norm() > 0.03 ? Vec2(d.normalized()) : unit(in.pose.theta_rad);
}

bool FetchSequencer::stand_elsewhere(SpotSearch& search, const std::string& place, MindEvent::Kind why,
                                     const Inputs& in) {
  const auto next = next_spot(search, in.paths);
  if (!next) return false;
  in.descriptors.recenter_spot(place, *next);
  in.events.push_back({why, {place}, {100 * (*next - search.base).norm()}});
  return true;
}

std::optional<Vec2> FetchSequencer::next_spot(SpotSearch& search, const PathGrid& paths) {
  // Two rings about the spot as believed, a third of a metre and twice that out (the map's
  // error, and the estimate's), each from the way it was approached and then alternately
  // to either side of it. Points the map fills (the bar's counter) are skipped.
  constexpr int kPerRing = 8;
  constexpr double kRings[] = {0.35, 0.7};
  while (search.tries < kPerRing * 2) {
    const int k = search.tries++;
    const int i = k % kPerRing;
    const double side = (i + 1) / 2 * (i % 2 ? 1.0 : -1.0);  // 0, +1, -1, +2, -2, ...
    const Vec2 q = search.base + rotate(search.dir * kRings[k / kPerRing], side * std::numbers::pi / 4);
    if (paths.free(q)) return q;
  }
  return std::nullopt;
}

}  // namespace edi::behaviors

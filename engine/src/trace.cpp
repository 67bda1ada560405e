#include "edi/engine/trace.hpp"

#include <algorithm>
#include <cstdio>

namespace edi::engine {

void Trace::observe(const World& w) {
  if (w.steps() % kStepsPerControl != 0) return;
  const auto* host = w.minds.find(w.robot());
  if (!host || !host->mind) return;
  const auto& view = host->mind->view();
  Row r;
  r.t_s = w.time_s();
  r.truth = w.robot_pose();
  r.estimate = view.estimate;
  r.location = view.location;
  // Ground truth against H, for whoever debugs localization; the mind never sees it.
  if (const auto possibility = host->mind->location_possibility(r.truth)) r.truth_possibility = *possibility;
  if (const auto* d = w.drives.find(w.robot())) {
    r.speed_mps = d->command.speed_mps;
    r.turn_rps = d->command.turn_rps;
  }
  for (std::size_t i = behaviors_.size(); i < view.activations.size(); ++i)
    behaviors_.push_back(view.activations[i].name);
  for (const auto& a : view.activations) r.activation.push_back(a.degree);
  rows_.push_back(std::move(r));
}

std::vector<double> Trace::series(const std::string& behavior) const {
  const auto it = std::find(behaviors_.begin(), behaviors_.end(), behavior);
  if (it == behaviors_.end()) return {};
  const auto k = static_cast<std::size_t>(it - behaviors_.begin());
  std::vector<double> out;
  for (const auto& r : rows_) out.push_back(k < r.activation.size() ? r.activation[k] : 0.0);
  return out;
}

std::string Trace::csv() const {
  std::string out =
      "t_s,x_m,y_m,theta_deg,est_x_m,est_y_m,est_theta_deg,speed_mps,turn_dps,h_x_m,h_y_m,h_theta_deg,h_half_x_m,h_"
      "half_y_m,h_half_theta_deg,h_reliability,h_truth";
  for (const auto& b : behaviors_) out += "," + b;
  out += "\n";
  char buf[64];
  for (const auto& r : rows_) {
    std::snprintf(buf, sizeof buf, "%.1f", r.t_s);
    out += buf;
    const auto& h = r.location;
    for (const double v : {r.truth.x_m, r.truth.y_m, rad_to_deg(r.truth.theta_rad), r.estimate.x_m, r.estimate.y_m,
                           rad_to_deg(r.estimate.theta_rad), r.speed_mps, rad_to_deg(r.turn_rps), h.pose.x_m,
                           h.pose.y_m, rad_to_deg(h.pose.theta_rad), h.half_x_m, h.half_y_m,
                           rad_to_deg(h.half_theta_rad), h.reliability, r.truth_possibility}) {
      std::snprintf(buf, sizeof buf, ",%.4f", v);
      out += buf;
    }
    for (std::size_t k = 0; k < behaviors_.size(); ++k) {
      std::snprintf(buf, sizeof buf, ",%.3f", k < r.activation.size() ? r.activation[k] : 0.0);
      out += buf;
    }
    out += "\n";
  }
  return out;
}

}  // namespace edi::engine

#pragma once
// The episode's trace, one row per control cycle: the true pose, the mind's estimate, the
// command, and every behavior's context activation (Fig. 10, bottom), as CSV. For
// `edi run --trace FILE.csv` and for tests that assert on how a plan unfolded.

#include "edi/engine/world.hpp"

#include <string>
#include <vector>

namespace edi::engine {

class Trace {
public:
  /// Call after every physics step; it samples once per control cycle.
  void observe(const World& world);

  struct Row {
    double t_s = 0;
    Pose2 truth, estimate;
    double speed_mps = 0, turn_rps = 0;
    edi::MindView::Location location;  ///< H, if the mind localizes itself
    double truth_possibility = -1;     ///< the true pose's degree in H (scoring only); -1 if none
    std::vector<double> activation;    ///< by behavior index; behaviors added later are missing
  };
  [[nodiscard]] const std::vector<Row>& rows() const { return rows_; }
  [[nodiscard]] const std::vector<std::string>& behaviors() const { return behaviors_; }
  /// The activation of `behavior` in each row (0 before it existed); empty if never built.
  [[nodiscard]] std::vector<double> series(const std::string& behavior) const;
  [[nodiscard]] std::string csv() const;

private:
  std::vector<Row> rows_;
  std::vector<std::string> behaviors_;
};

}  // namespace edi::engine

#pragma once
// One seeded random stream per source ("sonar", "odometry", "map", ...). The generator and
// the normal deviate are our own so that episodes are bit-identical across standard
// libraries, not only across runs.

#include <cstdint>
#include <string_view>

namespace edi::engine {

class Rng {
public:
  /// The stream for `source` under the episode's `seed`.
  Rng(std::uint64_t seed, std::string_view source);

  [[nodiscard]] std::uint64_t next_u64();
  /// Uniform in [0, 1).
  [[nodiscard]] double uniform();
  [[nodiscard]] double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal deviate (Box-Muller).
  [[nodiscard]] double normal();
  [[nodiscard]] double normal(double mean, double sigma) { return mean + sigma * normal(); }

private:
  std::uint64_t s_[4];
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace edi::engine

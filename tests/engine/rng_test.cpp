#include "edi/engine/rng.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using edi::engine::Rng;

TEST_CASE("rng: one stream per source, reproducible from the seed", "[rng]") {
  Rng a(42, "sonar"), b(42, "sonar"), c(42, "odometry"), d(43, "sonar");
  const auto x = a.next_u64();
  CHECK(x == b.next_u64());
  CHECK(x != c.next_u64());
  CHECK(x != d.next_u64());
}

TEST_CASE("rng: uniform and normal deviates have the right moments", "[rng]") {
  Rng r(1, "test");
  const int n = 200000;
  double su = 0, sn = 0, sn2 = 0, lo = 1, hi = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    su += u;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    const double z = r.normal();
    sn += z;
    sn2 += z * z;
  }
  CHECK(su / n == Approx(0.5).margin(0.005));
  CHECK(lo >= 0.0);
  CHECK(hi < 1.0);
  CHECK(sn / n == Approx(0.0).margin(0.01));
  CHECK(sn2 / n == Approx(1.0).margin(0.02));
}

#include "edi/behaviors/fuzzy_set.hpp"
#include "edi/behaviors/control_space.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace edi::behaviors;

TEST_CASE("fuzzy sets: shapes, edges and NaN", "[fuzzy]") {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  struct Row {
    FuzzySet set;
    double x, want;
  };
  const Row rows[] = {
      {FuzzySet::triangle(0, 1, 3), 0.5, 0.5},
      {FuzzySet::triangle(0, 1, 3), 1, 1},
      {FuzzySet::triangle(0, 1, 3), 2, 0.5},
      {FuzzySet::triangle(0, 1, 3), -1, 0},
      {FuzzySet::triangle(0, 1, 3), 3, 0},
      {FuzzySet::triangle(0, 0, 2), 0, 1},
      {FuzzySet::triangle(0, 1, 3), nan, 0},
      {FuzzySet::triangle(0, 1, 3), inf, 0},
      {FuzzySet::trapezoid(0, 1, 2, 4), 1.5, 1},
      {FuzzySet::trapezoid(0, 1, 2, 4), 3, 0.5},
      {FuzzySet::trapezoid(0, 1, 2, 4), 0.25, 0.25},
      {FuzzySet::ramp_up(1, 3), 2, 0.5},
      {FuzzySet::ramp_up(1, 3), -inf, 0},
      {FuzzySet::ramp_up(1, 3), inf, 1},
      {FuzzySet::ramp_down(1, 3), 1.5, 0.75},
      {FuzzySet::ramp_down(1, 3), 0, 1},
      {FuzzySet::ramp_down(1, 3), nan, 0},
      {FuzzySet::singleton(2), 2, 1},
      {FuzzySet::singleton(2), 2.0001, 0},
  };
  for (const auto& r : rows) {
    INFO(r.set.to_string() << " at " << r.x);
    CHECK(r.set(r.x) == Approx(r.want).margin(1e-12));
  }
}

TEST_CASE("control space: universes are sampled at midpoints, singletons at the nearest sample", "[fuzzy]") {
  const ControlSpace space;
  const ControlVariable& turn = space.var(ControlSpace::kTurn);
  CHECK(turn.resolution == 220);
  CHECK(turn.sample(0) == Approx(-109.5));
  CHECK(turn.sample(219) == Approx(109.5));
  const auto s = turn.sampled(FuzzySet::singleton(30.2));
  CHECK(s[140] == 1.0);  // sample 140 is 30.5, the one covering 30.2
  CHECK(std::count(s.begin(), s.end(), 0.0) == 219);
  const ControlSpace coarse(ControlSpaceDef{100, 50});
  CHECK(coarse.var(ControlSpace::kSpeed).resolution == 50);
}

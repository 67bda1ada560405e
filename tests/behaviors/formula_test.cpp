#include "edi/behaviors/formula.hpp"

#include <catch2/catch.hpp>

using namespace edi::behaviors;

TEST_CASE("formulas: AND, OR, NOT under each t-norm pair", "[fuzzy][formula]") {
  const double p[] = {0.3, 0.8};
  const Formula a = Formula::predicate(0), b = Formula::predicate(1);
  CHECK(Formula::conjoin(a, b).eval(p, Logic::min_max) == Approx(0.3));
  CHECK(Formula::disjoin(a, b).eval(p, Logic::min_max) == Approx(0.8));
  CHECK(Formula::conjoin(a, b).eval(p, Logic::product) == Approx(0.24));
  CHECK(Formula::disjoin(a, b).eval(p, Logic::product) == Approx(0.86));
  CHECK(Formula::conjoin(a, b).eval(p, Logic::lukasiewicz) == Approx(0.1));
  CHECK(Formula::disjoin(a, b).eval(p, Logic::lukasiewicz) == Approx(1.0));
  CHECK(Formula::negate(a).eval(p, Logic::min_max) == Approx(0.7));
  // De Morgan holds for min/max.
  CHECK(Formula::negate(Formula::conjoin(a, b)).eval(p, Logic::min_max) ==
        Approx(Formula::disjoin(Formula::negate(a), Formula::negate(b)).eval(p, Logic::min_max)));
}

TEST_CASE("formulas: nesting to any depth evaluates without recursion", "[fuzzy][formula]") {
  const double p[] = {0.25, 0.75};
  // ((((a AND b) OR a) AND b) ...) 1000 deep, and a right-leaning chain that needs a deep stack.
  Formula left = Formula::predicate(0);
  for (int i = 0; i < 1000; ++i)
    left = (i % 2) ? Formula::disjoin(left, Formula::predicate(1)) : Formula::conjoin(left, Formula::predicate(0));
  CHECK(left.eval(p, Logic::min_max) == Approx(0.75));
  Formula right = Formula::predicate(1);
  for (int i = 0; i < 100; ++i) right = Formula::conjoin(Formula::predicate(1), Formula::negate(right));
  CHECK(right.eval(p, Logic::min_max) >= 0.0);
  CHECK(right.eval(p, Logic::min_max) <= 1.0);
}

TEST_CASE("formulas: printed in the paper's notation", "[fuzzy][formula]") {
  const std::vector<std::string> names{"lane_too_right", "lane_angled_left", "x"};
  const Formula f = Formula::conjoin(Formula::predicate(0), Formula::negate(Formula::predicate(1)));
  CHECK(f.to_string(names) == "lane_too_right AND NOT lane_angled_left");
  const Formula g = Formula::disjoin(f, Formula::predicate(2));
  CHECK(g.to_string(names) == "(lane_too_right AND NOT lane_angled_left) OR x");
}

// Defuzzification: centroid (eq. 3) and the mode-safe choice for two-peaked desirability.
#include "edi/behaviors/defuzzify.hpp"
#include "edi/behaviors/rule_set.hpp"
#include "support/test_world.hpp"

#include <catch2/catch.hpp>

using namespace edi::behaviors;

TEST_CASE("defuzzify: an obstacle dead ahead: centroid goes straight on, mode-safe picks a side", "[defuzzify]") {
  // KEEP-OFF with the obstacle exactly ahead: both front arcs in danger, neither side freer.
  const ControlSpace space;
  RuleSet keep_off = load_rules(edi::test::source_path("behaviors/rules/keep_off.rules"), space);
  for (const char* in : {"front_left_m", "front_right_m"}) keep_off.set_input(keep_off.input(in), 0.6);
  keep_off.set_input(keep_off.input("left_m"), 2.0);
  keep_off.set_input(keep_off.input("right_m"), 2.0);
  // Exactly balanced, both "sharp left" and "sharp right" fire half.
  keep_off.set_input(keep_off.input("balance_m"), 0.0);
  keep_off.update_predicates();
  Desirability d(space);
  keep_off.desirability(d);
  const auto& var = space.var(ControlSpace::kTurn);
  const auto& des = d.values[ControlSpace::kTurn];

  const auto straight = defuzzify(var, des, Defuzzifier::centroid);
  REQUIRE(straight);
  CHECK(std::abs(*straight) < 1.0);  // averages the two escapes into "straight into it"

  const auto side = defuzzify(var, des, Defuzzifier::mode_safe);
  REQUIRE(side);
  CHECK(std::abs(*side) > 40.0);  // a real swerve, to one side
}

TEST_CASE("defuzzify: mode-safe equals centroid on a one-peaked desirability", "[defuzzify]") {
  const ControlSpace space;
  const auto& var = space.var(ControlSpace::kTurn);
  const auto des = var.sampled(FuzzySet::triangle(10, 40, 70));
  CHECK(*defuzzify(var, des, Defuzzifier::mode_safe) ==
        Approx(*defuzzify(var, des, Defuzzifier::centroid)).margin(1e-12));
  CHECK(*defuzzify(var, des, Defuzzifier::centroid) == Approx(40).margin(0.5));
}

TEST_CASE("defuzzify: the higher of two modes wins, even when the valley between them is not zero", "[defuzzify]") {
  // The valley (0.2) dips below half of the lower peak (0.6): two modes.
  const ControlSpace space;
  const auto& var = space.var(ControlSpace::kTurn);
  auto left = var.sampled(FuzzySet::triangle(20, 70, 110)), right = var.sampled(FuzzySet::triangle(-110, -70, -20));
  std::vector<double> des(left.size());
  for (std::size_t i = 0; i < des.size(); ++i)
    des[i] = std::max({0.2, std::min(0.9, left[i]), std::min(0.6, right[i])});
  const auto m = highest_mode(des);
  CHECK(var.sample(m.first) > -20);
  CHECK(*defuzzify(var, des, Defuzzifier::mode_safe) > 20);
}

TEST_CASE("defuzzify: a shallow dip between overlapping terms stays one mode", "[defuzzify]") {
  // "zero" at 0.64 and "medium left" at 0.36 overlap: the small correction must survive.
  const ControlSpace space;
  const auto& var = space.var(ControlSpace::kTurn);
  const auto zero = var.sampled(FuzzySet::triangle(-40, 0, 40)), medium = var.sampled(FuzzySet::triangle(10, 55, 100));
  std::vector<double> des(zero.size());
  for (std::size_t i = 0; i < des.size(); ++i) des[i] = std::max(std::min(0.64, zero[i]), std::min(0.36, medium[i]));
  const double safe = *defuzzify(var, des, Defuzzifier::mode_safe), plain = *defuzzify(var, des, Defuzzifier::centroid);
  CHECK(safe == Approx(plain).margin(1e-12));
  CHECK(safe > 5.0);
}

TEST_CASE("defuzzify: when no rule fires there is no choice", "[defuzzify]") {
  const ControlSpace space;
  const std::vector<double> zero(static_cast<std::size_t>(space.var(0).resolution), 0.0);
  CHECK_FALSE(defuzzify(space.var(0), zero, Defuzzifier::centroid));
  CHECK_FALSE(defuzzify(space.var(0), zero, Defuzzifier::mode_safe));
}

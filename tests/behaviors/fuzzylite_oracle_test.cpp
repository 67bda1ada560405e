// Our fuzzy engine against fuzzylite 6 on the same rule bases, at the same resolution:
// FOLLOW as it is, and KEEP-OFF blended with CROSS (flattened for fuzzylite).
// Where no rule fires, fuzzylite gives NaN and our engine gives no choice (the caller then
// uses the variable's fallback, 0).
#include "edi/behaviors/blending.hpp"
#include "edi/behaviors/defuzzify.hpp"
#include "support/fuzzylite_bridge.hpp"
#include "support/test_world.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace edi;
using namespace edi::behaviors;

namespace {

void expect_same(const std::optional<double>& ours, double theirs, int& agreed, int& no_rule) {
  if (std::isnan(theirs)) {
    CHECK_FALSE(ours.has_value());
    ++no_rule;
    return;
  }
  REQUIRE(ours.has_value());
  CHECK(*ours == Approx(theirs).margin(1e-9));
  ++agreed;
}

}  // namespace

TEST_CASE("oracle: FOLLOW equals fuzzylite's on a grid of inputs", "[oracle][fuzzylite]") {
  for (const ControlSpaceDef def : {ControlSpaceDef{100, 100}, ControlSpaceDef{220, 1000}}) {
    const ControlSpace space(def);
    RuleSet follow = load_rules(test::source_path("behaviors/rules/follow.rules"), space);
    auto fl = test::to_fuzzylite(space, nullptr, {{&follow, "FOLLOW"}});
    int agreed = 0, no_rule = 0;
    // The lane on the centerline, a little off it, and well off it (passing something).
    for (const double shift : {0.0, 0.1, 0.3})
      for (int i = 0; i <= 24; ++i)
        for (int j = 0; j <= 24; ++j) {
          const double offset = -1.2 + 0.1 * i, angle = -90 + 7.5 * j;
          follow.set_input(follow.input("lane_offset_m"), offset);
          follow.set_input(follow.input("lane_angle_deg"), angle);
          follow.set_input(follow.input("lane_shift_m"), shift);
          follow.update_predicates();
          Desirability d(space);
          follow.desirability(d);
          fl.inputs.at("lane_offset_m")->setValue(offset);
          fl.inputs.at("lane_angle_deg")->setValue(angle);
          fl.inputs.at("lane_shift_m")->setValue(shift);
          fl.engine->process();
          INFO("offset " << offset << " angle " << angle << " shift " << shift);
          for (int v = 0; v < space.size(); ++v)
            expect_same(defuzzify(space.var(v), d.values[static_cast<std::size_t>(v)], Defuzzifier::centroid),
                        fl.outputs[static_cast<std::size_t>(v)]->getValue(), agreed, no_rule);
        }
    CHECK(agreed > 3000);
  }
}

TEST_CASE("oracle: KEEP-OFF blended with CROSS equals the flattened fuzzylite engine", "[oracle][fuzzylite]") {
  const ControlSpace space;
  RuleSet keep_off = load_rules(test::source_path("behaviors/rules/keep_off.rules"), space);
  RuleSet cross = load_rules(test::source_path("behaviors/rules/cross.rules"), space);
  RuleSet context = load_rules(test::source_path("tests/data/rules/keep_off_cross.blend"), space);
  auto fl = test::to_fuzzylite(space, &context, {{&keep_off, "KEEP-OFF"}, {&cross, "CROSS"}});
  RuleNode keep_off_node("KEEP-OFF", keep_off), cross_node("CROSS", cross);
  Blend top("top", context, {&keep_off_node, &cross_node}, space);

  int agreed = 0, no_rule = 0;
  // The inputs vary independently, so the grid also holds points where KEEP-OFF is in
  // context but sees nothing: there no turn rule fires.
  const double fronts[] = {0.2, 0.5, 0.9, 1.5, 3.0}, sides[] = {0.3, 2.0}, aims[] = {-60, -20, 0, 15, 50},
               mins[] = {0.1, 0.6, 2.0};
  for (double front_min : mins)
    for (double fl_m : fronts)
      for (double fr_m : fronts)
        for (double l_m : sides)
          for (double r_m : sides)
            for (double aim : aims)
              for (double door_m : {0.8, 2.5}) {  // near the door (slow), across a corridor (medium)
                const double balance = fl_m + l_m - fr_m - r_m;
                const std::pair<const char*, double> in[] = {{"front_left_m", fl_m}, {"front_right_m", fr_m},
                                                             {"left_m", l_m},        {"right_m", r_m},
                                                             {"balance_m", balance}, {"side_balance_m", l_m - r_m}};
                for (const auto& [name, value] : in) {
                  keep_off.set_input(keep_off.input(name), value);
                  fl.inputs.at(name)->setValue(value);
                }
                cross.set_input(cross.input("aim_bearing_deg"), aim);
                fl.inputs.at("aim_bearing_deg")->setValue(aim);
                cross.set_input(cross.input("door_m"), door_m);
                fl.inputs.at("door_m")->setValue(door_m);
                top.context().set_input(top.context().input("front_min_m"), front_min);
                fl.inputs.at("front_min_m")->setValue(front_min);
                keep_off.update_predicates();
                cross.update_predicates();
                top.context().update_predicates();
                Desirability d(space);
                top.desirability(d);
                fl.engine->process();
                INFO("fl " << fl_m << " fr " << fr_m << " l " << l_m << " r " << r_m << " aim " << aim << " door "
                           << door_m);
                for (int v = 0; v < space.size(); ++v)
                  expect_same(defuzzify(space.var(v), d, static_cast<std::size_t>(v), Defuzzifier::centroid),
                              fl.outputs[static_cast<std::size_t>(v)]->getValue(), agreed, no_rule);
              }
  CHECK(agreed > 500);
  CHECK(no_rule > 0);  // the grid includes inputs where no rule fires
}

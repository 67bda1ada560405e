// Context-dependent blending (eq. 4), nested, with readable activations.
#include "edi/behaviors/blending.hpp"
#include "edi/behaviors/defuzzify.hpp"

#include <catch2/catch.hpp>

using namespace edi::behaviors;

namespace {
const ControlSpace kSpace;

// A behavior that always recommends one turn term, with a given degree.
class Fixed final : public BlendNode {
public:
  Fixed(std::string name, double turn_deg) : name_(std::move(name)) {
    rules_ = parse_rules("term turn t = triangle(" + std::to_string(turn_deg - 20) + ", " + std::to_string(turn_deg) +
                             ", " + std::to_string(turn_deg + 20) + ")\nIF 1 THEN turn t\n",
                         name_ + ".rules", kSpace);
  }
  void desirability(Desirability& out) override { rules_.desirability(out); }
  [[nodiscard]] std::string name() const override { return name_; }

private:
  std::string name_;
  RuleSet rules_;
};

RuleSet context(const std::string& text) {
  RuleParseOptions opt;
  opt.external_predicate = [](const std::string&) { return true; };
  return parse_rules(text, "cxt.rules", kSpace, opt);
}
}  // namespace

TEST_CASE("blending: each behavior's desirability is discounted by its context (eq. 4)", "[blending]") {
  Fixed left("LEFT", 60), right("RIGHT", -60);
  Blend top("top", context("IF a THEN LEFT\nIF NOT a THEN RIGHT\n"), {&left, &right}, kSpace);
  top.context().set_predicate(top.context().predicate("a"), 0.8);
  Desirability d(kSpace);
  top.desirability(d);
  const auto& turn = d.values[ControlSpace::kTurn];
  CHECK(*std::max_element(turn.begin(), turn.begin() + 110) == Approx(0.2).margin(0.02));  // RIGHT at 0.2
  CHECK(*std::max_element(turn.begin() + 110, turn.end()) == Approx(0.8).margin(0.02));    // LEFT at 0.8
  REQUIRE(top.activations().size() == 2);
  CHECK(top.activations()[0].context == Approx(0.8));
  CHECK(top.activations()[1].context == Approx(0.2));
  // The child's own desirability, before the context discounts it (samples fall beside the peak).
  CHECK(*std::max_element(top.activations()[1].des.values[0].begin(), top.activations()[1].des.values[0].end()) ==
        Approx(1.0).margin(0.03));
  CHECK(*defuzzify(kSpace.var(0), turn, Defuzzifier::mode_safe) == Approx(60).margin(1));
}

TEST_CASE("blending: blends nest, and only the top is defuzzified", "[blending]") {
  Fixed a("A", 40), b("B", -40), c("C", 0);
  Blend inner("INNER", context("IF p THEN A\nIF q THEN B\n"), {&a, &b}, kSpace);
  Blend outer("outer", context("IF r THEN INNER\nIF NOT r THEN C\n"), {&inner, &c}, kSpace);
  inner.context().set_predicate(inner.context().predicate("p"), 1.0);
  inner.context().set_predicate(inner.context().predicate("q"), 0.0);
  outer.context().set_predicate(outer.context().predicate("r"), 0.5);
  Desirability d(kSpace);
  outer.desirability(d);
  // A at 0.5 and C at 0.5 overlap: the blend's centroid lies between them.
  const double turn = *defuzzify(kSpace.var(0), d.values[0], Defuzzifier::centroid);
  CHECK(turn == Approx(20).margin(2));
  CHECK(inner.activations()[0].context == 1.0);
  CHECK(outer.activations()[0].context == 0.5);
}

TEST_CASE("blending: a context rule naming an unknown behavior is a rule error", "[blending]") {
  Fixed a("A", 0);
  CHECK_THROWS_AS(Blend("top", context("IF p THEN NOPE\n"), {&a}, kSpace), RuleError);
}

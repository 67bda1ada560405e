// The rule language: the paper's notation in, clear file:line:col errors for bad files.
#include "edi/behaviors/rule_set.hpp"
#include "support/test_world.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using namespace edi::behaviors;

namespace {
const ControlSpace kSpace;
const char* kTerms = "term turn medium_right = triangle(-110, -70, -30)\nterm turn zero = triangle(-30, 0, 30)\n";

RuleError parse_error(const std::string& text) {
  try {
    (void)parse_rules(text, "bad.rules", kSpace);
  } catch (const RuleError& e) {
    return e;
  }
  FAIL("parsed without error:\n" << text);
  throw;
}
}  // namespace

TEST_CASE("rules: the paper's notation parses and evaluates by eq. 2", "[rules]") {
  const std::string text = std::string(kTerms) + R"(
input offset_m, angle_deg
predicate lane_too_right = offset_m is ramp_down(-0.6, -0.05)
predicate lane_angled_left = angle_deg is ramp_up(0, 45)
IF lane_too_right AND NOT lane_angled_left THEN turn medium_right
IF NOT lane_too_right
   OR lane_angled_left
THEN turn zero
)";
  RuleSet rs = parse_rules(text, "follow.rules", kSpace);
  REQUIRE(rs.rules().size() == 2);
  rs.set_input(rs.input("offset_m"), -0.6);
  rs.set_input(rs.input("angle_deg"), 9.0);  // angled left by 0.2
  rs.update_predicates();
  CHECK(rs.degree(0) == Approx(0.8));
  CHECK(rs.degree(1) == Approx(0.2));
  Desirability d(kSpace);
  rs.desirability(d);
  const auto& turn = d.values[ControlSpace::kTurn];
  CHECK(turn[40] == Approx(0.8));   // -69.5 deg/s: medium_right clipped at 0.8
  CHECK(turn[110] == Approx(0.2));  // 0.5 deg/s: zero clipped at 0.2
  CHECK(rs.to_text(kSpace) ==
        "IF lane_too_right AND NOT lane_angled_left THEN turn medium_right\nIF NOT lane_too_right OR lane_angled_left "
        "THEN turn zero\n");
}

TEST_CASE("rules: context rules name behaviors, with arguments, and external predicates", "[rules]") {
  RuleParseOptions opt;
  opt.external_predicate = [](const std::string& n) { return n == "obstacle" || n.rfind("near(", 0) == 0; };
  const RuleSet rs = parse_rules("IF obstacle THEN KEEP-OFF\nIF near(Door-5) AND NOT obstacle THEN CROSS(Door-5)\n",
                                 "plan.rules", kSpace, opt);
  REQUIRE(rs.rules().size() == 2);
  CHECK(rs.rules()[0].behavior == "KEEP-OFF");
  CHECK(rs.rules()[1].behavior == "CROSS(Door-5)");
  CHECK(rs.predicate("near(Door-5)") >= 0);
  CHECK(rs.predicates()[static_cast<std::size_t>(rs.predicate("obstacle"))].input == -1);
}

TEST_CASE("rules: a selectable t-norm pair", "[rules]") {
  const std::string text = std::string(kTerms) + "logic product\npredicate a\npredicate b\nIF a AND b THEN turn zero\n";
  RuleSet rs = parse_rules(text, "p.rules", kSpace);
  CHECK(rs.logic() == Logic::product);
  rs.set_predicate(rs.predicate("a"), 0.5);
  rs.set_predicate(rs.predicate("b"), 0.5);
  CHECK(rs.degree(0) == Approx(0.25));
}

TEST_CASE("rules: every behavior's rule file loads, with 4 to 8 rules", "[rules]") {
  for (const char* f : {"follow.rules", "keep_off.rules", "cross.rules"}) {
    INFO(f);
    const RuleSet rs = load_rules(edi::test::source_path(std::string("behaviors/rules/") + f), kSpace);
    CHECK(rs.rules().size() >= 4);
    CHECK(rs.rules().size() <= 8);
  }
}

TEST_CASE("rules: parse errors give file:line:col and what was expected", "[rules]") {
  struct Row {
    std::string text;
    int line, col;
    std::string fragment;
  };
  const std::string t = kTerms;  // two lines
  const Row rows[] = {
      {t + "IF a THEN turn zero\n", 3, 4, "unknown predicate 'a'"},
      {t + "predicate a\nIF a THEN turn left\n", 4, 16, "unknown term 'left' of turn"},
      {t + "predicate a\nIF a THEN speeed zero\n", 4, 11, "expected a control variable (turn, speed)"},
      {t + "predicate a\nIF a turn zero\n", 4, 6, "expected AND, OR or THEN"},
      {t + "predicate a\nIF (a AND a THEN turn zero\n", 4, 13, "expected ')'"},
      {t + "input x\npredicate a = x is triangle(1, 2)\n", 4, 33, "found 2 parameters; expected 3 for triangle"},
      {t + "input x\npredicate a = x is blob(1, 2)\n", 4, 20, "expected a fuzzy set"},
      {t + "predicate a = y is ramp_up(0, 1)\n", 3, 15, "unknown input 'y'"},
      {t + "term steer zero = triangle(-1, 0, 1)\n", 3, 6, "expected a control variable (turn, speed)"},
      {t + "input x\npredicate a = x is ramp_up(1, 0)\n", 4, 20, "out of order"},
      {t + "logic fuzzy\n", 3, 7, "expected min-max, product or lukasiewicz"},
      {t + "predicate a\npredicate a\n", 4, 11, "declared twice"},
      {t + "IF THEN turn zero\n", 3, 4, "expected a condition after IF"},
      {t + "when a then b\n", 3, 1, "expected a statement"},
      {t + "predicate a\nIF a THEN turn zero extra\n", 4, 21, "expected the end of the statement"},
      {t + "include \"missing.rules\"\n", 3, 9, "cannot include \"missing.rules\""},
      {t + "predicate a $\n", 3, 13, "found '$'"},
  };
  for (const auto& r : rows) {
    INFO(r.text);
    const RuleError e = parse_error(r.text);
    CHECK(e.file() == "bad.rules");
    CHECK(e.line() == r.line);
    CHECK(e.col() == r.col);
    CHECK_THAT(e.what(), Catch::Contains(r.fragment));
    CHECK_THAT(e.what(), Catch::StartsWith("bad.rules:" + std::to_string(r.line) + ":" + std::to_string(r.col) + ": "));
  }
}

TEST_CASE("rules: the control space is what terms.rules declares with output, as fuzzylite's FLL does", "[rules]") {
  // The shipped rules: turn -110..110 deg/s mode-safe, speed -0.2..0.8 m/s by centroid.
  const ControlSpace shipped = ControlSpace::from_file(edi::test::source_path("behaviors/rules/terms.rules"));
  REQUIRE(shipped.size() == 2);
  const ControlVariable& turn = shipped.var(ControlSpace::kTurn);
  const ControlVariable& speed = shipped.var(ControlSpace::kSpeed);
  CHECK(turn.name == "turn");
  CHECK(turn.units == "deg/s");
  CHECK(turn.min == -110);
  CHECK(turn.max == 110);
  CHECK(turn.resolution == 220);
  CHECK(turn.defuzzifier == Defuzzifier::mode_safe);
  CHECK(speed.min == -0.2);
  CHECK(speed.max == 0.8);
  CHECK(speed.defuzzifier == Defuzzifier::centroid);
  CHECK(speed.fallback == 0);
  // Another file's space, and a resolution given by the caller.
  const std::string dir = std::filesystem::temp_directory_path() / "edi_rules_test";
  std::filesystem::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir + "/" + name) << text;
    return dir + "/" + name;
  };
  const std::string wide = write("wide.rules",
                                 "output turn \"deg/s\" range -90 90 resolution 180 defuzzifier centroid default 0\n"
                                 "output speed \"m/s\" range 0 1.5 resolution 150 defuzzifier centroid default 0.1\n"
                                 "term turn zero = triangle(-30, 0, 30)\n");
  const ControlSpace w = ControlSpace::from_file(wide, ControlSpaceDef{0, 30});
  CHECK(w.var(ControlSpace::kTurn).max == 90);
  CHECK(w.var(ControlSpace::kTurn).defuzzifier == Defuzzifier::centroid);
  CHECK(w.var(ControlSpace::kSpeed).resolution == 30);
  CHECK(w.var(ControlSpace::kSpeed).fallback == 0.1);
  // A behavior's file that declares another range than the space it is parsed over.
  const std::string other = "output turn \"deg/s\" range -90 90 resolution 180 defuzzifier centroid default 0\n";
  CHECK_THAT(parse_error(other).message(), Catch::Contains("over another range"));
  // Bad declarations: one line each, with the line and column.
  const auto space_error = [&](const std::string& name, const std::string& text) {
    try {
      (void)ControlSpace::from_file(write(name, text));
    } catch (const RuleError& e) {
      return e;
    }
    FAIL(name << " was accepted");
    throw;
  };
  const RuleError empty = space_error(
      "bad.rules", "# the space\noutput turn \"deg/s\" range 5 -5 resolution 10 defuzzifier centroid default 0\n");
  CHECK(empty.line() == 2);
  CHECK_THAT(empty.message(), Catch::Contains("expected MIN < MAX"));
  CHECK_THAT(space_error("one.rules", "output turn \"deg/s\" range -5 5 resolution 10 defuzzifier middle default 0\n")
                 .message(),
             Catch::Contains("expected centroid or mode-safe"));
  CHECK_THAT(
      space_error("speedless.rules", "output turn \"deg/s\" range -5 5 resolution 10 defuzzifier centroid default 0\n")
          .message(),
      Catch::Contains("expected two: turn, then speed"));
  std::filesystem::remove_all(dir);
}

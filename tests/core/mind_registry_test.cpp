// The minds a level can be run with, by name.
#include "edi/core/mind_registry.hpp"

#include "support/test_world.hpp"

#include <catch2/catch.hpp>

using namespace edi;

namespace {
MindSetup a_setup() {
  MindSetup s;
  s.map.size = {6, 4};
  s.task.kind = TaskSpec::Kind::wander;
  s.task.duration_s = 10;
  s.localization.kind = LocalizationSpec::Kind::none;
  return s;
}

}  // namespace

TEST_CASE("minds: --mind resolves the registered names and schemes, and an unknown one is an error listing them",
          "[minds]") {
  CHECK(resolve_mind("wander")(a_setup())->name() == "reactive-wanderer");
  CHECK(resolve_mind("fuzzy")(a_setup())->name() == "fuzzy");
  CHECK_THROWS_WITH(resolve_mind("nope"),
                    Catch::StartsWith("found 'nope', expected fuzzy") && Catch::Contains("wander"));

  add_mind_type({"test-still", "stands still", [](const MindSetup&) { return std::make_unique<test::StillMind>(); }});
  CHECK(resolve_mind("test-still")(a_setup())->name() == "still");
  std::string seen;
  add_mind_scheme("test", "a scheme", [&](const std::string& arg) -> MindFactory {
    if (arg.empty()) throw UnknownMind("found 'test:', expected test:NAME");
    seen = arg;
    return [](const MindSetup&) { return std::make_unique<test::StillMind>(); };
  });
  CHECK(resolve_mind("test:abc")(a_setup())->name() == "still");
  CHECK(seen == "abc");
  CHECK_THROWS_WITH(resolve_mind("test:"), "found 'test:', expected test:NAME");
  CHECK_THROWS_WITH(resolve_mind("tes:x"), Catch::Contains("test-still or test:ARG"));
  CHECK(mind_names_expected().find("test:ARG") != std::string::npos);
}

TEST_CASE("minds: what only a mind can check is its type's: the fuzzy mind's plan and way, nothing for wander",
          "[minds]") {
  MindSetup s;
  s.map.size = {5, 5};
  s.map.places.push_back({"A", PlaceKind::room, {0, 0, 5, 5}, 0});
  s.belief.pose = {1, 1, 0};
  s.task.kind = TaskSpec::Kind::go_to;
  s.task.place = "A";
  const MindType fuzzy = resolve_mind_type("fuzzy");
  REQUIRE(fuzzy.check);
  CHECK_NOTHROW(fuzzy.check(s));
  s.task.place = "Nowhere";  // a goal the map has not: no way
  try {
    fuzzy.check(s);
    FAIL("no MindCheckError");
  } catch (const MindCheckError& e) {
    CHECK(e.kind() == MindCheckError::Kind::no_way);
    CHECK(std::string(e.what()) == "no plan: the map has no place 'Nowhere'");
  }
  s.task.plan_file = "my.plan";  // a hand-written plan naming a behavior there is not
  s.task.plan_text = "IF obstacle THEN KEEP-OFF\nIF 1 THEN DANCE\n";
  try {
    fuzzy.check(s);
    FAIL("no MindCheckError");
  } catch (const MindCheckError& e) {
    CHECK(e.kind() == MindCheckError::Kind::bad_file);
    CHECK(e.file() == "my.plan");
    CHECK(e.line() == 2);
  }
  CHECK_FALSE(resolve_mind_type("wander").check);
  CHECK(default_mind_type().name == "fuzzy");
}

// The fuzzy mind's localizer, behind the Localizer interface.
#include "edi/behaviors/fuzzy_localizer.hpp"
#include "edi/engine/level_loader.hpp"
#include "edi/engine/prior_map.hpp"
#include "support/test_world.hpp"

#include <catch2/catch.hpp>

using namespace edi;
using namespace edi::behaviors;

TEST_CASE("localizer: from a known start it has an estimate and H about it, from ignorance none, and off nothing",
          "[mind][localization]") {
  const engine::Level L = engine::load_level(test::source_path("levels/empty_room.json")).level;
  MindSetup s = engine::build_mind_setup(L, 1);
  const Pose2 start = s.belief.pose;
  {
    FuzzyLocalizer known(s);
    std::unique_ptr<Localizer> as_interface = std::make_unique<FuzzyLocalizer>(s);
    CHECK(known.has_estimate());
    CHECK_FALSE(known.location().present);  // nothing shown before the first cycle
    DeadReckoning pose(start);
    known.update({}, Percepts{}, pose);
    CHECK(known.location().present);
    CHECK(known.location().pose.position().isApprox(start.position(), 0.3));
    REQUIRE(known.possibility(start));
    CHECK(*known.possibility(start) > 0.5);
    CHECK(*known.possibility({start.x_m + 3, start.y_m, start.theta_rad}) < 0.5);
    CHECK((pose.pose().position() - start.position()).norm() < 0.05);  // H agrees: little to correct
  }
  {
    MindSetup lost = s;
    lost.belief.kind = Belief::Kind::ignorance;
    FuzzyLocalizer ignorant(lost);
    CHECK_FALSE(ignorant.has_estimate());
    DeadReckoning pose(start);
    ignorant.update({}, Percepts{}, pose);
    CHECK_FALSE(ignorant.known());  // not trusted: H is everywhere
    CHECK_FALSE(ignorant.has_estimate());
  }
  {
    MindSetup off = s;
    off.localization.kind = LocalizationSpec::Kind::none;
    FuzzyLocalizer none(off);
    DeadReckoning pose(start);
    none.update({0.5, 0.0, 0.0}, Percepts{}, pose);
    CHECK_FALSE(none.possibility(start));
    CHECK_FALSE(none.location().present);
    CHECK(pose.pose().x_m == start.x_m);  // dead reckoning alone: the localizer leaves it be
  }
}

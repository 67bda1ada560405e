// The minds this library brings, registered before main in every program that links it
// (edi_behaviors lists this file among its interface sources): `fuzzy` first, the default,
// then `wander`. The core's registry knows no mind of its own.
#include "edi/behaviors/fuzzy_mind.hpp"
#include "edi/behaviors/reactive_wanderer.hpp"
#include "edi/core/mind_registry.hpp"

namespace {

[[maybe_unused]] const bool registered = [] {
  using namespace edi;
  add_mind_type({"fuzzy",
                 "the paper's fuzzy behavior-based controller: behaviors, anchoring, blending, plans, localization",
                 [](const MindSetup& s) { return behaviors::make_mind(s); }, behaviors::check_fuzzy_setup});
  add_mind_type({"wander", "a crisp reactive (Braitenberg-style) wanderer: the baseline, with no map and no task",
                 [](const MindSetup& s) { return std::make_unique<behaviors::ReactiveWanderer>(s); }});
  return true;
}();

}  // namespace

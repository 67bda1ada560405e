// The behaviors a plan may name, each with what its id must name and how it is built.
// Adding a behavior is its rule file, its schema (if the planner is to chain it), its
// class, and one line here (docs/mind.md, "Adding a behavior").
#include "behaviors/cross.hpp"
#include "behaviors/face.hpp"
#include "behaviors/find.hpp"
#include "behaviors/follow.hpp"
#include "behaviors/keep_off.hpp"
#include "behaviors/reach.hpp"
#include "behaviors/sense.hpp"
#include "behaviors/still.hpp"

namespace edi::behaviors {

namespace {

std::vector<BehaviorType>& registry() {
  static std::vector<BehaviorType> types = {
      {"KEEP-OFF", BehaviorArg::none, &KeepOff::build, false, BehaviorRole::reactive},
      {"STILL", BehaviorArg::none, &Still::build, false, BehaviorRole::holding},
      {"FOLLOW", BehaviorArg::corridor, &Follow::build},
      {"CROSS", BehaviorArg::door, &Cross::build, false, BehaviorRole::goal_directed, false},
      {"SENSE", BehaviorArg::corridor, &Sense::build, false, BehaviorRole::perceptual},
      {"FIND", BehaviorArg::door, &Find::build, false, BehaviorRole::perceptual},
      {"FACE", BehaviorArg::target, &Face::build},
      {"REACH", BehaviorArg::target, &Reach::build},
      {"GOTO", BehaviorArg::target, &Reach::build, true},
      {"GO-TO", BehaviorArg::target, &Reach::build, true},
  };
  return types;
}

}  // namespace

const std::vector<BehaviorType>& behavior_types() { return registry(); }

void add_behavior_type(const BehaviorType& type) {
  for (auto& t : registry())
    if (std::string(t.name) == type.name) {
      t = type;
      return;
    }
  registry().push_back(type);
}

void remove_behavior_type(const std::string& name) {
  std::erase_if(registry(), [&](const BehaviorType& t) { return name == t.name; });
}

const BehaviorType* find_behavior_type(const std::string& name) {
  for (const auto& t : behavior_types())
    if (name == t.name) return &t;
  return nullptr;
}

std::string behavior_names_expected() {
  std::vector<std::string> names;
  for (const auto& t : behavior_types()) {
    if (t.alias) continue;
    std::string n = t.name;
    switch (t.arg) {
      case BehaviorArg::none: break;
      case BehaviorArg::corridor: n += "(corridor)"; break;
      case BehaviorArg::door: n += "(door)"; break;
      case BehaviorArg::target: n += "(place)"; break;
    }
    names.push_back(std::move(n));
  }
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? ", or " : ", ") + names[i];
  return out;
}

}  // namespace edi::behaviors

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

const std::vector<BehaviorType>& behavior_types() {
  using A = const BehaviorArgs&;
  static const std::vector<BehaviorType> types = {
      {"KEEP-OFF", BehaviorArg::none,
       [](A a) -> std::unique_ptr<FuzzyBehavior> { return std::make_unique<KeepOff>(a.rules_dir, a.space); }},
      {"STILL", BehaviorArg::none,
       [](A a) -> std::unique_ptr<FuzzyBehavior> { return std::make_unique<Still>(a.rules_dir, a.space); }},
      {"FOLLOW", BehaviorArg::corridor,
       [](A a) -> std::unique_ptr<FuzzyBehavior> {
         return std::make_unique<Follow>(a.rules_dir, a.space, a.id, a.task_goal());
       }},
      {"CROSS", BehaviorArg::door,
       [](A a) -> std::unique_ptr<FuzzyBehavior> { return std::make_unique<Cross>(a.rules_dir, a.space, a.id); }},
      {"SENSE", BehaviorArg::corridor,
       [](A a) -> std::unique_ptr<FuzzyBehavior> { return std::make_unique<Sense>(a.rules_dir, a.space, a.id); }},
      {"FIND", BehaviorArg::door,
       [](A a) -> std::unique_ptr<FuzzyBehavior> { return std::make_unique<Find>(a.rules_dir, a.space, a.id); }},
      {"FACE", BehaviorArg::target,
       [](A a) -> std::unique_ptr<FuzzyBehavior> {
         return std::make_unique<Face>(a.rules_dir, a.space, a.id, a.target);
       }},
      {"REACH", BehaviorArg::target,
       [](A a) -> std::unique_ptr<FuzzyBehavior> {
         return std::make_unique<Reach>(a.rules_dir, a.space, a.id, a.target);
       }},
      {"GOTO", BehaviorArg::target,
       [](A a) -> std::unique_ptr<FuzzyBehavior> {
         return std::make_unique<Reach>(a.rules_dir, a.space, a.id, a.target);
       },
       true},
      {"GO-TO", BehaviorArg::target,
       [](A a) -> std::unique_ptr<FuzzyBehavior> {
         return std::make_unique<Reach>(a.rules_dir, a.space, a.id, a.target);
       },
       true},
  };
  return types;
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

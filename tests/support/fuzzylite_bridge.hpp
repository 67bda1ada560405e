#pragma once
// Builds the same rule base in fuzzylite 6 (tests and benchmarks only: fuzzylite is GPL).
// A blend is flattened, which is exact since min distributes over max:
//   max_j min(Cxt_j, max_i min(A_ij, C_ij)) = max_ij min(min(Cxt_j, A_ij), C_ij).
// fuzzylite's NOT applies to single terms only, so formulas go to negation normal form.

#include "edi/behaviors/rule_set.hpp"

#include <fl/Headers.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace edi::test {

struct FlBehavior {
  const behaviors::RuleSet* rules;
  std::string name;  ///< as the context rules call it
};

struct FlEngine {
  std::unique_ptr<fl::Engine> engine;
  std::map<std::string, fl::InputVariable*> inputs;
  std::vector<fl::OutputVariable*> outputs;  ///< in ControlSpace order
};

/// `context` may be null: then `behaviors` must hold one rule set, translated as it is.
[[nodiscard]] FlEngine to_fuzzylite(const behaviors::ControlSpace& space, const behaviors::RuleSet* context,
                                    const std::vector<FlBehavior>& behaviors);

}  // namespace edi::test

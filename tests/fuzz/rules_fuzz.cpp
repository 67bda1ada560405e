// libFuzzer harness: the rule language (behavior rule files and plans) on arbitrary text.
// A bad file must be a RuleError with a line and column: anything else thrown, a crash, a
// sanitizer report or a hang is a bug. Includes are served from memory (the input itself,
// so that include cycles are exercised too), never from the disk. `make fuzz` runs it.
#include "edi/behaviors/control_space.hpp"
#include "edi/behaviors/rule_set.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const edi::behaviors::ControlSpace space;
  const std::string text(reinterpret_cast<const char*>(data), size);
  edi::behaviors::RuleParseOptions opt;
  // As the mind's plans have them: calls of a few predicates on any argument.
  opt.external_predicate = [](const std::string& n) {
    return n == "obstacle" || n.rfind("near(", 0) == 0 || n.rfind("in(", 0) == 0;
  };
  opt.read_file = [&](const std::string&) { return text; };
  try {
    (void)edi::behaviors::parse_rules(text, "fuzz.rules", space, opt);
  } catch (const edi::behaviors::RuleError& e) {
    if (e.line() < 1 || e.col() < 1 || std::string(e.what()).find('\n') != std::string::npos) std::abort();
  }
  return 0;
}

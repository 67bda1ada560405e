#pragma once
// The minds a level can be run with, by name (`edi run --mind NAME`, `edi.Level.run(mind=)`).
// Built in: `fuzzy`, the paper's controller and the default, and `wander`, the crisp
// reactive baseline. Code outside the library adds its own (add_mind_type), and a scheme
// such as `python:FILE.py` turns the text after its colon into a mind (add_mind_scheme).

#include "edi/behaviors/mind.hpp"

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace edi::behaviors {

using MindFactory = std::function<std::unique_ptr<Mind>(const MindSetup&)>;

struct MindType {
  std::string name;     ///< what --mind takes
  std::string summary;  ///< one line for --help and docs/minds.md
  MindFactory build;
};

/// A mind name that names no mind: the message says what was found and what is expected.
class UnknownMind : public std::invalid_argument {
public:
  using std::invalid_argument::invalid_argument;
};

/// Every registered mind, built-ins first.
[[nodiscard]] const std::vector<MindType>& mind_types();
/// Registers a mind, or replaces the one of that name. Call before episodes start.
void add_mind_type(MindType type);
/// A scheme "NAME:": `resolve("ARG")` builds the factory for the mind "NAME:ARG", or throws
/// UnknownMind (or any std::exception) saying what is wrong with ARG.
void add_mind_scheme(const std::string& scheme, const std::string& summary,
                     std::function<MindFactory(const std::string& arg)> resolve);
/// The factory for a name ("fuzzy", "wander", "python:my_mind.py"). Throws UnknownMind
/// naming what was found and the names expected. Pinned by "minds: --mind resolves the
/// registered names and schemes, and an unknown one is an error listing them"
/// (tests/behaviors/mind_registry_test.cpp).
[[nodiscard]] MindFactory resolve_mind(const std::string& name);
/// "fuzzy, wander or python:ARG", for error messages.
[[nodiscard]] std::string mind_names_expected();

}  // namespace edi::behaviors

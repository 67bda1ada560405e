#pragma once
// The minds a level can be run with, by name (`edi run --mind NAME`, `edi.Level.run(mind=)`).
// The core knows no mind: each library registers its own (add_mind_type). Every program
// that links edi_behaviors has its built-ins, `fuzzy` (the paper's controller and the
// default) and `wander` (the crisp reactive baseline), registered before main
// (behaviors/src/builtin_minds.cpp). A scheme such as `python:FILE.py` turns the text after
// its colon into a mind (add_mind_scheme).

#include "edi/core/mind.hpp"

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace edi {

using MindFactory = std::function<std::unique_ptr<Mind>(const MindSetup&)>;

/// What only a mind can find wrong with a level: its own files (a rule file, the level's
/// plan) that do not parse, or a task its planner finds no way for. `edi check`, `edi run`
/// and `edi.Level` report it as the level's input error (engine::check_for_mind).
class MindCheckError : public std::runtime_error {
public:
  enum class Kind {
    bad_file,  ///< `file` at `line`, `column` is wrong: `message` says how
    no_way,    ///< the task has no way on the map as it stands at t = 0: `message` says why
  };
  MindCheckError(Kind kind, std::string file, int line, int column, const std::string& message)
      : std::runtime_error(message), kind_(kind), file_(std::move(file)), line_(line), column_(column) {}
  [[nodiscard]] Kind kind() const { return kind_; }
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] int column() const { return column_; }

private:
  Kind kind_;
  std::string file_;
  int line_, column_;
};

/// Checks a setup before any episode runs; throws MindCheckError. Empty: nothing to check.
using MindCheck = std::function<void(const MindSetup&)>;

struct MindType {
  std::string name;     ///< what --mind takes
  std::string summary;  ///< one line for --help and docs/minds.md
  MindFactory build;
  MindCheck check = {};
};

/// A mind name that names no mind: the message says what was found and what is expected.
class UnknownMind : public std::invalid_argument {
public:
  using std::invalid_argument::invalid_argument;
};

/// Every registered mind, in the order registered (the first is the default).
[[nodiscard]] const std::vector<MindType>& mind_types();
/// The mind run when none is named: the first registered. Throws UnknownMind if there is none
/// (a program that links no mind library).
[[nodiscard]] const MindType& default_mind_type();
/// Registers a mind, or replaces the one of that name. Call before episodes start.
void add_mind_type(MindType type);
/// A scheme "NAME:": `resolve("ARG")` builds the factory for the mind "NAME:ARG", or throws
/// UnknownMind (or any std::exception) saying what is wrong with ARG.
void add_mind_scheme(const std::string& scheme, const std::string& summary,
                     std::function<MindFactory(const std::string& arg)> resolve);
/// The type for a name ("fuzzy", "wander", "python:my_mind.py"; a scheme's type has no
/// check). Throws UnknownMind naming what was found and the names expected. Pinned by
/// "minds: --mind resolves the registered names and schemes, and an unknown one is an error
/// listing them" (tests/core/mind_registry_test.cpp).
[[nodiscard]] MindType resolve_mind_type(const std::string& name);
/// resolve_mind_type(name).build.
[[nodiscard]] MindFactory resolve_mind(const std::string& name);
/// "fuzzy, wander or python:ARG", for error messages.
[[nodiscard]] std::string mind_names_expected();

}  // namespace edi

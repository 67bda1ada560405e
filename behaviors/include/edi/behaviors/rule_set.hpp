#pragma once
// A rule set in the paper's notation, loaded from a text file:
//
//   input offset_m                                   # a crisp input set from C++ each cycle
//   predicate lane_too_right = offset_m is ramp_up(0.1, 1.0)
//   predicate obstacle_close                         # a predicate computed in C++
//   term turn medium_right = triangle(-70, -40, -10)
//   IF lane_too_right AND NOT lane_angled_left THEN turn medium_right
//   IF obstacle_close THEN KEEP-OFF                  # a context rule (eq. 5)
//
// Control rules give a desirability function per control variable by eq. (2); context
// rules name behaviors, and a Blend combines those by eq. (4).

#include "edi/behaviors/control_space.hpp"
#include "edi/behaviors/formula.hpp"

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace edi::behaviors {

/// A bad rule file: names the file, the line and column, what was found and expected.
class RuleError : public std::runtime_error {
public:
  RuleError(const std::string& file, int line, int col, const std::string& message)
      : std::runtime_error(file + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " + message),
        file_(file),
        line_(line),
        col_(col),
        message_(message) {}
  [[nodiscard]] const std::string& message() const { return message_; }
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] int col() const { return col_; }

private:
  std::string file_;
  int line_, col_;
  std::string message_;
};

class RuleSet {
public:
  struct Predicate {
    std::string name;
    int input = -1;  ///< -1: external, its value is set from C++
    FuzzySet set = FuzzySet::singleton(0);
  };
  struct Term {
    int variable;
    std::string name;
    FuzzySet set;
    std::vector<double> samples;
    int first = 0, last = -1;  ///< the samples outside [first, last] are 0
  };
  struct Rule {
    Formula antecedent;
    int variable = -1;  ///< control rule: the variable and term
    int term = -1;
    std::string behavior;  ///< context rule: the behavior it blends in
    int line = 0;
  };

  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] Logic logic() const { return logic_; }
  void set_logic(Logic l) { logic_ = l; }

  /// Index of an input or predicate by name, or -1.
  [[nodiscard]] int input(const std::string& name) const;
  [[nodiscard]] int predicate(const std::string& name) const;
  void set_input(int index, double value) { input_values_[static_cast<std::size_t>(index)] = value; }
  void set_predicate(int index, double value) { predicate_values_[static_cast<std::size_t>(index)] = value; }
  /// Recomputes every declared predicate from the inputs.
  void update_predicates();

  /// Eq. (2): max over control rules of (antecedent AND consequent), into `out`
  /// (which is OR-ed into, so several rule sets can share one Desirability).
  void desirability(Desirability& out) const;
  /// The truth of each rule's antecedent this cycle.
  [[nodiscard]] double degree(std::size_t rule) const;

  [[nodiscard]] const std::vector<Rule>& rules() const { return rules_; }
  [[nodiscard]] const std::vector<Predicate>& predicates() const { return predicates_; }
  [[nodiscard]] const std::vector<std::string>& predicate_names() const { return predicate_names_; }
  [[nodiscard]] const std::vector<double>& predicate_values() const { return predicate_values_; }
  [[nodiscard]] const std::vector<std::string>& inputs() const { return inputs_; }
  [[nodiscard]] const std::vector<double>& input_values() const { return input_values_; }
  [[nodiscard]] const std::vector<Term>& terms() const { return terms_; }
  /// The rules in the file's notation, one per line.
  [[nodiscard]] std::string to_text(const ControlSpace& space) const;

private:
  friend class RuleParser;
  std::string file_;
  Logic logic_ = Logic::min_max;
  std::vector<std::string> inputs_;
  std::vector<double> input_values_;
  std::vector<Predicate> predicates_;
  std::vector<std::string> predicate_names_;
  std::vector<double> predicate_values_;
  std::vector<Term> terms_;
  std::vector<Rule> rules_;
};

struct RuleParseOptions {
  /// Decides whether an undeclared name used in a formula is a predicate computed in C++
  /// (e.g. "near(Door-5)"). Without it, every predicate must be declared in the file.
  std::function<bool(const std::string&)> external_predicate;
  /// Why external_predicate refused a name, when it knows better than "unknown predicate"
  /// (a known predicate of an unknown place): the message, or empty.
  std::function<std::string(const std::string&)> refusal;
  /// Reads an `include "file"`; defaults to the file system, relative to the including file.
  std::function<std::string(const std::string& path)> read_file;
};

/// Where the rule files are: $EDI_RULES_DIR, else behaviors/rules in the source tree.
[[nodiscard]] std::string default_rules_dir();

/// The control variables a rule file declares with `output` (the control space), in
/// order: turn, then speed. Statements other than `output` are skipped. Throws RuleError.
[[nodiscard]] std::vector<ControlVariable> load_outputs(const std::string& path);

/// Parses rule text. An `output` statement must agree with `space` (the same variable and
/// range). Throws RuleError.
[[nodiscard]] RuleSet parse_rules(const std::string& text, const std::string& file, const ControlSpace& space,
                                  const RuleParseOptions& options = {});
/// Reads and parses a rule file. Throws RuleError (also when it cannot be read).
[[nodiscard]] RuleSet load_rules(const std::string& path, const ControlSpace& space,
                                 const RuleParseOptions& options = {});

}  // namespace edi::behaviors

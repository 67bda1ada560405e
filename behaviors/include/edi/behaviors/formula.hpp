#pragma once
// A fuzzy-logic formula over named predicates (AND, OR, NOT, nested to any depth),
// compiled to postfix so that evaluation is a tight loop with no recursion.

#include "edi/behaviors/fuzzy_logic.hpp"

#include <string>
#include <vector>

namespace edi::behaviors {

class Formula {
public:
  struct Op {
    enum class Kind : unsigned char { predicate, constant, not_, and_, or_ } kind;
    int predicate = -1;  ///< index into the predicate values, for Kind::predicate
    double value = 0.0;  ///< for Kind::constant
  };

  Formula() = default;
  static Formula predicate(int index);
  static Formula constant(double value);
  static Formula negate(Formula f);
  static Formula conjoin(Formula a, Formula b);
  static Formula disjoin(Formula a, Formula b);

  /// Truth value in [0, 1] given every predicate's current value.
  [[nodiscard]] double eval(const double* predicates, Logic logic) const;
  /// The paper's notation, with predicate names from `names`.
  [[nodiscard]] std::string to_string(const std::vector<std::string>& names) const;
  [[nodiscard]] const std::vector<Op>& ops() const { return ops_; }
  [[nodiscard]] bool empty() const { return ops_.empty(); }

private:
  static Formula combine(Formula a, Formula b, Op::Kind kind);
  std::vector<Op> ops_;
  int depth_ = 0;  ///< stack depth evaluation needs
};

}  // namespace edi::behaviors

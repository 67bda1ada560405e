#include "edi/behaviors/formula.hpp"

#include <algorithm>
#include <cassert>
#include <sstream>

namespace edi::behaviors {

Formula Formula::predicate(int index) {
  Formula f;
  f.ops_.push_back({Op::Kind::predicate, index, 0.0});
  f.depth_ = 1;
  return f;
}

Formula Formula::constant(double value) {
  Formula f;
  f.ops_.push_back({Op::Kind::constant, -1, value});
  f.depth_ = 1;
  return f;
}

Formula Formula::negate(Formula f) {
  f.ops_.push_back({Op::Kind::not_, -1, 0.0});
  return f;
}

Formula Formula::combine(Formula a, Formula b, Op::Kind kind) {
  // Postfix: a's ops, b's ops, then the operator; b is evaluated with a's result on the stack.
  const int depth = std::max(a.depth_, b.depth_ + 1);
  a.ops_.insert(a.ops_.end(), b.ops_.begin(), b.ops_.end());
  a.ops_.push_back({kind, -1, 0.0});
  a.depth_ = depth;
  return a;
}

Formula Formula::conjoin(Formula a, Formula b) { return combine(std::move(a), std::move(b), Op::Kind::and_); }
Formula Formula::disjoin(Formula a, Formula b) { return combine(std::move(a), std::move(b), Op::Kind::or_); }

double Formula::eval(const double* predicates, Logic logic) const {
  assert(!ops_.empty() && "evaluating an empty formula");
  constexpr int kInline = 32;
  double inline_stack[kInline];
  inline_stack[0] = 0.0;
  std::vector<double> heap;
  double* stack = inline_stack;
  if (depth_ > kInline) {
    heap.resize(static_cast<std::size_t>(depth_));
    stack = heap.data();
  }
  int top = 0;
  for (const Op& op : ops_) {
    switch (op.kind) {
      case Op::Kind::predicate: stack[top++] = predicates[op.predicate]; break;
      case Op::Kind::constant: stack[top++] = op.value; break;
      case Op::Kind::not_: stack[top - 1] = fuzzy_not(stack[top - 1]); break;
      case Op::Kind::and_:
        --top;
        stack[top - 1] = fuzzy_and(logic, stack[top - 1], stack[top]);
        break;
      case Op::Kind::or_:
        --top;
        stack[top - 1] = fuzzy_or(logic, stack[top - 1], stack[top]);
        break;
    }
  }
  return stack[0];
}

std::string Formula::to_string(const std::vector<std::string>& names) const {
  // Rebuild infix text from postfix, parenthesising every compound operand.
  struct Item {
    std::string text;
    bool compound;
  };
  std::vector<Item> st;
  for (const Op& op : ops_) {
    switch (op.kind) {
      case Op::Kind::predicate: st.push_back({names.at(static_cast<std::size_t>(op.predicate)), false}); break;
      case Op::Kind::constant: {
        std::ostringstream s;
        s << op.value;
        st.push_back({s.str(), false});
        break;
      }
      case Op::Kind::not_: {
        Item a = st.back();
        st.back() = {"NOT " + (a.compound ? "(" + a.text + ")" : a.text), false};
        break;
      }
      case Op::Kind::and_:
      case Op::Kind::or_: {
        Item b = st.back();
        st.pop_back();
        Item a = st.back();
        const char* word = op.kind == Op::Kind::and_ ? " AND " : " OR ";
        st.back() = {(a.compound ? "(" + a.text + ")" : a.text) + word + (b.compound ? "(" + b.text + ")" : b.text),
                     true};
        break;
      }
    }
  }
  return st.empty() ? "" : st.back().text;
}

}  // namespace edi::behaviors

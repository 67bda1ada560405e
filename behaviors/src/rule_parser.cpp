// The rule language: a small hand-written lexer and recursive-descent parser, so that every
// error can say file:line:col, what was found, and what was expected.
#include "edi/behaviors/rule_set.hpp"
#include "edi/core/files.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#ifndef EDI_RULES_DIR
#define EDI_RULES_DIR "behaviors/rules"
#endif

namespace edi::behaviors {

std::string default_rules_dir() {
  if (const char* env = std::getenv("EDI_RULES_DIR"); env && *env) return env;
  return EDI_RULES_DIR;
}

namespace {

struct Token {
  enum class Kind { name, number, string, symbol, newline, end } kind;
  std::string text;
  double number = 0;
  int line = 1, col = 1;
};

std::string describe(const Token& t) {
  switch (t.kind) {
    case Token::Kind::newline: return "end of line";
    case Token::Kind::end: return "end of file";
    case Token::Kind::string: return "\"" + t.text + "\"";
    default: return "'" + t.text + "'";
  }
}

bool name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; }

std::vector<Token> lex(const std::string& text, const std::string& file) {
  std::vector<Token> out;
  int line = 1, col = 1;
  std::size_t i = 0;
  auto advance = [&](std::size_t n) {
    for (std::size_t k = 0; k < n; ++k, ++i) {
      if (text[i] == '\n') {
        ++line;
        col = 1;
      } else
        ++col;
    }
  };
  while (i < text.size()) {
    const char c = text[i];
    if (c == '#') {
      while (i < text.size() && text[i] != '\n') advance(1);
    } else if (c == '\n') {
      out.push_back({Token::Kind::newline, "\n", 0, line, col});
      advance(1);
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      advance(1);
    } else if (name_start(c)) {
      std::size_t j = i;
      while (j < text.size() && name_char(text[j])) ++j;
      while (j > i + 1 && text[j - 1] == '-') --j;  // a name does not end in '-'

      out.push_back({Token::Kind::name, text.substr(i, j - i), 0, line, col});
      advance(j - i);
    } else if (std::isdigit(static_cast<unsigned char>(c)) ||
               ((c == '-' || c == '+' || c == '.') && i + 1 < text.size() &&
                (std::isdigit(static_cast<unsigned char>(text[i + 1])) || text[i + 1] == '.'))) {
      const char* begin = text.c_str() + i;
      char* end = nullptr;
      const double v = std::strtod(begin, &end);
      std::size_t n = static_cast<std::size_t>(end - begin);
      if (n == 0 || !std::isfinite(v))
        throw RuleError(file, line, col, "found a malformed number; expected a finite number");
      // "1..2" is a number, a range and a number, not "1." then ".2".
      if (n >= 2 && begin[n - 1] == '.' && i + n < text.size() && text[i + n] == '.') --n;
      out.push_back(
          {Token::Kind::number, text.substr(i, n), std::strtod(text.substr(i, n).c_str(), nullptr), line, col});
      advance(n);
    } else if (c == '"') {
      std::size_t j = i + 1;
      while (j < text.size() && text[j] != '"' && text[j] != '\n') ++j;
      if (j >= text.size() || text[j] != '"')
        throw RuleError(file, line, col, "found an unterminated string; expected a closing '\"'");
      out.push_back({Token::Kind::string, text.substr(i + 1, j - i - 1), 0, line, col});
      advance(j - i + 1);
    } else if (c == '.' && i + 1 < text.size() && text[i + 1] == '.') {
      out.push_back({Token::Kind::symbol, "..", 0, line, col});
      advance(2);
    } else if (c == '(' || c == ')' || c == ',' || c == '=') {
      out.push_back({Token::Kind::symbol, std::string(1, c), 0, line, col});
      advance(1);
    } else {
      const std::string shown = std::isprint(static_cast<unsigned char>(c))
                                    ? std::string(1, c)
                                    : "byte " + std::to_string(static_cast<unsigned char>(c));
      throw RuleError(file, line, col, "found '" + shown + "'; expected a name, a number or one of ( ) , = ..");
    }
  }
  out.push_back({Token::Kind::end, "", 0, line, col});
  return out;
}

bool keyword(const Token& t, const char* word) {
  if (t.kind != Token::Kind::name) return false;
  const std::string& s = t.text;
  std::size_t n = 0;
  for (; word[n]; ++n)
    if (n >= s.size() ||
        std::toupper(static_cast<unsigned char>(s[n])) != std::toupper(static_cast<unsigned char>(word[n])))
      return false;
  return n == s.size();
}

}  // namespace

class RuleParser {
public:
  RuleParser(const std::string& text, std::string file, const ControlSpace& space, const RuleParseOptions& options,
             RuleSet& out, int include_depth)
      : toks_(lex(text, file)),
        file_(std::move(file)),
        space_(space),
        options_(options),
        rs_(out),
        include_depth_(include_depth) {}

  /// Only the `output` statements, into `outputs` (the control space itself is read so).
  void parse_outputs(std::vector<ControlVariable>& outputs) {
    outputs_ = &outputs;
    while (true) {
      skip_newlines();
      const Token& t = peek();
      if (t.kind == Token::Kind::end) break;
      if (keyword(t, "output")) {
        output();
        end_of_statement();
      } else {
        while (peek().kind != Token::Kind::newline && peek().kind != Token::Kind::end) ++pos_;
      }
    }
  }

  void set_file_of_result(const std::string& f) { rs_.file_ = f; }

  void parse() {
    while (true) {
      skip_newlines();
      const Token& t = peek();
      if (t.kind == Token::Kind::end) break;
      if (keyword(t, "input"))
        input();
      else if (keyword(t, "output"))
        output();
      else if (keyword(t, "predicate"))
        predicate();
      else if (keyword(t, "term"))
        term();
      else if (keyword(t, "logic"))
        logic();
      else if (keyword(t, "include"))
        include();
      else if (keyword(t, "IF"))
        rule();
      else
        fail(t, "a statement: input, output, predicate, term, logic, include or IF");
      end_of_statement();
    }
  }

private:
  const Token& peek(std::size_t ahead = 0) const { return toks_[std::min(pos_ + ahead, toks_.size() - 1)]; }
  const Token& next() { return toks_[std::min(pos_++, toks_.size() - 1)]; }
  [[noreturn]] void fail(const Token& t, const std::string& expected) const {
    throw RuleError(file_, t.line, t.col, "found " + describe(t) + "; expected " + expected);
  }
  void skip_newlines() {
    while (peek().kind == Token::Kind::newline) ++pos_;
  }
  // Inside a rule a line break continues the statement when the next line goes on with
  // AND, OR, THEN or a comma.
  void skip_continuation() {
    std::size_t k = pos_;
    while (toks_[k].kind == Token::Kind::newline) ++k;
    const Token& t = toks_[k];
    if (k != pos_ && (keyword(t, "AND") || keyword(t, "OR") || keyword(t, "THEN") ||
                      (t.kind == Token::Kind::symbol && t.text == ",")))
      pos_ = k;
  }
  void end_of_statement() {
    const Token& t = peek();
    if (t.kind != Token::Kind::newline && t.kind != Token::Kind::end) fail(t, "the end of the statement");
  }
  const Token& expect_symbol(const char* s) {
    const Token& t = next();
    if (t.kind != Token::Kind::symbol || t.text != s) fail(t, std::string("'") + s + "'");
    return t;
  }
  std::string expect_name(const char* what) {
    const Token& t = next();
    if (t.kind != Token::Kind::name) fail(t, what);
    return t.text;
  }
  double expect_number() {
    const Token& t = next();
    if (t.kind != Token::Kind::number) fail(t, "a number");
    return t.number;
  }

  void define_predicate(const std::string& name, int input, FuzzySet set, const Token& at) {
    if (rs_.predicate(name) >= 0) throw RuleError(file_, at.line, at.col, "predicate '" + name + "' is declared twice");
    rs_.predicates_.push_back({name, input, set});
    rs_.predicate_names_.push_back(name);
    rs_.predicate_values_.push_back(0.0);
  }

  void input() {
    next();
    do {
      const Token& at = peek();
      const std::string name = expect_name("the name of an input");
      if (rs_.input(name) >= 0) throw RuleError(file_, at.line, at.col, "input '" + name + "' is declared twice");
      rs_.inputs_.push_back(name);
      rs_.input_values_.push_back(0.0);
    } while (peek().kind == Token::Kind::symbol && peek().text == "," && (next(), true));
  }

  FuzzySet set_expression() {
    const Token& t = next();
    if (t.kind != Token::Kind::name) fail(t, "a fuzzy set: triangle, trapezoid, ramp_up, ramp_down or singleton");
    std::size_t arity = 0;
    if (keyword(t, "triangle"))
      arity = 3;
    else if (keyword(t, "trapezoid"))
      arity = 4;
    else if (keyword(t, "ramp_up") || keyword(t, "ramp_down"))
      arity = 2;
    else if (keyword(t, "singleton"))
      arity = 1;
    else
      fail(t, "a fuzzy set: triangle, trapezoid, ramp_up, ramp_down or singleton");
    expect_symbol("(");
    std::vector<double> p;
    p.push_back(expect_number());
    while (peek().kind == Token::Kind::symbol && peek().text == ",") {
      next();
      p.push_back(expect_number());
    }
    const Token& close = peek();
    if (p.size() != arity)
      throw RuleError(
          file_, close.line, close.col,
          "found " + std::to_string(p.size()) + " parameters; expected " + std::to_string(arity) + " for " + t.text);
    expect_symbol(")");
    const bool ordered = std::is_sorted(p.begin(), p.end());
    if (!ordered)
      throw RuleError(file_, t.line, t.col,
                      "found " + t.text + " parameters out of order; expected them non-decreasing");
    if ((arity == 2 && p[0] == p[1]))
      throw RuleError(file_, t.line, t.col, "found a ramp of zero width; expected a < b");
    if (keyword(t, "triangle")) return FuzzySet::triangle(p[0], p[1], p[2]);
    if (keyword(t, "trapezoid")) return FuzzySet::trapezoid(p[0], p[1], p[2], p[3]);
    if (keyword(t, "ramp_up")) return FuzzySet::ramp_up(p[0], p[1]);
    if (keyword(t, "ramp_down")) return FuzzySet::ramp_down(p[0], p[1]);
    return FuzzySet::singleton(p[0]);
  }

  void predicate() {
    next();
    const Token& at = peek();
    const std::string name = expect_name("the name of a predicate");
    if (!(peek().kind == Token::Kind::symbol && peek().text == "=")) {
      define_predicate(name, -1, FuzzySet::singleton(0), at);  // computed in C++
      return;
    }
    next();
    const Token& in_tok = peek();
    const std::string in = expect_name("the name of an input");
    const int index = rs_.input(in);
    if (index < 0)
      throw RuleError(file_, in_tok.line, in_tok.col,
                      "found unknown input '" + in + "'; expected one declared with 'input'");
    if (!keyword(peek(), "is")) fail(peek(), "'is'");
    next();
    define_predicate(name, index, set_expression(), at);
  }

  int variable(const Token& t) const {
    const int v = space_.find(t.text);
    if (v < 0) {
      std::string names;
      for (int i = 0; i < space_.size(); ++i) names += (i ? ", " : "") + space_.var(i).name;
      fail(t, "a control variable (" + names + ")");
    }
    return v;
  }

  void term() {
    next();
    const Token& var_tok = next();
    const int var = variable(var_tok);
    const Token& at = peek();
    const std::string name = expect_name("the name of a term");
    for (const auto& t : rs_.terms_)
      if (t.variable == var && t.name == name)
        throw RuleError(file_, at.line, at.col, "term '" + name + "' is declared twice");
    expect_symbol("=");
    const FuzzySet set = set_expression();
    RuleSet::Term t{var, name, set, space_.var(var).sampled(set)};
    const auto nonzero = [](double y) { return y > 0.0; };
    const auto first = std::find_if(t.samples.begin(), t.samples.end(), nonzero);
    const auto last = std::find_if(t.samples.rbegin(), t.samples.rend(), nonzero);
    t.first = static_cast<int>(first - t.samples.begin());
    t.last = static_cast<int>(t.samples.rend() - last) - 1;
    rs_.terms_.push_back(std::move(t));
  }

  // output NAME "UNITS" range MIN MAX resolution N defuzzifier centroid|mode-safe default X
  void output() {
    next();
    ControlVariable v;
    const Token& name = next();
    if (name.kind != Token::Kind::name) fail(name, "the control variable's name");
    v.name = name.text;
    const Token& units = next();
    if (units.kind != Token::Kind::string) fail(units, "its units in double quotes");
    v.units = units.text;
    const auto number = [&] {
      const Token& n = next();
      if (n.kind != Token::Kind::number) fail(n, "a number");
      return n;
    };
    const auto word = [&](const char* w) {
      const Token& k = next();
      if (!keyword(k, w)) fail(k, std::string("'") + w + "'");
    };
    word("range");
    v.min = number().number;
    const Token& hi = number();
    v.max = hi.number;
    if (!(v.min < v.max)) throw RuleError(file_, hi.line, hi.col, "found a range that is empty; expected MIN < MAX");
    word("resolution");
    const Token& res = number();
    if (res.number < 2 || res.number > 100000 || res.number != std::floor(res.number))
      throw RuleError(file_, res.line, res.col,
                      "found resolution " + res.text + "; expected a whole number from 2 to 100000");
    v.resolution = static_cast<int>(res.number);
    word("defuzzifier");
    const Token& d = next();
    if (keyword(d, "centroid"))
      v.defuzzifier = Defuzzifier::centroid;
    else if (keyword(d, "mode-safe"))
      v.defuzzifier = Defuzzifier::mode_safe;
    else
      fail(d, "centroid or mode-safe");
    word("default");
    v.fallback = number().number;
    if (outputs_) {
      outputs_->push_back(std::move(v));
      return;
    }
    // A behavior's file (through its include) declares the space it was parsed over.
    const int i = space_.find(v.name);
    if (i < 0)
      throw RuleError(file_, name.line, name.col,
                      "found output '" + v.name + "'; expected one of the control space's variables");
    const ControlVariable& have = space_.var(i);
    if (have.min != v.min || have.max != v.max)
      throw RuleError(
          file_, name.line, name.col,
          "found output '" + v.name + "' over another range than the control space's; expected the same range");
  }

  void logic() {
    next();
    const Token& t = next();
    Logic l;
    if (t.kind != Token::Kind::name || !parse_logic(t.text, l)) fail(t, "min-max, product or lukasiewicz");
    rs_.logic_ = l;
  }

  void include() {
    next();
    const Token& t = next();
    if (t.kind != Token::Kind::string) fail(t, "a file name in double quotes");
    if (include_depth_ >= 8)
      throw RuleError(file_, t.line, t.col, "includes nested deeper than 8; expected no include cycle");
    const std::string path = (std::filesystem::path(file_).parent_path() / t.text).string();
    std::string text;
    try {
      text = options_.read_file ? options_.read_file(path) : read_file(path);
    } catch (const std::exception& e) {
      throw RuleError(file_, t.line, t.col, "cannot include \"" + t.text + "\": " + e.what());
    }
    RuleParser(text, path, space_, options_, rs_, include_depth_ + 1).parse();
  }

  static std::string read_file(const std::string& path) {
    auto text = edi::read_file(path);
    if (!text) throw std::runtime_error("no such readable file");
    return *text;
  }

  // formula := conj { OR conj };  conj := unary { AND unary };  unary := NOT unary | ( formula ) | atom
  Formula formula(int depth) {
    Formula f = conjunction(depth);
    while (skip_continuation(), keyword(peek(), "OR")) {
      next();
      f = Formula::disjoin(std::move(f), conjunction(depth));
    }
    return f;
  }
  Formula conjunction(int depth) {
    Formula f = unary(depth);
    while (skip_continuation(), keyword(peek(), "AND")) {
      next();
      f = Formula::conjoin(std::move(f), unary(depth));
    }
    return f;
  }
  Formula unary(int depth) {
    if (depth > 200) fail(peek(), "a formula nested less than 200 deep");
    const Token& t = peek();
    if (keyword(t, "NOT")) {
      next();
      return Formula::negate(unary(depth + 1));
    }
    if (t.kind == Token::Kind::symbol && t.text == "(") {
      next();
      Formula f = formula(depth + 1);
      expect_symbol(")");
      return f;
    }
    if (t.kind == Token::Kind::number) {
      next();
      if (t.number < 0 || t.number > 1) fail(t, "a truth constant in [0, 1]");
      return Formula::constant(t.number);
    }
    if (t.kind != Token::Kind::name || keyword(t, "AND") || keyword(t, "OR") || keyword(t, "THEN"))
      fail(t, "a predicate, NOT or '('");
    next();
    std::string name = t.text;
    if (peek().kind == Token::Kind::symbol && peek().text == "(") {  // near(Door-5)
      next();
      name += "(" + expect_name("an argument") + ")";
      expect_symbol(")");
    }
    int index = rs_.predicate(name);
    if (index < 0) {
      if (!options_.external_predicate || !options_.external_predicate(name)) {
        const std::string why = options_.refusal ? options_.refusal(name) : "";
        throw RuleError(
            file_, t.line, t.col,
            why.empty() ? "found unknown predicate '" + name + "'; expected one declared with 'predicate'" : why);
      }
      define_predicate(name, -1, FuzzySet::singleton(0), t);
      index = rs_.predicate(name);
    }
    return Formula::predicate(index);
  }

  void rule() {
    const Token& if_tok = next();
    if (peek().kind == Token::Kind::newline || keyword(peek(), "THEN")) fail(peek(), "a condition after IF");
    Formula antecedent = formula(0);
    skip_continuation();
    if (!keyword(peek(), "THEN")) fail(peek(), "AND, OR or THEN");
    next();
    do {
      const Token& head = next();
      if (head.kind != Token::Kind::name) fail(head, "a control variable and term, or a behavior");
      RuleSet::Rule r;
      r.antecedent = antecedent;
      r.line = if_tok.line;
      if (space_.find(head.text) < 0 && peek().kind == Token::Kind::name)
        variable(head);  // "speeed zero": a misspelt variable
      if (space_.find(head.text) >= 0 && peek().kind == Token::Kind::name) {
        r.variable = variable(head);
        const Token& term_tok = next();
        for (std::size_t k = 0; k < rs_.terms_.size(); ++k)
          if (rs_.terms_[k].variable == r.variable && rs_.terms_[k].name == term_tok.text) r.term = static_cast<int>(k);
        if (r.term < 0)
          throw RuleError(file_, term_tok.line, term_tok.col,
                          "found unknown term '" + term_tok.text + "' of " + head.text +
                              "; expected one declared with 'term " + head.text + " ...'");
      } else {
        r.behavior = head.text;
        if (peek().kind == Token::Kind::symbol && peek().text == "(") {  // FOLLOW(Corr-1)
          next();
          r.behavior += "(" + expect_name("an argument") + ")";
          expect_symbol(")");
        }
      }
      rs_.rules_.push_back(std::move(r));
      skip_continuation();
    } while (peek().kind == Token::Kind::symbol && peek().text == "," && (next(), true));
  }

  std::vector<Token> toks_;
  std::size_t pos_ = 0;
  std::string file_;
  const ControlSpace& space_;
  const RuleParseOptions& options_;
  RuleSet& rs_;
  int include_depth_;
  std::vector<ControlVariable>* outputs_ = nullptr;  ///< set: only the outputs are read
};

std::vector<ControlVariable> load_outputs(const std::string& path) {
  const auto text = read_file(path);
  if (!text) throw RuleError(path, 1, 1, "cannot read the rule file");
  const ControlSpace none{std::vector<ControlVariable>{}};
  RuleSet unused;
  std::vector<ControlVariable> vars;
  RuleParser(*text, path, none, RuleParseOptions{}, unused, 0).parse_outputs(vars);
  if (vars.size() != 2 || vars[0].name != "turn" || vars[1].name != "speed")
    throw RuleError(path, 1, 1,
                    "found " + std::to_string(vars.size()) + " output statements; expected two: turn, then speed");
  return vars;
}

RuleSet parse_rules(const std::string& text, const std::string& file, const ControlSpace& space,
                    const RuleParseOptions& options) {
  RuleSet rs;
  RuleParser parser(text, file, space, options, rs, 0);
  parser.set_file_of_result(file);
  parser.parse();
  return rs;
}

RuleSet load_rules(const std::string& path, const ControlSpace& space, const RuleParseOptions& options) {
  const auto text = read_file(path);
  if (!text) throw RuleError(path, 1, 1, "cannot read the rule file");
  return parse_rules(*text, path, space, options);
}

}  // namespace edi::behaviors

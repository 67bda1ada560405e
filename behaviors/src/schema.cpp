#include "edi/behaviors/schema.hpp"
#include "edi/core/files.hpp"

#include "edi/behaviors/rule_set.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace edi::behaviors {
namespace {

// name/arity of what a schema may mention
const std::map<std::string, int>& static_preds() {
  static const std::map<std::string, int> m{{"room", 1},   {"corridor", 1}, {"area", 1},     {"spot", 1},
                                            {"door", 1},   {"open", 1},     {"unplaced", 1}, {"side", 2},
                                            {"beside", 2}, {"within", 2},   {"overlaps", 2}, {"abuts", 2}};
  return m;
}
const std::map<std::string, int>& fuzzy_preds() {
  static const std::map<std::string, int> m{{"in", 1}, {"near", 1}, {"reached", 1}, {"anchored", 1}, {"stopped", 0}};
  return m;
}

std::string known(const std::map<std::string, int>& m) {
  std::string s;
  for (const auto& [k, n] : m) s += (s.empty() ? "" : ", ") + k;
  return s;
}

struct Tok {
  std::string text;
  int col = 1;
};

class LineParser {
public:
  LineParser(const std::string& line, const std::string& file, int lineno) : file_(file), line_(lineno) {
    std::size_t i = 0;
    while (i < line.size()) {
      const char c = line[i];
      if (c == '#') break;
      if (std::isspace(static_cast<unsigned char>(c))) {
        ++i;
        continue;
      }
      const int col = static_cast<int>(i) + 1;
      if (c == '(' || c == ')' || c == ',') {
        toks_.push_back({std::string(1, c), col});
        ++i;
        continue;
      }
      std::size_t j = i;
      while (j < line.size() &&
             (std::isalnum(static_cast<unsigned char>(line[j])) || line[j] == '_' || line[j] == '-' || line[j] == '?'))
        ++j;
      if (j == i) fail(col, std::string("found '") + c + "'; expected a name, '(', ')' or ','");
      toks_.push_back({line.substr(i, j - i), col});
      i = j;
    }
    end_col_ = static_cast<int>(line.size()) + 1;
  }
  [[nodiscard]] bool empty() const { return toks_.empty(); }
  [[nodiscard]] bool done() const { return pos_ >= toks_.size(); }
  [[nodiscard]] const Tok& peek() const {
    static const Tok end{"", 0};
    return done() ? end : toks_[pos_];
  }
  [[nodiscard]] int col() const { return done() ? end_col_ : toks_[pos_].col; }
  [[nodiscard]] std::string found() const { return done() ? "end of line" : "'" + toks_[pos_].text + "'"; }
  [[noreturn]] void fail(int col, const std::string& msg) const { throw RuleError(file_, line_, col, msg); }
  [[noreturn]] void expected(const std::string& what) const { fail(col(), "found " + found() + "; expected " + what); }

  std::string name(const std::string& what) {
    if (done() || peek().text == "(" || peek().text == ")" || peek().text == ",") expected(what);
    return toks_[pos_++].text;
  }
  bool accept(const std::string& s) {
    if (!done() && toks_[pos_].text == s) return ++pos_, true;
    return false;
  }
  void expect(const std::string& s) {
    if (!accept(s)) expected("'" + s + "'");
  }
  void end() {
    if (!done()) expected("end of line");
  }

  // pred or pred(arg, ...), checked against `preds`
  Atom atom(const std::map<std::string, int>& preds, const char* kind) {
    const int c = col();
    Atom a{name(std::string("a ") + kind + " proposition (" + known(preds) + ")"), {}};
    const auto it = preds.find(a.pred);
    if (it == preds.end())
      fail(c, "found '" + a.pred + "'; expected a " + kind + " proposition (" + known(preds) + ")");
    if (accept("(")) {
      do a.args.push_back(name("an argument (?var or an id)"));
      while (accept(","));
      expect(")");
    }
    if (static_cast<int>(a.args.size()) != it->second)
      fail(c, "found " + a.pred + " with " + std::to_string(a.args.size()) + " argument(s); expected " +
                  std::to_string(it->second));
    return a;
  }
  std::vector<Atom> conditions() {
    std::vector<Atom> out;
    if (!accept("if")) return out;
    do out.push_back(atom(static_preds(), "static"));
    while (accept(","));
    return out;
  }

private:
  std::string file_;
  int line_;
  std::vector<Tok> toks_;
  std::size_t pos_ = 0;
  int end_col_ = 1;
};

}  // namespace

std::string Atom::str() const {
  std::string s = pred;
  if (args.empty()) return s;
  s += "(";
  for (std::size_t i = 0; i < args.size(); ++i) s += (i ? ", " : "") + args[i];
  return s + ")";
}

Atom substitute(const Atom& a, const Binding& b) {
  Atom out = a;
  for (auto& x : out.args)
    if (const auto it = b.find(x); it != b.end()) x = it->second;
  return out;
}

Schema parse_schema(const std::string& text, const std::string& file) {
  Schema s;
  s.file = file;
  std::istringstream in(text);
  std::string line;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    LineParser p(line, file, lineno);
    if (p.empty()) continue;
    const int c = p.col();
    const std::string key = p.name("a keyword");
    if (s.behavior.empty() && key != "behavior")
      p.fail(c, "found '" + key + "'; expected 'behavior NAME(?var, ...)' first");
    if (key == "behavior") {
      if (!s.behavior.empty()) p.fail(c, "found a second 'behavior'; expected one schema per file");
      s.behavior = p.name("the behavior's name");
      s.line = lineno;
      if (p.accept("(")) {
        do {
          const int vc = p.col();
          const std::string v = p.name("a parameter (?var)");
          if (v.front() != '?') p.fail(vc, "found '" + v + "'; expected a parameter starting with '?'");
          s.params.push_back(v);
        } while (p.accept(","));
        p.expect(")");
      }
    } else if (key == "static") {
      do s.statics.push_back(p.atom(static_preds(), "static"));
      while (p.accept(","));
    } else if (key == "requires" || key == "achieves") {
      Clause cl{p.atom(fuzzy_preds(), "fuzzy"), {}};
      cl.when = p.conditions();
      (key == "requires" ? s.requires_ : s.achieves).push_back(std::move(cl));
    } else if (key == "perceives") {
      Clause cl{{"anchored", {p.name("the descriptor it needs anchored (?var or an id)")}}, {}};
      cl.when = p.conditions();
      s.perceives.push_back(std::move(cl));
    } else {
      p.fail(c, "found '" + key + "'; expected behavior, static, requires, perceives or achieves");
    }
    p.end();
  }
  if (s.behavior.empty()) throw RuleError(file, 1, 1, "found no 'behavior' line; expected 'behavior NAME(?var, ...)'");
  return s;
}

std::vector<Schema> load_schemas(const std::string& dir) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ".schema") files.push_back(e.path());
  if (ec)
    throw RuleError(dir, 1, 1,
                    "cannot list the directory (" + ec.message() + "); expected the behaviors' rule directory");
  std::sort(files.begin(), files.end());
  std::vector<Schema> out;
  for (const auto& f : files) {
    const auto text = read_file(f.string());
    if (!text) throw RuleError(f.string(), 1, 1, "cannot read the file; expected a readable schema");
    out.push_back(parse_schema(*text, f.string()));
  }
  return out;
}

Facts::Facts(const PriorMap& map, const TopologicalMap& topo) {
  auto add = [&](const std::string& pred, std::initializer_list<std::string> args) {
    facts_.insert(Atom{pred, std::vector<std::string>(args)}.str());
  };
  for (const auto& n : topo.nodes()) {
    objects_.push_back(n.id);
    where_[n.id] = n.rect.center();
    switch (n.kind) {
      case PlaceKind::room: add("room", {n.id}), add("area", {n.id}), add("within", {n.id, n.id}); break;
      case PlaceKind::corridor: add("corridor", {n.id}), add("area", {n.id}), add("within", {n.id, n.id}); break;
      case PlaceKind::spot:
        add("spot", {n.id});
        if (n.area >= 0) add("within", {n.id, topo.nodes()[static_cast<std::size_t>(n.area)].id});
        break;
    }
  }
  for (const auto& e : topo.edges()) {
    const std::string& a = topo.nodes()[static_cast<std::size_t>(e.a)].id;
    const std::string& b = topo.nodes()[static_cast<std::size_t>(e.b)].id;
    if (e.door.empty()) {
      add("beside", {a, b}), add("beside", {b, a});
      // Two areas beside each other share floor (their rects overlap: following one runs
      // into the other) or only an edge (they abut: the robot must turn across it). Pinned
      // by "planner: from a corridor into one that abuts it, FOLLOW to the junction, then
      // REACH into it".
      const char* how = e.shared_edge ? "abuts" : "overlaps";
      add(how, {a, b}), add(how, {b, a});
      continue;
    }
    add("side", {e.door, a}), add("side", {e.door, b});
    if (e.state == DoorState::open) add("open", {e.door});
  }
  for (const auto& d : map.doors) {
    objects_.push_back(d.id);
    where_[d.id] = d.at;
    add("door", {d.id});
    if (!d.position_known) add("unplaced", {d.id});
  }
}

bool Facts::holds(const Atom& ground) const { return facts_.count(ground.str()) > 0; }

Vec2 Facts::location(const Atom& ground) const {
  if (ground.args.empty()) return {0, 0};
  const auto it = where_.find(ground.args.front());
  return it == where_.end() ? Vec2{0, 0} : it->second;
}

}  // namespace edi::behaviors

#pragma once
// Behavior schemas: what the goal-regression planner knows of each behavior (paper §4,
// "a description, provided by the behavior designer, of the preconditions and effects of
// the basic behaviors"). They are data, one file beside each rule file
// (behaviors/rules/NAME.schema):
//
//   behavior CROSS(?d)
//   static   door(?d), open(?d)                 # facts of the topological map
//   requires near(?d)                           # fuzzy propositions the context will test
//   requires anchored(?d) if unplaced(?d)       # ... only where the condition holds
//   perceives ?d if unplaced(?d)                # a descriptor the plan must keep anchored
//   achieves in(?a) if side(?d, ?a)             # what it brings about
//
// Static facts (from the map): room(X), corridor(X), area(X), spot(X), door(X), open(D),
// unplaced(D) (the map does not say where D is), side(D, A) (door D opens onto area A),
// beside(A, B) (areas joined without a door), within(X, A) (spot X lies in area A; an area
// lies within itself). Fuzzy propositions: in(A), near(D), reached(X), anchored(X), stopped.

#include "edi/behaviors/topology.hpp"
#include "edi/core/mind_setup.hpp"

#include <map>
#include <set>
#include <string>
#include <vector>

namespace edi::behaviors {

/// pred(arg, ...): an argument starting with '?' is a variable, anything else an id.
struct Atom {
  std::string pred;
  std::vector<std::string> args;
  [[nodiscard]] std::string str() const;
  friend bool operator==(const Atom&, const Atom&) = default;
};

/// `atom if when...`
struct Clause {
  Atom atom;
  std::vector<Atom> when;
};

struct Schema {
  std::string behavior;             ///< e.g. "CROSS"
  std::vector<std::string> params;  ///< e.g. {"?d"}
  std::vector<Atom> statics;
  std::vector<Clause> requires_;
  std::vector<Clause> perceives;  ///< atom: the descriptor (a single argument)
  std::vector<Clause> achieves;
  std::string file;
  int line = 0;
};

/// Parses one schema file. Throws RuleError (file:line:col, found, expected).
[[nodiscard]] Schema parse_schema(const std::string& text, const std::string& file);
/// Every NAME.schema in `dir`, in file-name order. Throws RuleError.
[[nodiscard]] std::vector<Schema> load_schemas(const std::string& dir);

using Binding = std::map<std::string, std::string>;

/// The static facts of a map, as the schemas name them.
class Facts {
public:
  Facts(const PriorMap& map, const TopologicalMap& topo);
  [[nodiscard]] bool holds(const Atom& ground) const;
  /// Every id the facts talk about (places and doors).
  [[nodiscard]] const std::vector<std::string>& objects() const { return objects_; }
  /// Where a ground fuzzy proposition is achieved: an area's or a spot's centre, a door's
  /// believed place. (A route's cost takes an area at the door it is left by, not here.)
  [[nodiscard]] Vec2 location(const Atom& ground) const;

private:
  std::set<std::string> facts_;
  std::vector<std::string> objects_;
  std::map<std::string, Vec2> where_;
};

/// `a` with the variables of `b` replaced; unbound variables stay.
[[nodiscard]] Atom substitute(const Atom& a, const Binding& b);

}  // namespace edi::behaviors

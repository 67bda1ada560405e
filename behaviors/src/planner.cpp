#include "edi/behaviors/planner.hpp"

#include "edi/behaviors/fuzzy_behaviors.hpp"
#include "edi/behaviors/rule_set.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <queue>
#include <set>

namespace edi::behaviors {
namespace {

// What a door crossing adds to a route's length: lining up, the doorway at a crawl, and
// picking up the way beyond take some 15 s over the 2 m the crossing covers, as long as
// another 2 m along a corridor. Without it, routes wound through a room's side doors to
// save a metre of corridor.
constexpr double kCrossing_m = 2.0;

void vars_of(const Atom& a, std::set<std::string>& out) {
  for (const auto& x : a.args)
    if (!x.empty() && x.front() == '?') out.insert(x);
}

bool all_hold(const std::vector<Atom>& atoms, const Binding& b, const Facts& f) {
  return std::all_of(atoms.begin(), atoms.end(), [&](const Atom& a) { return f.holds(substitute(a, b)); });
}

std::string call(const Schema& s, const Binding& b) {
  if (s.params.empty()) return s.behavior;
  std::string out = s.behavior + "(";
  for (std::size_t i = 0; i < s.params.size(); ++i) out += (i ? "," : "") + b.at(s.params[i]);
  return out + ")";
}

// One ground use of a schema: the behavior, what it needs, what it brings about.
struct Instance {
  const Schema* schema = nullptr;
  Binding binding;
  Atom effect;
  std::vector<Atom> needs;      // ground requires (their conditions hold)
  std::vector<Atom> perceives;  // ground anchored(X) it wants kept
  [[nodiscard]] const Atom* place_need() const {
    for (const auto& a : needs)
      if (a.pred != "anchored") return &a;
    return nullptr;
  }
};

// The door a step goes through: one it binds, when what it achieves is being in an area.
std::string door_crossed(const Instance& inst, const Facts& facts) {
  if (inst.effect.pred != "in") return {};
  for (const auto& [var, id] : inst.binding)
    if (facts.holds({"door", {id}})) return id;
  return {};
}

// Every instance of every schema whose effect is `goal`.
std::vector<Instance> achievers(const std::vector<Schema>& schemas, const Facts& facts, const Atom& goal) {
  std::vector<Instance> out;
  for (const auto& s : schemas)
    for (const auto& cl : s.achieves) {
      if (cl.atom.pred != goal.pred || cl.atom.args.size() != goal.args.size()) continue;
      Binding b;
      bool ok = true;
      for (std::size_t i = 0; i < goal.args.size() && ok; ++i) {
        const std::string& x = cl.atom.args[i];
        if (x.front() != '?')
          ok = x == goal.args[i];
        else if (auto [it, fresh] = b.emplace(x, goal.args[i]); !fresh)
          ok = it->second == goal.args[i];
      }
      if (!ok) continue;
      std::set<std::string> vars(s.params.begin(), s.params.end());
      for (const auto& a : s.statics) vars_of(a, vars);
      for (const auto& a : cl.when) vars_of(a, vars);
      for (const auto& r : s.requires_)
        if (r.when.empty()) vars_of(r.atom, vars);
      std::vector<std::string> free;
      for (const auto& v : vars)
        if (!b.count(v)) free.push_back(v);
      // Try every id for the free variables (there are one or two, over a few dozen ids).
      auto each = [&](auto&& self, std::size_t k) -> void {
        if (k == free.size()) {
          if (!all_hold(s.statics, b, facts) || !all_hold(cl.when, b, facts)) return;
          Instance inst{&s, b, goal, {}, {}};
          for (const auto& r : s.requires_)
            if (all_hold(r.when, b, facts)) inst.needs.push_back(substitute(r.atom, b));
          for (const auto& p : s.perceives)
            if (all_hold(p.when, b, facts)) inst.perceives.push_back(substitute(p.atom, b));
          out.push_back(std::move(inst));
          return;
        }
        for (const auto& id : facts.objects()) {
          b[free[k]] = id;
          self(self, k + 1);
        }
        b.erase(free[k]);
      };
      each(each, 0);
    }
  return out;
}

std::string guarded(const std::string& guard, const std::string& context) {
  return guard.empty() ? context : guard + " AND " + context;
}

}  // namespace

std::vector<std::string> Plan::doors() const {
  std::vector<std::string> out;
  for (const auto& s : steps)
    if (!s.door.empty()) out.push_back(s.door);
  return out;
}

Planner::Planner(std::vector<Schema> schemas) : schemas_(std::move(schemas)) {
  for (const auto& s : schemas_) {
    std::set<std::string> bound(s.params.begin(), s.params.end());
    for (const auto& a : s.statics) vars_of(a, bound);
    for (const auto& r : s.requires_)
      if (r.when.empty()) vars_of(r.atom, bound);
    auto check = [&](const Clause& c, const char* what) {
      std::set<std::string> v;
      vars_of(c.atom, v);
      for (const auto& w : c.when) vars_of(w, v);
      for (const auto& x : v)
        if (!bound.count(x))
          throw RuleError(s.file, s.line, 1,
                          std::string("found ") + x + " only in a conditional '" + what +
                              "' line; expected it among the parameters, the statics or an unconditional requires");
    };
    for (const auto& r : s.requires_)
      if (!r.when.empty()) check(r, "requires");
    for (const auto& p : s.perceives) check(p, "perceives");
    for (const auto& a : s.achieves)
      if (a.atom.pred == "stopped" && s.params.empty() && s.requires_.empty()) holder_ = &s;
  }
  if (!holder_)
    throw RuleError("(schemas)", 1, 1,
                    "found no behavior that achieves 'stopped' from anywhere; expected one (STILL) to hold the goal");
}

Planner Planner::from_dir(const std::string& dir) { return Planner(load_schemas(dir)); }

Atom goal_of(const std::string& place) { return {"reached", {place}}; }

Plan Planner::plan(const PriorMap& map, const TopologicalMap& topo, const Vec2& start, const Atom& goal) const {
  Plan plan;
  plan.goal = goal.str();
  const PlanStep hold{plan.goal, holder_->behavior, "", ""};
  const std::string target = goal.args.empty() ? "" : goal.args.front();
  const int goal_node = topo.node(target);
  if (goal_node < 0 && !map.place(target)) throw NoPlan({MindEvent::Kind::no_place, {target}, {}});
  std::set<std::string> start_facts;
  for (const auto& n : topo.nodes())
    if (n.kind != PlaceKind::spot && n.rect.contains(start)) start_facts.insert(Atom{"in", {n.id}}.str());
  if (start_facts.empty())  // in a doorway, or just off the map's areas: the areas at hand
    for (const auto& n : topo.nodes())
      if (n.kind != PlaceKind::spot && n.rect.distance(start) < 0.6) start_facts.insert(Atom{"in", {n.id}}.str());
  if (start_facts.empty() || topo.area_of(goal_node) < 0) {
    // A map without rooms or corridors around the start or the goal: head straight for it.
    plan.steps = {{"NOT " + plan.goal, "REACH(" + target + ")", target, ""}, hold};
    return plan;
  }

  // Backwards from the goal: the cheapest way to each proposition that leads to the goal.
  const Facts facts(map, topo);
  struct Via {
    double cost = std::numeric_limits<double>::infinity();
    Instance step;  // achieves the next proposition on the way to the goal
    std::string next;
    Vec2 at{0, 0};    // where the robot heads from here: the place itself, or an area's way out
    std::string out;  // that place's proposition
  };
  std::map<std::string, Via> best;
  using Item = std::pair<double, std::string>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  std::map<std::string, Atom> atoms;
  best[plan.goal].cost = 0;
  best[plan.goal].at = facts.location(goal);
  best[plan.goal].out = plan.goal;
  atoms[plan.goal] = goal;
  queue.push({0.0, plan.goal});
  std::string reached_start;
  // A route costs the way the robot drives it: from door to door across an area, not by
  // the area's centre (a long corridor's centre is nowhere near the doors it joins, and a
  // route by it took a room's far door over the one onto the corridor beside the goal).
  // An area is a state per way out of it (the place the robot heads for there); the start
  // adds the way from the robot to the first place; and each crossing adds kCrossing_m.
  // Pinned by "planner: across a long corridor, the route is the shortest from door to
  // door, not by the corridor's middle".
  constexpr char kStart = '\x01';  // marks a start reached, with the way to it paid
  while (!queue.empty()) {
    const auto [cost, key] = queue.top();
    queue.pop();
    if (key[0] == kStart) {
      reached_start = key.substr(1);
      break;
    }
    if (cost > best[key].cost) continue;
    if (start_facts.count(atoms.at(key).str())) {
      queue.push({cost + (start - best[key].at).norm(), kStart + key});
      continue;
    }
    const Atom here = atoms.at(key);
    const Via& from = best.at(key);  // (a std::map's elements stay put as others are added)
    for (auto& inst : achievers(schemas_, facts, here)) {
      const Atom* need = inst.place_need();
      if (!need) continue;  // perceptual behaviors do not move the robot anywhere
      const bool area = need->pred == "in" && facts.holds({"area", {need->args.front()}});
      const std::string nk = area ? need->str() + "@" + from.out : need->str();
      const Vec2 need_at = area ? from.at : facts.location(*need);
      const double c =
          cost + (need_at - from.at).norm() + 0.01 + (door_crossed(inst, facts).empty() ? 0.0 : kCrossing_m);
      if (c >= best[nk].cost) continue;
      atoms[nk] = *need;
      best[nk] = {c, inst, key, need_at, area ? from.out : nk};
      queue.push({c, nk});
    }
  }
  if (reached_start.empty()) throw NoPlan({MindEvent::Kind::no_way, {target, plan.goal}, {}});
  plan.start = atoms.at(reached_start).str();

  // Forwards from the start: a step per instance, context = needs AND NOT effect.
  std::vector<std::string> perceived;
  auto perceive = [&](const Atom& a) {
    if (std::find(perceived.begin(), perceived.end(), a.args.front()) == perceived.end())
      perceived.push_back(a.args.front());
  };
  // The regression chains each step through one need (its place need: near(X) for REACH
  // across a junction), so a step with a second place need, in(A), was bound to whichever
  // area came first: at a crossing, REACH(Corr-main) from the south branch required
  // in(Corr-north), no rule held at the junction and the robot circled there. Forwards,
  // such a step is bound to the area the robot is in on the way there, the previous
  // step's. Pinned by "planner: across a crossing from either branch, REACH into the main
  // corridor from the branch the robot is in".
  std::string area_in;  // the previous step's in(...) need: where the robot is on its way
  auto needs_has = [](const Instance& i, const std::string& a) {
    return std::any_of(i.needs.begin(), i.needs.end(), [&](const Atom& n) { return n.str() == a; });
  };
  for (std::string key = reached_start; key != plan.goal;) {
    const Via& v = best.at(key);
    const Instance* inst = &v.step;
    std::vector<Instance> alternatives;
    const Atom* chained = v.step.place_need();
    const bool elsewhere =
        chained && !area_in.empty() && std::any_of(v.step.needs.begin(), v.step.needs.end(), [&](const Atom& n) {
          return n.pred == "in" && &n != chained && n.str() != area_in;
        });
    if (elsewhere) {
      alternatives = achievers(schemas_, facts, v.step.effect);
      for (const auto& alt : alternatives)
        if (alt.schema == v.step.schema && alt.place_need() && alt.place_need()->str() == chained->str() &&
            needs_has(alt, area_in)) {
          inst = &alt;
          break;
        }
    }
    std::string cxt;
    for (const auto& n : inst->needs) cxt += (cxt.empty() ? "" : " AND ") + n.str();
    cxt += " AND NOT " + inst->effect.str();
    PlanStep step{cxt, call(*inst->schema, inst->binding), inst->effect.args.empty() ? "" : inst->effect.args.front(),
                  ""};
    for (const auto& n : inst->needs)
      if (n.pred == "anchored") perceive(n);
    for (const auto& p : inst->perceives) perceive(p);
    step.door = door_crossed(*inst, facts);
    for (const auto& n : inst->needs)
      if (n.pred == "in") area_in = n.str();
    plan.steps.push_back(std::move(step));
    key = v.next;
  }
  plan.steps.push_back(hold);
  // Perceptual rules: the schema that anchors X from anywhere.
  for (const auto& x : perceived) {
    const Atom want{"anchored", {x}};
    for (const auto& inst : achievers(schemas_, facts, want))
      if (inst.needs.empty()) {
        plan.perceptual.push_back(
            {"NOT " + want.str() + " AND NOT " + plan.goal, call(*inst.schema, inst.binding), x, ""});
        break;
      }
  }
  return plan;
}

std::string plan_text(const Plan& plan, const std::string& guard) {
  std::string out;
  for (const auto& s : plan.steps)
    out += "IF NOT obstacle AND " + guarded(guard, "(" + s.context + ")") + " THEN " + s.behavior + "\n";
  for (const auto& s : plan.perceptual) out += "IF " + guarded(guard, s.context) + " THEN " + s.behavior + "\n";
  return out;
}

TaskPlan Planner::plan_task(const PriorMap& map, const TopologicalMap& topo, const Vec2& start, const TaskSpec& task,
                            bool delivering) const {
  TaskPlan tp;
  switch (task.kind) {
    case TaskSpec::Kind::go_to:
      tp.legs.push_back(plan(map, topo, start, goal_of(task.place)));
      tp.text = "IF obstacle THEN KEEP-OFF\n" + plan_text(tp.legs[0]);
      return tp;
    case TaskSpec::Kind::fetch: {
      // To the bar, wait for the pour, and back: the way back starts at the pickup.
      tp.text = "IF obstacle AND NOT waiting THEN KEEP-OFF\n";
      if (!delivering) {
        tp.legs.push_back(plan(map, topo, start, goal_of(task.pickup)));
        tp.text += plan_text(tp.legs.back(), "fetching") + "IF waiting THEN STILL\n";
      }
      const int pickup = topo.node(task.pickup);
      const Vec2 from = delivering || pickup < 0 ? start : topo.nodes()[static_cast<std::size_t>(pickup)].rect.center();
      tp.legs.push_back(plan(map, topo, from, goal_of(task.deliver)));
      tp.text += plan_text(tp.legs.back(), "delivering");
      return tp;
    }
    case TaskSpec::Kind::wander:
    case TaskSpec::Kind::localize: break;
  }
  tp.text = "IF 1 THEN KEEP-OFF\n";  // Fig. 6: KEEP-OFF alone
  return tp;
}

std::string make_plan(const PriorMap& map, const Pose2& start, const TaskSpec& task) {
  return Planner::from_dir(default_rules_dir()).plan_task(map, TopologicalMap(map), start.position(), task).text;
}

}  // namespace edi::behaviors

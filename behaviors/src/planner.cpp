#include "edi/behaviors/planner.hpp"

namespace edi::behaviors {

std::vector<PlanStep> plan_route(const TopologicalMap& topo, const Vec2& start, const std::string& goal) {
  const int goal_node = topo.node(goal);
  if (goal_node < 0) throw NoPlan("no plan: the map has no place '" + goal + "'");
  const int from = topo.area_at(start);
  if (from < 0 || topo.area_of(goal_node) < 0) {
    // A map without rooms or corridors around the start or the goal: head straight for it.
    return {{"reached(" + goal + ")", "STILL"}, {"NOT reached(" + goal + ")", "REACH(" + goal + ")"}};
  }
  const auto route = topo.route(from, goal_node);
  if (!route) throw NoPlan("no plan: '" + goal + "' cannot be reached over the doors the map believes open");

  // Regress from the goal. `next` is the precondition of the step after the current one.
  std::vector<PlanStep> steps;
  const auto& nodes = topo.nodes();
  auto area_name = [&](int a) { return nodes[static_cast<std::size_t>(a)].id; };
  std::string next = "reached(" + goal + ")";
  steps.push_back({next, "STILL"});
  std::string pre = "in(" + area_name(route->back().area) + ")";
  steps.push_back({pre + " AND NOT " + next, "REACH(" + goal + ")"});
  next = pre;
  for (std::size_t k = route->size() - 1; k > 0; --k) {
    const Hop& hop = (*route)[k];
    const int behind = (*route)[k - 1].area;
    const bool corridor = nodes[static_cast<std::size_t>(behind)].kind == PlaceKind::corridor;
    const std::string in = "in(" + area_name(behind) + ")";
    if (hop.door.empty()) {
      // A direct connection: along the corridor, or across the room, into the next area.
      steps.push_back({in + " AND NOT " + next, corridor ? "FOLLOW(" + area_name(behind) + ")" : "REACH(" + area_name(hop.area) + ")"});
      next = in;
      continue;
    }
    // Through the door: from near it, into the area beyond.
    const std::string near = "near(" + hop.door + ")";
    steps.push_back({near + " AND NOT " + next, "CROSS(" + hop.door + ")"});
    next = near;
    // Up to the door: along a corridor, or across a room.
    steps.push_back({in + " AND NOT " + next, corridor ? "FOLLOW(" + area_name(behind) + ")" : "REACH(" + hop.door + ")"});
    next = in;
  }
  return steps;
}

std::string plan_text(const std::vector<PlanStep>& steps, const std::string& guard) {
  std::string out;
  for (const auto& s : steps)
    out += "IF NOT obstacle AND " + (guard.empty() ? "" : guard + " AND ") + "(" + s.context + ") THEN " + s.behavior + "\n";
  return out;
}

std::string make_plan(const PriorMap& map, const Pose2& start, const TaskSpec& task) {
  const TopologicalMap topo(map);
  switch (task.kind) {
    case TaskSpec::Kind::go_to:
      return "IF obstacle THEN KEEP-OFF\n" + plan_text(plan_route(topo, start.position(), task.place));
    case TaskSpec::Kind::fetch: {
      // To the bar, wait for the pour, and back: the way back starts at the pickup.
      const auto out = plan_route(topo, start.position(), task.pickup);
      const int pickup = topo.node(task.pickup);
      const auto back = plan_route(topo, topo.nodes()[static_cast<std::size_t>(pickup)].rect.center(), task.deliver);
      return "IF obstacle AND NOT waiting THEN KEEP-OFF\n" + plan_text(out, "fetching") + "IF waiting THEN STILL\n" +
             plan_text(back, "delivering");
    }
    case TaskSpec::Kind::wander:
    case TaskSpec::Kind::localize: break;
  }
  return "IF 1 THEN KEEP-OFF\n";  // Fig. 6: KEEP-OFF alone
}

}  // namespace edi::behaviors

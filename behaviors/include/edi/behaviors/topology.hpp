#pragma once
// The topological map the planner works on, built from the robot's prior map: nodes are
// places (rooms, corridors, spots), edges are doors (with the state the map believes) and
// direct connections between areas that touch or overlap with no wall between them. A
// spot hangs off the area that contains it.

#include "edi/core/mind_setup.hpp"

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace edi::behaviors {

struct TopoNode {
  std::string id;
  PlaceKind kind = PlaceKind::room;
  Rect rect;
  int area = -1;  ///< for a spot: the room or corridor it lies in
};

struct TopoEdge {
  int a = -1, b = -1;  ///< areas (rooms or corridors)
  std::string door;    ///< empty: a direct connection
  Vec2 at{0, 0};       ///< the door, or the middle of the shared boundary
  DoorState state = DoorState::open;
  /// A direct connection between areas that share only an edge (they abut: a T drawn edge
  /// to edge), not floor (they overlap): that edge, as a segment. Empty otherwise.
  std::optional<Segment> shared_edge;
};

class TopologicalMap {
public:
  explicit TopologicalMap(const PriorMap& map);

  [[nodiscard]] const std::vector<TopoNode>& nodes() const { return nodes_; }
  [[nodiscard]] const std::vector<TopoEdge>& edges() const { return edges_; }
  /// Node index by place id, or -1.
  [[nodiscard]] int node(const std::string& id) const;
  /// The smallest room or corridor containing p, or -1.
  [[nodiscard]] int area_at(const Vec2& p) const;
  /// The area a node stands for: itself, or a spot's area.
  [[nodiscard]] int area_of(int node) const;

  /// What the robot has learned: a door is in another state than the map said.
  void set_door_state(const std::string& door, DoorState state);

private:
  std::vector<TopoNode> nodes_;
  std::vector<TopoEdge> edges_;
};

}  // namespace edi::behaviors

#pragma once
// Descriptors (paper §3, Fig. 5): what a goal-directed behavior acts on. Each starts from
// the prior map and is anchored, every cycle, to the percept that matches it; anchored(X)
// is 1 on a match and decays while percepts are missing. They live in the mind's own
// frame (its dead-reckoned estimate of the map frame), so they ride along with odometry
// between anchorings.

#include "edi/behaviors/features.hpp"
#include "edi/core/mind_setup.hpp"

#include <optional>
#include <string>
#include <vector>

namespace edi::behaviors {

struct AnchoringDef {
  bool enabled = true;   ///< off: descriptors stay where the map put them (for comparison)
  int grace_cycles = 3;  ///< cycles without a match before the degree decays
  double decay = 0.025;  ///< per cycle after that
  /// How a corridor's walls are matched to its descriptor.
  struct Corridor {
    double angle_rad = 0.44;  ///< 25 deg
    double offset_m = 1.2;
    double width_m = 0.8;
    /// One wall alone (the other hidden) holds a corridor's centerline across: a wall this
    /// long, within this angle of the corridor's axis and this far off where the descriptor
    /// has that side.
    double one_wall_length_m = 1.5;
    double one_wall_angle_rad = 0.17;  ///< 10 deg
    double one_wall_offset_m = 0.35;
  } corridor;
  /// How a door's gap, or its leaf, is matched to its descriptor.
  struct Door {
    double distance_m = 1.0;
    double angle_rad = 0.35;
    /// How far from the map's wall line a wall percept may lie and still be the wall a
    /// closed door's leaf stands in: the estimate's error across the wall, plus the map's own.
    double leaf_offset_m = 0.2;
    /// The sonars' cone (full width): an echo off a jamb is placed on the beam's axis, up
    /// to half a cone's width at its range into the opening, so from afar an open door's gap
    /// fills with its jambs' echoes. Only the part of the opening no jamb's echo can reach
    /// from where the robot is tells a leaf.
    double sonar_cone_rad = 0.436;
    /// A door is seen as a gap only from the side: once the robot turns to cross it, no
    /// percept matches. Its anchoring lasts longer, so the crossing can finish.
    int grace_cycles = 20;
    double decay = 0.01;
    /// A closed door is believed on evidence that lasts: its degree grows by this a cycle
    /// seen closed (past one half after a second), so a person walking through the opening
    /// is not a leaf.
    double closed_rise = 0.05;
  } door;
};

struct Anchor {
  double degree = 0.0;
  int missed = 0;
  void matched() { degree = 1.0, missed = 0; }
  void seen(double rise) { degree = std::min(1.0, degree + rise), missed = 0; }
  void unmatched(int grace_cycles, double decay) {
    if (++missed > grace_cycles) degree = std::max(0.0, degree - decay);
  }
  void unmatched(const AnchoringDef& d) { unmatched(d.grace_cycles, d.decay); }
};

struct CorridorDescriptor {
  std::string id;
  Vec2 point;           ///< a point on the centerline
  double axis_rad = 0;  ///< direction of the centerline (either way)
  double width_m = 2;
  Rect area;       ///< the map's rectangle, for "in the corridor"
  Vec2 map_point;  ///< the map's centerline
  double map_axis_rad = 0;
  Anchor anchor;
  double map_width_m = 2;  ///< the map's width: what a percept is checked against
};

struct DoorDescriptor {
  std::string id;
  Vec2 center;
  double wall_angle_rad = 0;
  double width_m = 0.9;
  bool position_known = true;
  DoorState believed = DoorState::open;
  double map_wall_angle_rad = 0;  ///< the wall's direction as the map has it: anchoring keeps near it
  /// Where along its wall the door can be: the opening's width about the map's place, or
  /// for a door the map does not place, the part of its wall the areas it joins share.
  Vec2 span_a{0, 0}, span_b{0, 0};
  /// From the map's door onto its map wall, across it (door_on_wall): where a closed
  /// leaf's wall is sought.
  Vec2 onto_wall{0, 0};
  bool found = false;  ///< anchored at least once: its centre comes from perception
  Anchor anchor;
  Anchor closed;  ///< seen as wall where the map has this door: anchored as a closed door
};

struct PlaceDescriptor {
  std::string id;
  PlaceKind kind = PlaceKind::room;
  Rect rect;
  /// A spot inside a corridor is anchored with it: it keeps its offset across the
  /// corridor's centerline (`across_m`) when the corridor is re-anchored.
  std::string corridor;
  double across_m = 0;
  Vec2 map_center{0, 0};  ///< where the map put it: its place along the corridor comes from here
};

/// How far inside a rectangle a point is, to its nearest edge (negative outside).
[[nodiscard]] double depth_in(const Rect& r, const Vec2& p);
/// How far inside a corridor a point is: along it, from the map's ends; across it, from
/// its walls as anchored or from the map's rectangle, whichever has the point further in.
/// The map's corridor may be off its walls by the map's uncertainty: a robot passing close
/// by a wall may be inside the walls but barely inside the map's rectangle, and in() must
/// not fall there (FOLLOW would drop out of context). Pinned by "anchoring: inside a
/// corridor across from its walls as anchored, along from the map's ends".
[[nodiscard]] double corridor_depth(const CorridorDescriptor& c, const Vec2& p);
/// The normal of door `d` (as anchored) that points into `place` (as mapped) from the map's
/// door `md`: the side of the door's wall, as the map has it, that the place's middle is on.
/// Not the side nearer its edge: the map may have a room's wall off by a few tenths, and with
/// the room reaching past the door's line both sides were as near, and the tie went to the
/// side the door's angle happened to point (a mirrored floor failed where the drawn one
/// passed). Nor across the wall as anchored: the middle of a long corridor is far along the
/// wall from a door near its end, and a door anchored 5 deg askew had it on the other side
/// (the robot, through the door, was never in the corridor). Pinned by "anchoring: a door's
/// way into a long corridor, from near its end, askew as anchored" and "mind: a crossing's
/// target is beyond a door the map has a little inside its room".
[[nodiscard]] Vec2 door_normal_into(const DoorDescriptor& d, const MapDoor& md, const Rect& place);

class Descriptors {
public:
  Descriptors(const PriorMap& map, AnchoringDef def = {});

  /// How well the mind knows its pose in the map frame (self-localization's H, once it is
  /// settled): then a corridor percept must agree with the map's corridor within this,
  /// not only with the descriptor's last anchoring (which a wall fitted over people and a
  /// cart would drag askew, a little more each cycle).
  struct PoseKnown {
    double half_theta_rad = 0, half_position_m = 0;
  };
  /// Anchors every descriptor to this cycle's percepts (robot frame) given the pose.
  void anchor(const Percepts& percepts, const Pose2& pose, const std::optional<PoseKnown>& known = std::nullopt);

  [[nodiscard]] CorridorDescriptor* corridor(const std::string& id);
  [[nodiscard]] const CorridorDescriptor* corridor(const std::string& id) const;
  [[nodiscard]] DoorDescriptor* door(const std::string& id);
  [[nodiscard]] const DoorDescriptor* door(const std::string& id) const;
  [[nodiscard]] const PlaceDescriptor* place(const std::string& id) const;
  [[nodiscard]] const std::vector<CorridorDescriptor>& corridors() const { return corridors_; }
  [[nodiscard]] const std::vector<DoorDescriptor>& doors() const { return doors_; }
  [[nodiscard]] const std::vector<PlaceDescriptor>& places() const { return places_; }
  /// anchored(X) for any descriptor id; 0 for unknown ids.
  [[nodiscard]] double anchored(const std::string& id) const;
  /// Where a door is believed to be, if anywhere: nothing for a door the map does not place
  /// and perception has not found yet.
  [[nodiscard]] std::optional<Vec2> door_center(const std::string& id) const;
  /// closed(X): how strongly door X has been seen closed.
  [[nodiscard]] double closed(const std::string& id) const;
  /// Experience over the map: spot `id` is believed centred at `center` from now on (the
  /// robot stood there, or was not served where the map put it). False for no such spot.
  bool recenter_spot(const std::string& id, const Vec2& center);

private:
  void carry_spots(const CorridorDescriptor& c, const Pose2& pose);
  void hold_to_wall(CorridorDescriptor& c, const Percepts& percepts, const Pose2& pose,
                    const std::optional<PoseKnown>& known);
  [[nodiscard]] bool seen_closed(const DoorDescriptor& d, const Percepts& percepts, const Pose2& pose) const;
  AnchoringDef def_;
  std::vector<CorridorDescriptor> corridors_;
  std::vector<DoorDescriptor> doors_;
  std::vector<PlaceDescriptor> places_;
};

}  // namespace edi::behaviors

#pragma once
// What a mind noticed, as data: a kind, the ids it is about and the numbers it carries.
// The world reads the kind and the ids (a door seen closed that is open is a mind's
// mistake, scored); the sentence in episode.json, on the summary and in traces is made
// from the event in one place, describe(). Pinned by "events: every kind of mind event
// reads as its sentence, and its kind's name is stable" (tests/core/mind_event_test.cpp).

#include <string>
#include <string_view>
#include <vector>

namespace edi {

struct MindEvent {
  enum class Kind {
    no_place,          ///< ids: the goal's place, which the map does not have
    no_way,            ///< ids: the target, the goal proposition; no way over open doors
    replan,            ///< ids: the doors of the new plan's current leg, in order
    uncovered,         ///< no rule of the plan holds where the robot is
    door_seen_closed,  ///< ids: the door, believed open, seen closed
    no_opening,        ///< ids: the door not found along its wall
    no_progress,       ///< ids: the door blamed, if any; values: the patience, s
    not_served,        ///< ids: the pickup; values: how far off the next spot tried is, cm
    not_taken,         ///< ids: the delivery; values: how far off the next spot tried is, cm
    stalled,           ///< the stall escape turns the robot on the spot to the free way
  };
  Kind kind = Kind::replan;
  std::vector<std::string> ids;
  std::vector<double> values;
};

/// The event as a sentence ("door D2 seen closed"): the `what` of episode.json.
[[nodiscard]] std::string describe(const MindEvent& event);
/// The kind's stable name ("door_seen_closed"): the `kind` of episode.json.
[[nodiscard]] std::string_view kind_name(MindEvent::Kind kind);

}  // namespace edi

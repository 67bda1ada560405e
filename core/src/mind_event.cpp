#include "edi/core/mind_event.hpp"

#include <cmath>

namespace edi {
namespace {

std::string id(const MindEvent& e, std::size_t i) { return i < e.ids.size() ? e.ids[i] : std::string(); }
long value(const MindEvent& e, std::size_t i) { return i < e.values.size() ? std::lround(e.values[i]) : 0L; }

std::string spot_retry(const MindEvent& e, const char* why) {
  return std::string(why) + " at " + id(e, 0) + ": trying " + std::to_string(value(e, 0)) +
         " cm from where it was believed";
}

}  // namespace

std::string describe(const MindEvent& e) {
  using K = MindEvent::Kind;
  switch (e.kind) {
    case K::no_place: return "no plan: the map has no place '" + id(e, 0) + "'";
    case K::no_way:
      return "no plan: '" + id(e, 0) + "' cannot be reached over the doors the map believes open (goal " + id(e, 1) +
             ")";
    case K::replan: {
      std::string via;
      for (const auto& d : e.ids) via += (via.empty() ? " via " : ", ") + d;
      return "replan" + via;
    }
    case K::uncovered: return "no rule of the plan holds here";
    case K::door_seen_closed: return "door " + id(e, 0) + " seen closed";
    case K::no_opening: return "no opening found for " + id(e, 0) + " along its wall";
    case K::no_progress: {
      const std::string door = id(e, 0);
      return "no progress for " + std::to_string(value(e, 0)) + " s" + (door.empty() ? "" : " at " + door);
    }
    case K::not_served: return spot_retry(e, "not served");
    case K::not_taken: return spot_retry(e, "not taken");
    case K::stalled: return "stalled: turning on the spot to the free way";
  }
  return "event";
}

std::string_view kind_name(MindEvent::Kind kind) {
  using K = MindEvent::Kind;
  switch (kind) {
    case K::no_place: return "no_place";
    case K::no_way: return "no_way";
    case K::replan: return "replan";
    case K::uncovered: return "uncovered";
    case K::door_seen_closed: return "door_seen_closed";
    case K::no_opening: return "no_opening";
    case K::no_progress: return "no_progress";
    case K::not_served: return "not_served";
    case K::not_taken: return "not_taken";
    case K::stalled: return "stalled";
  }
  return "event";
}

}  // namespace edi

#include "edi/engine/level_transform.hpp"

#include <cmath>
#include <filesystem>

namespace edi::engine {
namespace {

using Json = nlohmann::ordered_json;

double tidy(double v) {
  const double r = std::round(v * 1e9) / 1e9;
  return r == 0.0 ? 0.0 : r;  // no -0
}

// The transform on points, vectors (offsets) and headings, for a floor of w x h.
struct Map {
  LevelTransform t;
  double w, h;

  [[nodiscard]] bool mirror() const { return t == LevelTransform::mirror_x || t == LevelTransform::mirror_y; }
  [[nodiscard]] bool quarter() const { return t == LevelTransform::rotate_90 || t == LevelTransform::rotate_270; }

  [[nodiscard]] std::pair<double, double> vector(double x, double y) const {
    switch (t) {
      case LevelTransform::mirror_x: return {-x, y};
      case LevelTransform::mirror_y: return {x, -y};
      case LevelTransform::rotate_90: return {-y, x};
      case LevelTransform::rotate_180: return {-x, -y};
      case LevelTransform::rotate_270: return {y, -x};
    }
    return {x, y};
  }
  [[nodiscard]] std::pair<double, double> point(double x, double y) const {
    switch (t) {
      case LevelTransform::mirror_x: return {w - x, y};
      case LevelTransform::mirror_y: return {x, h - y};
      case LevelTransform::rotate_90: return {h - y, x};
      case LevelTransform::rotate_180: return {w - x, h - y};
      case LevelTransform::rotate_270: return {y, w - x};
    }
    return {x, y};
  }
  /// A heading, degrees.
  [[nodiscard]] double heading(double deg) const {
    double out = deg;
    switch (t) {
      case LevelTransform::mirror_x: out = 180.0 - deg; break;
      case LevelTransform::mirror_y: out = -deg; break;
      case LevelTransform::rotate_90: out = deg + 90.0; break;
      case LevelTransform::rotate_180: out = deg + 180.0; break;
      case LevelTransform::rotate_270: out = deg + 270.0; break;
    }
    out = std::remainder(out, 360.0);
    return tidy(out == -180.0 ? 180.0 : out);
  }
  /// A rotation (of an object, of a map note), degrees: a mirror turns it the other way.
  [[nodiscard]] double rotation(double deg) const { return mirror() ? tidy(-deg) : deg; }
};

void point_in_place(Json& p, const Map& m) {
  const auto [x, y] = m.point(p[0].get<double>(), p[1].get<double>());
  p = Json::array({tidy(x), tidy(y)});
}

void vector_in_place(Json& v, const Map& m) {
  const auto [x, y] = m.vector(v[0].get<double>(), v[1].get<double>());
  v = Json::array({tidy(x), tidy(y)});
}

void rect_in_place(Json& r, const Map& m) {
  const auto [ax, ay] = m.point(r[0].get<double>(), r[1].get<double>());
  const auto [bx, by] = m.point(r[2].get<double>(), r[3].get<double>());
  r = Json::array({tidy(std::min(ax, bx)), tidy(std::min(ay, by)), tidy(std::max(ax, bx)), tidy(std::max(ay, by))});
}

// A per-object "map" note: its offset is a vector, its rotate_deg a rotation.
void map_note_in_place(Json& obj, const Map& m) {
  if (!obj.contains("map") || !obj["map"].is_object()) return;
  Json& note = obj["map"];
  if (note.contains("offset")) vector_in_place(note["offset"], m);
  if (note.contains("rotate_deg")) note["rotate_deg"] = m.rotation(note["rotate_deg"].get<double>());
}

// A box (furniture, cart) at an angle: a quarter turn swaps its sides rather than turning
// it, which is the same box; a mirror turns it the other way.
void box_in_place(Json& b, const Map& m) {
  if (b.contains("center")) point_in_place(b["center"], m);
  if (m.quarter() && b.contains("size")) b["size"] = Json::array({b["size"][1], b["size"][0]});
  if (b.contains("angle_deg")) b["angle_deg"] = m.rotation(b["angle_deg"].get<double>());
}

template <class F>
void each(Json& doc, const char* key, F f) {
  if (doc.contains(key) && doc[key].is_array())
    for (auto& item : doc[key]) f(item);
}

}  // namespace

const char* transform_suffix(LevelTransform t) {
  switch (t) {
    case LevelTransform::mirror_x: return "mirror_x";
    case LevelTransform::mirror_y: return "mirror_y";
    case LevelTransform::rotate_90: return "rot90";
    case LevelTransform::rotate_180: return "rot180";
    case LevelTransform::rotate_270: return "rot270";
  }
  return "";
}

Json transform_level(const Json& level, LevelTransform t, const std::string& from_dir, const std::string& to_dir) {
  Json doc = level;
  const double w = doc["size"][0].get<double>(), h = doc["size"][1].get<double>();
  const Map m{t, w, h};
  if (m.quarter()) doc["size"] = Json::array({doc["size"][1], doc["size"][0]});
  if (doc.contains("name")) doc["name"] = doc["name"].get<std::string>() + "_" + transform_suffix(t);
  if (doc.contains("title")) {
    static const char* words[] = {"mirrored in x", "mirrored in y", "turned 90 degrees", "turned 180 degrees",
                                  "turned 270 degrees"};
    doc["title"] = doc["title"].get<std::string>() + " (" + words[static_cast<int>(t)] + ")";
  }

  each(doc, "walls", [&](Json& wall) {
    for (auto& p : wall["points"]) point_in_place(p, m);
    map_note_in_place(wall, m);
  });
  each(doc, "places", [&](Json& p) {
    rect_in_place(p["rect"], m);
    map_note_in_place(p, m);
  });
  each(doc, "doors", [&](Json& d) {
    point_in_place(d["at"], m);
    map_note_in_place(d, m);
  });
  each(doc, "furniture", [&](Json& f) {
    box_in_place(f, m);
    map_note_in_place(f, m);
  });
  each(doc, "carts", [&](Json& c) { box_in_place(c, m); });
  each(doc, "people", [&](Json& p) {
    point_in_place(p["at"], m);
    if (p.contains("path"))
      for (auto& q : p["path"]) point_in_place(q, m);
  });
  each(doc, "zones", [&](Json& z) { rect_in_place(z["rect"], m); });

  Json& robot = doc["robot"];
  point_in_place(robot["at"], m);
  if (robot.contains("heading_deg")) robot["heading_deg"] = m.heading(robot["heading_deg"].get<double>());
  if (robot.contains("belief") && robot["belief"].is_object()) {
    Json& b = robot["belief"];
    if (b.contains("at")) point_in_place(b["at"], m);
    if (b.contains("heading_deg")) b["heading_deg"] = m.heading(b["heading_deg"].get<double>());
    if (m.quarter() && b.contains("uncertainty"))
      b["uncertainty"] = Json::array({b["uncertainty"][1], b["uncertainty"][0], b["uncertainty"][2]});
  }
  // A mirrored robot is the mirror image of the robot: its transducers too.
  if (m.mirror() && robot.contains("sonar") && robot["sonar"].contains("layout") && robot["sonar"]["layout"].is_array())
    for (auto& s : robot["sonar"]["layout"]) s["angle_deg"] = m.rotation(s["angle_deg"].get<double>());

  Json& task = doc["task"];
  if (task.contains("route"))
    for (auto& q : task["route"]) point_in_place(q, m);
  if (task.contains("plan") && task["plan"].is_string()) {
    namespace fs = std::filesystem;
    const fs::path plan = fs::absolute(fs::path(from_dir) / task["plan"].get<std::string>()).lexically_normal();
    task["plan"] = plan.lexically_relative(fs::absolute(to_dir).lexically_normal()).string();
  }
  return doc;
}

}  // namespace edi::engine

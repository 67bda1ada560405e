// JSON (already schema-valid) to Level structs. Where a key is absent the struct's own
// initializer stands (level.hpp holds the format's defaults); nothing here is a default.
#include "level_parse.hpp"

#include <cmath>

namespace edi::engine {
namespace {

using nlohmann::json;

// Reads an optional key into `field`, which keeps its default when the key is absent.
template <class T>
void read(const json& j, const char* key, T& field) {
  if (j.contains(key)) field = j[key].get<T>();
}
// The same for an angle written in degrees and kept in radians.
void read_deg(const json& j, const char* key, double& field_rad) {
  if (j.contains(key)) field_rad = deg_to_rad(j[key].get<double>());
}

Vec2 vec(const json& j) { return {j[0].get<double>(), j[1].get<double>()}; }
Rect rect(const json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>(), j[3].get<double>()}; }
DoorState door_state(const json& j) { return j.get<std::string>() == "closed" ? DoorState::closed : DoorState::open; }

MapNote map_note(const json& parent) {
  MapNote m;
  if (!parent.contains("map")) return m;
  const json& j = parent["map"];
  read(j, "known", m.known);
  if (j.contains("offset")) m.offset = vec(j["offset"]);
  read_deg(j, "rotate_deg", m.rotate_rad);
  if (j.contains("state")) m.state = door_state(j["state"]);
  m.position_unknown = j.value("position", "known") == "unknown";
  return m;
}

SonarDef sonar(const json& j) {
  SonarDef s;
  s.transducers = ring16();
  if (j.contains("layout") && j["layout"].is_array()) {
    s.transducers.clear();
    for (const auto& e : j["layout"]) {
      const double a = wrap_angle(deg_to_rad(e["angle_deg"].get<double>()));
      s.transducers.push_back({a, a});
    }
  }
  read(j, "range_m", s.range_m);
  read(j, "min_range_m", s.min_range_m);
  read_deg(j, "cone_deg", s.cone_rad);
  read(j, "noise_m", s.noise_m);
  read(j, "noise_rel", s.noise_rel);
  read_deg(j, "specular_deg", s.specular_rad);
  read(j, "rate_hz", s.rate_hz);
  return s;
}

RobotDef robot(const json& j) {
  RobotDef r;
  r.at = vec(j["at"]);
  read_deg(j, "heading_deg", r.heading_rad);
  read(j, "radius", r.radius_m);
  read(j, "max_speed_mps", r.max_speed_mps);
  read_deg(j, "max_turn_dps", r.max_turn_rps);
  r.sonar = sonar(j.value("sonar", json::object()));
  const json odo = j.value("odometry", json::object());
  read(odo, "noise_rel", r.odometry.noise_rel);
  read_deg(odo, "heading_noise_deg_per_m", r.odometry.heading_noise_rad_per_m);

  using K = edi::Belief::Kind;
  r.belief.pose = {r.at.x(), r.at.y(), r.heading_rad};
  if (j.contains("belief")) {
    const json& b = j["belief"];
    if (b.is_string()) {
      r.belief.kind = b.get<std::string>() == "ignorance" ? K::ignorance : K::exact;
    } else {
      r.belief.kind = K::uncertain;
      const Vec2 at = vec(b["at"]);
      r.belief.pose = {at.x(), at.y(), r.heading_rad};  // the belief's heading is the robot's unless it says
      read_deg(b, "heading_deg", r.belief.pose.theta_rad);
      if (b.contains("uncertainty")) {
        r.belief.sigma_x_m = b["uncertainty"][0].get<double>();
        r.belief.sigma_y_m = b["uncertainty"][1].get<double>();
        r.belief.sigma_theta_rad = deg_to_rad(b["uncertainty"][2].get<double>());
      }
    }
  }
  if (j.contains("localization")) {
    const json& l = j["localization"];
    const std::string kind =
        l.is_string() ? l.get<std::string>() : l.value("kind", "grid");  // the object form defaults to the grid
    using LK = edi::LocalizationSpec::Kind;
    r.localization.kind = kind == "triangular" ? LK::triangular : kind == "none" ? LK::none : LK::grid;
    if (l.is_object()) read(l, "cell_m", r.localization.cell_m);
  }
  return r;
}

TaskDef task(const json& j) {
  TaskDef t;
  using K = edi::TaskSpec::Kind;
  const std::string kind = j["kind"].get<std::string>();
  t.spec.kind = kind == "goto" ? K::go_to : kind == "fetch" ? K::fetch : kind == "localize" ? K::localize : K::wander;
  read(j, "place", t.spec.place);
  read(j, "pickup", t.spec.pickup);
  read(j, "deliver", t.spec.deliver);
  t.spec.handoff_s = TaskDef::kHandoff_s;
  read(j, "handoff_s", t.spec.handoff_s);
  t.spec.duration_s = kind == "localize" ? TaskDef::kLocalizeDuration_s : TaskDef::kDuration_s;
  read(j, "duration_s", t.spec.duration_s);
  for (const auto& p : j.value("route", json::array())) t.spec.route.push_back(vec(p));
  read(j, "plan", t.spec.plan_file);  // resolved and read by the semantic checks
  const json c = j.value("coffee", json::object());
  read(c, "poured_c", t.coffee.poured_c);
  read(c, "ambient_c", t.coffee.ambient_c);
  read(c, "cooling_tau_s", t.coffee.cooling_tau_s);
  read(c, "cup_radius_m", t.coffee.cup_radius_m);
  read(c, "fill_m", t.coffee.fill_m);
  read(c, "freeboard_m", t.coffee.freeboard_m);
  return t;
}

PassDef pass(const json& j) {
  PassDef p;
  read(j, "time_limit_s", p.time_limit_s);
  read(j, "max_collisions", p.max_collisions);
  read(j, "min_clearance_people_m", p.min_clearance_people_m);
  read(j, "no_spill", p.no_spill);
  read(j, "min_coffee_c", p.min_coffee_c);
  read(j, "min_distance_m", p.min_distance_m);
  if (j.contains("max_position_error_m")) p.max_position_error_m = j["max_position_error_m"].get<double>();
  if (j.contains("max_mean_position_error_m"))
    p.max_mean_position_error_m = j["max_mean_position_error_m"].get<double>();
  if (j.contains("max_centerline_error_m")) p.max_centerline_error_m = j["max_centerline_error_m"].get<double>();
  if (j.contains("max_rms_jerk_mps3")) p.max_rms_jerk_mps3 = j["max_rms_jerk_mps3"].get<double>();
  return p;
}

}  // namespace

Level parse_level(const json& doc, const std::string& file) {
  Level L;
  L.file = file;
  L.name = doc["name"].get<std::string>();
  read(doc, "title", L.title);
  read(doc, "description", L.description);
  read(doc, "seed", L.seed);
  L.size = vec(doc["size"]);

  for (std::size_t i = 0; i < doc["walls"].size(); ++i) {
    const json& w = doc["walls"][i];
    WallDef d;
    for (const auto& p : w["points"]) d.points.push_back(vec(p));
    read(w, "closed", d.closed);
    read(w, "thickness", d.thickness_m);
    d.map = map_note(w);
    d.pointer = "/walls/" + std::to_string(i);
    L.walls.push_back(std::move(d));
  }
  for (const auto& p : doc.value("places", json::array())) {
    const std::string kind = p["kind"].get<std::string>();
    L.places.push_back({p["id"].get<std::string>(),
                        kind == "corridor" ? PlaceKind::corridor
                        : kind == "spot"   ? PlaceKind::spot
                                           : PlaceKind::room,
                        rect(p["rect"]), map_note(p)});
  }
  for (const auto& d : doc.value("doors", json::array())) {
    DoorDef door;
    door.id = d["id"].get<std::string>();
    door.at = vec(d["at"]);
    read(d, "width", door.width_m);
    if (d.contains("state")) door.state = door_state(d["state"]);
    for (const auto& e : d.value("events", json::array()))
      door.events.push_back({e["at_s"].get<double>(), door_state(e["state"])});
    for (const auto& c : d.value("connects", json::array())) door.connects.push_back(c.get<std::string>());
    door.map = map_note(d);
    L.doors.push_back(std::move(door));
  }
  int auto_id = 0;
  auto id_or = [&](const json& j, const char* prefix) {
    return j.contains("id") ? j["id"].get<std::string>() : std::string(prefix) + "-" + std::to_string(++auto_id);
  };
  for (const auto& f : doc.value("furniture", json::array())) {
    ObstacleDef o;
    o.id = id_or(f, "furniture");
    o.circle = f.contains("shape") && f["shape"] == "circle";
    o.center = vec(f["center"]);
    if (f.contains("size")) o.size = vec(f["size"]);
    read(f, "radius", o.radius_m);
    read_deg(f, "angle_deg", o.angle_rad);
    o.map = map_note(f);
    if (!f.contains("map") || !f["map"].contains("known"))
      o.map.known = false;  // furniture is absent from the map unless it says
    L.furniture.push_back(std::move(o));
  }
  for (const auto& c : doc.value("carts", json::array())) {
    CartDef k;
    k.id = id_or(c, "cart");
    k.center = vec(c["center"]);
    if (c.contains("size")) k.size = vec(c["size"]);
    read_deg(c, "angle_deg", k.angle_rad);
    read(c, "mass_kg", k.mass_kg);
    L.carts.push_back(std::move(k));
  }
  for (const auto& p : doc.value("people", json::array())) {
    PersonDef d;
    d.id = id_or(p, "person");
    d.at = vec(p["at"]);
    read(p, "radius", d.radius_m);
    for (const auto& q : p.value("path", json::array())) d.path.push_back(vec(q));
    read(p, "speed_mps", d.speed_mps);
    read(p, "loop", d.loop);
    read(p, "pause_s", d.pause_s);
    read(p, "start_s", d.start_s);
    read(p, "sway_m", d.sway_m);
    L.people.push_back(std::move(d));
  }
  for (const auto& z : doc.value("zones", json::array())) {
    ZoneDef d;
    read(z, "kind", d.kind);
    d.rect = rect(z["rect"]);
    d.friction = d.kind == "wet" ? ZoneDef::kWetFriction : ZoneDef::kFloorFriction;
    read(z, "friction", d.friction);
    L.zones.push_back(d);
  }
  L.robot = robot(doc["robot"]);
  const json m = doc.value("map", json::object());
  read(m, "position_noise_m", L.map_noise.position_noise_m);
  read_deg(m, "heading_noise_deg", L.map_noise.heading_noise_rad);
  const json dist = doc.value("disturbances", json::object());
  read(dist, "people_m", L.disturbances.people_m);
  read(dist, "carts_m", L.disturbances.carts_m);
  read(dist, "zones_m", L.disturbances.zones_m);
  read(dist, "map_m", L.map_noise.max_offset_m);
  L.task = task(doc["task"]);
  L.pass = pass(doc.value("pass", json::object()));
  return L;
}

std::vector<Transducer> ring16() {
  std::vector<Transducer> out;
  for (double a : {90.0, 50.0, 30.0, 10.0, -10.0, -30.0, -50.0, -90.0}) {
    const double mount = std::abs(a) == 90.0 ? a - std::copysign(20.0, a) : a;
    out.push_back({deg_to_rad(a), deg_to_rad(mount)});
  }
  for (double a : {-90.0, -130.0, -150.0, -170.0, 170.0, 150.0, 130.0, 90.0}) {
    const double mount = std::abs(a) == 90.0 ? a + std::copysign(20.0, a) : a;
    out.push_back({deg_to_rad(a), deg_to_rad(mount)});
  }
  return out;
}

}  // namespace edi::engine

#include "edi/python/controller.hpp"

#include "edi/core/mind_registry.hpp"

#include <pybind11/embed.h>
#include <pybind11/stl.h>

#include <cmath>
#include <filesystem>
#include <mutex>
#include <stdexcept>

namespace edi::python {

using edi::MindSetup;

Observer::Observer(const MindSetup& setup)
    : mounts_(setup.body.sonars),
      ranges_(setup.body.sonars.size(), setup.body.sonar_range_m),
      odometry_(setup.belief.pose) {}

void Observer::update(const edi::Perception& p) {
  t_s_ = p.time_s;
  odometry_.apply(p.odometry);
  cup_ = p.cup_full;
  // Each reading goes to the transducer it came from: the one at its mount (the values a
  // reading carries are its mount's, bit for bit; the nearest is taken all the same).
  for (const auto& r : p.sonar) {
    std::size_t best = 0;
    double best_d = INFINITY;
    for (std::size_t i = 0; i < mounts_.size(); ++i) {
      const double d = std::abs(mounts_[i].x_m - r.mount_x_m) + std::abs(mounts_[i].y_m - r.mount_y_m) +
                       std::abs(std::remainder(mounts_[i].angle_rad - r.angle_rad, 2 * M_PI));
      if (d < best_d) {
        best_d = d;
        best = i;
      }
    }
    if (best < ranges_.size()) ranges_[best] = r.range_m;
  }
}

py::dict Observer::obs() const {
  py::dict d;
  d["t"] = t_s_;
  py::tuple sonar(ranges_.size());
  for (std::size_t i = 0; i < ranges_.size(); ++i) sonar[i] = py::float_(ranges_[i]);
  d["sonar"] = sonar;
  const Pose2& q = odometry_.pose();
  d["odometry"] = py::make_tuple(q.x_m, q.y_m, q.theta_rad);
  d["cup"] = cup_ ? py::object(py::bool_(*cup_)) : py::object(py::none());
  return d;
}

namespace {
py::tuple xy(const Vec2& v) { return py::make_tuple(v.x(), v.y()); }

const char* task_kind(edi::TaskSpec::Kind k) {
  using K = edi::TaskSpec::Kind;
  switch (k) {
    case K::go_to: return "goto";
    case K::fetch: return "fetch";
    case K::localize: return "localize";
    case K::wander: return "wander";
  }
  return "wander";
}
}  // namespace

py::dict setup_info(const MindSetup& s) {
  py::dict task;
  task["kind"] = task_kind(s.task.kind);
  if (!s.task.place.empty()) task["place"] = s.task.place;
  if (!s.task.pickup.empty()) task["pickup"] = s.task.pickup;
  if (!s.task.deliver.empty()) task["deliver"] = s.task.deliver;
  if (s.task.kind == edi::TaskSpec::Kind::fetch) task["handoff_s"] = s.task.handoff_s;
  if (s.task.kind == edi::TaskSpec::Kind::wander || s.task.kind == edi::TaskSpec::Kind::localize)
    task["duration_s"] = s.task.duration_s;

  py::dict places;
  for (const auto& p : s.map.places) {
    py::dict pl;
    pl["kind"] = p.kind == edi::PlaceKind::room ? "room" : p.kind == edi::PlaceKind::corridor ? "corridor" : "spot";
    pl["center"] = xy(p.rect.center());
    pl["rect"] = py::make_tuple(p.rect.x0, p.rect.y0, p.rect.x1, p.rect.y1);
    places[py::str(p.id)] = pl;
  }
  py::list walls;
  for (const auto& w : s.map.walls) walls.append(py::make_tuple(xy(w.a), xy(w.b), w.thickness_m));
  py::list doors;
  for (const auto& d : s.map.doors) {
    py::dict dd;
    dd["id"] = d.id;
    dd["at"] = xy(d.at);
    dd["width_m"] = d.width_m;
    dd["open"] = d.state == edi::DoorState::open;
    dd["position_known"] = d.position_known;
    // Where along its wall the door may be: its width about `at`, or, when the map does not
    // place it, the stretch the areas it joins share.
    const auto [a, b] = edi::door_stretch(s.map, d);
    dd["stretch"] = py::make_tuple(xy(a), xy(b));
    dd["connects"] = d.connects;
    doors.append(dd);
  }
  py::list furniture;
  for (const auto& f : s.map.furniture) {
    py::dict fd;
    fd["id"] = f.id;
    fd["shape"] = f.circle ? "circle" : "box";
    fd["center"] = xy(f.center);
    if (f.circle)
      fd["radius_m"] = f.radius_m;
    else
      fd["size"] = xy(f.size);
    fd["angle_rad"] = f.angle_rad;
    furniture.append(fd);
  }
  py::dict map;
  map["size"] = xy(s.map.size);
  map["furniture"] = furniture;
  map["walls"] = walls;
  map["doors"] = doors;
  map["places"] = places;

  py::list mounts;
  for (const auto& m : s.body.sonars) mounts.append(py::make_tuple(m.x_m, m.y_m, m.angle_rad));
  py::dict body;
  body["radius_m"] = s.body.radius_m;
  body["max_speed_mps"] = s.body.max_speed_mps;
  body["max_turn_rps"] = s.body.max_turn_rps;
  body["sonar_mounts"] = mounts;
  body["sonar_range_m"] = s.body.sonar_range_m;
  body["sonar_cone_rad"] = s.body.sonar_cone_rad;

  py::dict info;
  info["task"] = task;
  info["map"] = map;
  info["body"] = body;
  info["start"] = py::make_tuple(s.belief.pose.x_m, s.belief.pose.y_m, s.belief.pose.theta_rad);
  info["start_known"] = s.belief.kind != edi::Belief::Kind::ignorance;
  return info;
}

edi::Command command_of(py::handle action, const edi::BodySpec& body, const std::string& who) {
  const std::string expected = "; expected two finite numbers (forward m/s, turn rad/s)";
  double v[2] = {0, 0};
  bool ok = !py::isinstance<py::str>(action) && !py::isinstance<py::bytes>(action) && py::hasattr(action, "__len__") &&
            py::len(action) == 2;
  if (ok) {
    try {
      for (int i = 0; i < 2; ++i) v[i] = action[py::int_(i)].cast<double>();
    } catch (const std::exception&) {
      ok = false;
    }
  }
  if (!ok) throw std::invalid_argument(who + " gave " + py::repr(action).cast<std::string>() + expected);
  if (!std::isfinite(v[0]) || !std::isfinite(v[1]))
    throw std::invalid_argument(who + " gave " + py::repr(action).cast<std::string>() + expected);
  return {std::clamp(v[0], -body.max_speed_mps, body.max_speed_mps),
          std::clamp(v[1], -body.max_turn_rps, body.max_turn_rps)};
}

std::string describe(const py::error_already_set& e, const std::string& who, const std::string& what) {
  std::string where = who + ": ";
  try {
    const py::object tb = py::module_::import("traceback");
    // The innermost frame of a file (importlib's own frames are "<frozen ...>"); a syntax
    // error says where it is itself.
    if (e.trace() && !e.matches(PyExc_SyntaxError)) {
      const py::list frames = tb.attr("extract_tb")(e.trace());
      for (const auto& f : frames) {
        const std::string file = f.attr("filename").cast<std::string>();
        if (!file.empty() && file[0] != '<') where = file + ":" + std::to_string(f.attr("lineno").cast<int>()) + ": ";
      }
    }
    if (e.matches(PyExc_SyntaxError)) {
      const py::object v = e.value();
      if (py::hasattr(v, "filename") && !v.attr("filename").is_none())
        where = py::str(v.attr("filename")).cast<std::string>() + ":" + py::str(v.attr("lineno")).cast<std::string>() +
                ": ";
      return where + what + " raised " + py::str(e.type().attr("__name__")).cast<std::string>() + ": " +
             py::str(v.attr("msg")).cast<std::string>();
    }
    const py::list lines = tb.attr("format_exception_only")(e.type(), e.value());
    std::string text;
    for (const auto& l : lines) text += l.cast<std::string>();
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    for (auto& c : text)
      if (c == '\n') c = ' ';
    return where + what + " raised " + text;
  } catch (const std::exception&) {
    return where + what + " raised " + e.what();
  }
}

PythonMind::PythonMind(const MindSetup& setup, py::object controller, std::string who)
    : body_(setup.body), observer_(setup), who_(std::move(who)) {
  py::gil_scoped_acquire gil;
  try {
    controller_ = std::move(controller);
    act_ = py::hasattr(controller_, "act") ? controller_.attr("act") : controller_;
    if (!PyCallable_Check(act_.ptr()))
      throw edi::MindError(who_ + ": has no act(obs); expected a function act(obs) -> (v, w)");
    view_.has_estimate = setup.belief.kind != edi::Belief::Kind::ignorance;
    view_.estimate = observer_.pose();
    if (py::hasattr(controller_, "reset")) {
      try {
        controller_.attr("reset")(setup_info(setup));
      } catch (py::error_already_set& e) {
        throw edi::MindError(describe(e, who_, "reset(info)"));
      }
    }
  } catch (...) {
    // The members let go of their references while the GIL is still held.
    act_ = py::object();
    controller_ = py::object();
    throw;
  }
}

PythonMind::~PythonMind() {
  py::gil_scoped_acquire gil;
  act_ = py::object();
  controller_ = py::object();
}

edi::Command PythonMind::step(const edi::Perception& perception) {
  observer_.update(perception);
  view_.estimate = observer_.pose();
  py::gil_scoped_acquire gil;
  try {
    const py::object action = act_(observer_.obs());
    return command_of(action, body_, who_ + ": act(obs)");
  } catch (py::error_already_set& e) {
    throw edi::MindError(describe(e, who_, "act(obs)"));
  } catch (const std::invalid_argument& e) {
    throw edi::MindError(e.what());
  }
}

py::object load_controller(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw std::invalid_argument("found 'python:" + path + "', expected python:FILE.py naming a Python file");
  const py::module_ util = py::module_::import("importlib.util");
  const std::string dir = fs::absolute(path).parent_path().string();
  // The controller's own directory is importable, as for a script run with python3.
  py::list sys_path = py::module_::import("sys").attr("path");
  if (!sys_path.contains(py::str(dir))) sys_path.insert(0, dir);
  try {
    const py::object spec = util.attr("spec_from_file_location")(fs::path(path).stem().string(), path);
    py::object module = util.attr("module_from_spec")(spec);
    spec.attr("loader").attr("exec_module")(module);
    if (!py::hasattr(module, "act") || !PyCallable_Check(module.attr("act").ptr()))
      throw std::invalid_argument(path + ": has no act(obs); expected a function act(obs) -> (v, w)");
    return module;
  } catch (py::error_already_set& e) {
    throw std::invalid_argument(describe(e, path, "loading"));
  }
}

namespace {
// The interpreter the edi command starts for its first python: mind, kept for the
// process's life. The GIL is let go at once: each episode's thread takes it per step.
// Python's own signal handlers are not installed: Ctrl-C stays the command's, which stops
// the episode and finishes its files.
void ensure_interpreter() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (Py_IsInitialized()) return;
    py::initialize_interpreter(/*init_signal_handlers=*/false);
    PyEval_SaveThread();
  });
}
}  // namespace

void register_python_minds() {
  edi::add_mind_scheme("python",
                       "python:FILE.py runs the act(obs) -> (v, w) of a Python file, loaded afresh each episode",
                       [](const std::string& path) -> edi::MindFactory {
                         ensure_interpreter();
                         {
                           py::gil_scoped_acquire gil;
                           (void)load_controller(path);  // fails now, before any episode runs, if it cannot load
                         }
                         return [path](const MindSetup& setup) -> std::unique_ptr<edi::Mind> {
                           py::object controller;
                           {
                             py::gil_scoped_acquire gil;
                             try {
                               controller = load_controller(path);
                             } catch (const std::invalid_argument& e) {
                               throw edi::MindError(e.what());
                             }
                           }
                           auto mind = std::make_unique<PythonMind>(setup, std::move(controller), path);
                           py::gil_scoped_acquire gil;
                           controller = py::object();
                           return mind;
                         };
                       });
}

}  // namespace edi::python

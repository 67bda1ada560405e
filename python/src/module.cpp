// `import edi`: levels, episodes, batches and a Gymnasium-style Env, from Python.
// The contract (observations, actions, the reward, errors) is docs/minds.md.
#include "edi/behaviors/rule_set.hpp"
#include "edi/core/mind_registry.hpp"
#include "edi/engine/batch.hpp"
#include "edi/engine/episode.hpp"
#include "edi/engine/errors.hpp"
#include "edi/engine/level_loader.hpp"
#include "edi/engine/prior_map.hpp"
#include "edi/python/controller.hpp"
#include "edi/render/gl_context.hpp"
#include "edi/render/png.hpp"
#include "edi/render/recorder.hpp"
#include "edi/render/scene.hpp"

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace edi::python {
namespace {

using edi::MindFactory;
using edi::MindSetup;
using engine::InputError;

py::object to_python(const nlohmann::ordered_json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

// A Python object held by C++ code that may copy it without the GIL (a mind factory is
// copied into every episode's options, on batch threads): the last owner lets go of it
// under the GIL.
std::shared_ptr<py::object> hold(py::object o) {
  return {new py::object(std::move(o)), [](py::object* p) {
            py::gil_scoped_acquire gil;
            delete p;
          }};
}

struct ChosenMind {
  MindFactory factory;
  std::string name;
};

// A mind given from Python: a registered name ("fuzzy", "python:FILE.py"), or a
// controller object (act(obs), optionally reset(info)) or function. GIL held.
ChosenMind choose_mind(const py::handle& mind) {
  if (py::isinstance<py::str>(mind)) {
    const std::string name = mind.cast<std::string>();
    try {
      return {edi::resolve_mind(name), name};
    } catch (const std::exception& e) {
      throw InputError("edi", "mind", e.what());
    }
  }
  const bool has_act = py::hasattr(mind, "act");
  if (!has_act && !PyCallable_Check(mind.ptr()))
    throw InputError("edi", "mind",
                     "found " + py::repr(mind).cast<std::string>() + ", expected " + edi::mind_names_expected() +
                         ", an object with act(obs) or a function act(obs)");
  const std::string who = py::repr(mind).cast<std::string>();
  auto held = hold(py::reinterpret_borrow<py::object>(mind));
  return {[held, who](const MindSetup& setup) -> std::unique_ptr<edi::Mind> {
            py::gil_scoped_acquire gil;
            return std::make_unique<PythonMind>(setup, *held, who);
          },
          "python"};
}

// A level, checked by the default mind as well as the world (its plan parses, its planner
// finds a way): the mind is chosen only when the level runs.
engine::LoadedLevel load_checked(const std::string& path) {
  engine::LoadedLevel loaded = engine::load_level(path);
  engine::check_for_mind(loaded, edi::default_mind_type());
  return loaded;
}

// One episode, with its recording (frames, summary.png, episode.json, episode.html) when `record` is set.
engine::EpisodeResult run_one(const engine::Level& level, std::uint64_t seed, const ChosenMind& mind,
                              const std::string& record, std::function<bool()> stop) {
  engine::EpisodeOptions opt;
  opt.seed = seed;
  opt.stop = std::move(stop);
  opt.mind_factory = mind.factory;
  opt.mind_name = mind.name;
  std::unique_ptr<render::Recorder> recorder;
  if (!record.empty()) {
    recorder = std::make_unique<render::Recorder>(level, render::RecorderDef{record, 5.0});
    opt.observer = [&](const engine::World& w) { recorder->observe(w); };
  }
  engine::EpisodeResult r = engine::run_episode(level, opt);
  if (recorder) {
    recorder->finish();
    recorder->write_episode(engine::to_json(r).dump(2) + "\n");
  }
  return r;
}

// Ctrl-C while episodes run with the GIL let go: Python's handler only notes the signal,
// so the thread that called in (the main thread, where signals are handled) looks every
// tenth of a second, and the episodes stop at their next step. Then KeyboardInterrupt is
// raised, as for any long call.
class Interrupts {
public:
  /// Asked by the episodes (any thread), without the GIL.
  [[nodiscard]] bool stop() const { return stop_.load(std::memory_order_relaxed); }
  /// On the calling thread, with the GIL let go: true once a signal's handler raised.
  bool poll() {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      error_ = std::make_unique<py::error_already_set>();
      stop_ = true;
    }
    return stop_;
  }
  /// With the GIL: raises what the handler raised, if it did.
  void raise() {
    if (error_) {
      auto e = std::move(error_);
      e->restore();
      throw py::error_already_set();
    }
  }

private:
  std::atomic<bool> stop_{false};
  std::unique_ptr<py::error_already_set> error_;
};

// Runs `work` on a thread of its own while the calling thread polls for Ctrl-C.
template <class Work>
void with_interrupts(Interrupts& interrupts, Work work) {
  std::atomic<bool> finished{false};
  std::exception_ptr failure;
  {
    py::gil_scoped_release release;
    std::thread worker([&] {
      try {
        work();
      } catch (...) {
        failure = std::current_exception();
      }
      finished = true;
    });
    while (!finished) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (!finished) interrupts.poll();
    }
    worker.join();
  }
  interrupts.raise();
  if (failure) std::rethrow_exception(failure);
}

class PyLevel {
public:
  PyLevel(const std::string& path, bool as_drawn) : path_(path), loaded_(load_checked(path)) {
    if (as_drawn) loaded_.level = engine::as_drawn(loaded_.level);
  }
  [[nodiscard]] const engine::Level& level() const { return loaded_.level; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::vector<std::string>& warnings() const { return loaded_.warnings; }

  py::object run(std::optional<std::uint64_t> seed, const py::object& mind, const std::string& record) const {
    const ChosenMind chosen = choose_mind(mind);
    engine::EpisodeResult r;
    Interrupts interrupts;
    with_interrupts(interrupts, [&] {
      r = run_one(level(), seed.value_or(level().seed), chosen, record, [&] { return interrupts.stop(); });
    });
    return to_python(engine::to_json(r));
  }

private:
  std::string path_;
  engine::LoadedLevel loaded_;
};

// The levels of a batch: Level objects or paths.
std::vector<std::shared_ptr<const PyLevel>> levels_of(const py::handle& levels, bool as_drawn) {
  std::vector<std::shared_ptr<const PyLevel>> out;
  auto one = [&](const py::handle& l) {
    if (py::isinstance<PyLevel>(l))
      out.push_back(std::make_shared<PyLevel>(l.cast<const PyLevel&>()));
    else if (py::isinstance<py::str>(l) || py::hasattr(l, "__fspath__"))
      out.push_back(std::make_shared<PyLevel>(py::str(l).cast<std::string>(), as_drawn));
    else
      throw InputError("edi", "levels",
                       "found " + py::repr(l).cast<std::string>() + ", expected a level file's path or an edi.Level");
  };
  if (py::isinstance<py::str>(levels) || py::isinstance<PyLevel>(levels))
    one(levels);
  else
    for (const auto& l : levels) one(l);
  if (out.empty()) throw InputError("edi", "levels", "found none, expected at least one level");
  return out;
}

py::list batch(const py::handle& levels, const py::handle& seeds, int jobs, const py::handle& minds, bool as_drawn) {
  if (jobs < 1) throw InputError("edi", "jobs", "found " + std::to_string(jobs) + ", expected at least 1");
  const auto lv = levels_of(levels, as_drawn);
  std::vector<std::uint64_t> sv;
  if (py::isinstance<py::int_>(seeds))
    sv.push_back(seeds.cast<std::uint64_t>());
  else
    for (const auto& s : seeds) {
      if (!py::isinstance<py::int_>(s) || s.cast<py::int_>() < py::int_(0))
        throw InputError("edi", "seeds",
                         "found " + py::repr(s).cast<std::string>() + ", expected whole numbers from 0 to 2^53 - 1");
      sv.push_back(s.cast<std::uint64_t>());
    }
  std::vector<ChosenMind> mv;
  if (py::isinstance<py::str>(minds) || !py::hasattr(minds, "__iter__"))
    mv.push_back(choose_mind(minds));
  else
    for (const auto& m : minds) mv.push_back(choose_mind(m));
  engine::Batch run;
  for (const auto& l : lv) run.levels.push_back(&l->level());
  for (const auto& m : mv) run.minds.push_back({m.name, m.factory});
  run.jobs = engine::batch_jobs(lv.size(), mv.size(), sv);
  run.threads = jobs;
  std::vector<engine::EpisodeResult> results(run.jobs.size());
  run.finished = [&](std::size_t i, engine::EpisodeResult&& r) { results[i] = std::move(r); };
  Interrupts interrupts;
  run.stop = [&] { return interrupts.stop(); };
  with_interrupts(interrupts, [&] { engine::run_batch(run); });
  py::list out;
  for (const auto& r : results) out.append(to_python(engine::to_json(r)));
  return out;
}

// The mind of an Env: it answers what the Python loop gave step().
class ExternalMind final : public edi::Mind {
public:
  explicit ExternalMind(const Observer& observer, bool has_estimate) : observer_(observer) {
    view_.has_estimate = has_estimate;
    view_.estimate = observer.pose();
  }
  edi::Command step(const edi::Perception&) override {
    view_.estimate = observer_.pose();
    return next;
  }
  [[nodiscard]] const edi::MindView& view() const override { return view_; }
  [[nodiscard]] std::string name() const override { return "python"; }
  edi::Command next;

private:
  const Observer& observer_;
  edi::MindView view_;
};

// A Gymnasium-style environment over one level. reset(seed) -> (obs, info);
// step(action) -> (obs, reward, terminated, truncated, info). Pinned by
// "test_env_*" (tests/python/test_edi.py).
class Env {
public:
  Env(const std::string& path, std::optional<std::string> record, std::string render_mode, bool as_drawn, double fps)
      : level_(load_checked(path).level), record_(std::move(record)), render_mode_(std::move(render_mode)), fps_(fps) {
    if (as_drawn) level_ = engine::as_drawn(level_);
    if (render_mode_ != "png" && render_mode_ != "rgb_array")
      throw InputError("edi", "render_mode", "found '" + render_mode_ + "', expected 'png' or 'rgb_array'");
    if (!(fps_ >= 0.1 && fps_ <= 60.0))
      throw InputError("edi", "fps", "found " + std::to_string(fps_) + ", expected a number from 0.1 to 60");
    next_seed_ = level_.seed;
  }
  ~Env() {
    try {
      close();
    } catch (...) {  // a destructor reports nothing; close() does
    }
  }

  [[nodiscard]] const engine::Level& level() const { return level_; }

  py::tuple reset(std::optional<std::uint64_t> seed) {
    close();
    episode_.reset();  // before the observer its mind refers to is replaced
    seed_ = seed.value_or(next_seed_);
    next_seed_ = seed_ + 1;
    engine::EpisodeOptions opt;
    opt.seed = seed_;
    opt.mind_name = "python";
    opt.mind_factory = [this](const MindSetup& setup) -> std::unique_ptr<edi::Mind> {
      setup_ = setup;
      observer_ = std::make_unique<Observer>(setup);
      auto mind = std::make_unique<ExternalMind>(*observer_, setup.belief.kind != edi::Belief::Kind::ignorance);
      mind_ = mind.get();
      return mind;
    };
    if (record_) {
      recorder_ = std::make_unique<render::Recorder>(level_, render::RecorderDef{*record_, fps_});
      opt.observer = [this](const engine::World& w) { recorder_->observe(w); };
    }
    episode_ = std::make_unique<engine::Episode>(level_, opt);
    collisions_ = 0;
    path_m_ = 0;
    target_.clear();
    target_distance_m_ = 0;
    events_seen_ = 0;
    cycle_ = 0;
    advance();
    py::dict info = setup_info(setup_);
    info["level"] = level_.name;
    info["seed"] = seed_;
    info["control_dt_s"] = engine::kPhysicsDt_s * engine::kStepsPerControl;
    info["time_limit_s"] = engine::episode_end_s(level_);
    return py::make_tuple(observer_->obs(), info);
  }

  py::tuple step(const py::handle& action) {
    if (!episode_) throw std::logic_error("step() before reset(); call reset() first");
    if (episode_->over()) throw std::logic_error("step() after the episode ended; call reset() first");
    try {
      mind_->next = command_of(action, setup_.body, "step(action)");
    } catch (const std::invalid_argument& e) {
      throw py::value_error(e.what());
    }
    episode_->finish_control_step();
    advance();
    ++cycle_;

    // The reward (docs/minds.md): metres of progress toward the task's place, -1 for each
    // collision begun, +1 when the episode ends passed.
    const engine::World& w = episode_->world();
    double reward = 0;
    const std::string target = episode_->target_place();
    if (!target.empty()) {
      const double d = (w.robot_pose().position() - level_.place(target)->rect.center()).norm();
      if (target == target_) reward += target_distance_m_ - d;
      target_ = target;
      target_distance_m_ = d;
    } else if (level_.task.spec.kind == edi::TaskSpec::Kind::wander) {
      reward += w.scoring().path_length_m - path_m_;
    }
    path_m_ = w.scoring().path_length_m;
    reward -= w.scoring().collisions - collisions_;
    collisions_ = w.scoring().collisions;

    const bool over = episode_->over();
    const engine::EpisodeResult r = episode_->result(over);
    if (over && r.passed) reward += 1.0;
    py::dict info;
    info["t"] = w.time_s();
    info["target"] = target;
    info["collisions"] = collisions_;
    py::list checks;
    for (const auto& c : r.checks) {
      py::dict cd;
      cd["name"] = c.name;
      cd["value"] = c.value ? py::object(py::float_(*c.value)) : py::object(py::none());
      cd["limit"] = c.limit;
      cd["passed"] = c.passed;
      checks.append(cd);
    }
    info["checks"] = checks;
    info["passed"] = r.passed;
    py::list events;
    for (; events_seen_ < w.events().size(); ++events_seen_) {
      const auto& e = w.events()[events_seen_];
      events.append(py::make_tuple(e.t_s, e.what));
    }
    info["events"] = events;
    if (over) {
      info["episode"] = to_python(engine::to_json(r));
      finish_recording(r);
    }
    const bool terminated = over && episode_->task_done();
    return py::make_tuple(observer_->obs(), reward, terminated, over && !terminated, info);
  }

  py::object render() {
    if (!episode_) throw std::logic_error("render() before reset(); call reset() first");
    if (!scene_) scene_ = std::make_unique<render::SceneRenderer>(render::fit_view(level_.size, 800, 0));
    const render::Image img = scene_->draw(episode_->world(), render::Overlay{});
    if (render_mode_ == "png") return py::bytes(render::encode_png(img));
    const py::module_ np = py::module_::import("numpy");
    const py::object flat =
        np.attr("frombuffer")(py::bytes(reinterpret_cast<const char*>(img.rgba.data()), img.rgba.size()), "uint8");
    return flat.attr("reshape")(img.height, img.width, 4)[py::make_tuple(py::ellipsis(), py::slice(0, 3, 1))].attr(
        "copy")();
  }

  void close() {
    if (episode_ && recorder_) finish_recording(episode_->result());
    recorder_.reset();
  }

private:
  // To the next control cycle, and what the mind is given there.
  void advance() {
    if (episode_->advance_to_control()) observer_->update(episode_->world().perception_of(episode_->world().robot()));
  }
  void finish_recording(const engine::EpisodeResult& r) {
    if (!recorder_) return;
    auto rec = std::move(recorder_);
    rec->finish();
    rec->write_episode(engine::to_json(r).dump(2) + "\n");
  }

  engine::Level level_;
  std::optional<std::string> record_;
  std::string render_mode_;
  double fps_;
  std::uint64_t seed_ = 0, next_seed_ = 0;
  MindSetup setup_;
  std::unique_ptr<Observer> observer_;
  std::unique_ptr<render::Recorder> recorder_;
  std::unique_ptr<render::SceneRenderer> scene_;
  std::unique_ptr<engine::Episode> episode_;  ///< after observer_: its mind refers to it
  ExternalMind* mind_ = nullptr;              ///< owned by episode_'s world
  int collisions_ = 0;
  double path_m_ = 0;
  std::string target_;
  double target_distance_m_ = 0;
  std::size_t events_seen_ = 0;
  std::int64_t cycle_ = 0;
};

// The C++ cost of one Env cycle without Python: what the binding's cost is measured
// against (tests/bench/env_step_bench.py).
double control_cycle_seconds(const std::string& path, std::uint64_t seed, int cycles) {
  const engine::Level level = engine::load_level(path).level;
  py::gil_scoped_release release;
  std::unique_ptr<Observer> observer;
  ExternalMind* mind = nullptr;
  engine::EpisodeOptions opt;
  opt.seed = seed;
  opt.mind_factory = [&](const MindSetup& setup) -> std::unique_ptr<edi::Mind> {
    observer = std::make_unique<Observer>(setup);
    auto m = std::make_unique<ExternalMind>(*observer, true);
    mind = m.get();
    return m;
  };
  engine::Episode episode(level, opt);
  const auto t0 = std::chrono::steady_clock::now();
  int done = 0;
  for (; done < cycles && episode.advance_to_control(); ++done) {
    observer->update(episode.world().perception_of(episode.world().robot()));
    mind->next = {0.3, 0.2};
    episode.finish_control_step();
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return done > 0 ? s / done : 0.0;
}

}  // namespace
}  // namespace edi::python

PYBIND11_MODULE(edi, m) {
  using namespace edi::python;
  namespace engine = edi::engine;
  m.doc() = "Edi: a sandbox for robot control under uncertainty (Saffiotti 1997). See docs/minds.md.";

  static py::exception<engine::InputError> input_error(m, "InputError", PyExc_ValueError);
  m.attr("LevelError") = input_error;
  static py::exception<edi::MindError> mind_error(m, "MindError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const engine::InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const edi::MindError& e) {
      PyErr_SetString(mind_error.ptr(), e.what());
    } catch (const edi::behaviors::RuleError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const edi::render::RenderError& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
  register_python_minds();

  m.def(
      "minds",
      [] {
        std::vector<std::string> names;
        for (const auto& t : edi::mind_types()) names.push_back(t.name);
        names.emplace_back("python:FILE.py");
        return names;
      },
      "The names a mind can be chosen by.");

  py::class_<PyLevel, std::shared_ptr<PyLevel>>(m, "Level", "A level file, parsed and validated.")
      .def(py::init<const std::string&, bool>(), py::arg("path"), py::arg("as_drawn") = false,
           "Raises edi.LevelError (a ValueError) with the CLI's one-line message for a bad level.")
      .def_property_readonly("name", [](const PyLevel& l) { return l.level().name; })
      .def_property_readonly("path", &PyLevel::path)
      .def_property_readonly("seed", [](const PyLevel& l) { return l.level().seed; })
      .def_property_readonly("warnings", &PyLevel::warnings)
      .def_property_readonly("time_limit_s", [](const PyLevel& l) { return engine::episode_end_s(l.level()); })
      .def("run", &PyLevel::run, py::arg("seed") = py::none(), py::arg("mind") = "fuzzy", py::arg("record") = "",
           "Runs one episode; returns the episode.json document as a dict. `mind`: a name (edi.minds()), or a "
           "controller with act(obs) -> (v, w) (and, optionally, reset(info)).")
      .def("__repr__", [](const PyLevel& l) { return "edi.Level('" + l.path() + "')"; });

  m.def("batch", &batch, py::arg("levels"), py::arg("seeds"), py::arg("jobs") = 1, py::arg("mind") = "fuzzy",
        py::arg("as_drawn") = false,
        "Runs every level with every mind and seed, `jobs` at a time; returns the episode.json documents in "
        "level, mind, seed order.");

  py::class_<Env>(m, "Env", "A Gymnasium-style environment over one level (docs/minds.md).")
      .def(py::init<const std::string&, std::optional<std::string>, std::string, bool, double>(), py::arg("path"),
           py::arg("record") = py::none(), py::arg("render_mode") = "png", py::arg("as_drawn") = false,
           py::arg("fps") = 5.0)
      .def("reset", &Env::reset, py::arg("seed") = py::none(), "-> (obs, info)")
      .def("step", &Env::step, py::arg("action"),
           "(forward m/s, turn rad/s) -> (obs, reward, terminated, truncated, info)")
      .def("render", &Env::render, "The frame now: PNG bytes, or an (H, W, 3) uint8 array with render_mode='rgb_array'")
      .def("close", &Env::close, "Finishes a recording in progress")
      .def_property_readonly(
          "action_low",
          [](const Env& e) { return py::make_tuple(-e.level().robot.max_speed_mps, -e.level().robot.max_turn_rps); })
      .def_property_readonly(
          "action_high",
          [](const Env& e) { return py::make_tuple(e.level().robot.max_speed_mps, e.level().robot.max_turn_rps); })
      .def("__enter__", [](Env& e) -> Env& { return e; })
      .def("__exit__", [](Env& e, const py::args&) { e.close(); });

  m.def("_control_cycle_seconds", &control_cycle_seconds, py::arg("path"), py::arg("seed") = 1,
        py::arg("cycles") = 2000, "The C++ cost of one Env cycle (no Python), for the binding benchmark.");
}

#pragma once
// A controller written in Python, seen from C++. The observation a Python controller gets
// each control cycle is built from the Perception alone (never ground truth), and is the
// same dict for edi.Env and for a `python:FILE.py` mind; PythonMind asks a Python object's
// act(obs) for its command. The contract is docs/minds.md.

#include "edi/core/dead_reckoning.hpp"
#include "edi/core/mind.hpp"

#include <pybind11/pybind11.h>

#include <optional>
#include <string>
#include <vector>

namespace edi::python {

namespace py = pybind11;

/// Python's view of the perceptions so far: the latest range of each transducer, the
/// odometry integrated from the believed start pose, the load cell, the time.
class Observer {
public:
  explicit Observer(const edi::MindSetup& setup);
  /// Takes one control cycle's perception (needs no GIL).
  void update(const edi::Perception& p);
  /// {"t": s, "sonar": (m, ...), "odometry": (x, y, heading), "cup": None | bool}. GIL held.
  [[nodiscard]] py::dict obs() const;
  [[nodiscard]] const Pose2& pose() const { return odometry_.pose(); }

private:
  std::vector<edi::SonarMount> mounts_;
  std::vector<double> ranges_;
  DeadReckoning odometry_;
  double t_s_ = 0.0;
  std::optional<bool> cup_;
};

/// What a controller is told once, at the start of an episode: the task, the prior map,
/// the body and its sonar ring, the believed start. GIL held.
[[nodiscard]] py::dict setup_info(const edi::MindSetup& setup);

/// The command in a Python action (forward m/s, turn rad/s), clipped to the body's limits.
/// Throws std::invalid_argument naming `who` when it is not two finite numbers.
[[nodiscard]] edi::Command command_of(py::handle action, const edi::BodySpec& body, const std::string& who);

/// One line for a Python exception being handled: "FILE:LINE: WHAT raised TYPE: message",
/// at the innermost frame of a file in the traceback ("WHO: WHAT raised ..." without one).
[[nodiscard]] std::string describe(const py::error_already_set& e, const std::string& who, const std::string& what);

/// A mind that asks a Python controller: an object with act(obs) -> (v, w) and, optionally,
/// reset(info), or a plain callable act. Each step takes the GIL; an exception in act, or
/// an answer that is not a command, is a edi::MindError naming `who`. Pinned by the
/// Python tests "test_cli_python_mind*" (tests/python/test_edi.py).
// Hidden, as pybind11 keeps its own types: its Python references must not be seen outside.
class __attribute__((visibility("hidden"))) PythonMind final : public edi::Mind {
public:
  PythonMind(const edi::MindSetup& setup, py::object controller, std::string who);
  ~PythonMind() override;
  edi::Command step(const edi::Perception& perception) override;
  [[nodiscard]] const edi::MindView& view() const override { return view_; }
  [[nodiscard]] std::string name() const override { return "python"; }

private:
  edi::BodySpec body_;
  Observer observer_;
  py::object controller_, act_;
  std::string who_;
  edi::MindView view_;
};

/// FILE.py loaded as a fresh module, with globals of its own: what one episode runs, so
/// that episodes do not share a controller's state and run alike in any order. Throws
/// std::invalid_argument when the file cannot be read, does not run, or has no act. GIL held.
[[nodiscard]] py::object load_controller(const std::string& path);

/// Registers the mind scheme `python:FILE.py`. When no interpreter runs (the edi
/// command), the first such mind starts one.
void register_python_minds();

}  // namespace edi::python

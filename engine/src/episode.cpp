#include "edi/engine/episode.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace edi::engine {
namespace {

constexpr double kStoppedSpeed_mps = 0.05;
constexpr double kStoppedTurn_rps = 0.15;
constexpr double kCenterlineWarmup_s = 3.0;

using TaskKind = edi::TaskSpec::Kind;

// `slack` > 1 widens the thresholds: once the pour has begun, a robot settling on its
// wheels has not left.
bool stopped(const World& w, double slack = 1.0) {
  return w.robot_velocity().norm() < slack * kStoppedSpeed_mps &&
         std::abs(w.robot_turn_rate()) < slack * kStoppedTurn_rps;
}

// Follows the task on ground truth: goto, and the fetch sequence pickup, handoff, deliver.
struct TaskMonitor {
  enum class Phase { to_pickup, handoff, to_deliver, done } phase = Phase::to_pickup;
  double handoff_started_s = 0.0;
  std::optional<double> done_at_s;
  std::optional<double> coffee_at_delivery_c;
  double phase_s[3] = {0, 0, 0};  ///< time spent going to the pickup, in the handoff, carrying

  void update(World& w) {
    step(w);
    // The words only when the phase changes: this runs every physics step.
    const int key = 2 * static_cast<int>(phase) + (done_at_s ? 1 : 0);
    if (key != phase_shown) {
      phase_shown = key;
      w.task_phase = phase_text(w.level().task.spec);
    }
  }
  int phase_shown = -1;  ///< the phase (and whether done) World::task_phase says

  [[nodiscard]] std::string phase_text(const edi::TaskSpec& task) const {
    switch (task.kind) {
      case TaskKind::wander: return done_at_s ? "wandered" : "wandering";
      case TaskKind::localize: return done_at_s ? "localized" : "localizing";
      case TaskKind::go_to: return (done_at_s ? "arrived at " : "going to ") + task.place;
      case TaskKind::fetch: break;
    }
    switch (phase) {
      case Phase::to_pickup: return "going to " + task.pickup + " for the coffee";
      case Phase::handoff: return "waiting at " + task.pickup + " for the coffee";
      case Phase::to_deliver: return "carrying the coffee to " + task.deliver;
      case Phase::done: break;
    }
    return "delivered to " + task.deliver;
  }

  void step(World& w) {
    const Level& L = w.level();
    const auto& task = L.task.spec;
    const Vec2 p = w.robot_pose().position();
    const double t = w.time_s();
    switch (task.kind) {
      case TaskKind::wander:
      case TaskKind::localize:
        if (!done_at_s && t + 1e-9 >= task.duration_s) done_at_s = t;
        return;
      case TaskKind::go_to:
        if (!done_at_s && L.place(task.place)->rect.contains(p) && stopped(w)) {
          done_at_s = t;
          w.log("arrived", "arrived at " + task.place);
        }
        return;
      case TaskKind::fetch: break;
    }
    if (phase != Phase::done) phase_s[static_cast<int>(phase)] += kPhysicsDt_s;
    const bool at_pickup = L.place(task.pickup)->rect.contains(p) && stopped(w);
    CupComp* cup = w.cups.find(w.robot());
    switch (phase) {
      case Phase::to_pickup:
        if (at_pickup) {
          phase = Phase::handoff;
          handoff_started_s = t;
          w.log("waiting", "waiting at " + task.pickup + " for the coffee");
        }
        break;
      case Phase::handoff:
        if (!L.place(task.pickup)->rect.contains(p) || !stopped(w, 2.0)) {
          phase = Phase::to_pickup;  // left before the pour finished: start over
          w.log("left_early", "left " + task.pickup + " before the coffee was poured");
        } else if (t - handoff_started_s + 1e-9 >= task.handoff_s) {
          phase = Phase::to_deliver;
          cup->filled = true;
          cup->filled_at_s = t;
          cup->temperature_c = cup->def.poured_c;
          w.log("coffee_loaded", "coffee loaded");
        }
        break;
      case Phase::to_deliver:
        if (L.place(task.deliver)->rect.contains(p) && stopped(w)) {
          phase = Phase::done;
          done_at_s = t;
          coffee_at_delivery_c = cup->temperature_c;
          // Taken: the load cell goes light, as it went heavy at the pour.
          cup->filled = false;
          cup->taken = true;
          w.log("delivered", "delivered to " + task.deliver);
        }
        break;
      case Phase::done: break;
    }
  }
};

// Metrics sampled at the control rate.
struct Metrics {
  // The estimate's error, a bucket a second: the first sample of the second, for the series
  // in episode.json, and the sum and count, for the mean over the last half. Past 2,000
  // buckets, neighbours merge and a bucket spans twice as long: an episode of hours keeps
  // kilobytes, not the megabytes of every control sample.
  struct Second {
    float start, t_first, e_first, e_sum;
    std::uint32_t n;
  };
  static constexpr std::size_t kMaxBuckets = 2000;
  double bucket_s = 1.0;
  std::vector<Second> position_error;
  double position_error_last = 0, position_error_max = 0;
  double heading_error_sum = 0, heading_error_last = 0;
  int heading_error_n = 0;
  // Self-localization: how often the true pose is inside H's 0.5-cut, and when the
  // estimate first came (and stayed a second) within 0.5 m.
  int in_core = 0, located_samples = 0, close_run = 0;
  std::optional<double> converged_s;
  double centerline_sum = 0.0;
  int centerline_n = 0;
  double odometry_error_max_m = 0.0;
  double jerk_sq_sum = 0.0, turn_jerk_sq_sum = 0.0;
  int jerk_n = 0;
  double prev_speed = 0, prev_accel = 0, prev_turn = 0, prev_turn_accel = 0;
  int samples = 0;
  // Smoothness: the peak speed (for LDLJ) and the heading turned per metre driven.
  double peak_speed = 0, turned_rad = 0, prev_theta = 0;

  void sample(const World& w) {
    const Level& L = w.level();
    const Pose2 truth = w.robot_pose();
    const double t = w.time_s();
    if (const auto* m = w.minds.find(w.robot()); m && m->mind->view().has_estimate) {
      const Pose2 est = m->mind->view().estimate;
      const double e = (est.position() - truth.position()).norm();
      const double start = bucket_s * std::floor((t + 1e-9) / bucket_s);
      if (position_error.empty() || position_error.back().start + 1e-6 < start) {
        if (position_error.size() == kMaxBuckets) {
          for (std::size_t i = 0; i < kMaxBuckets / 2; ++i) {
            Second& a = position_error[2 * i];
            const Second& b = position_error[2 * i + 1];
            position_error[i] = {a.start, a.t_first, a.e_first, a.e_sum + b.e_sum, a.n + b.n};
          }
          position_error.resize(kMaxBuckets / 2);
          bucket_s *= 2;
        }
        position_error.push_back({static_cast<float>(start), static_cast<float>(t), static_cast<float>(e), 0.0f, 0});
      }
      position_error.back().e_sum += static_cast<float>(e);
      ++position_error.back().n;
      position_error_last = e;
      position_error_max = std::max(position_error_max, e);
      heading_error_last = std::abs(rad_to_deg(wrap_angle(est.theta_rad - truth.theta_rad)));
      heading_error_sum += heading_error_last;
      ++heading_error_n;
      close_run = e < 0.5 ? close_run + 1 : 0;
      if (!converged_s && close_run >= 10) converged_s = std::round((t - 0.9) * 10) / 10;
    }
    if (const auto* m = w.minds.find(w.robot())) {
      // Ground truth against the mind's H (scoring only: the mind never sees this).
      if (const auto possibility = m->mind->location_possibility(truth)) {
        ++located_samples;
        if (*possibility >= 0.5) ++in_core;
      }
    }
    const auto& odo = w.odometries.get(w.robot());
    odometry_error_max_m = std::max(odometry_error_max_m, (odo.pose.position() - truth.position()).norm());
    if (t > kCenterlineWarmup_s) {
      for (const auto& pl : L.places) {
        if (pl.kind != PlaceKind::corridor || !pl.rect.contains(truth.position())) continue;
        const Vec2 c = pl.rect.center();
        centerline_sum +=
            pl.rect.width() >= pl.rect.height() ? std::abs(truth.y_m - c.y()) : std::abs(truth.x_m - c.x());
        ++centerline_n;
        break;
      }
    }
    // Jerk from the forward speed and turn rate at the control rate.
    const double dt = kPhysicsDt_s * kStepsPerControl;
    const Vec2 fwd = unit(truth.theta_rad);
    const double speed = w.robot_velocity().dot(fwd), turn = w.robot_turn_rate();
    const double accel = (speed - prev_speed) / dt, turn_accel = (turn - prev_turn) / dt;
    if (samples >= 2) {
      const double j = (accel - prev_accel) / dt, tj = (turn_accel - prev_turn_accel) / dt;
      jerk_sq_sum += j * j;
      turn_jerk_sq_sum += tj * tj;
      ++jerk_n;
    }
    prev_speed = speed;
    prev_turn = turn;
    prev_accel = accel;
    prev_turn_accel = turn_accel;
    peak_speed = std::max(peak_speed, std::abs(speed));
    if (samples > 0) turned_rad += std::abs(wrap_angle(truth.theta_rad - prev_theta));
    prev_theta = truth.theta_rad;
    ++samples;
  }
};

Check check_max(std::string name, std::optional<double> value, double limit) {
  return {std::move(name), value, limit, value.has_value() && *value <= limit + 1e-12};
}
Check check_min(std::string name, std::optional<double> value, double limit) {
  return {std::move(name), value, limit, value.has_value() && *value >= limit - 1e-12};
}

}  // namespace

double episode_end_s(const Level& level) {
  const auto& spec = level.task.spec;
  const bool timed_task = spec.kind == TaskKind::wander || spec.kind == TaskKind::localize;
  return timed_task ? std::min(spec.duration_s, level.pass.time_limit_s) : level.pass.time_limit_s;
}

struct Episode::State {
  State(const Level& level, const EpisodeOptions& opts)
      : wall_start(std::chrono::steady_clock::now()),
        options(opts),
        world(level, {opts.seed, true, opts.mind_factory}),
        max_steps(static_cast<std::int64_t>(std::ceil(episode_end_s(level) / kPhysicsDt_s - 1e-9))) {}
  std::chrono::steady_clock::time_point wall_start;
  EpisodeOptions options;
  World world;
  TaskMonitor task;
  Metrics metrics;
  std::int64_t max_steps;
  bool interrupted = false;
  bool in_step = false;  ///< advance_to_control() stopped inside a step

  // What follows every physics step: the task monitor, the metrics, the observer.
  void after_step() {
    task.update(world);
    if (world.steps() % kStepsPerControl == 0) metrics.sample(world);
    if (options.observer) options.observer(world);
    if (options.stop && options.stop()) interrupted = true;
  }
};

Episode::Episode(const Level& level, const EpisodeOptions& options) : s_(std::make_unique<State>(level, options)) {}
Episode::~Episode() = default;

bool Episode::over() const {
  return s_->interrupted || s_->task.done_at_s.has_value() || s_->world.steps() >= s_->max_steps;
}

const World& Episode::world() const { return s_->world; }

bool Episode::task_done() const { return s_->task.done_at_s.has_value(); }

std::string Episode::target_place() const {
  const auto& spec = s_->world.level().task.spec;
  if (spec.kind == TaskKind::go_to) return spec.place;
  if (spec.kind != TaskKind::fetch || s_->task.phase == TaskMonitor::Phase::done) return {};
  return s_->task.phase == TaskMonitor::Phase::to_deliver ? spec.deliver : spec.pickup;
}

bool Episode::step() {
  if (s_->in_step) throw std::logic_error("Episode::step() between advance_to_control() and finish_control_step()");
  if (over()) return false;
  s_->world.step();
  s_->after_step();
  return !over();
}

bool Episode::advance_to_control() {
  if (s_->in_step) return true;
  while (!over()) {
    if (s_->world.step_sense()) {
      s_->in_step = true;
      return true;
    }
    s_->world.step_act();
    s_->after_step();
  }
  return false;
}

void Episode::finish_control_step() {
  if (!s_->in_step) return;
  s_->in_step = false;
  mind_system(s_->world);
  s_->world.step_act();
  s_->after_step();
}

EpisodeResult run_episode(const Level& level, const EpisodeOptions& options) {
  Episode episode(level, options);
  while (episode.step()) {
  }
  return episode.result();
}

EpisodeResult Episode::result(bool with_metrics) const {
  const World& world = s_->world;
  const Level& level = world.level();
  const TaskMonitor& task = s_->task;
  const Metrics& metrics = s_->metrics;
  const EpisodeOptions& options = s_->options;
  const bool interrupted = s_->interrupted;
  const auto& spec = level.task.spec;
  EpisodeResult r;
  r.interrupted = interrupted;
  r.level = level.name;
  r.seed = options.seed;
  r.mind = options.mind_name;
  r.sim_time_s = world.time_s();
  if (with_metrics) r.events = world.events();
  const Scoring& s = world.scoring();
  const PassDef& pass = level.pass;

  r.checks.push_back(check_max("time_limit_s", task.done_at_s, pass.time_limit_s));
  r.checks.push_back(check_max("max_collisions", s.collisions, pass.max_collisions));
  if (!level.people.empty())
    r.checks.push_back(check_min("min_clearance_people_m", s.min_clearance_people_m, pass.min_clearance_people_m));
  const CupComp* cup = world.cups.find(world.robot());
  if (spec.kind == TaskKind::fetch) {
    if (pass.no_spill) r.checks.push_back(check_max("no_spill", cup->spilled_ml, 0.0));
    r.checks.push_back(check_min("min_coffee_c", task.coffee_at_delivery_c, pass.min_coffee_c));
  }
  if (pass.min_distance_m > 0) r.checks.push_back(check_min("min_distance_m", s.path_length_m, pass.min_distance_m));
  std::optional<double> final_error, mean_error;
  if (!metrics.position_error.empty()) {
    final_error = metrics.position_error_last;
    // Over the seconds that begin in the last half.
    double sum = 0;
    std::uint64_t n = 0;
    for (const auto& b : metrics.position_error)
      if (b.start >= r.sim_time_s / 2 - 1e-6) {
        sum += b.e_sum;
        n += b.n;
      }
    if (n > 0) mean_error = sum / n;
  }
  if (pass.max_position_error_m)
    r.checks.push_back(check_max("max_position_error_m", final_error, *pass.max_position_error_m));
  if (pass.max_mean_position_error_m)
    r.checks.push_back(check_max("max_mean_position_error_m", mean_error, *pass.max_mean_position_error_m));
  std::optional<double> centerline;
  if (metrics.centerline_n > 0) centerline = metrics.centerline_sum / metrics.centerline_n;
  if (pass.max_centerline_error_m && (spec.kind == TaskKind::go_to || spec.kind == TaskKind::wander))
    r.checks.push_back(check_max("max_centerline_error_m", centerline, *pass.max_centerline_error_m));
  std::optional<double> rms_jerk;
  if (metrics.jerk_n > 0) rms_jerk = std::sqrt(metrics.jerk_sq_sum / metrics.jerk_n);
  if (pass.max_rms_jerk_mps3) r.checks.push_back(check_max("max_rms_jerk_mps3", rms_jerk, *pass.max_rms_jerk_mps3));
  r.passed = !interrupted && std::all_of(r.checks.begin(), r.checks.end(), [](const Check& c) { return c.passed; });
  if (!with_metrics) return r;

  auto& m = r.metrics;
  m["mind"] = world.minds.size() ? world.minds.at(0).mind->name() : "none";
  m["task_done"] = task.done_at_s.has_value();
  m["path_length_m"] = s.path_length_m;
  m["collisions"] = s.collisions;
  m["doors_seen_closed_open"] = s.doors_seen_closed_open;
  if (std::isfinite(s.min_clearance_people_m)) {
    m["min_clearance_people_m"] = s.min_clearance_people_m;
    m["closest_person"] = s.closest_person;
    m["closest_person_at_s"] = s.closest_person_at_s;
  }
  m["mean_speed_mps"] = r.sim_time_s > 0 ? s.path_length_m / r.sim_time_s : 0.0;
  const auto& odo = world.odometries.get(world.robot());
  m["odometry_error_final_m"] = (odo.pose.position() - world.robot_pose().position()).norm();
  m["odometry_error_max_m"] = metrics.odometry_error_max_m;
  if (final_error) m["position_error_final_m"] = *final_error;
  if (mean_error) m["position_error_mean_last_half_m"] = *mean_error;
  if (!metrics.position_error.empty()) {
    m["position_error_max_m"] = metrics.position_error_max;
    m["heading_error_final_deg"] = metrics.heading_error_last;
    m["heading_error_mean_deg"] = metrics.heading_error_sum / metrics.heading_error_n;
    // The error over time, a sample a second: (t, m).
    auto& series = m["position_error_m"] = nlohmann::ordered_json::array();
    for (const auto& b : metrics.position_error)
      series.push_back({std::round(static_cast<double>(b.t_first) * 10) / 10,
                        std::round(static_cast<double>(b.e_first) * 1000) / 1000});
  }
  if (metrics.located_samples > 0)
    m["truth_in_location_core_fraction"] = static_cast<double>(metrics.in_core) / metrics.located_samples;
  if (metrics.converged_s) m["converged_s"] = *metrics.converged_s;
  if (centerline) m["centerline_error_mean_m"] = *centerline;
  if (metrics.jerk_n > 0) {
    m["rms_jerk_mps3"] = std::sqrt(metrics.jerk_sq_sum / metrics.jerk_n);
    m["rms_turn_jerk_rps3"] = std::sqrt(metrics.turn_jerk_sq_sum / metrics.jerk_n);
    // Log dimensionless jerk (Balasubramanian et al. 2015) of the forward speed over the
    // episode: -ln(T^3 / v_peak^2 * integral of jerk^2). Nearer 0 is smoother.
    const double T = metrics.samples * kPhysicsDt_s * kStepsPerControl,
                 integral = metrics.jerk_sq_sum * kPhysicsDt_s * kStepsPerControl;
    if (metrics.peak_speed > 1e-6 && integral > 0)
      m["ldlj"] = -std::log(T * T * T / (metrics.peak_speed * metrics.peak_speed) * integral);
  }
  if (s.path_length_m > 0.01) m["path_irregularity_rad_per_m"] = metrics.turned_rad / s.path_length_m;
  if (cup) {
    m["coffee_loaded"] = cup->filled || cup->taken;
    m["coffee_temperature_c"] = cup->temperature_c;
    m["max_wave_m"] = cup->max_wave_m;
    m["max_slosh_fraction"] =
        cup->def.freeboard_m > 0 ? cup->max_wave_m / cup->def.freeboard_m : 0.0;  // of the freeboard
    m["spilled_ml"] = cup->spilled_ml;
    if (task.coffee_at_delivery_c) m["coffee_at_delivery_c"] = *task.coffee_at_delivery_c;
    auto tenth = [](double x) { return std::round(x * 10) / 10; };
    m["phase_s"] = {{"to_pickup", tenth(task.phase_s[0])},
                    {"handoff", tenth(task.phase_s[1])},
                    {"to_deliver", tenth(task.phase_s[2])}};
  }
  m["final_pose"] = {world.robot_pose().x_m, world.robot_pose().y_m, rad_to_deg(world.robot_pose().theta_rad)};
  char hash[20];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(world.state_hash()));
  m["state_hash"] = hash;
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - s_->wall_start).count();
  return r;
}

nlohmann::ordered_json to_json(const EpisodeResult& r) {
  nlohmann::ordered_json j;
  j["level"] = r.level;
  j["seed"] = r.seed;
  j["mind"] = r.mind;
  j["passed"] = r.passed;
  j["checks"] = nlohmann::ordered_json::array();
  for (const auto& c : r.checks) {
    nlohmann::ordered_json cj;
    cj["name"] = c.name;
    cj["value"] = c.value ? nlohmann::ordered_json(*c.value) : nlohmann::ordered_json(nullptr);
    cj["limit"] = c.limit;
    cj["passed"] = c.passed;
    j["checks"].push_back(cj);
  }
  j["sim_time_s"] = r.sim_time_s;
  j["wall_time_s"] = r.wall_time_s;
  if (r.interrupted) j["interrupted"] = true;
  j["events"] = nlohmann::ordered_json::array();
  for (const auto& e : r.events) j["events"].push_back({{"t", e.t_s}, {"what", e.what}, {"kind", e.kind}});
  j["metrics"] = r.metrics;
  return j;
}

}  // namespace edi::engine

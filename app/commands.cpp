#include "commands.hpp"

#include "edi/behaviors/planner.hpp"
#include "edi/core/files.hpp"
#include "edi/engine/atomic_file.hpp"
#include "edi/engine/batch.hpp"
#include "edi/engine/episode.hpp"
#include "edi/engine/errors.hpp"
#include "edi/engine/generator.hpp"
#include "edi/engine/level_loader.hpp"
#include "edi/engine/level_transform.hpp"
#include "edi/engine/prior_map.hpp"
#include "edi/engine/trace.hpp"
#include "edi/render/recorder.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

namespace edi::app {
namespace {

using engine::InputError;

std::string fmt(double x, int decimals = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  return buf;
}

void print_summary(std::ostream& out, const engine::EpisodeResult& r) {
  out << r.level << " seed " << r.seed << ": " << (r.passed ? "PASSED" : "FAILED") << " after " << fmt(r.sim_time_s, 1)
      << " s simulated (" << fmt(r.wall_time_s, 2) << " s wall)\n";
  for (const auto& c : r.checks) {
    char line[160];
    std::snprintf(line, sizeof line, "  [%s] %-26s %12s   limit %s\n", c.passed ? " ok " : "FAIL", c.name.c_str(),
                  c.value ? fmt(*c.value).c_str() : "n/a", fmt(c.limit).c_str());
    out << line;
  }
}

}  // namespace

std::uint64_t parse_count(const std::string& s, const std::string& what, std::uint64_t max) {
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  const std::string range = "an integer from 0 to " + std::to_string(max);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || v > max)
    throw InputError("edi", what, "found '" + s + "', expected " + range);
  return v;
}

void parse_frame_size(const std::string& text, RunArgs& args) {
  const std::string expected = "expected WxH with W from " + std::to_string(render::kMinFrameWidth) + " to " +
                               std::to_string(render::kMaxFrameWidth) + " and H from " +
                               std::to_string(render::kMinFrameHeight) + " to " +
                               std::to_string(render::kMaxFrameHeight) + ", both even (1280x720 by default)";
  const auto x = text.find('x');
  int w = 0, h = 0;
  const char* end = text.data() + text.size();
  const bool parsed = x != std::string::npos &&
                      std::from_chars(text.data(), text.data() + x, w).ptr == text.data() + x && x + 1 < text.size() &&
                      std::from_chars(text.data() + x + 1, end, h).ptr == end;
  // Even sides: H.264 in yuv420p halves the colour planes, and a player pads an odd side.
  if (!parsed || w < render::kMinFrameWidth || w > render::kMaxFrameWidth || h < render::kMinFrameHeight ||
      h > render::kMaxFrameHeight || w % 2 || h % 2)
    throw InputError("edi", "--size", "found '" + text + "', " + expected);
  args.width = w;
  args.height = h;
}

MindType mind_type(const std::string& name) {
  try {
    return edi::resolve_mind_type(name);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError("edi", "--mind", e.what());
  }
}

namespace {

// Progress while recording: a bar on a terminal, a plain line every 10 % otherwise.
class Progress {
public:
  Progress(double total_s, bool enabled) : total_s_(total_s), enabled_(enabled), tty_(::isatty(STDERR_FILENO)) {}
  void update(double t) {
    if (!enabled_) return;
    const int pct = static_cast<int>(100 * std::min(1.0, t / total_s_));
    if (pct == last_) return;
    last_ = pct;
    if (tty_) {
      std::fprintf(stderr, "\r[%-40s] %3d%%  t = %.0f s",
                   std::string(static_cast<std::size_t>(pct * 40 / 100), '#').c_str(), pct, t);
    } else if (pct % 10 == 0) {
      std::fprintf(stderr, "recording: %d%% (t = %.0f s)\n", pct, t);
    }
  }
  void done() {
    if (enabled_ && tty_) std::fprintf(stderr, "\n");
  }

private:
  double total_s_;
  bool enabled_, tty_;
  int last_ = -1;
};

std::string find_in_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  for (std::size_t start = 0; start <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string candidate = dirs.substr(start, end - start) + "/" + program;
    if (end > start && ::access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return "";
}

render::Camera camera_of(const std::string& view) {
  if (view == "floor") return render::Camera::floor;
  if (view == "follow") return render::Camera::follow;
  return render::Camera::automatic;
}

void write_video(const std::string& dir, double fps, int frames, bool quiet) {
  const std::string ffmpeg = find_in_path("ffmpeg");
  if (ffmpeg.empty()) {
    std::cerr << "edi: ffmpeg not found; --video skipped (the frames are in " << dir << "/frames)\n";
    return;
  }
  const std::string out = dir + "/episode.mp4", tmp = dir + "/episode.tmp.mp4";
  // H.264 in yuv420p, what browsers play, at the rate the frames were taken; the index at
  // the front (faststart) so that a browser starts playing before the whole file is read.
  const std::string cmd = "'" + ffmpeg + "' -y -loglevel error -framerate " + std::to_string(fps) + " -i '" + dir +
                          "/frames/frame_%05d.png' -frames:v " + std::to_string(frames) +
                          " -c:v libx264 -preset veryfast -crf 23 -pix_fmt yuv420p "
                          "-movflags +faststart -f mp4 '" +
                          tmp + "'";
  if (std::system(cmd.c_str()) != 0 || std::rename(tmp.c_str(), out.c_str()) != 0) {
    std::remove(tmp.c_str());
    std::cerr << "edi: ffmpeg failed; no video written (the frames are in " << dir << "/frames)\n";
  } else if (!quiet) {
    std::cerr << "video: " << out << "\n";
  }
}

}  // namespace

namespace {
// Ctrl-C (or a batch system's SIGTERM) during a run: the episode stops at the next step and
// what was recorded so far is finished properly. A second one kills at once.
volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void on_interrupt(int sig) {
  g_interrupted = sig;
  std::signal(sig, SIG_DFL);
}
}  // namespace

int run_command(const RunArgs& args) {
  // From the start: a Ctrl-C while the level loads and the recorder opens (a second or more
  // on a busy machine) stops the run after its first step, as one later does.
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  const auto loaded = engine::load_level(args.level);
  const MindType mind = mind_type(args.mind);
  engine::check_for_mind(loaded, mind);
  for (const auto& w : loaded.warnings) std::cerr << w << "\n";
  const engine::Level level = args.as_drawn ? engine::as_drawn(loaded.level) : loaded.level;

  engine::EpisodeOptions opt;
  opt.seed = args.seed.value_or(level.seed);
  opt.mind_factory = mind.build;
  opt.mind_name = args.mind;
  std::unique_ptr<render::Recorder> recorder;
  Progress progress(engine::episode_end_s(level), !args.record_dir.empty() && !args.quiet);
  engine::Trace trace;
  if (!args.trace_file.empty()) {
    // Fail before the run, not after it: the directory must take the file.
    const auto parent = std::filesystem::path(args.trace_file).parent_path();
    if (!parent.empty()) engine::ensure_directory(parent.string());
  }
  if (!args.record_dir.empty())
    recorder = std::make_unique<render::Recorder>(
        level, render::RecorderDef{args.record_dir, args.fps, args.width, args.height, camera_of(args.view)});
  if (recorder || !args.trace_file.empty())
    opt.observer = [&](const engine::World& w) {
      if (!args.trace_file.empty()) trace.observe(w);
      if (recorder) {
        recorder->observe(w);
        progress.update(w.time_s());
      }
    };
  opt.stop = [] { return g_interrupted != 0; };
  const engine::EpisodeResult r = engine::run_episode(level, opt);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  progress.done();
  const std::string doc = engine::to_json(r).dump(2) + "\n";
  if (recorder) {
    recorder->finish();
    recorder->write_episode(doc);
    if (args.video) write_video(args.record_dir, args.fps, recorder->frames_written(), args.quiet);
  }
  if (!args.trace_file.empty()) engine::write_file_atomic(args.trace_file, trace.csv());
  if (r.interrupted) {
    // Everything written is whole (each file went through a temporary name): say what.
    std::cerr
        << "edi: interrupted at t = " << std::fixed << std::setprecision(1) << r.sim_time_s << " s"
        << (recorder
                ? "; " + args.record_dir +
                      " holds the frames so far, summary.png, episode.json (\"interrupted\": true) and episode.html"
                : std::string())
        << "\n";
    return 128 + static_cast<int>(g_interrupted);
  }
  if (args.json) std::cout << doc;
  if (!args.quiet) print_summary(args.json ? std::cerr : std::cout, r);
  return r.passed ? 0 : 1;
}

int plan_command(const PlanArgs& args) {
  const auto loaded = engine::load_level(args.level);
  const auto setup = engine::build_mind_setup(loaded.level, loaded.level.seed);
  try {
    std::cout << behaviors::make_plan(setup.map, setup.belief.pose, setup.task);
  } catch (const behaviors::NoPlan& e) {
    throw InputError(args.level, "/task", e.what());
  }
  return 0;
}

int render_command(const RenderArgs& args) {
  const auto loaded = engine::load_level(args.level);
  const engine::Level& level = loaded.level;
  engine::World world(level, {level.seed, false});
  render::SceneRenderer scene(render::fit_view(level.size, 800, 0));
  const auto parent = std::filesystem::path(args.output).parent_path();
  if (!parent.empty()) engine::ensure_directory(parent.string());
  render::write_png(args.output, scene.draw_level(world, engine::build_prior_map(level, level.seed)),
                    render::PngCompression::small);
  return 0;
}

int generate_command(const GenerateArgs& args) {
  const auto kind = engine::generate_kind(args.kind);
  if (!kind) throw InputError("edi", "--kind", "found '" + args.kind + "', expected goto, fetch, localize or any");
  const std::string text = engine::generate_level(args.seed, *kind).dump(2) + "\n";
  const auto parent = std::filesystem::path(args.output).parent_path();
  if (args.output != "-" && !parent.empty()) engine::ensure_directory(parent.string());
  engine::write_file_atomic(args.output, text);
  return 0;
}

int transform_command(const TransformArgs& args) {
  const int chosen = static_cast<int>(args.mirror_x) + static_cast<int>(args.mirror_y) + (args.rotate ? 1 : 0);
  if (chosen != 1)
    throw InputError(
        "edi", "transform",
        "found " + std::to_string(chosen) + " transforms, expected one of --mirror-x, --mirror-y, --rotate");
  engine::LevelTransform t = engine::LevelTransform::mirror_x;
  if (args.mirror_y) t = engine::LevelTransform::mirror_y;
  if (args.rotate) {
    if (*args.rotate != 90 && *args.rotate != 180 && *args.rotate != 270)
      throw InputError("edi", "--rotate", "found " + std::to_string(*args.rotate) + ", expected 90, 180 or 270");
    t = *args.rotate == 90    ? engine::LevelTransform::rotate_90
        : *args.rotate == 180 ? engine::LevelTransform::rotate_180
                              : engine::LevelTransform::rotate_270;
  }
  engine::check_for_mind(engine::load_level(args.level), default_mind_type());  // bad input fails here
  std::ifstream in(args.level, std::ios::binary);
  const auto doc = nlohmann::ordered_json::parse(in);
  namespace fs = std::filesystem;
  const bool to_stdout = args.output == "-";
  const std::string from_dir = fs::path(args.level).parent_path().string();
  const std::string to_dir = to_stdout ? std::string(".") : fs::path(args.output).parent_path().string();
  const auto out = engine::transform_level(doc, t, from_dir.empty() ? "." : from_dir, to_dir.empty() ? "." : to_dir);
  const std::string text = out.dump(2) + "\n";
  // What is written is a valid level: checked before it is (in its directory, where its
  // plan file is looked for).
  if (!to_stdout && !fs::path(args.output).parent_path().empty())
    engine::ensure_directory(fs::path(args.output).parent_path().string());
  engine::check_for_mind(engine::load_level_text(text, to_stdout ? "-" : args.output), default_mind_type());
  engine::write_file_atomic(args.output, text);
  return 0;
}

int check_command(const CheckArgs& args) {
  int rc = 0;
  for (const auto& file : args.levels) {
    if (engine::is_json_schema_file(file)) {
      if (!args.quiet) std::cout << file << ": skipped (a JSON Schema, not a level)\n";
      continue;
    }
    try {
      const auto loaded = engine::load_level(file);
      engine::check_for_mind(loaded, default_mind_type());
      for (const auto& w : loaded.warnings) std::cout << w << "\n";
      if (!args.quiet) std::cout << file << ": ok\n";
    } catch (const InputError& e) {
      std::cout << e.what() << "\n";
      rc = 2;
    }
  }
  return rc;
}

namespace {

std::string hex64(std::uint64_t h) {
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::uint64_t fnv1a(std::string_view bytes, std::uint64_t h = 0xcbf29ce484222325ULL) {
  for (const unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

std::string file_bytes(const std::string& path) { return read_file(path).value_or(""); }

// What makes two batch lines the same episode: the level's content (and whether it ran as
// drawn), the seed, and the build that ran it (the executable's own bytes).
const std::string& build_id() {
  static const std::string id = hex64(fnv1a(file_bytes("/proc/self/exe")));
  return id;
}

// The episodes already in a batch's --out file, by "level hash/mind/seed", for --resume. A line
// that is not whole JSON (the torn last line of a killed batch) or is of another build is
// left out; a torn tail of a regular file is cut off, so that appending starts on a line.
std::map<std::string, nlohmann::ordered_json> read_done(const std::string& path) {
  std::map<std::string, nlohmann::ordered_json> done;
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return done;
  const std::string text = file_bytes(path);
  std::size_t from = 0, whole = 0;
  for (std::size_t nl; (nl = text.find('\n', from)) != std::string::npos; from = nl + 1) {
    whole = nl + 1;
    const auto j = nlohmann::ordered_json::parse(text.substr(from, nl - from), nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("batch") || !j["batch"].is_object()) continue;
    const auto& b = j["batch"];
    if (b.value("build", "") != build_id() || !j.contains("seed")) continue;
    done[b.value("level_hash", "") + "/" + j.value("mind", "fuzzy") + "/" +
         std::to_string(j["seed"].get<std::uint64_t>())] = j;
  }
  if (whole < text.size()) std::filesystem::resize_file(path, whole);
  return done;
}

}  // namespace

int batch_command(const BatchArgs& args) {
  // Seeds: "A..B" inclusive, or one seed.
  std::uint64_t first = 1, last = 1;
  if (const auto dots = args.seeds.find(".."); dots != std::string::npos) {
    first = parse_count(args.seeds.substr(0, dots), "--seeds", kMaxSeed);
    last = parse_count(args.seeds.substr(dots + 2), "--seeds", kMaxSeed);
    if (last < first) throw InputError("edi", "--seeds", "found '" + args.seeds + "', expected A..B with A <= B");
  } else {
    first = last = parse_count(args.seeds, "--seeds", kMaxSeed);
  }
  if (last - first >= 1000000)
    throw InputError("edi", "--seeds", "found '" + args.seeds + "', expected at most a million seeds");
  std::uint64_t shard_i = 1, shard_n = 1;
  if (!args.shard.empty()) {
    const auto slash = args.shard.find('/');
    if (slash == std::string::npos)
      throw InputError("edi", "--shard", "found '" + args.shard + "', expected I/N such as 1/4");
    shard_i = parse_count(args.shard.substr(0, slash), "--shard", 1000000);
    shard_n = parse_count(args.shard.substr(slash + 1), "--shard", 1000000);
    if (shard_n == 0 || shard_i == 0 || shard_i > shard_n)
      throw InputError("edi", "--shard", "found '" + args.shard + "', expected I/N with 1 <= I <= N");
  }
  if (args.jobs < 1) throw InputError("edi", "--jobs", "found " + std::to_string(args.jobs) + ", expected at least 1");

  // Load every level first: bad input fails before any work is done.
  std::vector<engine::LoadedLevel> levels;
  for (const auto& f : args.levels)
    if (!engine::is_json_schema_file(f)) {
      levels.push_back(engine::load_level(f));
      if (args.as_drawn) levels.back().level = engine::as_drawn(levels.back().level);
    }
  if (levels.empty()) throw InputError("edi", "batch", "no level among the files given; expected at least one level");
  // Each --mind given (a comma list or the option repeated), resolved before any work.
  std::vector<std::string> minds;
  for (const auto& m : args.minds)
    for (std::size_t from = 0;;) {
      const std::size_t comma = std::min(m.find(',', from), m.size());
      const std::string name = m.substr(from, comma - from);
      if (std::find(minds.begin(), minds.end(), name) == minds.end()) minds.push_back(name);
      if (comma == m.size()) break;
      from = comma + 1;
    }
  if (minds.empty()) minds.push_back("fuzzy");
  std::vector<engine::BatchMind> batch_minds;
  for (const auto& m : minds) {
    const MindType type = mind_type(m);
    for (const auto& l : levels) engine::check_for_mind(l, type);
    batch_minds.push_back({m, type.build});
  }
  if (!args.out.empty()) {
    const auto parent = std::filesystem::path(args.out).parent_path();
    if (!parent.empty()) engine::ensure_directory(parent.string());
  }
  const bool out_stdout = args.out == "-";  // the lines streamed to standard output
  if (args.resume && (args.out.empty() || out_stdout))
    throw InputError("edi", "--resume", "found no --out file; expected --out FILE to resume");
  std::vector<std::string> level_hash;  // in the order of `levels`
  for (const auto& f : args.levels)
    if (!engine::is_json_schema_file(f))
      level_hash.push_back(hex64(fnv1a(args.as_drawn ? "as-drawn" : "", fnv1a(file_bytes(f)))));

  std::vector<std::uint64_t> seeds;
  for (std::uint64_t s = first; s <= last; ++s) seeds.push_back(s);
  const auto all_jobs = engine::batch_jobs(levels.size(), minds.size(), seeds);
  std::vector<engine::BatchJob> jobs;
  for (std::size_t k = 0; k < all_jobs.size(); ++k)
    if (k % shard_n == shard_i - 1) jobs.push_back(all_jobs[k]);
  // What --resume knows an episode by: the level's content, the mind and the seed.
  auto key_of = [](const std::string& hash, const std::string& mind, std::uint64_t seed) {
    return hash + "/" + mind + "/" + std::to_string(seed);
  };

  // Each episode's line: the episode.json document, and what --resume knows it by.
  auto line_of = [&](const engine::EpisodeResult& r, std::size_t level) {
    auto j = engine::to_json(r);
    j["batch"] = {{"level_hash", level_hash[level]}, {"build", build_id()}};
    return j;
  };
  // With --out, the lines already there (--resume) stand, and the rest are appended as the
  // episodes finish, in job order, each in one write and flushed: a batch killed at any
  // point leaves every line written before whole (a torn last line is cut off on resume).
  std::map<std::string, nlohmann::ordered_json> done_before;
  if (args.resume) done_before = read_done(args.out);
  std::vector<nlohmann::ordered_json> lines_of(jobs.size());
  std::vector<char> have(jobs.size(), 0);
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (const auto it = done_before.find(key_of(level_hash[jobs[i].level], minds[jobs[i].mind], jobs[i].seed));
        it != done_before.end()) {
      lines_of[i] = it->second;
      have[i] = 1;
    }
  int out_fd = out_stdout ? STDOUT_FILENO : -1;
  if (!args.out.empty() && !out_stdout) {
    struct stat st {};
    const bool regular = ::stat(args.out.c_str(), &st) != 0 || S_ISREG(st.st_mode);
    out_fd = ::open(args.out.c_str(), O_WRONLY | O_CREAT | O_APPEND | (args.resume || !regular ? 0 : O_TRUNC), 0644);
    if (out_fd < 0) throw InputError(args.out, "", std::string("cannot write: ") + std::strerror(errno));
  }
  engine::Batch batch;
  for (const auto& l : levels) batch.levels.push_back(&l.level);
  batch.minds = batch_minds;
  batch.threads = args.jobs;
  std::vector<std::size_t> todo;  // the jobs to run, in order
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (!have[i]) {
      todo.push_back(i);
      batch.jobs.push_back(jobs[i]);
    }
  std::size_t flushed = 0, done = 0;  // todo[0..flushed) are in the file
  const bool tty = ::isatty(STDERR_FILENO);
  batch.finished = [&](std::size_t t, engine::EpisodeResult&& r) {
    const std::size_t i = todo[t];
    lines_of[i] = line_of(r, jobs[i].level);
    have[i] = 1;
    for (; flushed < todo.size() && have[todo[flushed]]; ++flushed) {
      const std::string text = lines_of[todo[flushed]].dump() + "\n";
      if (out_fd >= 0 && ::write(out_fd, text.data(), text.size()) != static_cast<ssize_t>(text.size()))
        throw InputError(args.out, "", std::string("cannot write: ") + std::strerror(errno));
    }
    if (tty) std::fprintf(stderr, "\r%zu/%zu episodes", ++done, todo.size());
  };
  std::exception_ptr failure;
  try {
    engine::run_batch(batch);
  } catch (...) {
    failure = std::current_exception();
  }
  if (tty) std::fprintf(stderr, "\n");
  if (out_fd >= 0 && !out_stdout) ::close(out_fd);
  if (failure) std::rethrow_exception(failure);

  if (args.out.empty())
    for (const auto& j : lines_of) std::cout << j.dump() << "\n";
  // The table: pass rate per level (and mind, when more than one ran) and the failing seeds.
  std::ostream& table = args.out.empty() || out_stdout ? std::cerr : std::cout;
  std::map<std::string, std::pair<int, std::vector<std::uint64_t>>> by_row;
  std::vector<std::string> order;
  for (const auto& j : lines_of) {
    std::string row = j.value("level", "");
    if (minds.size() > 1) row += " [" + j.value("mind", "fuzzy") + "]";
    if (!by_row.count(row)) order.push_back(row);
    auto& e = by_row[row];
    if (j.value("passed", false))
      ++e.first;
    else
      e.second.push_back(j.value("seed", std::uint64_t{0}));
  }
  std::size_t width = 24;
  for (const auto& name : order) width = std::max(width, name.size());
  char head[160];
  std::snprintf(head, sizeof head, "%-*s %7s %9s  %s\n", static_cast<int>(width),
                minds.size() > 1 ? "level [mind]" : "level", "passed", "rate", "failing seeds");
  table << head;
  bool all = true;
  for (const auto& name : order) {
    const auto& [passed, failing] = by_row[name];
    const int total = passed + static_cast<int>(failing.size());
    std::string failing_seeds;
    for (std::size_t i = 0; i < failing.size(); ++i) failing_seeds += (i ? "," : "") + std::to_string(failing[i]);
    char row[512];
    std::snprintf(row, sizeof row, "%-*s %3d/%-3d %8.1f%%  %s\n", static_cast<int>(width), name.c_str(), passed, total,
                  100.0 * passed / total, failing_seeds.empty() ? "-" : failing_seeds.c_str());
    table << row;
    all = all && failing.empty();
  }
  return all ? 0 : 1;
}

}  // namespace edi::app

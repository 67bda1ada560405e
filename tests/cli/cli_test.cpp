// The `edi` command line, end to end: exit codes, one-line errors, --json, batch.
#include "edi/render/png.hpp"
#include "support/test_world.hpp"

#include <sys/stat.h>
#include <sys/wait.h>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <unistd.h>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Result {
  int code = -1;
  std::string out, err;
};

// A shell script run from the source directory, its standard error captured.
Result run_shell(const std::string& script) {
  const fs::path err = fs::temp_directory_path() / ("edi-cli-" + std::to_string(::getpid()) + ".err");
  const std::string cmd = std::string("cd '") + EDI_SOURCE_DIR + "' && { " + script + "; } 2>'" + err.string() + "'";
  Result r;
  FILE* p = ::popen(cmd.c_str(), "r");
  REQUIRE(p);
  char buf[4096];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
  const int status = ::pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  fs::remove(err);
  return r;
}

Result run_edi(const std::string& args, const std::string& env = "") {
  return run_shell(env + "'" + EDI_BINARY + "' " + args);
}

// A directory of this process's own under the temporary directory, empty.
fs::path fresh_dir(const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("edi-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

// `edi run LEVEL --quiet --record DIR`, behind a shell prefix (a signal, a limit).
Result record(const std::string& level, const fs::path& dir, const std::string& prefix) {
  return run_edi("run " + level + " --quiet --record '" + dir.string() + "'", prefix);
}
std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

nlohmann::json without_wall_time(nlohmann::json j) {
  j.erase("wall_time_s");
  return j;
}

}  // namespace

TEST_CASE("cli: edi check levels/*.json exits 0", "[cli]") {
  const Result r = run_edi("check levels/*.json");
  INFO(r.out << r.err);
  CHECK(r.code == 0);
}

TEST_CASE("cli: every bad level exits 2 with one line naming its pointer", "[cli][bad_levels]") {
  std::ifstream in(edi::test::source_path("tests/data/bad_levels/cases.tsv"));
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::string file = line.substr(0, line.find('\t'));
    const std::string rest = line.substr(line.find('\t') + 1);
    const std::string where = rest.substr(0, rest.find('\t'));
    const Result r = run_edi("run tests/data/bad_levels/" + file);
    INFO(file << ": " << r.err);
    CHECK(r.code == 2);
    CHECK(r.out.empty());
    CHECK(lines(r.err) == 1);
    CHECK_THAT(r.err, Catch::StartsWith("tests/data/bad_levels/" + file + ": " + (where.empty() ? "" : where + ": ")));
    ++n;
  }
  CHECK(n >= 50);
}

TEST_CASE("cli: every bad plan (a hand-written rule file) exits 2 with one line naming its line and column",
          "[cli][bad_plans]") {
  // Each plan of tests/data/bad_plans/ stands in for corridor_follow's own, in a copy of that
  // level written to a temporary directory.
  const fs::path dir = fresh_dir("bad-plans");
  fs::create_directories(dir);
  auto level = nlohmann::json::parse(std::ifstream(edi::test::source_path("levels/corridor_follow.json")));
  std::ifstream in(edi::test::source_path("tests/data/bad_plans/cases.tsv"));
  std::vector<std::string> listed;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::string file = line.substr(0, line.find('\t'));
    const std::string rest = line.substr(line.find('\t') + 1);
    const std::string where = rest.substr(0, rest.find('\t')), fragment = rest.substr(rest.find('\t') + 1);
    const std::string plan = edi::test::source_path("tests/data/bad_plans/" + file);
    level["task"]["plan"] = plan;
    const fs::path level_file = dir / (file + ".json");
    std::ofstream(level_file) << level.dump();
    const Result r = run_edi("run '" + level_file.string() + "'");
    INFO(file << ": " << r.err);
    CHECK(r.code == 2);
    CHECK(r.out.empty());
    CHECK(lines(r.err) == 1);
    CHECK_THAT(r.err, Catch::StartsWith(plan + ": " + where + ": "));
    CHECK_THAT(r.err, Catch::Contains(fragment));
    listed.push_back(file);
  }
  fs::remove_all(dir);
  CHECK(listed.size() >= 20);
  for (const auto& entry : fs::directory_iterator(edi::test::source_path("tests/data/bad_plans"))) {
    if (entry.path().extension() != ".plan") continue;
    INFO(entry.path().filename());
    CHECK(std::find(listed.begin(), listed.end(), entry.path().filename().string()) != listed.end());
  }
}

namespace {
// Every file a recording left is whole: frames that decode, nothing half-written.
void check_recording_whole(const fs::path& dir) {
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = entry.path().filename().string();
    INFO(entry.path());
    CHECK(name.find(".tmp") == std::string::npos);
    if (entry.path().extension() == ".png") {
      std::ifstream in(entry.path(), std::ios::binary);
      std::stringstream ss;
      ss << in.rdbuf();
      CHECK_NOTHROW(edi::render::decode_png(ss.str()));
    }
  }
}

}  // namespace

TEST_CASE("cli: Ctrl-C during a recording stops the run and leaves a whole recording", "[cli][recording]") {
  const fs::path dir = fresh_dir("cli-interrupted");
  // One SIGINT, once the recording is under way (its sixth frame is written). After a fixed
  // second instead, `timeout` raced the start: on a loaded machine with a sanitized build
  // the signal came before edi had set its handler, or twice (timeout signals its process
  // group as well as the command), and a second one kills at once, by design, before
  // episode.json is written.
  const std::string d = "'" + dir.string() + "'";
  const Result r = run_shell(std::string("'") + EDI_BINARY + "' run levels/coffee_run.json --quiet --record " + d +
                             " & p=$!; while kill -0 $p 2>/dev/null && [ ! -e " + d +
                             "/frames/frame_00005.png ]; do sleep 0.05; done; kill -INT $p 2>/dev/null; wait $p");
  INFO(r.err);
  CHECK(r.code == 130);
  CHECK(lines(r.err) == 1);
  CHECK_THAT(r.err, Catch::StartsWith("edi: interrupted at t = "));
  const auto doc = nlohmann::json::parse(std::ifstream(dir / "episode.json"));
  CHECK(doc["interrupted"] == true);
  CHECK(doc["passed"] == false);
  CHECK(doc["sim_time_s"].get<double>() < 900);
  CHECK(fs::exists(dir / "summary.png"));
  CHECK(fs::exists(dir / "frames" / "frame_00000.png"));
  check_recording_whole(dir);
  fs::remove_all(dir);
}

TEST_CASE("cli: a write that fails mid-recording (a full disk) is one clear line, exit 2, no half file",
          "[cli][recording]") {
  const fs::path dir = fresh_dir("cli-full");
  // A 16 kB file-size limit stands in for the full disk: frames are larger, so the first fails.
  const Result r = record("levels/room5.json", dir, "ulimit -f 16; ");
  INFO(r.err);
  CHECK(r.code == 2);
  CHECK(lines(r.err) == 1);
  CHECK_THAT(r.err, Catch::Contains("cannot write: File too large"));
  check_recording_whole(dir);
  fs::remove_all(dir);
}

TEST_CASE("cli: edi run --json prints a valid episode.json, the same for the same seed", "[cli][determinism]") {
  const Result a = run_edi("run levels/empty_room.json --json"), b = run_edi("run levels/empty_room.json --json");
  REQUIRE(a.code == 0);
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  CHECK(ja["level"] == "empty_room");
  CHECK(ja["passed"] == true);
  CHECK(without_wall_time(ja) == without_wall_time(jb));
  const Result c = run_edi("run levels/empty_room.json --json --seed 2");
  CHECK(without_wall_time(nlohmann::json::parse(c.out)) != without_wall_time(ja));
}

TEST_CASE("cli: --as-drawn runs coffee_run without its per-seed disturbances, in run and batch alike",
          "[cli][disturbances]") {
  // The same seed in another world: the episode's state hash differs once the smokers, the
  // cart and the map are elsewhere; batch and run agree on the world as drawn.
  const Result drawn = run_edi("run levels/coffee_run.json --seed 4 --as-drawn --json");
  const Result disturbed = run_edi("run levels/coffee_run.json --seed 4 --json");
  REQUIRE(drawn.code <= 1);
  REQUIRE(disturbed.code <= 1);
  const auto jd = nlohmann::json::parse(drawn.out), jx = nlohmann::json::parse(disturbed.out);
  CHECK(jd["metrics"]["state_hash"] != jx["metrics"]["state_hash"]);
  const Result batch = run_edi("batch levels/coffee_run.json --seeds 4 --as-drawn");
  REQUIRE(batch.code <= 1);
  const auto jb = nlohmann::json::parse(batch.out.substr(0, batch.out.find('\n')));
  CHECK(jb["metrics"]["state_hash"] == jd["metrics"]["state_hash"]);
}

TEST_CASE("cli: empty_room passes for seeds 1 to 3", "[cli][levels]") {
  for (int seed = 1; seed <= 3; ++seed) {
    const Result r = run_edi("run levels/empty_room.json --quiet --seed " + std::to_string(seed));
    INFO("seed " << seed << ": " << r.err);
    CHECK(r.code == 0);
  }
}

TEST_CASE("cli: a failed level exits 1 and says which checks failed", "[cli]") {
  // The coffee run within 30 s: no mind can fetch coffee that fast.
  const fs::path level = fs::temp_directory_path() / "edi-cli-short.json";
  auto j = nlohmann::json::parse(std::ifstream(edi::test::source_path("levels/coffee_run.json")));
  j["pass"]["time_limit_s"] = 30;
  std::ofstream(level) << j.dump();
  const Result r = run_edi("run " + level.string());
  CHECK(r.code == 1);
  CHECK_THAT(r.out, Catch::Contains("[FAIL] time_limit_s"));
  fs::remove(level);
}

TEST_CASE("cli: edi render writes a still, and refuses an unwritable path", "[cli][render]") {
  const fs::path out = fs::temp_directory_path() / "edi-still.png";
  fs::remove(out);
  const Result ok = run_edi("render levels/coffee_run.json -o " + out.string());
  CHECK(ok.code == 0);
  CHECK(fs::file_size(out) > 1000);
  const fs::path file = fs::temp_directory_path() / "edi-cli-a-file2";
  std::ofstream(file) << "x";
  const Result bad = run_edi("render levels/coffee_run.json -o " + (file / "still.png").string());
  CHECK(bad.code == 2);
  CHECK(lines(bad.err) == 1);
  fs::remove(file);
}

TEST_CASE("cli: --record writes episode.json and an unwritable directory exits 2", "[cli]") {
  const fs::path dir = fs::temp_directory_path() / "edi-cli-record";
  fs::remove_all(dir);
  const Result ok = run_edi("run levels/empty_room.json --quiet --record " + dir.string());
  CHECK(ok.code == 0);
  CHECK(fs::exists(dir / "episode.json"));
  CHECK(fs::exists(dir / "summary.png"));
  CHECK(fs::exists(dir / "frames" / "frame_00000.png"));
  CHECK(fs::exists(dir / "episode.html"));
  CHECK_NOTHROW(nlohmann::json::parse(std::ifstream(dir / "episode.json")));
  // Again, shorter and smaller, through the follow camera: the frames are the size asked
  // for, and none of the longer run's frames is left behind.
  const auto first_frames = std::distance(fs::directory_iterator(dir / "frames"), fs::directory_iterator());
  auto level = nlohmann::json::parse(std::ifstream(edi::test::source_path("levels/empty_room.json")));
  level["pass"]["time_limit_s"] = 3;
  const fs::path short_level = fs::temp_directory_path() / "edi-cli-record-short.json";
  std::ofstream(short_level) << level.dump();
  std::ofstream(dir / "frames" / "notes.txt") << "a user's file: not a frame";
  const Result again =
      run_edi("run " + short_level.string() + " --quiet --size 640x360 --view follow --record " + dir.string());
  CHECK(again.code == 1);                           // three seconds are too few to arrive
  CHECK(fs::exists(dir / "frames" / "notes.txt"));  // only frames are replaced
  fs::remove(dir / "frames" / "notes.txt");
  CHECK_FALSE(fs::exists(dir / ".frames-replaced"));  // the old frames, moved aside, are gone
  const auto frames = std::distance(fs::directory_iterator(dir / "frames"), fs::directory_iterator());
  CHECK(frames == 16);  // 0 to 3 s at 5 a second
  CHECK(frames < first_frames);
  std::ifstream png(dir / "frames" / "frame_00003.png", std::ios::binary);
  std::string head(24, '\0');
  png.read(head.data(), 24);
  auto be32 = [&](int at) {
    return (static_cast<unsigned char>(head[at]) << 24) | (static_cast<unsigned char>(head[at + 1]) << 16) |
           (static_cast<unsigned char>(head[at + 2]) << 8) | static_cast<unsigned char>(head[at + 3]);
  };
  CHECK(be32(16) == 640);  // IHDR's width and height
  CHECK(be32(20) == 360);
  fs::remove(short_level);
  fs::remove_all(dir);

  const fs::path file = fs::temp_directory_path() / "edi-cli-a-file";
  std::ofstream(file) << "x";
  const Result bad = run_edi("run levels/empty_room.json --record " + (file / "sub").string());
  CHECK(bad.code == 2);
  CHECK(lines(bad.err) == 1);
  CHECK_THAT(bad.err, Catch::Contains("cannot create output directory"));
  fs::remove(file);
}

TEST_CASE("cli: --video without ffmpeg says so and does not fail", "[cli][render]") {
  const fs::path dir = fs::temp_directory_path() / "edi-cli-video";
  fs::remove_all(dir);
  auto level = nlohmann::json::parse(std::ifstream(edi::test::source_path("levels/door_offset.json")));
  level["pass"]["time_limit_s"] = 2;
  level["task"]["plan"] = edi::test::source_path("levels/door_offset.plan");
  const fs::path file = fs::temp_directory_path() / "edi-cli-video.json";
  std::ofstream(file) << level.dump();
  const Result r =
      run_edi("run " + file.string() + " --record " + dir.string() + " --video --quiet", "PATH=/nonexistent ");
  CHECK(r.code == 1);  // two seconds are not enough to arrive: a failed level, not an error
  CHECK_THAT(r.err, Catch::Contains("ffmpeg not found; --video skipped"));
  CHECK(fs::exists(dir / "summary.png"));
  CHECK_FALSE(fs::exists(dir / "episode.mp4"));
  fs::remove_all(dir);
  fs::remove(file);
}

TEST_CASE("cli: --video writes an H.264 MP4 in yuv420p at the rate the frames were recorded", "[cli][render]") {
  if (std::system("command -v ffprobe > /dev/null 2>&1") != 0) FAIL("no ffprobe: make test installs Debian's ffmpeg");
  const fs::path dir = fs::temp_directory_path() / "edi-cli-mp4";
  fs::remove_all(dir);
  auto level = nlohmann::json::parse(std::ifstream(edi::test::source_path("levels/empty_room.json")));
  level["pass"]["time_limit_s"] = 4;
  const fs::path file = fs::temp_directory_path() / "edi-cli-mp4.json";
  std::ofstream(file) << level.dump();
  const Result r = run_edi("run " + file.string() + " --record " + dir.string() + " --video --fps 4 --quiet");
  CHECK(r.code == 1);
  REQUIRE(fs::exists(dir / "episode.mp4"));
  const Result probe = run_shell(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,pix_fmt,width,height,r_frame_rate,nb_read_frames -of csv=p=0 '" +
      (dir / "episode.mp4").string() + "'");
  CHECK(probe.code == 0);
  CHECK_THAT(probe.out, Catch::StartsWith("h264,1280,720,yuv420p,4/1,17"));  // 0 to 4 s at 4 a second
  fs::remove_all(dir);
  fs::remove(file);
}

TEST_CASE("cli: an unsupported GALLIUM_DRIVER is bad input, not a crash", "[cli][render]") {
  const fs::path dir = fs::temp_directory_path() / "edi-cli-gallium";
  const Result r = run_edi("render levels/empty_room.json -o " + (dir / "x.png").string(), "GALLIUM_DRIVER=zink ");
  CHECK(r.code == 2);
  CHECK(lines(r.err) == 1);
  CHECK_THAT(r.err, Catch::Contains("GALLIUM_DRIVER=zink is not supported"));
  CHECK_FALSE(fs::exists(dir / "x.png"));
}

TEST_CASE("cli: edi plan prints the planner's context rules, or no plan", "[cli][planner]") {
  const Result ok = run_edi("plan levels/coffee_run.json");
  CHECK(ok.code == 0);
  CHECK_THAT(ok.out, Catch::StartsWith("IF obstacle AND NOT waiting THEN KEEP-OFF\n"));
  CHECK_THAT(ok.out, Catch::Contains("THEN CROSS(Door-Office)"));
  // The map believes both ways into the cafeteria closed: no plan.
  auto level = nlohmann::json::parse(std::ifstream(edi::test::source_path("levels/coffee_run.json")));
  for (auto& d : level["doors"])
    if (d["id"] == "Door-Side" || d["id"] == "Door-Main") d["map"] = {{"state", "closed"}};
  const fs::path file = fs::temp_directory_path() / "edi-cli-noplan.json";
  std::ofstream(file) << level.dump();
  const Result none = run_edi("plan " + file.string());
  CHECK(none.code == 2);
  CHECK(lines(none.err) == 1);
  CHECK_THAT(none.err, Catch::Contains("no plan: 'Bar' cannot be reached"));
  fs::remove(file);
}

TEST_CASE("cli: bad arguments exit 2 with one line", "[cli]") {
  for (const char* args : {"", "frob", "run", "run levels/empty_room.json --seed abc",
                           "run levels/empty_room.json --fps 0", "batch levels/empty_room.json --seeds 5..1",
                           "batch levels/empty_room.json --seeds 1..2 --shard 3/2", "check /nonexistent.json"}) {
    const Result r = run_edi(args);
    INFO("edi " << args << " -> " << r.out << r.err);
    CHECK(r.code == 2);
    CHECK(lines(r.err + r.out) == 1);
  }
}

TEST_CASE("cli: batch prints one JSON line per episode and a pass-rate table and shards partition", "[cli][batch]") {
  const Result all = run_edi("batch levels/empty_room.json --seeds 1..4 --jobs 2");
  CHECK(all.code == 0);
  REQUIRE(lines(all.out) == 4);
  std::istringstream in(all.out);
  std::vector<int> seeds;
  for (std::string line; std::getline(in, line);) seeds.push_back(nlohmann::json::parse(line)["seed"].get<int>());
  CHECK(seeds == std::vector<int>{1, 2, 3, 4});
  CHECK_THAT(all.err, Catch::Contains("empty_room") && Catch::Contains("4/4"));

  const Result s1 = run_edi("batch levels/empty_room.json --seeds 1..4 --shard 1/2");
  const Result s2 = run_edi("batch levels/empty_room.json --seeds 1..4 --shard 2/2");
  CHECK(lines(s1.out) + lines(s2.out) == 4);
  CHECK(lines(s1.out) == 2);

  const fs::path out = fs::temp_directory_path() / "edi-batch.jsonl";
  const Result f = run_edi("batch levels/empty_room.json --seeds 1..2 --out " + out.string());
  CHECK(f.code == 0);
  CHECK(f.out.find("2/2") != std::string::npos);  // the table goes to stdout when lines go to a file
  std::ifstream lines_in(out);
  std::string first;
  std::getline(lines_in, first);
  CHECK(nlohmann::json::parse(first)["level"] == "empty_room");
  fs::remove(out);
}

TEST_CASE("cli: batch --mind runs each mind on every level and seed, one table row each", "[cli][batch][minds]") {
  const Result r = run_edi("batch levels/empty_room.json --seeds 1..2 --mind fuzzy,wander");
  REQUIRE(lines(r.out) == 4);
  std::istringstream in(r.out);
  std::vector<std::string> minds;
  for (std::string line; std::getline(in, line);) minds.push_back(nlohmann::json::parse(line)["mind"]);
  CHECK(minds == std::vector<std::string>{"fuzzy", "fuzzy", "wander", "wander"});
  CHECK_THAT(r.err, Catch::Contains("empty_room [fuzzy]") && Catch::Contains("empty_room [wander]"));
  // The reactive wanderer drives without a plan: its episode is not the fuzzy mind's.
  const Result one = run_edi("run levels/empty_room.json --mind wander --json --quiet");
  CHECK(nlohmann::json::parse(one.out)["metrics"]["mind"] == "reactive-wanderer");
}

TEST_CASE("cli: edi transform writes a level that runs from anywhere, its plan file found", "[cli][transform]") {
  const fs::path dir = fresh_dir("transform");
  const std::string out = (dir / "sub" / "cf.json").string();
  const Result t = run_edi("transform levels/corridor_follow.json --rotate 90 -o '" + out + "'");
  REQUIRE(t.code == 0);
  const Result r = run_edi("run '" + out + "' --json --quiet");
  CHECK(r.code <= 1);  // its hand-written plan (a file beside the input) was found: not 2
  CHECK(nlohmann::json::parse(r.out)["level"] == "corridor_follow_rot90");
  const Result piped = run_edi("transform levels/room5.json --mirror-y -o -");
  CHECK(piped.code == 0);
  CHECK(nlohmann::json::parse(piped.out)["name"] == "room5_mirror_y");
  fs::remove_all(dir);
}

TEST_CASE("cli: every bad command line exits 2 with one line, prints nothing and writes nothing", "[cli][bad_cli]") {
  // tests/data/bad_cli/cases.tsv: the arguments, then a fragment of the one-line error.
  // @OUT@ is an empty scratch directory that must stay empty.
  const fs::path out = fresh_dir("bad-cli");
  fs::create_directories(out);
  std::ifstream in(edi::test::source_path("tests/data/bad_cli/cases.tsv"));
  int cases = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::string args = line.substr(0, line.find('\t'));
    const std::string fragment = line.substr(line.find('\t') + 1);
    for (auto at = args.find("@OUT@"); at != std::string::npos; at = args.find("@OUT@"))
      args.replace(at, 5, out.string());
    const Result r = run_edi(args);
    INFO("edi " << args << "\n" << r.err);
    CHECK(r.code == 2);
    CHECK(r.out.empty());
    CHECK(lines(r.err) == 1);
    CHECK_THAT(r.err, Catch::Contains(fragment));
    CHECK(fs::is_empty(out));
    ++cases;
  }
  CHECK(cases >= 30);
  fs::remove_all(out);
}

TEST_CASE("cli: outputs onto -, /dev/stdout, a symlink and a FIFO are written through, never replaced",
          "[cli][output]") {
  // `-` and /dev/stdout: standard output, the link staying the system's.
  const Result png = run_edi("render levels/empty_room.json -o -");
  CHECK(png.code == 0);
  CHECK(png.out.rfind("\x89PNG\r\n\x1a\n", 0) == 0);
  const Result lines_out = run_edi("batch levels/empty_room.json --seeds 1..2 --out /dev/stdout");
  CHECK(lines_out.code == 0);
  // (The table follows the lines on standard output, as it does whenever --out is given.)
  const auto episodes = [](const std::string& text) {
    std::size_t n = 0;
    for (std::size_t at = text.find("{\"level\""); at != std::string::npos; at = text.find("{\"level\"", at + 1)) ++n;
    return n;
  };
  CHECK(episodes(lines_out.out) == 2);
  CHECK_THAT(lines_out.out, Catch::Contains("empty_room") && Catch::Contains("2/2"));
  CHECK(fs::is_symlink("/dev/stdout"));
  // `--out -`: the lines streamed to standard output, the table to standard error.
  const Result dash = run_edi("batch levels/empty_room.json --seeds 1..2 --out -");
  CHECK(dash.code == 0);
  CHECK(episodes(dash.out) == 2);
  CHECK(lines(dash.out) == 2);
  CHECK_FALSE(fs::exists(fs::path(EDI_SOURCE_DIR) / "-"));
  // A trace onto a symlink: the target gets the rows, the link stays.
  const fs::path dir = fresh_dir("links");
  fs::create_directories(dir);
  std::ofstream(dir / "real.csv") << "";
  fs::create_symlink("real.csv", dir / "link.csv");
  CHECK(run_edi("run levels/empty_room.json --quiet --trace '" + (dir / "link.csv").string() + "'").code == 0);
  CHECK(fs::is_symlink(dir / "link.csv"));
  std::ifstream real(dir / "real.csv");
  std::string header;
  std::getline(real, header);
  CHECK_THAT(header, Catch::StartsWith("t_s"));
  // A batch's lines into a FIFO with a reader.
  const fs::path fifo = dir / "lines";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  const Result via_fifo = run_edi("batch levels/empty_room.json --seeds 1..2 --out '" + fifo.string() + "' & cat '" +
                                  fifo.string() + "'; wait");
  CHECK(episodes(via_fifo.out) == 2);
  CHECK(fs::is_fifo(fifo));
  fs::remove_all(dir);
}

TEST_CASE("cli: a batch killed with SIGKILL keeps its lines, and --resume gives the episodes of an unbroken run",
          "[cli][batch]") {
  const fs::path dir = fresh_dir("resume");
  fs::create_directories(dir);
  const std::string whole = (dir / "whole.jsonl").string(), part = (dir / "part.jsonl").string();
  const std::string batch = "batch levels/empty_room.json levels/door_offset.json --seeds 1..6 --jobs 1 --out ";
  REQUIRE(run_edi(batch + "'" + whole + "'").code == 0);
  // Killed once its third line is down (each line is appended, whole, as its episode ends).
  const std::string killer = "(" + std::string("'") + EDI_BINARY + "' " + batch + "'" + part +
                             "' > /dev/null 2>&1 & p=$!; while [ $(cat '" + part +
                             "' 2>/dev/null | wc -l) -lt 3 ]; do sleep 0.05; done; kill -9 $p; wait $p); true; ";
  REQUIRE(run_edi("--version", killer).code == 0);
  std::ifstream in(part);
  std::vector<std::string> kept;
  for (std::string line; std::getline(in, line);) kept.push_back(line);
  in.close();
  REQUIRE(kept.size() >= 3);
  REQUIRE(kept.size() < 12);
  for (const auto& l : kept) CHECK_FALSE(nlohmann::json::parse(l, nullptr, false).is_discarded());
  // A torn last line, as a kill in mid-write leaves: ignored, and cut off.
  std::ofstream(part, std::ios::app) << "{\"level\": \"empty_ro";
  const Result resumed = run_edi(batch + "'" + part + "' --resume");
  CHECK(resumed.code == 0);
  CHECK_THAT(resumed.out, Catch::Contains("empty_room") && Catch::Contains("6/6"));
  // The same episodes, each once, as the run that was never interrupted.
  const auto episodes = [](const std::string& file) {
    std::map<std::string, std::string> by;
    std::ifstream f(file);
    for (std::string line; std::getline(f, line);) {
      const auto j = nlohmann::json::parse(line);
      const std::string key = j["level"].get<std::string>() + "/" + std::to_string(j["seed"].get<int>());
      CHECK(by.count(key) == 0);
      by[key] = j["metrics"]["state_hash"].get<std::string>();
    }
    return by;
  };
  const auto a = episodes(whole), b = episodes(part);
  CHECK(a.size() == 12);
  CHECK(a == b);
  // Resumed again with nothing left to run, it runs nothing and still prints the table.
  const Result again = run_edi(batch + "'" + part + "' --resume");
  CHECK(again.code == 0);
  CHECK(episodes(part).size() == 12);
  fs::remove_all(dir);
}

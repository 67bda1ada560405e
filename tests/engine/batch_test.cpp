// The one batch runner under `edi batch`, `edi.batch` and the suite.
#include "edi/engine/batch.hpp"
#include "edi/engine/level_loader.hpp"
#include "support/test_world.hpp"

#include <catch2/catch.hpp>

#include <set>
#include <stdexcept>

using namespace edi;
using namespace edi::engine;

namespace {

// A mind that fails at its first cycle.
class Fails final : public Mind {
public:
  Command step(const Perception&) override { throw MindError("the controller failed"); }
  [[nodiscard]] const MindView& view() const override { return view_; }
  [[nodiscard]] std::string name() const override { return "fails"; }

private:
  MindView view_;
};

}  // namespace

TEST_CASE("batch: every job runs once, results come back by job, and a failing episode stops the batch and is rethrown",
          "[engine][batch]") {
  Level level = load_level(test::source_path("levels/empty_room.json")).level;
  level.task.spec.duration_s = 2;  // a short wander
  level.task.spec.kind = TaskSpec::Kind::wander;
  const MindFactory still = [](const MindSetup&) { return std::make_unique<test::StillMind>(); };
  Batch batch;
  batch.levels = {&level};
  batch.minds = {{"still", still}, {"still-too", still}};
  batch.jobs = batch_jobs(1, 2, {4, 5, 6});
  REQUIRE(batch.jobs.size() == 6);
  CHECK(batch.jobs[1].mind == 0);
  CHECK(batch.jobs[1].seed == 5);
  CHECK(batch.jobs[3].mind == 1);
  CHECK(batch.jobs[3].seed == 4);
  batch.threads = 3;
  std::vector<EpisodeResult> results(batch.jobs.size());
  std::multiset<std::size_t> seen;
  batch.finished = [&](std::size_t i, EpisodeResult&& r) {
    seen.insert(i);
    results[i] = std::move(r);
  };
  run_batch(batch);
  CHECK(seen.size() == 6);
  for (std::size_t i = 0; i < 6; ++i) {
    CHECK(seen.count(i) == 1);
    CHECK(results[i].seed == batch.jobs[i].seed);
    CHECK(results[i].mind == batch.minds[batch.jobs[i].mind].name);
  }
  // A mind that fails: the batch stops and says why.
  batch.minds[1].build = [](const MindSetup&) { return std::make_unique<Fails>(); };
  batch.threads = 1;
  seen.clear();
  CHECK_THROWS_AS(run_batch(batch), MindError);
  CHECK(seen.size() == 3);  // the first mind's three episodes, then the failure; nothing after it
}

#include "edi/engine/batch.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

namespace edi::engine {

std::vector<BatchJob> batch_jobs(std::size_t levels, std::size_t minds, const std::vector<std::uint64_t>& seeds) {
  std::vector<BatchJob> jobs;
  jobs.reserve(levels * minds * seeds.size());
  for (std::size_t l = 0; l < levels; ++l)
    for (std::size_t m = 0; m < minds; ++m)
      for (const std::uint64_t s : seeds) jobs.push_back({l, m, s});
  return jobs;
}

void run_batch(const Batch& batch) {
  const auto& jobs = batch.jobs;
  std::atomic<std::size_t> next{0};
  std::mutex mutex;  // `finished` and the failure
  std::exception_ptr failure;
  auto fail = [&] {
    if (!failure) failure = std::current_exception();
    next = jobs.size();
  };
  auto stopped = [&] { return batch.stop && batch.stop(); };
  auto worker = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < jobs.size() && !stopped();) {
      const BatchJob& job = jobs[i];
      EpisodeOptions opt;
      opt.seed = job.seed;
      opt.mind_factory = batch.minds[job.mind].build;
      opt.mind_name = batch.minds[job.mind].name;
      opt.stop = batch.stop;
      EpisodeResult result;
      try {
        result = run_episode(*batch.levels[job.level], opt);
      } catch (...) {
        std::lock_guard lock(mutex);
        fail();
        return;
      }
      std::lock_guard lock(mutex);
      try {
        if (batch.finished) batch.finished(i, std::move(result));
      } catch (...) {
        fail();
        return;
      }
    }
  };
  const int threads = std::max(1, std::min<int>(batch.threads, static_cast<int>(jobs.size())));
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace edi::engine

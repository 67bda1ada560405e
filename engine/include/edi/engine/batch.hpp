#pragma once
// Many episodes at once: every level with every mind and seed, on a pool of threads. The one
// runner under `edi batch`, `edi.batch` and the suite (which runs `edi batch`): each caller
// keeps only what is its own (the app its --out file, --resume and table; the module its
// Ctrl-C and its list of documents). Pinned by "batch: every job runs once, results come
// back by job, and a failing episode stops the batch and is rethrown" (tests/engine/batch_test.cpp).

#include "edi/core/mind_registry.hpp"
#include "edi/engine/episode.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace edi::engine {

/// A mind of the batch: what episode.json and the tables call it, and how it is built.
struct BatchMind {
  std::string name;
  MindFactory build;
};

/// One episode: indices into the batch's levels and minds, and its seed.
struct BatchJob {
  std::size_t level = 0, mind = 0;
  std::uint64_t seed = 1;
};

/// Every level with every mind and every seed, in that order (level, then mind, then seed).
[[nodiscard]] std::vector<BatchJob> batch_jobs(std::size_t levels, std::size_t minds,
                                               const std::vector<std::uint64_t>& seeds);

struct Batch {
  std::vector<const Level*> levels;
  std::vector<BatchMind> minds;
  std::vector<BatchJob> jobs;
  int threads = 1;  ///< at most this many episodes at once (and no more than there are jobs)
  /// Asked by every episode at every step (Ctrl-C); may be empty. Jobs not yet started when
  /// it holds are not run.
  std::function<bool()> stop;
  /// Called as each job's episode ends (job index, its result), on the worker's thread but
  /// never two at once. It may throw: the batch then stops as for a failing episode.
  std::function<void(std::size_t, EpisodeResult&&)> finished;
};

/// Runs the batch's jobs, each once, `threads` at a time. The first exception (a mind that
/// failed, `finished` that threw) stops the batch: jobs not started are not run, and it is
/// rethrown once every thread has joined.
void run_batch(const Batch& batch);

}  // namespace edi::engine

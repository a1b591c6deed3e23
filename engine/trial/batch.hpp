#pragma once
// A batch of independent fitness trials: the unit of work that evolution, evaluation and
// tournaments hand to a runner. Where the trials run (threads here, MPI ranks in app/) is the
// runner's business; each trial's terrain seed is fixed in its task, so every runner gives the
// same results in the same order.
#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "biped2d/params.hpp"
#include "control/controller.hpp"
#include "trial/trial2d.hpp"

namespace walklab::trial {

struct TrialTask {
  int controller = 0;             ///< index into TrialBatch::controllers
  std::uint64_t terrain_seed = 0;
};

struct TrialBatch {
  std::vector<control::Controller> controllers;
  std::vector<TrialTask> tasks;
  TrialConfig config;
  double roughness = 1.0;
};

/// Called with (trials done, trials in all) as trials finish, from any thread.
using BatchProgress = std::function<void(int, int)>;

class BatchRunner {
 public:
  virtual ~BatchRunner() = default;
  /// results[k] is the trial of batch.tasks[k]. If `cancel` becomes true, returns early with the
  /// results incomplete (the caller discards them).
  virtual std::vector<TrialResult> run(const biped2d::Params& params, const TrialBatch& batch,
                                       const BatchProgress& progress = {},
                                       const std::atomic<bool>* cancel = nullptr) = 0;
};

/// Runs a batch on threads of this process (0 = all cores).
class ThreadBatchRunner : public BatchRunner {
 public:
  explicit ThreadBatchRunner(int threads = 0) : threads_(threads) {}
  std::vector<TrialResult> run(const biped2d::Params& params, const TrialBatch& batch,
                               const BatchProgress& progress = {},
                               const std::atomic<bool>* cancel = nullptr) override;

 private:
  int threads_;
};

/// Runs tasks [first, last) of a batch on `threads` threads; the building block of every runner.
std::vector<TrialResult> run_tasks(const biped2d::Params& params, const TrialBatch& batch, std::size_t first,
                                   std::size_t last, int threads, const BatchProgress& progress = {},
                                   const std::atomic<bool>* cancel = nullptr);

}  // namespace walklab::trial

#include "trial/batch.hpp"

#include "core/parallel.hpp"

namespace walklab::trial {

std::vector<TrialResult> run_tasks(const biped2d::Params& params, const TrialBatch& batch, std::size_t first,
                                   std::size_t last, int threads, const BatchProgress& progress,
                                   const std::atomic<bool>* cancel) {
  std::vector<TrialResult> results(last - first);
  std::atomic<int> done{0};
  parallel_for(static_cast<int>(last - first), threads, [&](int k) {
    const TrialTask& task = batch.tasks[first + static_cast<std::size_t>(k)];
    results[static_cast<std::size_t>(k)] =
        run_trial(params, batch.controllers[static_cast<std::size_t>(task.controller)], batch.config,
                  task.terrain_seed, batch.roughness);
    const int n = done.fetch_add(1) + 1;
    if (progress) progress(n, static_cast<int>(last - first));
  }, cancel);
  return results;
}

std::vector<TrialResult> ThreadBatchRunner::run(const biped2d::Params& params, const TrialBatch& batch,
                                                const BatchProgress& progress, const std::atomic<bool>* cancel) {
  return run_tasks(params, batch, 0, batch.tasks.size(), threads_, progress, cancel);
}

}  // namespace walklab::trial

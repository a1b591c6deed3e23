#include "trial/evaluate.hpp"

#include <cmath>

#include "core/parallel.hpp"
#include "core/random.hpp"

namespace walklab::trial {
namespace {

struct MeanStd {
  double mean = 0.0, std = 0.0;
};
template <class F>
MeanStd mean_std(const std::vector<TrialResult>& results, bool walked_only, F value) {
  double sum = 0.0, sum_sq = 0.0;
  int n = 0;
  for (const TrialResult& r : results) {
    if (walked_only && r.fell()) continue;
    const double v = value(r);
    sum += v;
    sum_sq += v * v;
    ++n;
  }
  if (n == 0) return {};
  const double mean = sum / n;
  return {mean, n > 1 ? std::sqrt(std::max(0.0, (sum_sq - n * mean * mean) / (n - 1))) : 0.0};
}

}  // namespace

EvaluationSummary summarise(const std::vector<TrialResult>& results) {
  EvaluationSummary s;
  s.trials = static_cast<int>(results.size());
  for (const TrialResult& r : results) {
    s.falls += r.fell();
    s.max_knee_hyperextension = std::max(s.max_knee_hyperextension, r.max_knee_hyperextension);
  }
  s.fall_percent = s.trials ? 100.0 * s.falls / s.trials : 0.0;
  const MeanStd distance = mean_std(results, false, [](const TrialResult& r) { return r.distance; });
  s.distance_mean = distance.mean;
  s.distance_std = distance.std;
  const MeanStd cmt = mean_std(results, true, [](const TrialResult& r) { return r.cmt; });
  s.cmt_mean = cmt.mean;
  s.cmt_std = cmt.std;
  s.speed_mean = mean_std(results, true, [](const TrialResult& r) { return r.speed; }).mean;
  s.step_length_mean = mean_std(results, true, [](const TrialResult& r) { return r.step_length; }).mean;
  s.double_stance_percent = mean_std(results, true, [](const TrialResult& r) { return r.double_stance_percent; }).mean;
  s.torque_cost_mean = mean_std(results, false, [](const TrialResult& r) { return r.torque_cost; }).mean;
  return s;
}

std::vector<TrialResult> evaluate(const biped2d::Params& params, const control::Controller& controller,
                                  const EvaluationSpec& spec, const std::function<void(int, int)>& progress,
                                  const std::atomic<bool>* cancel) {
  std::vector<TrialResult> results(static_cast<std::size_t>(spec.trials));
  std::atomic<int> done{0};
  parallel_for(spec.trials, spec.threads, [&](int i) {
    results[static_cast<std::size_t>(i)] =
        run_trial(params, controller, spec.config, derive_seed(spec.seed, static_cast<std::uint64_t>(i)), spec.roughness);
    const int finished = done.fetch_add(1) + 1;
    if (progress) progress(finished, spec.trials);
  }, cancel);
  return results;
}

}  // namespace walklab::trial

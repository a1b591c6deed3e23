#include "trial/evaluate.hpp"

#include <algorithm>
#include <cmath>

#include "core/random.hpp"

namespace walklab::trial {
namespace {

struct MeanStd {
  double mean = 0.0, std = 0.0;
};
struct MeanStdCount : MeanStd {
  int n = 0;
};
template <class Keep, class F>
MeanStdCount mean_std_where(const std::vector<TrialResult>& results, Keep keep, F value) {
  double sum = 0.0, sum_sq = 0.0;
  int n = 0;
  for (const TrialResult& r : results) {
    if (!keep(r)) continue;
    const double v = value(r);
    sum += v;
    sum_sq += v * v;
    ++n;
  }
  if (n == 0) return {};
  const double mean = sum / n;
  return {{mean, n > 1 ? std::sqrt(std::max(0.0, (sum_sq - n * mean * mean) / (n - 1))) : 0.0}, n};
}
template <class F>
MeanStd mean_std(const std::vector<TrialResult>& results, bool walked_only, F value) {
  return mean_std_where(results, [walked_only](const TrialResult& r) { return !walked_only || !r.fell(); }, value);
}

// The 25th, 50th and 75th percentiles, linearly interpolated between order statistics; zeros
// for no values.
std::array<double, 3> quartiles(std::vector<double> values) {
  std::array<double, 3> q{};
  if (values.empty()) return q;
  std::sort(values.begin(), values.end());
  for (int k = 0; k < 3; ++k) {
    const double position = 0.25 * (k + 1) * static_cast<double>(values.size() - 1);
    const auto below = static_cast<std::size_t>(position);
    const std::size_t above = std::min(below + 1, values.size() - 1);
    q[static_cast<std::size_t>(k)] = values[below] + (position - static_cast<double>(below)) * (values[above] - values[below]);
  }
  return q;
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
  std::vector<double> fall_distances;
  fall_distances.reserve(static_cast<std::size_t>(s.falls));
  for (const TrialResult& r : results) {
    s.trials_with_flight += r.longest_flight > 0.0;
    s.longest_flight = std::max(s.longest_flight, r.longest_flight);
    if (!r.fell()) continue;
    ++s.falls_by_reason[static_cast<std::size_t>(r.fall_reason)];
    s.falls_within_2m += r.distance < kStartDistance;
    fall_distances.push_back(r.distance);
  }
  s.fall_distance_quartiles = quartiles(fall_distances);
  const MeanStd distance = mean_std(results, false, [](const TrialResult& r) { return r.distance; });
  s.distance_mean = distance.mean;
  s.distance_std = distance.std;
  const auto walked_forward = [](const TrialResult& r) { return !r.fell() && r.distance >= kMinCostOfTransportDistance; };
  const MeanStdCount cmt = mean_std_where(results, walked_forward, [](const TrialResult& r) { return r.cmt; });
  s.cmt_mean = cmt.mean;
  s.cmt_std = cmt.std;
  s.cmt_trials = cmt.n;
  const MeanStdCount cmt_all = mean_std_where(
      results, [](const TrialResult& r) { return r.distance >= kStartDistance; }, [](const TrialResult& r) { return r.cmt; });
  s.cmt_all_mean = cmt_all.mean;
  s.cmt_all_std = cmt_all.std;
  s.cmt_all_trials = cmt_all.n;
  s.cmt_pooled_mean = mean_std_where(results, walked_forward, [](const TrialResult& r) { return r.cmt_pooled; }).mean;
  s.speed_mean = mean_std(results, true, [](const TrialResult& r) { return r.speed; }).mean;
  s.step_length_mean = mean_std(results, true, [](const TrialResult& r) { return r.step_length; }).mean;
  s.double_stance_percent = mean_std(results, true, [](const TrialResult& r) { return r.double_stance_percent; }).mean;
  s.torque_cost_mean = mean_std(results, false, [](const TrialResult& r) { return r.torque_cost; }).mean;
  // Over the same trials as cmt_mean, so that work_per_metre.positive / (m g) is cmt_mean.
  for (const TrialResult& r : results)
    if (walked_forward(r)) s.work_per_metre += where_work_went(r) * (1.0 / r.distance);
  if (s.cmt_trials > 0) s.work_per_metre = s.work_per_metre * (1.0 / s.cmt_trials);
  return s;
}

TrialBatch evaluation_batch(const control::Controller& controller, const EvaluationSpec& spec) {
  TrialBatch batch;
  batch.controllers = {controller};
  batch.config = spec.config;
  batch.roughness = spec.roughness;
  batch.tasks.reserve(static_cast<std::size_t>(spec.trials));
  for (int i = 0; i < spec.trials; ++i) batch.tasks.push_back({0, derive_seed(spec.seed, static_cast<std::uint64_t>(i))});
  return batch;
}

std::vector<TrialResult> evaluate(const biped2d::Params& params, const control::Controller& controller,
                                  const EvaluationSpec& spec, const std::function<void(int, int)>& progress,
                                  const std::atomic<bool>* cancel, BatchRunner* runner) {
  ThreadBatchRunner threads(spec.threads);
  return (runner ? *runner : threads).run(params, evaluation_batch(controller, spec), progress, cancel);
}

}  // namespace walklab::trial

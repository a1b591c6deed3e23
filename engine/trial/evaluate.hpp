#pragma once
// Many trials of one controller on new terrains, and the paper's summary metrics (§3.3, §3.4).
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "trial/batch.hpp"
#include "trial/trial2d.hpp"

namespace walklab::trial {

struct EvaluationSpec {
  int trials = 100;
  std::uint64_t seed = 1;   ///< trial i walks terrain derive_seed(seed, i)
  double roughness = 1.0;
  int threads = 0;          ///< 0 = all cores
  TrialConfig config;
};

/// [m] The hip travel that tells a fall in the gait initiation (paper §2.6) from one while walking.
inline constexpr double kStartDistance = 2.0;

/// Summary over trials (SPEC §7). Gait metrics (speed, step length, double stance, Cmt) are
/// averaged over the trials that did not fall, as the paper's Table 5 uses successful trials.
struct EvaluationSummary {
  int trials = 0;
  int falls = 0;
  /// The trials the gait metrics average over; with none they are 0, which means "no value".
  int walked() const { return trials - falls; }
  double fall_percent = 0.0;
  double distance_mean = 0.0;
  double distance_std = 0.0;
  /// Cmt over the trials that did not fall and got forward (a trial that ends where it began, a
  /// time cap of milliseconds say, has no cost per distance); cmt_trials counts them, and with
  /// none the mean and sd are 0, which means "no value".
  double cmt_mean = 0.0;
  double cmt_std = 0.0;
  int cmt_trials = 0;
  /// Cmt over every trial, fallen or not, that got past the start (kStartDistance of hip
  /// travel): the paper's Table 4 averages "the Cmt values computed over the 1000 runs" (§3.3),
  /// falls included, where its Table 5 uses successful trials. A trial that ends within its
  /// first steps has no cost per distance worth the name (a few joules over centimetres), so it
  /// is left out [A], whether it fell or not (a time cap that short, a walker standing still);
  /// cmt_all_trials says how many counted, and with none the mean and sd are 0.
  double cmt_all_mean = 0.0;
  double cmt_all_std = 0.0;
  int cmt_all_trials = 0;
  /// TrialResult::cmt_pooled over the same trials as cmt_mean: Cmt were the motors' powers
  /// summed before the negative part is dropped (a diagnostic of W⁺'s definition, not the paper's).
  double cmt_pooled_mean = 0.0;
  double speed_mean = 0.0;
  double step_length_mean = 0.0;
  double double_stance_percent = 0.0;
  double torque_cost_mean = 0.0;
  /// Where the positive work went (where_work_went) per metre walked [J/m], averaged over the
  /// trials that did not fall; its ground shares need TrialConfig::measure_contact_work (else 0,
  /// and the rest holds them).
  WorkDestination work_per_metre;
  double max_knee_hyperextension = 0.0;  ///< [rad] the largest over all trials
  /// How and where the falls happened, to tell a walker that fails in its first steps (within
  /// 2 m of hip travel: the 2D gait initiation, paper §2.6) from one that walks and is tripped.
  std::array<int, kFallReasons> falls_by_reason{};  ///< indexed by FallReason
  int falls_within_2m = 0;                          ///< fell before kStartDistance of hip travel
  std::array<double, 3> fall_distance_quartiles{};  ///< [m] 25th, 50th, 75th percentile of the falls' distance
  /// Trials with any flight phase, fatal or not: with the paper's rule the flight falls; with
  /// TrialConfig::flight_tolerance the excess over them counts the walkers that hopped and landed.
  int trials_with_flight = 0;
  /// [s] over all trials; under the paper's rule a flight's first step ends the trial, so this
  /// is one integration step whenever a trial flew.
  double longest_flight = 0.0;
};

EvaluationSummary summarise(const std::vector<TrialResult>& results);

/// The batch of spec.trials trials of one controller: trial i walks terrain derive_seed(seed, i).
TrialBatch evaluation_batch(const control::Controller& controller, const EvaluationSpec& spec);

/// Runs spec.trials trials in parallel; `progress(done, total)` is called from worker threads.
/// With a runner, the trials run wherever it puts them (spec.threads is then the runner's).
std::vector<TrialResult> evaluate(const biped2d::Params& params, const control::Controller& controller,
                                  const EvaluationSpec& spec,
                                  const std::function<void(int, int)>& progress = {},
                                  const std::atomic<bool>* cancel = nullptr, BatchRunner* runner = nullptr);

}  // namespace walklab::trial

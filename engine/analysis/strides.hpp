#pragma once
// Strides of the walkers for kinematic plots (paper §3.4, Figures 6 and 8; the 3D walker's in
// strides3d.hpp).
//
// A stride runs from one heel strike (a foot that was in the air touches down) to the next heel
// strike of the other foot, the trial's step. Within a stride the stance leg is the leg that
// struck at its start, for the whole stride [A]: the controller's own stance assignment switches
// at the end of double support instead, which would make stance-relative angles jump early in
// every stride. Touchdowns of the stride's own stance foot (a bounce) do not end it.
#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <string_view>
#include <vector>

#include "biped2d/params.hpp"
#include "control/controller.hpp"
#include "trial/trial2d.hpp"

namespace walklab::analysis {

/// The seven angles of Figure 6, the controller's angle inputs: upper-body lean, stance thigh,
/// inter-leg, stance and swing knee, stance and swing ankle [rad].
inline constexpr int kKinematicVariables = 7;
inline constexpr std::array<std::string_view, kKinematicVariables> kKinematicNames = {
    "upper-body angle", "stance thigh angle", "inter-leg angle",  "stance knee angle",
    "swing knee angle", "stance ankle angle", "swing ankle angle"};

/// Figure 8's angles of the 3D walker [rad]: the torso's pitch and roll, the shared hip
/// adduction, and stance and swing hip, knee and ankle pitch (strides3d.hpp).
inline constexpr int kKinematicVariables3d = 9;
inline constexpr std::array<std::string_view, kKinematicVariables3d> kKinematicNames3d = {
    "torso pitch",      "torso roll",        "hip adduction",      "stance hip angle", "swing hip angle",
    "stance knee angle", "swing knee angle", "stance ankle pitch", "swing ankle pitch"};

/// A stride sample's angles: the 2D walker's first kKinematicVariables, or the 3D walker's.
using KinematicValues = std::array<double, kKinematicVariables3d>;

struct Stride {
  double start_time = 0.0;              ///< [s] heel strike that began it
  double duration = 0.0;                ///< [s] to the next heel strike
  int stance_leg = 0;                   ///< the leg that struck at the start
  std::vector<double> phase;            ///< sample phases in [0, 1], increasing, 0 and 1 included
  std::vector<KinematicValues> values;  ///< at each phase

  /// A variable at a phase in [0, 1], linear between samples.
  double at(int variable, double phase) const;
};

/// Watches a trial step by step and cuts its motion into strides. Not thread-safe; one per trial.
class StrideRecorder {
 public:
  /// Samples the angles every `sample_interval` [s] (and at each heel strike).
  explicit StrideRecorder(double sample_interval = 0.005) : interval_(sample_interval) {}
  /// Call after every trial step (and once before the first).
  void observe(const trial::Trial2D& trial);
  /// The same for any walker: the time [s], whether each foot touches, and the stride's angles
  /// given its stance leg.
  void observe(double time, const std::array<bool, 2>& touching,
               const std::function<KinematicValues(int stance_leg)>& read);
  /// The completed strides so far, in time order; an unfinished stride is not included.
  const std::vector<Stride>& strides() const { return strides_; }
  std::vector<Stride> take_strides() { return std::move(strides_); }

 private:
  void sample(double time, const KinematicValues& values);

  double interval_;
  std::array<bool, 2> was_touching_{true, true};
  bool primed_ = false;
  bool open_ = false;
  double next_sample_ = 0.0;
  Stride current_;
  std::vector<double> times_;  ///< sample times of the open stride
  std::vector<Stride> strides_;
};

struct StrideCollectionOptions {
  int min_strides = 1000;  ///< stop once at least this many are collected (Figure 6: thousands)
  int max_trials = 5000;   ///< and never run more trials than this
  std::uint64_t first_seed = 1;  ///< terrain seeds first_seed, first_seed + 1, ...
  double roughness = 1.0;
  bool include_falls = false;      ///< the paper uses trials without falls only
  int skip_first = 1;              ///< strides dropped at each trial's start (gait initiation)
  double min_duration = 0.2;       ///< [s] strides shorter or longer are stumbles, dropped
  double max_duration = 2.0;       ///< [s]
  double sample_interval = 0.005;  ///< [s]
  int threads = 0;                 ///< 0 = all cores; the result does not depend on it
  /// Called after each batch with the strides and trials so far (for a progress bar), or empty.
  std::function<void(int strides, int trials)> progress;
};

struct StrideCollection {
  std::vector<Stride> strides;
  int trials = 0;       ///< run
  int fell = 0;         ///< of which fell
  int used_trials = 0;  ///< whose strides were kept
};

/// Runs trials of `controller` on new terrains (the paper's generator) until enough strides are
/// collected. Trials run in fixed-size batches whose results are kept in seed order, so the
/// strides are the same on any number of threads.
StrideCollection collect_strides(const biped2d::Params& params,
                                 const control::Controller& controller,
                                 const trial::TrialConfig& config,
                                 const StrideCollectionOptions& options);

/// One trial on the terrain of a seed: its strides and whether it fell.
struct TrialStrides {
  std::vector<Stride> strides;
  bool fell = false;
};
/// The collection loop for any walker: `run_trial(terrain_seed)` walks one trial (called from
/// several threads at once); the batches, their order and the stride filters are
/// collect_strides'.
StrideCollection collect_strides_with(const StrideCollectionOptions& options,
                                      const std::function<TrialStrides(std::uint64_t terrain_seed)>& run_trial);

}  // namespace walklab::analysis

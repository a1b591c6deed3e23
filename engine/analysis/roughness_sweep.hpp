#pragma once
// How a walker's falls and cost change with the terrain's roughness: the same many-terrain
// evaluation (paper §3.3) repeated at each roughness. WalkLab's diagnostic, not a figure of the
// paper: it shows where a gait evolved on gentle terrain stops coping (the roughness schedule of
// §3.5.2, and `evolve --roughness-max-falls`), and what the terrain costs a walker that copes.
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "trial/evaluate.hpp"

namespace walklab::analysis {

struct RoughnessPoint {
  double roughness = 0.0;
  trial::EvaluationSummary summary;
};

/// One controller's evaluations along the roughness values, in the order given.
struct RoughnessCurve {
  std::string name;  ///< the legend's label
  std::vector<RoughnessPoint> points;
};

/// Evaluates `controller` with `spec` at every roughness in `roughness` (spec.roughness is
/// ignored). Every roughness walks the same terrain seeds, and a terrain's roughness scales its
/// random walk's steps (SPEC §2.1), so trial i meets the same profile, flatter or steeper, at
/// every point of the curve: the curve's wiggles are the walker's, not the draw's (common
/// random numbers). `progress(done, total)` counts trials over the whole sweep; `on_point` has
/// each roughness's point as soon as it is done (the desktop draws the curve as it grows). If
/// `cancel` becomes true the sweep stops and returns the points done so far, without the one it
/// was walking.
RoughnessCurve sweep_roughness(const biped2d::Params& params, const control::Controller& controller,
                               const std::vector<double>& roughness, trial::EvaluationSpec spec,
                               const std::function<void(int, int)>& progress = {},
                               trial::BatchRunner* runner = nullptr,
                               const std::atomic<bool>* cancel = nullptr,
                               const std::function<void(const RoughnessPoint&)>& on_point = {});

/// The curves as CSV: one row per walker and roughness (label, roughness, trials, falls,
/// fall_percent, then over the trials that did not fall cmt_mean, cmt_std, speed_mean,
/// step_length_mean, double_stance_percent, then cmt_all_trials, cmt_all_mean, distance_mean).
/// A mean over no trial is an empty cell, not 0.
std::string roughness_csv(const std::vector<RoughnessCurve>& curves);

}  // namespace walklab::analysis

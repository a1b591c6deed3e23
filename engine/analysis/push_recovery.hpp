#pragma once
// How hard a push a 2D walker recovers from: WalkLab's robustness measure, not the paper's (the
// paper measures robustness as falls on rough terrain, §3.3). On each of many terrains the
// walker walks to a chosen touchdown; a chosen time later a force (horizontal unless asked
// otherwise) acts on its upper body's centre of mass or its hip for a chosen time; the walker
// has recovered if it then takes a number of steps without falling. Terrain by terrain, the
// force rises in steps until the walker fails, then bisection closes in: the largest push below
// which it recovered from every push tried. Walkers (a FIL against the SIL pruned from it, one
// before and after a hand edit) so compare on the same pushes at the same gait phase on the
// same terrains. No budget and no time cap end a test: the measure is recovery, not economy.
#include <atomic>
#include <cstdint>
#include <functional>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "biped2d/params.hpp"
#include "control/controller.hpp"
#include "trial/trial2d.hpp"

namespace walklab::analysis {

struct PushRecoverySpec {
  int trials = 20;          ///< terrains; trial i walks terrain derive_seed(seed, i), as evaluate
  std::uint64_t seed = 1;
  double roughness = 1.0;
  int threads = 0;          ///< 0 = all cores; the result is the same whatever the count
  /// The trial's rules (falls, flights); its budget and time cap are set aside (see above).
  trial::TrialConfig config;
  double direction = 0.0;   ///< [rad] of the force: 0 pushes forward, π backward, π/2 up
  bool at_hip = false;      ///< at the hip rather than the upper body's centre of mass
  int after_touchdowns = 6; ///< the push follows this touchdown, counted from the start (the walk settled)
  double delay = 0.1;       ///< [s] after that touchdown: the gait phase pushed (within the step)
  double duration = 0.1;    ///< [s] the push acts
  int recovery_steps = 8;   ///< touchdowns after the push's end, without a fall, that count as recovered
  double recovery_time = 15.0;  ///< [s] after the push's end: a walker that has not taken them by then has not recovered
  double reach_time = 60.0;     ///< [s] a walk that has not reached the push by then does not reach it
  double max_force = 3000.0;    ///< [N] the top; a walker that recovers from every force to it is censored there
  double force_step = 50.0;     ///< [N] the rise between forces tried before the first failure
  double tolerance = 5.0;       ///< [N] the bisection then stops within this
};

/// One terrain's test.
struct PushRecoveryTrial {
  std::uint64_t terrain_seed = 0;
  /// The walker reached the push: it took after_touchdowns touchdowns without falling, within
  /// reach_time. A trial that did not reach it has no largest force.
  bool reached = false;
  /// It reached the push but did not take the recovery steps even unpushed (a fall or a stall
  /// of its own): no largest force either.
  bool fails_unpushed = false;
  double largest_force = 0.0;  ///< [N] below it, every push tried was recovered from
  bool censored = false;       ///< it recovered from every force up to max_force: the largest is at least that
  /// [s] the push's start, in trial time.
  double push_time = 0.0;
};

struct PushRecoveryResult {
  std::vector<PushRecoveryTrial> trials;
  int reached = 0;
  int fails_unpushed = 0;  ///< of those reached
  int censored = 0;
  int measured() const { return reached - fails_unpushed; }
  /// Over the trials measured (reached, and recovering unpushed) [N]: the 25th, 50th and 75th
  /// percentile of the largest force; 0 with none.
  double force_quartiles[3] = {0.0, 0.0, 0.0};
  double impulse_median = 0.0;  ///< [N s] the median force times the push's duration
};

/// "the 6th": English ordinals for touchdowns.
std::string ordinal(int n);

/// The pieces the 2D and 3D measures (push_recovery3d.hpp) share.
namespace push_search {

/// [s] A touchdown as the trials count a strike: a foot landing after this long in the air, so
/// that a heel's bounce is none (the desktop's pushes "at touchdown" count them the same way).
inline constexpr double kMinSwing = 0.05;

/// Counts touchdowns of a walker's state or sensors (`foot_touching(leg)` for legs 0 and 1,
/// `time` [s]).
template <class Sensed>
class TouchdownCounter {
 public:
  explicit TouchdownCounter(const Sensed& s) {
    for (int leg = 0; leg < 2; ++leg) down_[leg] = s.foot_touching(leg);
  }
  /// After a step: whether a foot touched down in it.
  bool observe(const Sensed& s) {
    bool landed = false;
    for (int leg = 0; leg < 2; ++leg) {
      const bool down = s.foot_touching(leg);
      if (!down && down_[leg]) lift_off_[leg] = s.time;
      if (down && !down_[leg] && s.time - lift_off_[leg] >= kMinSwing) landed = true;
      down_[leg] = down;
    }
    return landed;
  }

 private:
  bool down_[2] = {false, false};
  double lift_off_[2] = {-1e9, -1e9};  // a foot in the air at the start has swung long enough
};

/// The trial's rules without its budget and time cap: only a fall (or a flight, as the rules
/// say) ends a test, and the test's own times (reach_time, recovery_time) bound it.
trial::TrialConfig without_budget_or_cap(trial::TrialConfig config);

/// Thrown by a terrain's test once the search is cancelled (between its pushes, and every few
/// hundred steps of a walk): that terrain is left unmeasured (not reached) rather than answered
/// from the pushes tried so far.
struct Cancelled {};
/// Throws Cancelled if `cancel` is set (a test calls it before each push it tries, and the walks
/// below every kCancelCheckSteps steps, so that a cancel waits for neither a terrain's whole
/// search nor one walk).
inline void stop_if_cancelled(const std::atomic<bool>* cancel) {
  if (cancel && cancel->load(std::memory_order_relaxed)) throw Cancelled{};
}

inline constexpr int kCancelCheckSteps = 500;

/// Walks `trial` to a push's start: `after_touchdowns` touchdowns, then `delay` [s]. False if it
/// falls first or has not got there by `reach_time` [s]. `sensed(trial)` is what the counter
/// reads (the 2D state, the 3D sensors), with `time` [s].
template <class Trial, class Sensed, class Sense>
bool walk_to_push(Trial& trial, TouchdownCounter<Sensed>& touchdowns, int after_touchdowns, double delay,
                  double reach_time, double h, Sense sensed, const std::atomic<bool>* cancel = nullptr) {
  long steps = 0;
  for (int landed = 0; landed < after_touchdowns && !trial.finished();) {
    if (sensed(trial).time >= reach_time) return false;
    if (++steps % kCancelCheckSteps == 0) stop_if_cancelled(cancel);
    trial.step();
    if (touchdowns.observe(sensed(trial))) ++landed;
  }
  const double start = sensed(trial).time + delay;
  while (!trial.finished() && sensed(trial).time < start - 0.5 * h) {
    trial.step();
    touchdowns.observe(sensed(trial));
  }
  return !trial.finished();
}

/// After the push: whether the walker takes `steps` touchdowns without a fall within `time` [s]
/// (nothing but a fall ends the trial).
template <class Trial, class Sensed, class Sense>
bool takes_steps(Trial& trial, TouchdownCounter<Sensed>& touchdowns, int steps, double time, Sense sensed,
                 const std::atomic<bool>* cancel = nullptr) {
  const double give_up = sensed(trial).time + time;
  int taken = 0;
  for (long k = 1; !trial.finished() && taken < steps && sensed(trial).time < give_up; ++k) {
    if (k % kCancelCheckSteps == 0) stop_if_cancelled(cancel);
    trial.step();
    if (touchdowns.observe(sensed(trial))) ++taken;
  }
  return !trial.finished() && taken >= steps;
}

/// describe()'s sentence for either spec (their fields of the same names), with the terrain
/// ("roughness 1.00") and the point pushed ("the hip") in words.
template <class Spec>
std::string describe_search(const Spec& spec, const std::string& terrain, const std::string& where) {
  std::ostringstream text;
  text << std::fixed << spec.trials << (spec.trials == 1 ? " terrain" : " terrains") << " (seed " << spec.seed << ", "
       << terrain << "), a push of " << std::setprecision(3) << spec.duration << " s on " << where << " " << spec.delay
       << " s after the " << ordinal(spec.after_touchdowns) << " touchdown; the largest it recovers from ("
       << spec.recovery_steps << " steps without a fall within " << std::setprecision(0) << spec.recovery_time << " s)";
  return text.str();
}

/// One terrain's search, given whether the walker recovers from a push of a force [N]: none if
/// it fails even unpushed; else up in `force_step` steps to the first failure, then bisection
/// within that step to `tolerance`. Below the answer every force tried was recovered from
/// (recovery need not be monotone in the force; a bisection over the whole range could land on
/// any of several boundaries). Fills `out`'s fails_unpushed, largest_force and censored.
void search(const std::function<bool(double)>& recovers_from, double max_force, double force_step,
            double tolerance, PushRecoveryTrial& out);

/// The counts and quartiles of `result.trials`, for pushes of `duration` [s].
void summarise(PushRecoveryResult& result, double duration);

/// `trials` terrains on `threads`: `test(out)` fills terrain `i`'s trial (its terrain_seed,
/// derive_seed(seed, i), set), then the summary. `progress` and `cancel` as push_recovery's; a
/// terrain whose test throws Cancelled is not reached and not counted done.
PushRecoveryResult over_terrains(int trials, std::uint64_t seed, int threads, double duration,
                                 const std::function<void(PushRecoveryTrial&)>& test,
                                 const std::function<void(int, int)>& progress, const std::atomic<bool>* cancel);

}  // namespace push_search

/// What the search asks, in words: "20 terrains (seed 1, roughness 1.00), a push of 0.100 s on
/// the hip 0.100 s after the 6th touchdown; the largest it recovers from (8 steps without a fall
/// within 15 s)". Not the direction (a search often tries several) nor the trial's rules.
std::string describe(const PushRecoverySpec& spec);

/// Whether the walker recovers from a push of `force` [N] on `terrain` under `spec` (the
/// building block of the bisection, exposed for tests and one-off questions).
struct PushOutcome {
  bool reached = false;
  bool recovered = false;
  double push_time = 0.0;            ///< [s] the push's start
  biped2d::Vec2 com_velocity_change = biped2d::Vec2::Zero();  ///< [m/s] of the whole walker, over the push
  double body_rate_change = 0.0;  ///< [rad/s] of the upper body's angle (counter-clockwise), over the push
};
PushOutcome try_push(const biped2d::Params& params, const terrain::Terrain2D& terrain,
                     const control::Controller& controller, const PushRecoverySpec& spec, double force);

/// The largest push recovered from on each of spec.trials terrains. `progress(done, total)`
/// counts terrains, from worker threads; `cancel` stops handing out terrains (the result is then
/// incomplete, its trials not reached).
PushRecoveryResult push_recovery(const biped2d::Params& params, const control::Controller& controller,
                                 const PushRecoverySpec& spec,
                                 const std::function<void(int, int)>& progress = {},
                                 const std::atomic<bool>* cancel = nullptr);

}  // namespace walklab::analysis

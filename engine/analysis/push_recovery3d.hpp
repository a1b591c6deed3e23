#pragma once
// How hard a push the 3D walker recovers from: analysis/push_recovery.hpp's measure on the
// nine-link walker, whose interesting pushes are sideways (the hip adduction keeps it from
// toppling over by the width of its next step, paper §2.5.3). The force is horizontal, on the
// torso's centre of mass (where the desktop's 3D pushes act), at an angle in the ground plane.
// ODE's world cannot be copied, so every force tried walks from the start again to the same
// moment on the same terrain; the walk there is the same each time (a 3D trial is
// deterministic). WalkLab's measure, not the paper's.
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "analysis/push_recovery.hpp"
#include "biped3d/params.hpp"
#include "control/controller.hpp"
#include "trial/trial3d.hpp"

namespace walklab::analysis {

struct PushRecoverySpec3D {
  int trials = 20;          ///< terrains; trial i walks terrain derive_seed(seed, i), as evaluate
  std::uint64_t seed = 1;
  double roughness = 0.002; ///< r of Appendix A (0.002: the paper's slightly rough terrain)
  int threads = 0;          ///< 0 = all cores; the result is the same whatever the count
  /// The trial's rules; its budget and time cap are set aside (no budget or cap ends a test).
  trial::TrialConfig config = trial::default_trial_config_3d();
  /// [rad] of the horizontal force, from the walking direction (+x) towards the walker's left
  /// (+y): 0 pushes forward, π/2 to the left, -π/2 to the right, π backward.
  double direction = 0.0;
  int after_touchdowns = 6;     ///< the push follows this touchdown, counted from the start
  double delay = 0.1;           ///< [s] after that touchdown
  double duration = 0.1;        ///< [s] the push acts
  int recovery_steps = 8;       ///< touchdowns after the push's end, without a fall, that count as recovered
  double recovery_time = 15.0;  ///< [s] after the push's end
  double reach_time = 60.0;     ///< [s] a walk that has not reached the push by then does not reach it
  double max_force = 500.0;     ///< [N] the top (the walker weighs 144 N); recovering from every force to it is censored there
  double force_step = 10.0;     ///< [N] the rise before the first failure
  double tolerance = 1.0;       ///< [N] the bisection then stops within this
};

/// One test (the search's building block, for tests and one-off questions): whether the walker
/// reaches the push on `terrain` and recovers from `force` [N].
struct PushTest3D {
  bool reached = false;
  bool recovered = false;
  double push_time = 0.0;  ///< [s] the push's start
};
PushTest3D try_push_3d(const biped3d::Params& params, const terrain::Terrain3D& terrain,
                       const control::Controller& controller, const PushRecoverySpec3D& spec, double force);

/// The 3D search in words, as describe(PushRecoverySpec) ("20 terrains (seed 1, r 0.002), a push
/// of 0.100 s on the torso ...").
std::string describe(const PushRecoverySpec3D& spec);

/// The largest push recovered from on each of spec.trials terrains (PushRecoveryResult, as in
/// 2D). `progress(done, total)` counts terrains, from worker threads; `cancel` stops handing out
/// terrains.
PushRecoveryResult push_recovery_3d(const biped3d::Params& params, const control::Controller& controller,
                                    const PushRecoverySpec3D& spec,
                                    const std::function<void(int, int)>& progress = {},
                                    const std::atomic<bool>* cancel = nullptr);

}  // namespace walklab::analysis

#include "analysis/push_recovery3d.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>

#include "core/parallel.hpp"
#include "core/random.hpp"

namespace walklab::analysis {

namespace {

using TouchdownCounter = push_search::TouchdownCounter<biped3d::Sensors>;

const biped3d::Sensors& sensors_of(const trial::Trial3D& trial) { return trial.sensors(); }

trial::TrialConfig test_config(const PushRecoverySpec3D& spec) { return push_search::without_budget_or_cap(spec.config); }

// One test on a fresh trial: walk to the push (false in `reached` if it falls first or has not
// got there by reach_time), push with `force` [N], then the recovery.
PushTest3D run_test(const biped3d::Params& params, const terrain::Terrain3D& terrain, const control::Controller& controller,
              const trial::TrialConfig& config, const PushRecoverySpec3D& spec, double force,
              const std::atomic<bool>* cancel = nullptr) {
  trial::Trial3D trial(params, terrain, controller, config);
  TouchdownCounter touchdowns(trial.sensors());
  const double h = params.time_step;
  PushTest3D test;
  if (!push_search::walk_to_push(trial, touchdowns, spec.after_touchdowns, spec.delay, spec.reach_time, h, sensors_of,
                                 cancel))
    return test;
  test.reached = true;
  test.push_time = trial.sensors().time;
  const biped3d::Vec3 push(force * std::cos(spec.direction), force * std::sin(spec.direction), 0.0);
  const double push_end = trial.sensors().time + spec.duration;
  while (!trial.finished() && trial.sensors().time < push_end - 0.5 * h) {
    trial.push(biped3d::kTorso, push);  // for the coming step, as the desktop's pushes
    trial.step();
    touchdowns.observe(trial.sensors());
  }
  test.recovered =
      push_search::takes_steps(trial, touchdowns, spec.recovery_steps, spec.recovery_time, sensors_of, cancel);
  return test;
}

}  // namespace

PushTest3D try_push_3d(const biped3d::Params& params, const terrain::Terrain3D& terrain,
                       const control::Controller& controller, const PushRecoverySpec3D& spec, double force) {
  return run_test(params, terrain, controller, test_config(spec), spec, force);
}

std::string describe(const PushRecoverySpec3D& spec) {
  std::ostringstream terrain;
  terrain << "r " << std::fixed << std::setprecision(4) << spec.roughness;
  return push_search::describe_search(spec, terrain.str(), "the torso");
}

PushRecoveryResult push_recovery_3d(const biped3d::Params& params, const control::Controller& controller,
                                    const PushRecoverySpec3D& spec, const std::function<void(int, int)>& progress,
                                    const std::atomic<bool>* cancel) {
  const trial::TrialConfig config = test_config(spec);
  return push_search::over_terrains(
      spec.trials, spec.seed, spec.threads, spec.duration,
      [&](PushRecoveryTrial& out) {
        const terrain::Terrain3D terrain = trial::make_trial_terrain_3d(out.terrain_seed, spec.roughness);
        // The unpushed walk answers whether it reaches the push at all.
        push_search::stop_if_cancelled(cancel);
        const PushTest3D unpushed = run_test(params, terrain, controller, config, spec, 0.0, cancel);
        out.reached = unpushed.reached;
        out.push_time = unpushed.push_time;
        if (out.reached)
          push_search::search(
              [&](double force) {
                if (force == 0.0) return unpushed.recovered;
                push_search::stop_if_cancelled(cancel);
                return run_test(params, terrain, controller, config, spec, force, cancel).recovered;
              },
              spec.max_force, spec.force_step, spec.tolerance, out);
      },
      progress, cancel);
}

}  // namespace walklab::analysis

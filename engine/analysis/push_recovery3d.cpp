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

trial::TrialConfig test_config(const PushRecoverySpec3D& spec) {
  trial::TrialConfig config = spec.config;
  config.torque_budget = std::numeric_limits<double>::infinity();
  config.max_time = std::numeric_limits<double>::infinity();
  return config;
}

// One test on a fresh trial: walk to the push (false in `reached` if it falls first or has not
// got there by reach_time), push with `force` [N], then the recovery.
PushTest3D run_test(const biped3d::Params& params, const terrain::Terrain3D& terrain, const control::Controller& controller,
              const trial::TrialConfig& config, const PushRecoverySpec3D& spec, double force) {
  trial::Trial3D trial(params, terrain, controller, config);
  TouchdownCounter touchdowns(trial.sensors());
  const double h = params.time_step;
  PushTest3D test;
  for (int landed = 0; landed < spec.after_touchdowns && !trial.finished();) {
    if (trial.sensors().time >= spec.reach_time) return test;
    trial.step();
    if (touchdowns.observe(trial.sensors())) ++landed;
  }
  const double start = trial.sensors().time + spec.delay;
  while (!trial.finished() && trial.sensors().time < start - 0.5 * h) {
    trial.step();
    touchdowns.observe(trial.sensors());
  }
  if (trial.finished()) return test;
  test.reached = true;
  test.push_time = trial.sensors().time;
  const biped3d::Vec3 push(force * std::cos(spec.direction), force * std::sin(spec.direction), 0.0);
  const double push_end = trial.sensors().time + spec.duration;
  while (!trial.finished() && trial.sensors().time < push_end - 0.5 * h) {
    trial.push(biped3d::kTorso, push);  // for the coming step, as the desktop's pushes
    trial.step();
    touchdowns.observe(trial.sensors());
  }
  const double give_up = trial.sensors().time + spec.recovery_time;
  int steps = 0;
  while (!trial.finished() && steps < spec.recovery_steps && trial.sensors().time < give_up) {
    trial.step();
    if (touchdowns.observe(trial.sensors())) ++steps;
  }
  test.recovered = !trial.finished() && steps >= spec.recovery_steps;  // nothing but a fall ends the trial
  return test;
}

}  // namespace

PushTest3D try_push_3d(const biped3d::Params& params, const terrain::Terrain3D& terrain,
                       const control::Controller& controller, const PushRecoverySpec3D& spec, double force) {
  return run_test(params, terrain, controller, test_config(spec), spec, force);
}

std::string describe(const PushRecoverySpec3D& spec) {
  std::ostringstream text;
  text << std::fixed << spec.trials << (spec.trials == 1 ? " terrain" : " terrains") << " (seed " << spec.seed
       << ", r " << std::setprecision(4) << spec.roughness << "), a push of " << std::setprecision(3) << spec.duration
       << " s on the torso " << spec.delay << " s after the " << ordinal(spec.after_touchdowns)
       << " touchdown; the largest it recovers from (" << spec.recovery_steps << " steps without a fall within "
       << std::setprecision(0) << spec.recovery_time << " s)";
  return text.str();
}

PushRecoveryResult push_recovery_3d(const biped3d::Params& params, const control::Controller& controller,
                                    const PushRecoverySpec3D& spec, const std::function<void(int, int)>& progress,
                                    const std::atomic<bool>* cancel) {
  PushRecoveryResult result;
  result.trials.resize(static_cast<std::size_t>(std::max(0, spec.trials)));
  const trial::TrialConfig config = test_config(spec);
  std::atomic<int> done{0};
  parallel_for(
      spec.trials, spec.threads,
      [&](int i) {
        PushRecoveryTrial& out = result.trials[static_cast<std::size_t>(i)];
        out.terrain_seed = derive_seed(spec.seed, static_cast<std::uint64_t>(i));
        const terrain::Terrain3D terrain = trial::make_trial_terrain_3d(out.terrain_seed, spec.roughness);
        // The unpushed walk answers whether it reaches the push at all.
        const PushTest3D unpushed = run_test(params, terrain, controller, config, spec, 0.0);
        out.reached = unpushed.reached;
        out.push_time = unpushed.push_time;
        if (out.reached)
          push_search::search(
              [&](double force) {
                return force == 0.0 ? unpushed.recovered
                                    : run_test(params, terrain, controller, config, spec, force).recovered;
              },
              spec.max_force, spec.force_step, spec.tolerance, out);
        const int n = done.fetch_add(1) + 1;
        if (progress) progress(n, spec.trials);
      },
      cancel);
  push_search::summarise(result, spec.duration);
  return result;
}

}  // namespace walklab::analysis

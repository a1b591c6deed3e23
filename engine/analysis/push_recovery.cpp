#include "analysis/push_recovery.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "biped2d/kinematics.hpp"
#include "biped2d/walker.hpp"
#include "core/parallel.hpp"
#include "core/random.hpp"
#include "terrain/terrain2d.hpp"

namespace walklab::analysis {

namespace {

using TouchdownCounter = push_search::TouchdownCounter<biped2d::State>;

// The trial's rules without its budget and time cap: only a fall (or a flight, as the rules
// say) ends a test, and the test's own times (reach_time, recovery_time) bound it.
trial::TrialConfig test_config(const PushRecoverySpec& spec) {
  trial::TrialConfig config = spec.config;
  config.torque_budget = std::numeric_limits<double>::infinity();
  config.max_time = std::numeric_limits<double>::infinity();
  return config;
}

// Walks the trial to the push's start: spec.after_touchdowns touchdowns, then spec.delay. False
// if it falls first or has not got there by spec.reach_time.
bool walk_to_push(trial::Trial2D& trial, TouchdownCounter& touchdowns, const PushRecoverySpec& spec) {
  const double h = trial.params().time_step;
  for (int landed = 0; landed < spec.after_touchdowns && !trial.finished();) {
    if (trial.state().time >= spec.reach_time) return false;
    trial.step();
    if (touchdowns.observe(trial.state())) ++landed;
  }
  const double start = trial.state().time + spec.delay;
  while (!trial.finished() && trial.state().time < start - 0.5 * h) {
    trial.step();
    touchdowns.observe(trial.state());
  }
  return !trial.finished();
}

biped2d::Vec2 com_velocity(const trial::Trial2D& trial) {
  const biped2d::State& s = trial.state();
  return biped2d::centre_of_mass_velocity(trial.params(), biped2d::compute_kinematics(trial.params(), s.q), s.qd);
}

// From the push's start (the trial and its counter copied there): the push, then the recovery.
// `out`, if given, gets the changes over the push of the walker's centre-of-mass velocity and
// its upper body's rate.
bool recovers(trial::Trial2D trial, TouchdownCounter touchdowns, const PushRecoverySpec& spec, double force,
              PushOutcome* out = nullptr) {
  const biped2d::Params& params = trial.params();
  const double h = params.time_step;
  const biped2d::Vec2 push(force * std::cos(spec.direction), force * std::sin(spec.direction));
  const biped2d::Vec2 before = out ? com_velocity(trial) : biped2d::Vec2::Zero();
  const double body_rate_before = trial.state().qd[biped2d::kBodyAngle];
  const double push_end = trial.state().time + spec.duration;
  while (!trial.finished() && trial.state().time < push_end - 0.5 * h) {
    const biped2d::Vec9& q = trial.state().q;
    const biped2d::Kinematics kin = biped2d::compute_kinematics(params, q);
    // Both points ride on the upper body's segment (the hip is its joint with the thighs).
    const biped2d::Vec2 at = spec.at_hip ? kin.hip : biped2d::Vec2(kin.hip + kin.body_com);
    const biped2d::Vec9 generalised = biped2d::point_force_generalised(params, q, biped2d::kBodyAngle, at, push);
    trial.step(&generalised);
    touchdowns.observe(trial.state());
  }
  if (out) {
    out->com_velocity_change = com_velocity(trial) - before;
    out->body_rate_change = trial.state().qd[biped2d::kBodyAngle] - body_rate_before;
  }
  const double give_up = trial.state().time + spec.recovery_time;
  int steps = 0;
  while (!trial.finished() && steps < spec.recovery_steps && trial.state().time < give_up) {
    trial.step();
    if (touchdowns.observe(trial.state())) ++steps;
  }
  return !trial.finished() && steps >= spec.recovery_steps;  // nothing but a fall ends the trial
}

}  // namespace

namespace push_search {

namespace {
double quantile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return 0.0;
  const double at = p * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(at));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (at - static_cast<double>(below)) * (sorted[above] - sorted[below]);
}

}  // namespace

void search(const std::function<bool(double)>& recovers_from, double max_force, double force_step,
            double tolerance, PushRecoveryTrial& out) {
  if (!recovers_from(0.0)) {
    out.fails_unpushed = true;
    return;
  }
  // Guards against a loop without end: a rise and a tolerance of at least a millionth of the top.
  const double step = std::max(force_step, 1e-6 * max_force);
  tolerance = std::max(tolerance, 1e-6 * max_force);
  double lo = 0.0, hi = -1.0;
  for (double f = std::min(step, max_force);; f = std::min(f + step, max_force)) {
    if (!recovers_from(f)) {
      hi = f;
      break;
    }
    lo = f;
    if (f >= max_force) break;
  }
  if (hi < 0.0) {
    out.largest_force = max_force;
    out.censored = true;
    return;
  }
  while (hi - lo > tolerance) {
    const double mid = 0.5 * (lo + hi);
    if (recovers_from(mid))
      lo = mid;
    else
      hi = mid;
  }
  out.largest_force = lo;
}

void summarise(PushRecoveryResult& result, double duration) {
  std::vector<double> forces;
  for (const PushRecoveryTrial& t : result.trials) {
    if (!t.reached) continue;
    ++result.reached;
    if (t.fails_unpushed) {
      ++result.fails_unpushed;
      continue;
    }
    result.censored += t.censored ? 1 : 0;
    forces.push_back(t.largest_force);
  }
  std::sort(forces.begin(), forces.end());
  for (int k = 0; k < 3; ++k) result.force_quartiles[k] = quantile(forces, 0.25 * (k + 1));
  result.impulse_median = result.force_quartiles[1] * duration;
}

}  // namespace push_search

namespace {

terrain::Terrain2D terrain_of(std::uint64_t seed, double roughness) {
  terrain::RoughTerrainSpec spec;
  spec.roughness = roughness;
  return terrain::make_rough_terrain(seed, spec);
}

}  // namespace

PushOutcome try_push(const biped2d::Params& params, const terrain::Terrain2D& terrain,
                     const control::Controller& controller, const PushRecoverySpec& spec, double force) {
  const trial::TrialConfig config = test_config(spec);
  trial::Trial2D trial(params, terrain, controller, config);
  TouchdownCounter touchdowns(trial.state());
  PushOutcome out;
  out.reached = walk_to_push(trial, touchdowns, spec);
  out.push_time = trial.state().time;
  out.recovered = out.reached && recovers(trial, touchdowns, spec, force, &out);
  return out;
}

std::string ordinal(int n) {
  const int tens = n % 100;
  const char* suffix = tens >= 11 && tens <= 13 ? "th" : n % 10 == 1 ? "st" : n % 10 == 2 ? "nd" : n % 10 == 3 ? "rd" : "th";
  return std::to_string(n) + suffix;
}

std::string describe(const PushRecoverySpec& spec) {
  std::ostringstream text;
  text << std::fixed << spec.trials << (spec.trials == 1 ? " terrain" : " terrains") << " (seed " << spec.seed
       << ", roughness " << std::setprecision(2) << spec.roughness << "), a push of " << std::setprecision(3)
       << spec.duration << " s on " << (spec.at_hip ? "the hip" : "the upper body's centre of mass") << " "
       << spec.delay << " s after the " << ordinal(spec.after_touchdowns)
       << " touchdown; the largest it recovers from (" << spec.recovery_steps << " steps without a fall within "
       << std::setprecision(0) << spec.recovery_time << " s)";
  return text.str();
}

PushRecoveryResult push_recovery(const biped2d::Params& params, const control::Controller& controller,
                                 const PushRecoverySpec& spec, const std::function<void(int, int)>& progress,
                                 const std::atomic<bool>* cancel) {
  PushRecoveryResult result;
  result.trials.resize(static_cast<std::size_t>(std::max(0, spec.trials)));
  std::atomic<int> done{0};
  const trial::TrialConfig config = test_config(spec);
  parallel_for(
      spec.trials, spec.threads,
      [&](int i) {
        PushRecoveryTrial& out = result.trials[static_cast<std::size_t>(i)];
        out.terrain_seed = derive_seed(spec.seed, static_cast<std::uint64_t>(i));
        const terrain::Terrain2D terrain = terrain_of(out.terrain_seed, spec.roughness);
        trial::Trial2D trial(params, terrain, controller, config);
        TouchdownCounter touchdowns(trial.state());
        out.reached = walk_to_push(trial, touchdowns, spec);
        out.push_time = trial.state().time;
        if (out.reached) {
          // Every force tried walks on from the same moment (the trial copied there).
          push_search::search([&](double force) { return recovers(trial, touchdowns, spec, force); },
                              spec.max_force, spec.force_step, spec.tolerance, out);
        }
        const int n = done.fetch_add(1) + 1;
        if (progress) progress(n, spec.trials);
      },
      cancel);
  push_search::summarise(result, spec.duration);
  return result;
}

}  // namespace walklab::analysis

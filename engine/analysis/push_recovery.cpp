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

const biped2d::State& state_of(const trial::Trial2D& trial) { return trial.state(); }

trial::TrialConfig test_config(const PushRecoverySpec& spec) { return push_search::without_budget_or_cap(spec.config); }

bool walk_to_push(trial::Trial2D& trial, TouchdownCounter& touchdowns, const PushRecoverySpec& spec,
                  const std::atomic<bool>* cancel = nullptr) {
  return push_search::walk_to_push(trial, touchdowns, spec.after_touchdowns, spec.delay, spec.reach_time,
                                   trial.params().time_step, state_of, cancel);
}

biped2d::Vec2 com_velocity(const trial::Trial2D& trial) {
  const biped2d::State& s = trial.state();
  return biped2d::centre_of_mass_velocity(trial.params(), biped2d::compute_kinematics(trial.params(), s.q), s.qd);
}

// From the push's start (the trial and its counter copied there): the push, then the recovery.
// `out`, if given, gets the changes over the push of the walker's centre-of-mass velocity and
// its upper body's rate.
bool recovers(trial::Trial2D trial, TouchdownCounter touchdowns, const PushRecoverySpec& spec, double force,
              PushOutcome* out = nullptr, const std::atomic<bool>* cancel = nullptr) {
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
  return push_search::takes_steps(trial, touchdowns, spec.recovery_steps, spec.recovery_time, state_of, cancel);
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

trial::TrialConfig without_budget_or_cap(trial::TrialConfig config) {
  config.torque_budget = std::numeric_limits<double>::infinity();
  config.max_time = std::numeric_limits<double>::infinity();
  return config;
}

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

PushRecoveryResult over_terrains(int trials, std::uint64_t seed, int threads, double duration,
                                 const std::function<void(PushRecoveryTrial&)>& test,
                                 const std::function<void(int, int)>& progress, const std::atomic<bool>* cancel) {
  PushRecoveryResult result;
  result.trials.resize(static_cast<std::size_t>(std::max(0, trials)));
  // Every terrain's seed, those a cancel leaves untried too.
  for (int i = 0; i < trials; ++i)
    result.trials[static_cast<std::size_t>(i)].terrain_seed = derive_seed(seed, static_cast<std::uint64_t>(i));
  std::atomic<int> done{0};
  parallel_for(
      trials, threads,
      [&](int i) {
        PushRecoveryTrial& out = result.trials[static_cast<std::size_t>(i)];
        try {
          test(out);
        } catch (const Cancelled&) {
          out = PushRecoveryTrial{};
          out.terrain_seed = derive_seed(seed, static_cast<std::uint64_t>(i));
          return;
        }
        const int n = done.fetch_add(1) + 1;
        if (progress) progress(n, trials);
      },
      cancel);
  summarise(result, duration);
  return result;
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
  std::ostringstream terrain;
  terrain << "roughness " << std::fixed << std::setprecision(2) << spec.roughness;
  return push_search::describe_search(spec, terrain.str(), spec.at_hip ? "the hip" : "the upper body's centre of mass");
}

PushRecoveryResult push_recovery(const biped2d::Params& params, const control::Controller& controller,
                                 const PushRecoverySpec& spec, const std::function<void(int, int)>& progress,
                                 const std::atomic<bool>* cancel) {
  const trial::TrialConfig config = test_config(spec);
  return push_search::over_terrains(
      spec.trials, spec.seed, spec.threads, spec.duration,
      [&](PushRecoveryTrial& out) {
        const terrain::Terrain2D terrain = terrain_of(out.terrain_seed, spec.roughness);
        trial::Trial2D trial(params, terrain, controller, config);
        TouchdownCounter touchdowns(trial.state());
        out.reached = walk_to_push(trial, touchdowns, spec, cancel);
        out.push_time = trial.state().time;
        if (out.reached)  // every force tried walks on from the same moment (the trial copied there)
          push_search::search(
              [&](double force) {
                push_search::stop_if_cancelled(cancel);
                return recovers(trial, touchdowns, spec, force, nullptr, cancel);
              },
                              spec.max_force, spec.force_step, spec.tolerance, out);
      },
      progress, cancel);
}

}  // namespace walklab::analysis

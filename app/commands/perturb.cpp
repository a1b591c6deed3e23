// `walklab perturb`: the largest push each walker recovers from, on the same terrains at the same
// gait phase (analysis/push_recovery.hpp). The JSON is identical for any thread count.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <mutex>
#include <numbers>
#include <sstream>

#include "analysis/push_recovery.hpp"
#include "analysis/push_recovery3d.hpp"
#include "app/commands/common.hpp"
#include "app/commands/model3d.hpp"
#include "core/error.hpp"
#include "io/controller_json.hpp"

namespace walklab::app {

namespace {

struct Direction {
  std::string name;  ///< as given: forward, backward, up, down, or degrees
  double radians = 0.0;
};

// In 2D the angle is in the walker's plane (90: up); in 3D in the ground plane (90: to the left).
Direction parse_direction(const std::string& text, bool three_d) {
  if (text == "forward") return {text, 0.0};
  if (text == "backward") return {text, std::numbers::pi};
  const char* const named = three_d ? "forward, backward, left, right" : "forward, backward, up, down";
  if (three_d ? text == "up" || text == "down" : text == "left" || text == "right")
    throw InputError("--direction: " + text + " is not a push of the " + (three_d ? "3D" : "2D") +
                     " walker's; give " + named + " or an angle in degrees");
  if (text == "up" || text == "left") return {text, 0.5 * std::numbers::pi};
  if (text == "down" || text == "right") return {text, -0.5 * std::numbers::pi};
  // An angle in degrees: a decimal number, nothing else (no hex, no spaces, finite).
  const bool decimal = !text.empty() && text.find_first_not_of("0123456789+-.eE") == std::string::npos;
  std::size_t used = 0;
  double degrees = 0.0;
  try {
    if (decimal) degrees = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (!decimal || used != text.size() || !std::isfinite(degrees))
    throw InputError("--direction: \"" + text + "\" is none of " + named + " or an angle in degrees");
  return {text + "°", degrees * std::numbers::pi / 180.0};
}

// The largest --max-force: 100 kN, over 140 times the 2D walker's weight (70 kg) and 30 times
// the default top; no walker recovers from a tenth of it, so a larger one is a slip (1e9).
constexpr double kMaxPushForce = 1e5;

// The search's forces as given, or InputError: the search would otherwise raise a rise or a
// tolerance under a millionth of the top to that millionth (its guard against a search without
// end, push_search::search), and answer with forces coarser than asked (0 N at 1e9).
void check_push_forces(double max_force, double force_step, double tolerance) {
  const auto text = [](double n) {
    std::ostringstream out;
    out << n;
    return out.str();
  };
  if (max_force > kMaxPushForce)
    throw InputError("--max-force: at most " + text(kMaxPushForce) + " N (over 140 times the 2D walker's weight), not " +
                     text(max_force));
  const double finest = 1e-6 * max_force;
  if (force_step < finest)
    throw InputError("--force-step: at least a millionth of --max-force (" + text(finest) + " N), not " + text(force_step));
  if (tolerance < finest)
    throw InputError("--tolerance: at least a millionth of --max-force (" + text(finest) + " N), not " + text(tolerance));
}

}  // namespace

int run_perturb(const PerturbOptions& o) {
  say_when_interrupted("walklab perturb: interrupted; nothing was written\n");
  std::vector<control::Controller> controllers;
  for (const std::string& path : o.controllers) {
    controllers.push_back(io::load_controller(path));
    if (controllers.back().model != controllers.front().model)
      throw InputError(path + ": a " + controllers.back().model + " walker beside a " + controllers.front().model +
                       " one; perturb compares walkers of one model");
  }
  if (controllers.empty()) throw InputError("--controller: give at least one");
  const bool three_d = controllers.front().model == "3d";
  std::vector<Direction> directions;
  for (const std::string& d : o.directions) directions.push_back(parse_direction(d, three_d));
  if (directions.empty()) throw InputError("--direction: give at least one");
  if (three_d && o.at == "hip")
    throw InputError("--at hip: the 3D walker is pushed on its torso, as on the desktop");
  const biped2d::Params params = three_d ? biped2d::Params{} : load_model_params(o.model_params);
  const std::optional<biped3d::Params> params3d =
      three_d ? std::optional<biped3d::Params>(load_model3d_params(o.model_params)) : std::nullopt;

  // What the 2D and 3D searches share comes from the options alike.
  const auto common = [&o](auto& spec) {
    spec.trials = o.trials;
    spec.seed = o.seed;
    spec.threads = o.threads;
    spec.after_touchdowns = o.after_touchdowns;
    spec.delay = o.phase;
    spec.duration = o.push_duration;
    spec.recovery_steps = o.recovery_steps;
    spec.recovery_time = o.recovery_time;
  };
  analysis::PushRecoverySpec spec;
  common(spec);
  spec.roughness = o.roughness;
  spec.at_hip = o.at == "hip";
  spec.max_force = o.max_force;
  spec.force_step = o.force_step;
  spec.tolerance = o.tolerance;
  // The 3D walker weighs a fifth of the 2D one: its own scale of forces unless given.
  analysis::PushRecoverySpec3D spec3d;
  common(spec3d);
  spec3d.roughness = o.roughness_given ? o.roughness : kDefaultRoughness3d;
  if (three_d) check_roughness_3d(spec3d.roughness);
  if (o.max_force_given) spec3d.max_force = o.max_force;
  if (o.force_step_given) spec3d.force_step = o.force_step;
  if (o.tolerance_given) spec3d.tolerance = o.tolerance;
  const double max_force = three_d ? spec3d.max_force : spec.max_force;
  check_push_forces(max_force, three_d ? spec3d.force_step : spec.force_step, three_d ? spec3d.tolerance : spec.tolerance);

  const int total = static_cast<int>(controllers.size() * directions.size()) * o.trials;
  ProgressBar bar("perturb", total, o.progress);
  std::mutex bar_mutex;
  int finished_before = 0;
  nlohmann::json out_controllers = nlohmann::json::array();
  std::ostringstream text;
  text << std::fixed;
  for (std::size_t k = 0; k < controllers.size(); ++k) {
    CommonTrialOptions trial_options = o;
    trial_options.controller = o.controllers[k];
    // Its rules; no budget or cap ends a test.
    if (three_d)
      spec3d.config = trial_config_3d(trial_options);
    else
      spec.config = trial_config(trial_options, controllers[k]);
    nlohmann::json out_directions = nlohmann::json::array();
    text << o.controllers[k] << ": " << (three_d ? analysis::describe(spec3d) : analysis::describe(spec)) << ":\n";
    for (const Direction& d : directions) {
      const auto progress = [&](int done, int) {
        std::lock_guard lock(bar_mutex);
        bar.update(finished_before + done);
      };
      spec.direction = spec3d.direction = d.radians;
      const analysis::PushRecoveryResult r = three_d ? analysis::push_recovery_3d(*params3d, controllers[k], spec3d, progress)
                                                     : analysis::push_recovery(params, controllers[k], spec, progress);
      finished_before += o.trials;
      // Per terrain: the largest force (null where none: not reached, or failing unpushed) and
      // when the push started.
      nlohmann::json per_trial = nlohmann::json::array(), push_times = nlohmann::json::array();
      for (const analysis::PushRecoveryTrial& t : r.trials) {
        per_trial.push_back(t.reached && !t.fails_unpushed ? nlohmann::json(t.largest_force) : nlohmann::json());
        push_times.push_back(t.reached ? nlohmann::json(t.push_time) : nlohmann::json());
      }
      const bool any = r.measured() > 0;
      out_directions.push_back(
          {{"direction", d.name},
           {"direction_rad", d.radians},
           {"reached", r.reached},
           {"fails_unpushed", r.fails_unpushed},
           {"measured", r.measured()},
           {"censored", r.censored},
           {"force_quartiles_n",
            any ? nlohmann::json(std::vector<double>(r.force_quartiles, r.force_quartiles + 3)) : nlohmann::json()},
           {"impulse_median_ns", any ? nlohmann::json(r.impulse_median) : nlohmann::json()},
           {"largest_force_n", per_trial},
           {"push_time_s", push_times}});
      text << "  " << std::left << std::setw(9) << d.name << std::right;
      if (!any) {
        text << (r.reached == 0 ? "no walk reached the push (each fell first)"
                                : "every walk that reached the push failed its recovery even unpushed")
             << "\n";
        continue;
      }
      text << std::setprecision(0) << "median " << r.force_quartiles[1] << " N (" << std::setprecision(1)
           << r.impulse_median << " N s), quartiles " << std::setprecision(0) << r.force_quartiles[0] << " to "
           << r.force_quartiles[2] << " N, over the " << r.measured() << " of " << o.trials
           << " that reached the push and recovered unpushed";
      if (r.fails_unpushed > 0) text << " (" << r.fails_unpushed << " reached it and failed even unpushed)";
      if (r.censored > 0) text << "; " << r.censored << " recovered from every force to " << max_force << " N";
      text << "\n";
    }
    out_controllers.push_back({{"controller", o.controllers[k]}, {"directions", out_directions}});
  }
  bar.finish();
  if (o.json) {
    print_json({{"trials", o.trials},
                {"seed", o.seed},
                {"model", three_d ? "3d" : "2d"},
                {"roughness", three_d ? spec3d.roughness : o.roughness},
                {"push",
                 {{"at", three_d ? "torso centre of mass" : spec.at_hip ? "hip" : "upper body centre of mass"},
                  {"after_touchdowns", o.after_touchdowns},
                  {"phase_s", o.phase},
                  {"duration_s", o.push_duration},
                  {"max_force_n", max_force},
                  {"force_step_n", three_d ? spec3d.force_step : spec.force_step},
                  {"tolerance_n", three_d ? spec3d.tolerance : spec.tolerance},
                  {"recovery_steps", o.recovery_steps},
                  {"recovery_time_s", o.recovery_time}}},
                {"flight_rule", "the paper's: any flight is a fall"},
                {"controllers", out_controllers}});
  } else {
    std::cout << text.str();
  }
  return 0;
}

}  // namespace walklab::app

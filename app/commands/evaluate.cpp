// `walklab evaluate`: many trials on new terrains; the JSON is identical for any thread count.
#include <iomanip>
#include <iostream>

#include "analysis/transitions.hpp"
#include "app/commands/common.hpp"
#include "core/error.hpp"
#include "app/commands/model3d.hpp"
#include "io/controller_json.hpp"
#include "trial/evaluate.hpp"

namespace walklab::app {

int run_evaluate(const EvaluateOptions& o) {
  say_when_interrupted("walklab evaluate: interrupted; nothing was written\n");
  const control::Controller controller = io::load_controller(o.controller);
  // A 3D controller walks the 3D walker through its own batch runner (model3d.hpp); the rest is
  // the same.
  const bool model3d = controller.model == "3d";
  if (o.transitions && model3d) throw InputError("--transitions: the 2D walker's only");
  if (o.ledger && model3d) throw InputError("--ledger: the 2D walker's only");
  // The 3D walker's --roughness is its terrain's r, checked as every other 3D command does:
  // before the trials, not after 100 % falls on a 2D-scale value.
  const double roughness = model3d ? roughness_3d(o) : o.roughness;
  const biped2d::Params params = load_model_params(model3d ? "" : o.model_params);
  const std::unique_ptr<trial::BatchRunner> runner3d = model3d ? make_batch_runner_3d(o.model_params, o.threads) : nullptr;
  trial::EvaluationSpec spec;
  spec.trials = o.trials;
  spec.seed = o.seed;
  spec.roughness = roughness;
  spec.threads = o.threads;
  spec.config = model3d ? trial_config_3d(o) : trial_config(o, controller);
  spec.config.measure_contact_work = o.ledger;  // the motion is the same either way
  ProgressBar bar("evaluate", o.trials, o.progress);
  std::mutex bar_mutex;
  const auto results = trial::evaluate(params, controller, spec, [&](int done, int) {
    std::lock_guard lock(bar_mutex);
    bar.update(done);
  }, nullptr, runner3d ? runner3d.get() : cluster_runner());
  bar.finish();
  const trial::EvaluationSummary s = trial::summarise(results);
  // Per metre of walked trial as Cmt: J/m over the walker's weight m g (§3.3).
  const trial::WorkDestination ledger = s.work_per_metre * (1.0 / (params.total_mass() * params.gravity));
  const analysis::TransitionSummary steps =
      o.transitions ? analysis::evaluate_transitions(params, controller, spec) : analysis::TransitionSummary{};
  if (o.json) {
    nlohmann::json j = {{"model", controller.model},
                {"controller", o.controller},
                {"trials", s.trials},
                {"seed", o.seed},
                {"roughness", spec.roughness},
                {"torque_budget", spec.config.torque_budget},
                {"falls", s.falls},
                {"fall_percent", s.fall_percent},
                {"distance_mean", s.distance_mean},
                {"distance_std", s.distance_std},
                {"cmt_all_mean", mean_or_null(s.cmt_all_trials > 0, s.cmt_all_mean)},
                {"cmt_all_std", mean_or_null(s.cmt_all_trials > 0, s.cmt_all_std)},
                {"cmt_all_trials", s.cmt_all_trials},
                {"torque_cost_mean", s.torque_cost_mean},
                {"max_knee_hyperextension_rad", s.max_knee_hyperextension}};
    nlohmann::json reasons = nlohmann::json::object();
    for (int reason = 1; reason < trial::kFallReasons; ++reason)
      if (s.falls_by_reason[reason] > 0)
        reasons[trial::to_string(static_cast<trial::FallReason>(reason))] = s.falls_by_reason[reason];
    j["fall_reasons"] = reasons;
    j["falls_within_2m"] = s.falls_within_2m;
    j.update(walked_metrics_json(s));
    j["fall_distance_quartiles_m"] = s.falls > 0 ? nlohmann::json(s.fall_distance_quartiles) : nlohmann::json();
    j["trials_with_flight"] = s.trials_with_flight;
    j["longest_flight_s"] = s.longest_flight;
    if (spec.config.flight_tolerance > 0.0) j["flight_tolerance_s"] = spec.config.flight_tolerance;
    if (spec.config.max_collision_angle < trial::TrialConfig::kCollisionAngleOff)
      j["max_collision_angle_rad"] = spec.config.max_collision_angle;
    if (spec.config.limits_in_budget) j["limits_in_ct"] = true;
    if (spec.config.budget_counts_work) j["work_budget"] = true;
    if (spec.config.budget_counts_only_positive_work) j["positive_work_only"] = true;
    if (spec.config.budget_pools_motor_power) j["pooled_power"] = true;
    if (o.transitions) j["transitions"] = transitions_json(steps);
    if (o.ledger) j["work_destination_cmt"] = s.cmt_trials > 0 ? work_destination_json(ledger) : nlohmann::json();
    print_json(j);
  } else {
    std::cout << std::fixed << std::setprecision(3) << count_of(s.trials, "trial") << ": " << s.fall_percent << " % fell, distance "
              << s.distance_mean << " ± " << s.distance_std << " m\n"
              << describe_walked_metrics(s) << "\n";
    if (s.cmt_trials > 0)
      std::cout << "Cmt with the motors' powers summed before the negative part is dropped (a diagnostic, not the "
                   "paper's W+): "
                << s.cmt_pooled_mean << "\n";
    if (s.cmt_all_trials > 0)
      std::cout << "over all " << count_of(s.cmt_all_trials, "trial") << " past the start (" << trial::kStartDistance
                << " m), falls included as in Table 4: Cmt " << s.cmt_all_mean << " ± " << s.cmt_all_std << "\n";
    if (s.falls > 0) {
      std::cout << "falls: " << s.falls_within_2m << " within the first 2 m; median fall at " << s.fall_distance_quartiles[1]
                << " m;";
      for (int reason = 1; reason < trial::kFallReasons; ++reason)
        if (s.falls_by_reason[reason] > 0)
          std::cout << ' ' << trial::to_string(static_cast<trial::FallReason>(reason)) << ' ' << s.falls_by_reason[reason];
      std::cout << "\n";
    }
    if (spec.config.flight_tolerance > 0.0)
      std::cout << "flights up to " << spec.config.flight_tolerance << " s tolerated (not the paper's rule): "
                << count_of(s.trials_with_flight, "trial") << " flew, the longest flight " << s.longest_flight << " s\n";
    if (o.transitions) print_transitions(steps);
    if (o.ledger && s.cmt_trials > 0)
      std::cout << "where W+ went, per metre as Cmt (" << ledger.positive << "): " << describe_work_destination(ledger, "")
                << "\n";
  }
  return 0;
}

}  // namespace walklab::app

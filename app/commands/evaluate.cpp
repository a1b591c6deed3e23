// `walklab evaluate`: many trials on new terrains; the JSON is identical for any thread count.
#include <iomanip>
#include <iostream>

#include "app/commands/common.hpp"
#include "io/controller_json.hpp"
#include "trial/evaluate.hpp"

namespace walklab::app {

int run_evaluate(const EvaluateOptions& o) {
  const biped2d::Params params = load_model_params(o.model_params);
  const control::Controller controller = io::load_controller(o.controller);
  trial::EvaluationSpec spec;
  spec.trials = o.trials;
  spec.seed = o.seed;
  spec.roughness = o.roughness;
  spec.threads = o.threads;
  spec.config = trial_config(o, controller);
  ProgressBar bar("evaluate", o.trials, o.progress);
  std::mutex bar_mutex;
  const auto results = trial::evaluate(params, controller, spec, [&](int done, int) {
    std::lock_guard lock(bar_mutex);
    bar.update(done);
  });
  bar.finish();
  const trial::EvaluationSummary s = trial::summarise(results);
  if (o.json) {
    print_json({{"controller", o.controller},
                {"trials", s.trials},
                {"seed", o.seed},
                {"roughness", o.roughness},
                {"torque_budget", spec.config.torque_budget},
                {"falls", s.falls},
                {"fall_percent", s.fall_percent},
                {"distance_mean", s.distance_mean},
                {"distance_std", s.distance_std},
                {"cmt_mean", s.cmt_mean},
                {"cmt_std", s.cmt_std},
                {"speed_mean", s.speed_mean},
                {"step_length_mean", s.step_length_mean},
                {"double_stance_percent", s.double_stance_percent},
                {"torque_cost_mean", s.torque_cost_mean},
                {"max_knee_hyperextension_rad", s.max_knee_hyperextension}});
  } else {
    std::cout << std::fixed << std::setprecision(3) << s.trials << " trials: " << s.fall_percent << " % fell, distance "
              << s.distance_mean << " ± " << s.distance_std << " m\n"
              << "over trials that did not fall: Cmt " << s.cmt_mean << " ± " << s.cmt_std << ", speed " << s.speed_mean
              << " m/s, step length " << s.step_length_mean << " m, double stance " << s.double_stance_percent << " %\n";
  }
  return 0;
}

}  // namespace walklab::app

#include "analysis/roughness_sweep.hpp"

#include <algorithm>
#include <sstream>

namespace walklab::analysis {

RoughnessCurve sweep_roughness(const biped2d::Params& params, const control::Controller& controller,
                               const std::vector<double>& roughness, trial::EvaluationSpec spec,
                               const std::function<void(int, int)>& progress,
                               trial::BatchRunner* runner, const std::atomic<bool>* cancel,
                               const std::function<void(const RoughnessPoint&)>& on_point) {
  RoughnessCurve curve;
  curve.name = controller.name;
  const int total = spec.trials * static_cast<int>(roughness.size());
  int done_before = 0;
  for (const double r : roughness) {
    spec.roughness = r;
    auto step_progress = [&](int done, int) {
      if (progress) progress(done_before + done, total);
    };
    if (cancel && cancel->load()) break;
    std::vector<trial::TrialResult> results =
        trial::evaluate(params, controller, spec, step_progress, cancel, runner);
    if (cancel && cancel->load()) break;  // the results are incomplete
    curve.points.push_back({r, trial::summarise(results)});
    if (on_point) on_point(curve.points.back());
    done_before += spec.trials;
  }
  return curve;
}

std::string roughness_csv(const std::vector<RoughnessCurve>& curves) {
  std::ostringstream out;
  out.precision(17);
  out << "label,roughness,trials,falls,fall_percent,cmt_mean,cmt_std,speed_mean,step_length_mean,"
         "double_stance_percent,cmt_all_trials,cmt_all_mean,distance_mean\n";
  // A mean over no trials: an empty cell.
  auto cell = [&out](bool defined, double value) {
    out << ',';
    if (defined) out << value;
  };
  for (const RoughnessCurve& c : curves) {
    std::string name = c.name;  // a label: a comma in it would shift the columns
    std::replace(name.begin(), name.end(), ',', ';');
    for (const RoughnessPoint& p : c.points) {
      const trial::EvaluationSummary& s = p.summary;
      const bool walked = s.walked() > 0;
      out << name << ',' << p.roughness << ',' << s.trials << ',' << s.falls;
      cell(s.trials > 0, s.fall_percent);
      cell(s.cmt_trials > 0, s.cmt_mean);  // no Cmt where no trial got forward
      cell(s.cmt_trials > 0, s.cmt_std);
      for (const double v : {s.speed_mean, s.step_length_mean, s.double_stance_percent}) cell(walked, v);
      out << ',' << s.cmt_all_trials;
      cell(s.cmt_all_trials > 0, s.cmt_all_mean);
      cell(s.trials > 0, s.distance_mean);
      out << '\n';
    }
  }
  return out.str();
}

}  // namespace walklab::analysis

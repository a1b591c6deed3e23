#include "app/gui/roughness_runner.hpp"

#include <QMetaType>
#include <algorithm>
#include <memory>

#include "trial/trial3d.hpp"

namespace walklab::gui {

RoughnessRunner::RoughnessRunner(const biped2d::Params& params, QObject* parent)
    : QObject(parent), params_(params) {
  qRegisterMetaType<walklab::analysis::RoughnessPoint>();  // for the queued point_ready
}

RoughnessRunner::~RoughnessRunner() {
  cancel_.store(true);
  if (worker_.joinable()) worker_.join();
}

bool RoughnessRunner::start(const control::Controller& controller, std::vector<double> roughness,
                            const trial::EvaluationSpec& spec, QString* error) {
  const auto fail = [&](const QString& message) {
    if (error) *error = message;
    return false;
  };
  if (running_.load()) return fail(tr("a sweep is already going: cancel it first"));
  if (roughness.empty()) return fail(tr("no roughness to sweep"));
  if (spec.trials < 1) return fail(tr("terrains: at least 1 at each roughness"));
  if (controller.model == "3d" && !params3d_) return fail(tr("3D: no 3D model loaded"));
  if (worker_.joinable()) worker_.join();  // the previous sweep has finished
  cancel_.store(false);
  running_.store(true);
  worker_ =
      std::thread(&RoughnessRunner::work, this, controller, std::move(roughness), spec, params3d_);
  return true;
}

void RoughnessRunner::work(control::Controller controller, std::vector<double> roughness,
                           trial::EvaluationSpec spec, std::optional<biped3d::Params> params3d) {
  bool completed = false;
  QString message;
  try {
    std::unique_ptr<trial::BatchRunner> runner3d;
    if (controller.model == "3d")
      runner3d = std::make_unique<trial::Trial3DBatchRunner>(*params3d, spec.threads);
    const analysis::RoughnessCurve curve = analysis::sweep_roughness(
        params_, controller, roughness, spec,
        [this](int done, int total) { emit progress(done, total); }, runner3d.get(), &cancel_,
        [this](const analysis::RoughnessPoint& p) { emit point_ready(p); });
    completed = curve.points.size() == roughness.size();
    if (completed) {
      const auto worst = std::max_element(curve.points.begin(), curve.points.end(),
                                          [](const auto& a, const auto& b) {
                                            return a.summary.fall_percent < b.summary.fall_percent;
                                          });
      // The 3D walker's terrain is Appendix A's scale r, the 2D walker's SPEC §2.1's roughness.
      const bool three_d = controller.model == "3d";
      message = (three_d ? tr("swept %1 terrain scales, %2 terrains each: ") : tr("swept %1 roughness values, %2 terrains each: "))
                    .arg(curve.points.size())
                    .arg(spec.trials) +
                (worst->summary.falls == 0 ? tr("no falls")
                                           : (three_d ? tr("most falls %1\u00a0% at r\u00a0=\u00a0%2") : tr("most falls %1\u00a0% at roughness %2"))
                                                 .arg(worst->summary.fall_percent, 0, 'f', 1)
                                                 .arg(worst->roughness));
    } else {
      message = tr("sweep cancelled after %1 of %2 roughness values")
                    .arg(curve.points.size())
                    .arg(roughness.size());
    }
  } catch (const std::exception& e) {
    message = tr("the sweep stopped: %1").arg(QString::fromUtf8(e.what()));
  }
  running_.store(false);
  emit finished(completed, message);
}

}  // namespace walklab::gui

#pragma once
// A terrain sweep from the desktop application (DESIGN.md § Threads): one controller evaluated
// at several roughness values (analysis::sweep_roughness, as `walklab plot roughness` does) on a
// worker thread. Each roughness's point reaches the GUI as a queued signal as soon as it is
// done, so the curve grows while the window stays usable; a cancel flag stops the sweep between
// trials. A 3D controller walks the 3D walker (trial::Trial3DBatchRunner on set_params_3d's
// model). Construct, start and cancel on the GUI thread; the signals arrive there.
#include <QObject>
#include <QString>
#include <atomic>
#include <optional>
#include <thread>
#include <vector>

#include "analysis/roughness_sweep.hpp"
#include "biped2d/params.hpp"
#include "biped3d/params.hpp"

namespace walklab::gui {

class RoughnessRunner : public QObject {
  Q_OBJECT

 public:
  explicit RoughnessRunner(const biped2d::Params& params, QObject* parent = nullptr);
  /// Cancels a sweep in progress and waits for its worker.
  ~RoughnessRunner() override;
  /// The 3D walker's model, for sweeps of 3D controllers; a sweep going keeps its own copy.
  void set_params_3d(const biped3d::Params& params) { params3d_ = params; }

  /// Sweeps `controller` over `roughness` (the terrain's own values: 2D SPEC §2.1's scale, 3D
  /// Appendix A's r) with `spec`'s trials, seed, threads and trial rules. Returns false with a
  /// one-line `error` (and starts nothing) if a sweep is going or the settings cannot work.
  bool start(const control::Controller& controller, std::vector<double> roughness,
             const trial::EvaluationSpec& spec, QString* error);
  /// Asks the sweep to stop between trials; finished(false, ...) follows.
  void cancel() { cancel_.store(true); }
  bool running() const { return running_.load(); }

 signals:
  /// Trials done over the whole sweep.
  void progress(int done, int total);
  void point_ready(const walklab::analysis::RoughnessPoint& point);
  void finished(bool completed, const QString& message);

 private:
  void work(control::Controller controller, std::vector<double> roughness,
            trial::EvaluationSpec spec, std::optional<biped3d::Params> params3d);

  const biped2d::Params params_;
  std::optional<biped3d::Params> params3d_;
  std::thread worker_;
  std::atomic<bool> cancel_{false};
  std::atomic<bool> running_{false};
};

}  // namespace walklab::gui

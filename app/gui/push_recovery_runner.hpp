#pragma once
// The push panel's "Find the largest push" (DESIGN.md § Threads): analysis::push_recovery, as
// `walklab perturb` runs it, for the walker as edited, on a worker thread; the result reaches the
// GUI as a queued signal and a cancel flag stops it between terrains; for the 3D walker
// analysis::push_recovery_3d.
// Construct, start and cancel on the GUI thread; the signals arrive there.
#include <QObject>
#include <QString>
#include <atomic>
#include <functional>
#include <thread>

#include "analysis/push_recovery.hpp"
#include "analysis/push_recovery3d.hpp"
#include "biped2d/params.hpp"
#include "biped3d/params.hpp"

namespace walklab::gui {

class PushRecoveryRunner : public QObject {
  Q_OBJECT

 public:
  explicit PushRecoveryRunner(const biped2d::Params& params, QObject* parent = nullptr);
  /// Cancels a search in progress and waits for its worker.
  ~PushRecoveryRunner() override;

  /// Starts the search; false with a one-line `error` (and nothing started) if one is going or
  /// the controller is not a 2D walker's.
  bool start(const control::Controller& controller, const analysis::PushRecoverySpec& spec, QString* error);
  /// The same for a 3D walker of `params` (copied for the search).
  bool start_3d(const biped3d::Params& params, const control::Controller& controller,
                const analysis::PushRecoverySpec3D& spec, QString* error);
  void cancel() { cancel_.store(true); }
  /// Cancels the search in progress and drops what it would still report: the walker it was
  /// for has gone (a switch between 2D and 3D). GUI thread.
  void forget() {
    cancel();
    ++search_;
    forgotten_ = true;
  }
  bool running() const { return running_.load(); }

 signals:
  void progress(int done, int total);
  /// `completed` false: cancelled or failed, `message` says which; the result is then partial.
  void finished(bool completed, const QString& message, const walklab::analysis::PushRecoveryResult& result);

  // The worker's reports, numbered by its search; passed on as progress and finished on the GUI
  // thread only while that search is the current one (not forgotten, no newer one started).
  void worker_progress(int search, int done, int total);
  void worker_finished(int search, bool completed, const QString& message,
                       const walklab::analysis::PushRecoveryResult& result);

 private:
  /// One search: the measure with its progress report and cancel flag.
  using Search = std::function<analysis::PushRecoveryResult(const std::function<void(int, int)>&, const std::atomic<bool>*)>;
  bool launch(Search search, int trials, QString* error);
  void work(Search search, int trials, int number);

  const biped2d::Params params_;
  std::thread worker_;
  std::atomic<bool> cancel_{false};
  std::atomic<bool> running_{false};
  int search_ = 0;  ///< the current search's number (GUI thread)
  /// The worker's search was forgotten: a new one waits for it to stop (within one push tried)
  /// rather than being refused. GUI thread.
  bool forgotten_ = false;
};

}  // namespace walklab::gui

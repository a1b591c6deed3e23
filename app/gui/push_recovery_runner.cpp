#include "app/gui/push_recovery_runner.hpp"

#include <QMetaType>

namespace walklab::gui {

PushRecoveryRunner::PushRecoveryRunner(const biped2d::Params& params, QObject* parent)
    : QObject(parent), params_(params) {
  qRegisterMetaType<walklab::analysis::PushRecoveryResult>();  // for the queued finished
  connect(this, &PushRecoveryRunner::worker_progress, this,
          [this](int search, int done, int total) {
            if (search == search_) emit progress(done, total);
          },
          Qt::QueuedConnection);
  connect(this, &PushRecoveryRunner::worker_finished, this,
          [this](int search, bool completed, const QString& message, const analysis::PushRecoveryResult& result) {
            if (search == search_) emit finished(completed, message, result);
          },
          Qt::QueuedConnection);
}

PushRecoveryRunner::~PushRecoveryRunner() {
  cancel_.store(true);
  if (worker_.joinable()) worker_.join();
}

bool PushRecoveryRunner::start(const control::Controller& controller, const analysis::PushRecoverySpec& spec,
                               QString* error) {
  if (controller.model != "2d") {
    if (error) *error = tr("a 2D search for a %1 walker").arg(QString::fromStdString(controller.model));
    return false;
  }
  return launch(
      [this, controller, spec](const std::function<void(int, int)>& progress, const std::atomic<bool>* cancel) {
        return analysis::push_recovery(params_, controller, spec, progress, cancel);
      },
      spec.trials, error);
}

bool PushRecoveryRunner::start_3d(const biped3d::Params& params, const control::Controller& controller,
                                  const analysis::PushRecoverySpec3D& spec, QString* error) {
  if (controller.model != "3d") {
    if (error) *error = tr("a 3D search for a %1 walker").arg(QString::fromStdString(controller.model));
    return false;
  }
  return launch(
      [params, controller, spec](const std::function<void(int, int)>& progress, const std::atomic<bool>* cancel) {
        return analysis::push_recovery_3d(params, controller, spec, progress, cancel);
      },
      spec.trials, error);
}

bool PushRecoveryRunner::launch(Search search, int trials, QString* error) {
  const auto fail = [&](const QString& message) {
    if (error) *error = message;
    return false;
  };
  if (running_.load() && !forgotten_) return fail(tr("a search is already going: stop it first"));
  if (trials < 1) return fail(tr("terrains: at least 1"));
  // The previous search has finished, or, forgotten and cancelled, ends within the push it is
  // trying.
  if (worker_.joinable()) worker_.join();
  forgotten_ = false;
  cancel_.store(false);
  running_.store(true);
  worker_ = std::thread(&PushRecoveryRunner::work, this, std::move(search), trials, ++search_);
  return true;
}

void PushRecoveryRunner::work(Search search, int trials, int number) {
  analysis::PushRecoveryResult result;
  bool completed = false;
  QString message;
  try {
    std::atomic<int> done{0};
    result = search(
        [&](int n, int total) {
          // Workers finish out of order: report the most done, never fewer than before.
          int before = done.load();
          while (n > before && !done.compare_exchange_weak(before, n)) {
          }
          if (n > before) emit worker_progress(number, n, total);
        },
        &cancel_);
    completed = !cancel_.load() || done.load() == trials;
    if (!completed) message = tr("stopped after %1 of %2 terrains").arg(done.load()).arg(trials);
  } catch (const std::exception& e) {
    message = tr("the search stopped: %1").arg(QString::fromUtf8(e.what()));
  }
  running_.store(false);
  emit worker_finished(number, completed, message, result);
}

}  // namespace walklab::gui

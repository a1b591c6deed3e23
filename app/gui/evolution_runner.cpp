#include "app/gui/evolution_runner.hpp"

#include <QMetaType>
#include <filesystem>

#include "core/error.hpp"
#include "evolution/run_folder.hpp"

Q_DECLARE_METATYPE(walklab::evolution::GenerationStats)

namespace walklab::gui {
namespace {

// Forwards the strategy's observer calls as signals (emitted on the worker thread, delivered
// queued to receivers on the GUI thread).
class SignalObserver : public evolution::RunObserver {
 public:
  explicit SignalObserver(EvolutionRunner* runner) : runner_(runner) {}
  void on_evaluated(int done, int total) override { emit runner_->evaluated(done, total); }

 private:
  EvolutionRunner* runner_;
};

}  // namespace

EvolutionRunner::EvolutionRunner(const biped2d::Params& params, QObject* parent)
    : QObject(parent), params_(params) {
  qRegisterMetaType<walklab::evolution::GenerationStats>();
}

EvolutionRunner::~EvolutionRunner() {
  cancel_.store(true);
  if (worker_.joinable()) worker_.join();
}

bool EvolutionRunner::start(const evolution::RunConfig& config,
                            std::optional<control::Controller> bootstrap, int threads,
                            const QString& out_dir, QString* error) {
  const auto fail = [&](const QString& message) {
    if (error) *error = message;
    return false;
  };
  if (running_.load()) return fail(tr("a run is already going: cancel it first"));
  if (config.population < 2) return fail(tr("population: at least 2 individuals"));
  if (config.generations < 1) return fail(tr("generations: at least 1"));
  if (config.topology != control::Topology::kLPD && !bootstrap)
    return fail(tr("%1 runs start from an LPD controller (paper §2.7.4): tick \"start from the "
                   "current controller\"")
                    .arg(QString::fromStdString(control::to_string(config.topology))));
  if (!out_dir.isEmpty() && std::filesystem::exists(out_dir.toStdString()) &&
      !std::filesystem::is_empty(out_dir.toStdString()))
    return fail(tr("%1: the folder exists and is not empty; choose a new one").arg(out_dir));
  if (worker_.joinable()) worker_.join();  // the previous run has finished
  cancel_.store(false);
  running_.store(true);
  {
    std::lock_guard lock(best_mutex_);
    best_.reset();
  }
  worker_ = std::thread(&EvolutionRunner::work, this, config, std::move(bootstrap), threads,
                        out_dir.toStdString());
  return true;
}

void EvolutionRunner::cancel() {
  cancel_.store(true);
}

std::optional<evolution::Elite> EvolutionRunner::best() const {
  std::lock_guard lock(best_mutex_);
  return best_;
}

void EvolutionRunner::work(evolution::RunConfig config,
                           std::optional<control::Controller> bootstrap, int threads,
                           std::string out_dir) {
  bool completed = true;
  QString message;
  try {
    evolution::RunState state =
        evolution::start_run(config, bootstrap ? &*bootstrap : nullptr, config.mutation.sigma);
    std::optional<evolution::RunFolder> folder;
    if (!out_dir.empty()) {
      folder = evolution::RunFolder::create(out_dir);
      folder->checkpoint(state);
    }
    SignalObserver observer(this);
    while (state.generation < config.generations) {
      bool done = false;
      const evolution::GenerationStats stats =
          evolution::run_generation(state, params_, threads, &observer, &cancel_, &done);
      if (!done) {
        completed = false;
        message = tr("cancelled after %1 generations").arg(state.generation);
        break;
      }
      if (folder) folder->record(stats, state);
      if (!state.elites.empty()) {
        std::lock_guard lock(best_mutex_);
        best_ = state.elites.back();
      }
      emit generation_finished(stats, config.generations);
    }
    if (completed)
      message =
          tr("finished %1 generations%2")
              .arg(state.generation)
              .arg(out_dir.empty() ? QString() : tr(" in %1").arg(QString::fromStdString(out_dir)));
  } catch (const std::exception& e) {
    completed = false;
    message = tr("the run stopped: %1").arg(QString::fromUtf8(e.what()));
  }
  running_.store(false);
  emit run_finished(completed, message);
}

}  // namespace walklab::gui

#pragma once
// An evolution run from the desktop application (DESIGN.md § Threads): the generations run on a
// worker thread (run_generation's own pool below it), per-generation statistics reach the GUI as
// queued signals, a cancel flag stops the run between evaluations, and the newest elite is kept
// for "adopt best". Optionally the run is written to a run folder like `walklab evolve --out`.
// Construct, start, cancel and read best() on the GUI thread; the signals arrive there.
#include <QObject>
#include <QString>
#include <atomic>
#include <mutex>
#include <optional>
#include <thread>

#include "biped2d/params.hpp"
#include "evolution/strategy.hpp"

namespace walklab::gui {

class EvolutionRunner : public QObject {
  Q_OBJECT

 public:
  explicit EvolutionRunner(const biped2d::Params& params, QObject* parent = nullptr);
  /// Cancels a run in progress and waits for its worker.
  ~EvolutionRunner() override;

  /// Starts a run of `config`, bootstrapped from `bootstrap` when given (start_run), on
  /// `threads` threads (0 = all cores), written to `out_dir` when not empty. Returns false with
  /// a one-line `error` (and starts nothing) if a run is going or the settings cannot work.
  bool start(const evolution::RunConfig& config, std::optional<control::Controller> bootstrap,
             int threads, const QString& out_dir, QString* error);
  /// Asks the run to stop between evaluations; run_finished(false, ...) follows.
  void cancel();
  bool running() const { return running_.load(); }
  /// The newest elite (the generation's best, as best.json holds it), once a generation is done.
  std::optional<evolution::Elite> best() const;

 signals:
  void evaluated(int done, int total);
  void generation_finished(const walklab::evolution::GenerationStats& stats, int total_generations);
  void run_finished(bool completed, const QString& message);

 private:
  void work(evolution::RunConfig config, std::optional<control::Controller> bootstrap, int threads,
            std::string out_dir);

  const biped2d::Params params_;
  std::thread worker_;
  std::atomic<bool> cancel_{false};
  std::atomic<bool> running_{false};
  mutable std::mutex best_mutex_;
  std::optional<evolution::Elite> best_;
};

}  // namespace walklab::gui

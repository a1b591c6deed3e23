#pragma once
// An evolution run from the desktop application (DESIGN.md § Threads): the generations run on a
// worker thread (run_generation's own pool below it), per-generation statistics reach the GUI as
// queued signals, a cancel flag stops the run between evaluations, and the newest elite is kept
// for "adopt best". Optionally the run is written to a run folder like `walklab evolve --out`.
// The finished (or cancelled) run's state stays in memory, so that it can go on as a pruning run
// (`walklab prune`, §2.7.5) or hold its tournament (`walklab tournament`, §2.7.3) on the same
// worker; the tournament's champion is kept for "adopt winner". A run whose config.model is "3d"
// walks the 3D walker (trial::Trial3DBatchRunner on set_params_3d's model), as `walklab evolve
// --model 3d` does.
// Construct, start, cancel and read best() on the GUI thread; the signals arrive there.
#include <QObject>
#include <QString>
#include <atomic>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>

#include <vector>

#include "analysis/run_log.hpp"
#include "biped2d/params.hpp"
#include "biped3d/params.hpp"
#include "evolution/run_folder.hpp"
#include "evolution/strategy.hpp"
#include "evolution/tournament.hpp"

namespace walklab::gui {

class EvolutionRunner : public QObject {
  Q_OBJECT

 public:
  /// The controller a desktop run started from, in its run folder.
  static constexpr const char* kStartFile = evolution::RunFolder::kStartFile;

  explicit EvolutionRunner(const biped2d::Params& params, QObject* parent = nullptr);
  /// Cancels a run in progress and waits for its worker.
  ~EvolutionRunner() override;
  /// The 3D walker's model, for runs and tournaments of 3D runs. GUI thread; ignored while a job
  /// runs (its worker's trials read the model), so give it again before starting a 3D job.
  void set_params_3d(const biped3d::Params& params) {
    if (!running()) params3d_ = params;
  }

  /// Starts a run of `config`, bootstrapped from `bootstrap` when given (start_run), on
  /// `threads` threads (0 = all cores), written to `out_dir` when not empty. Returns false with
  /// a one-line `error` (and starts nothing) if a run is going or the settings cannot work.
  /// A run folder also gets the bootstrap as `start.json` (kStartFile), so that the command
  /// its files record (`--from DIR/start.json`) can be run again.
  bool start(const evolution::RunConfig& config, std::optional<control::Controller> bootstrap,
             int threads, const QString& out_dir, QString* error);
  /// What a resumed run is, for the panel: where its checkpoint left it and its target.
  struct Resumed {
    int generation = 0;           ///< the first generation to run (the checkpoint's)
    int generations = 0;          ///< the run's target
    int trials_per_generation = 0;  ///< population × terrains each
    bool pruning = false;         ///< a pruning run (its target moves when the stop rule fires)
    int pruning_started_at = -1;  ///< its first pruning generation (-1: not recorded)
    int pruning_stopped_at = -1;  ///< the generation its stop rule (or cap) ended pruning, or -1
    std::optional<evolution::Elite> elite;       ///< the checkpoint's newest elite
    std::vector<analysis::RunLogRow> history;    ///< the log's rows, as trimmed to the checkpoint
    evolution::RunConfig config;                 ///< the run's settings and trial rules
  };
  /// Goes on with the run in folder `dir` from its checkpoint, as `walklab evolve --resume DIR`
  /// does: the checkpoint's settings, `threads` threads (0 = all cores). The folder is taken for
  /// writing (evolution::RunFolderLock) until the run ends, and its log is trimmed to the
  /// checkpoint. A run that has run all its generations goes on to `new_target` when that is
  /// more (as `--resume DIR --generations N`, and its files' command says so). False with a
  /// one-line `error` (and nothing starts, the folder untouched) while a run is going, for a
  /// folder that is not a run's, one another run is writing, a run at its target with no later
  /// one given, an ended pruning run, or a 3D run without the 3D model loaded.
  bool resume(const QString& dir, int threads, QString* error, Resumed* resumed = nullptr, int new_target = 0);
  /// Continues the last run as a pruning run (evolution::begin_pruning, §2.7.5):
  /// `after_generations` without pruning once the stop rule fires, at most `max_generations`
  /// of pruning. A run with a folder prunes into a new one beside it (pruning_folder_for), as
  /// `walklab prune --from DIR --out DIR-prune` does and with that command in its files, so
  /// that it resumes and holds its tournament as that one's would; `folder` is set to it. A run
  /// without a folder prunes in memory (`folder` empty). False with a one-line `error` (and
  /// nothing starts) where evolution::pruning_refusal refuses (under 50 generations, a CMA-ES,
  /// 3D or pruning run), while a run is going, or if the new folder cannot be made.
  bool start_pruning(int after_generations, int max_generations, int threads, QString* error,
                     QString* folder = nullptr);
  /// Where the pruning of the run in `run_dir` goes: `run_dir`-prune, or -prune-2, -prune-3, …
  /// beside it (the path made absolute and normal first), the first that does not exist or is
  /// an empty folder.
  static std::filesystem::path pruning_folder_for(const std::filesystem::path& run_dir);
  /// Holds the tournament of the run in memory (evolution::run_tournament, §2.7.3): every kept
  /// elite walks `candidate_trials` new terrains, the winner `final_trials`. tournament_progress
  /// reports, tournament_won then run_finished end it. False with a one-line `error` (and
  /// nothing starts) without a run that has elites, or while a run is going.
  bool start_tournament(int candidate_trials, int final_trials, int threads, QString* error,
                        evolution::TournamentPick pick = evolution::TournamentPick::kBestMean);
  /// Asks the run or tournament to stop between evaluations; run_finished(false, ...) follows.
  void cancel();
  bool running() const { return running_.load(); }
  /// The newest elite (the generation's best, as best.json holds it), once a generation is done.
  std::optional<evolution::Elite> best() const;
  /// The state of the last run or pruning run at its end (or cancel), kept for pruning and the
  /// tournament; nullopt before the first one ends.
  std::optional<evolution::RunState> state() const;
  /// The last tournament of the run in memory; reset when a run or pruning run starts.
  std::optional<evolution::TournamentResult> tournament() const;
  /// Where the last tournament's winner was saved ("saved to DIR/winner.json", or why it
  /// could not be), for a run with a folder; empty otherwise.
  QString winner_saved() const;
  /// The file the last tournament's winner was saved to, or empty (no folder, or not saved).
  QString winner_file() const;
  /// Why start_pruning / start_tournament would refuse now, as one line ("" if they would not).
  QString pruning_refusal() const;
  /// The model ("2d", "3d") of what Adopt would take, the tournament's winner or the newest
  /// elite, or empty without either; cheap (each edit of the live walker asks).
  std::string adoptable_model() const;
  QString tournament_refusal() const;
  /// The model ("2d", "3d") of the run kept for pruning and the tournament, or empty without
  /// one; cheap.
  std::string run_model() const;

  /// Generations a run must have before it can be pruned (§2.7.5's reference window).
  static constexpr int kPruningReference = 50;

 signals:
  void evaluated(int done, int total);
  /// `total_generations` is the run's target; a pruning run's changes when its stop rule fires.
  void generation_finished(const walklab::evolution::GenerationStats& stats, int total_generations);
  /// Trials done of the whole tournament (the elites' and then the winner's).
  void tournament_progress(int done, int total);
  /// The winner: its generation, mean over the candidate terrains [m] and falls there, then
  /// over the final terrains its fall %, mean Cmt, mean speed [m/s], and its connection count.
  /// `cmt` is NaN when no trial got forward without a fall.
  void tournament_won(int generation, double mean, int candidate_falls, double fall_percent, double cmt,
                      double speed, int connections);
  void run_finished(bool completed, const QString& message);

 private:
  // A run folder being written, with its lock (held by the worker until the run ends).
  struct WrittenFolder {
    evolution::RunFolder folder;
    evolution::RunFolderLock lock;
  };
  // Makes run folder `dir` (new, or an empty folder) holding `state` as its checkpoint and
  // `start`, when given, as kStartFile; taken for writing. On failure the folder is left as it
  // was, and the error thrown.
  static WrittenFolder make_folder(const std::filesystem::path& dir, const evolution::RunState& state,
                                   const control::Controller* start);
  // Runs `state`'s generations up to its target on the worker thread (on the 2D walker
  // `params2d`), recording each in `folder` when given, then keeps the state in state_.
  void work(evolution::RunState state, biped2d::Params params2d, int threads,
            std::optional<WrittenFolder> folder, QString what);
  void work_tournament(evolution::RunState state, evolution::TournamentSpec spec, std::string folder);
  // How a pruning run's pruning ended, for its result line: ", the stop rule ended ...".
  static QString pruning_end_text(const evolution::RunState& state);
  // Joins the previous worker and marks a new job as running.
  void begin_job();

  // The 2D walker a run walks: the model its checkpoint holds (evolve --model-params), else the
  // window's.
  biped2d::Params walker_of(const evolution::RunState& state) const;
  // The 3D trials of a 3D run (nullptr for a 2D one), made on the worker thread.
  std::unique_ptr<trial::BatchRunner> runner_for(const evolution::RunState& state, int threads) const;

  const biped2d::Params params_;
  std::optional<biped3d::Params> params3d_;
  std::thread worker_;
  std::atomic<bool> cancel_{false};
  std::atomic<bool> running_{false};
  mutable std::mutex mutex_;  // guards best_, state_, tournament_
  std::optional<evolution::Elite> best_;
  std::optional<evolution::RunState> state_;
  std::optional<evolution::TournamentResult> tournament_;
  /// The run folder whose checkpoint holds state_ (empty: a run without one, or pruned in
  /// memory since): a tournament's winner goes there as winner.json, as `walklab tournament`
  /// writes it (it was lost with the window).
  std::string state_folder_;
  QString winner_saved_;  ///< where the last tournament's winner was saved, in words (or why not)
  QString winner_file_;   ///< the file it was saved to, or empty
};

}  // namespace walklab::gui

#include "app/gui/evolution_runner.hpp"

#include <cmath>
#include <QMetaType>
#include <filesystem>

#include "core/command_text.hpp"
#include "core/error.hpp"
#include "evolution/run_folder.hpp"
#include "io/controller_json.hpp"
#include "trial/trial3d.hpp"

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

void EvolutionRunner::begin_job() {
  if (worker_.joinable()) worker_.join();  // the previous job has finished
  cancel_.store(false);
  running_.store(true);
}

EvolutionRunner::WrittenFolder EvolutionRunner::make_folder(const std::filesystem::path& dir,
                                                             const evolution::RunState& state,
                                                             const control::Controller* start) {
  // The callers refuse a folder that is not empty, so that a failed start leaves it empty.
  evolution::RunFolderLock lock;
  evolution::RunFolder made = evolution::RunFolder::begin(dir, state, &lock, start);
  return WrittenFolder{std::move(made), std::move(lock)};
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
  if (config.model == "3d" && !params3d_) return fail(tr("3D: no 3D model loaded"));
  if (config.model == "3d" && (!bootstrap || bootstrap->model != "3d"))
    return fail(tr("3D runs start from a 3D controller (paper §3.5.1): tick \"start from the current controller\""));
  if (config.topology == control::Topology::kSIL && config.model == "2d" &&
      (!bootstrap || control::topology_of_links(*bootstrap) == control::Topology::kLPD))
    return fail(tr("SIL runs keep the links of the walker they start from: start from a pruned walker "
                   "(tick \"start from the current controller\"), not an LPD one (paper §2.7.4)"));
  if (config.topology != control::Topology::kLPD && !bootstrap)
    return fail(tr("%1 runs start from an LPD controller (paper §2.7.4): tick \"start from the "
                   "current controller\"")
                    .arg(QString::fromStdString(control::to_string(config.topology))));
  if (!out_dir.isEmpty() && std::filesystem::exists(out_dir.toStdString()) &&
      !std::filesystem::is_empty(out_dir.toStdString()))
    return fail(tr("%1: the folder exists and is not empty; choose a new one").arg(out_dir));
  evolution::RunState state;
  std::optional<WrittenFolder> folder;
  try {
    state = evolution::start_run(config, bootstrap ? &*bootstrap : nullptr, config.mutation.sigma);
  } catch (const std::exception& e) {
    return fail(QString::fromUtf8(e.what()));
  }
  // The folder is made here, so that a path that cannot be written is said before the run.
  if (!out_dir.isEmpty()) {
    try {
      folder.emplace(make_folder(out_dir.toStdString(), state, bootstrap ? &*bootstrap : nullptr));
    } catch (const std::exception& e) {
      return fail(QString::fromUtf8(e.what()));
    }
  }
  begin_job();
  {
    std::lock_guard lock(mutex_);
    best_.reset();
    tournament_.reset();
  }
  worker_ = std::thread(&EvolutionRunner::work, this, std::move(state), params_, threads, std::move(folder),
                        tr("finished %1 generations"));
  return true;
}

bool EvolutionRunner::resume(const QString& dir, int threads, QString* error, Resumed* resumed, int new_target) {
  const auto fail = [&](const QString& message) {
    if (error) *error = message;
    return false;
  };
  if (running_.load()) return fail(tr("a run is already going: cancel it first"));
  if (dir.trimmed().isEmpty()) return fail(tr("choose the run folder to resume"));
  evolution::RunState state;
  std::optional<WrittenFolder> folder;
  try {
    evolution::RunFolder opened = evolution::RunFolder::open(dir.toStdString());
    // Taken first, so that the checkpoint read is the last (no other run writes after it);
    // a refused resume leaves the log and checkpoint as they were.
    evolution::RunFolderLock lock = opened.lock_for_writing();
    state = opened.read();
    if (state.config.model == "3d" && !params3d_) return fail(tr("%1 is a 3D run: no 3D model loaded").arg(dir));
    if (state.generation >= state.config.generations && state.config.pruning.enabled)
      return fail(tr("%1: its pruning run has ended (its last generation: %2)").arg(dir).arg(state.generation - 1));
    if (state.generation >= state.config.generations) {
      if (new_target <= state.generation)
        return fail(tr("%1 has run all %2 of its generations: set Generations above %2 to take it further")
                        .arg(dir)
                        .arg(state.config.generations));
      // As `walklab evolve --resume DIR --generations N`, which the elites' command then names.
      state.config.generations = new_target;
      state.config.command += " && walklab evolve --resume " + shell_word(dir.toStdString()) +
                              " --generations " + std::to_string(new_target);
    }
    opened.trim_log(state);
    if (resumed) {
      resumed->generation = state.generation;
      resumed->generations = state.config.generations;
      resumed->trials_per_generation = static_cast<int>(state.population.size()) * state.config.trials_per_individual;
      resumed->pruning = state.config.pruning.enabled;
      resumed->pruning_started_at = state.config.pruning.started_at;
      resumed->pruning_stopped_at = state.pruning_stopped_at;
      if (!state.elites.empty()) resumed->elite = state.elites.back();
      resumed->config = state.config;
      // Read before the worker appends to it. A run cancelled in its first generation has no
      // rows yet, which read_run_log refuses: its history is empty.
      try {
        resumed->history = analysis::read_run_log(opened.log_path()).rows;
      } catch (const InputError&) {
        resumed->history.clear();
      }
    }
    folder.emplace(WrittenFolder{std::move(opened), std::move(lock)});
  } catch (const std::exception& e) {
    return fail(QString::fromUtf8(e.what()));
  }
  begin_job();
  {
    std::lock_guard lock(mutex_);
    best_ = state.elites.empty() ? std::nullopt : std::optional(state.elites.back());
    tournament_.reset();
  }
  const biped2d::Params walker = walker_of(state);
  worker_ = std::thread(&EvolutionRunner::work, this, std::move(state), walker, threads, std::move(folder),
                        tr("finished the run's %1 generations"));
  return true;
}

std::filesystem::path EvolutionRunner::pruning_folder_for(const std::filesystem::path& run_dir) {
  // The run's folder by its full name, so that "DIR/", "." and "DIR/." name a sibling of it,
  // not a folder inside it (a trailing separator or dot leaves no file name to extend).
  std::error_code ec;
  std::filesystem::path run = std::filesystem::absolute(run_dir, ec).lexically_normal();
  if (!run.has_filename()) run = run.parent_path();
  for (int n = 1;; ++n) {
    std::filesystem::path candidate = run;
    candidate += n == 1 ? std::string("-prune") : "-prune-" + std::to_string(n);
    // Free: nothing there, or an empty folder (not an empty file, which RunFolder refuses).
    if (!std::filesystem::exists(candidate, ec) ||
        (std::filesystem::is_directory(candidate, ec) && std::filesystem::is_empty(candidate, ec)))
      return candidate;
  }
}

bool EvolutionRunner::start_pruning(int after_generations, int max_generations, int threads,
                                    QString* error, QString* folder_made) {
  const auto fail = [&](const QString& message) {
    if (error) *error = message;
    return false;
  };
  if (folder_made) folder_made->clear();
  if (const QString why = pruning_refusal(); !why.isEmpty()) return fail(why);
  if (after_generations < 0) return fail(tr("generations after pruning: 0 or more"));
  if (max_generations < 1) return fail(tr("pruning cap: at least 1 generation"));
  evolution::RunState state = *this->state();
  std::string run_dir;
  {
    std::lock_guard lock(mutex_);
    run_dir = state_folder_;
  }
  const std::filesystem::path out = run_dir.empty() ? std::filesystem::path() : pruning_folder_for(run_dir);
  evolution::PruningStart start;
  start.after_generations = after_generations;
  start.max_generations = max_generations;
  start.reference_generations = kPruningReference;
  // The command that makes the same pruning run again: from the run's folder, whose checkpoint
  // holds the state pruned here.
  start.command = run_dir.empty() ? QStringLiteral("walklab (desktop) prune --after %1 --max-generations %2")
                                        .arg(after_generations)
                                        .arg(max_generations)
                                        .toStdString()
                                  : "walklab prune --from " + shell_word(run_dir) + " --out " +
                                        shell_word(out.string()) + " --after " + std::to_string(after_generations) +
                                        " --max-generations " + std::to_string(max_generations);
  std::optional<WrittenFolder> folder;
  try {
    evolution::begin_pruning(state, start);
    if (!out.empty()) folder.emplace(make_folder(out, state, nullptr));  // an empty folder or none (pruning_folder_for)
  } catch (const std::exception& e) {
    return fail(QString::fromUtf8(e.what()));
  }
  begin_job();
  {
    std::lock_guard lock(mutex_);
    tournament_.reset();
  }
  if (folder_made) *folder_made = QString::fromStdString(out.string());
  const biped2d::Params walker = walker_of(state);
  worker_ = std::thread(&EvolutionRunner::work, this, std::move(state), walker, threads, std::move(folder),
                        tr("the pruning run finished: %1 generations in all"));
  return true;
}

bool EvolutionRunner::start_tournament(int candidate_trials, int final_trials, int threads,
                                       QString* error, evolution::TournamentPick pick) {
  const auto fail = [&](const QString& message) {
    if (error) *error = message;
    return false;
  };
  if (const QString why = tournament_refusal(); !why.isEmpty()) return fail(why);
  if (candidate_trials < 1 || final_trials < 1)
    return fail(tr("tournament: at least 1 terrain per elite and 1 for the winner"));
  evolution::TournamentSpec spec;
  spec.candidate_trials = candidate_trials;
  spec.final_trials = final_trials;
  spec.threads = threads;
  spec.pick = pick;
  evolution::RunState state = *this->state();
  std::string folder;
  begin_job();
  {
    std::lock_guard lock(mutex_);
    tournament_.reset();
    folder = state_folder_;
  }
  worker_ = std::thread(&EvolutionRunner::work_tournament, this, std::move(state), spec, std::move(folder));
  return true;
}

void EvolutionRunner::cancel() {
  cancel_.store(true);
}

std::optional<evolution::Elite> EvolutionRunner::best() const {
  std::lock_guard lock(mutex_);
  return best_;
}

std::optional<evolution::RunState> EvolutionRunner::state() const {
  std::lock_guard lock(mutex_);
  return state_;
}

std::optional<evolution::TournamentResult> EvolutionRunner::tournament() const {
  std::lock_guard lock(mutex_);
  return tournament_;
}

QString EvolutionRunner::winner_saved() const {
  std::lock_guard lock(mutex_);
  return tournament_ ? winner_saved_ : QString();
}

QString EvolutionRunner::winner_file() const {
  std::lock_guard lock(mutex_);
  return tournament_ ? winner_file_ : QString();
}

QString EvolutionRunner::pruning_refusal() const {
  if (running_.load()) return tr("a run is going: wait for it or cancel it");
  std::lock_guard lock(mutex_);
  if (!state_) return tr("pruning continues a FIL run: run one first");
  const std::string why = evolution::pruning_refusal(*state_, kPruningReference);
  return QString::fromStdString(why);
}

std::string EvolutionRunner::adoptable_model() const {
  std::lock_guard lock(mutex_);
  if (tournament_) return tournament_->champion.model;
  return best_ ? best_->controller.model : std::string();
}

std::string EvolutionRunner::run_model() const {
  std::lock_guard lock(mutex_);
  return state_ ? state_->config.model : std::string();
}

QString EvolutionRunner::tournament_refusal() const {
  if (running_.load()) return tr("a run is going: wait for it or cancel it");
  std::lock_guard lock(mutex_);
  if (!state_ || state_->elites.empty())
    return tr("the tournament needs a run with elites: run one first");
  return {};
}

biped2d::Params EvolutionRunner::walker_of(const evolution::RunState& state) const {
  return state.config.model_params ? *state.config.model_params : params_;
}

std::unique_ptr<trial::BatchRunner> EvolutionRunner::runner_for(const evolution::RunState& state,
                                                                int threads) const {
  if (state.config.model != "3d") return nullptr;
  // The model the run evolved on (evolve --model 3d --model-params), else the desktop's.
  if (state.config.model3d_params)
    return std::make_unique<trial::OwningTrial3DBatchRunner>(*state.config.model3d_params, threads);
  if (!params3d_) throw std::runtime_error("no 3D model loaded");
  return std::make_unique<trial::Trial3DBatchRunner>(*params3d_, threads);
}

QString EvolutionRunner::pruning_end_text(const evolution::RunState& state) {
  // A generation's name counts from 0, as Adopt's "gen. N" does; the cap (WalkLab's, not the
  // paper's) is not the stop rule (§2.7.5), and is not called it.
  const evolution::PruningSpec& p = state.config.pruning;
  if (state.pruning_stopped_at < 0) return tr(", the stop rule did not fire");
  // What ended it, as the run recorded it; for a checkpoint from before that, from its files
  // (`--stop-pruning` names itself in the command; the cap's last generation is its).
  evolution::PruningStop by = state.pruning_stopped_by;
  if (by == evolution::PruningStop::kNone)
    by = state.config.command.find("--stop-pruning") != std::string::npos ? evolution::PruningStop::kByHand
         : p.max_generations > 0 && p.started_at >= 0 && state.pruning_stopped_at == p.started_at + p.max_generations - 1
             ? evolution::PruningStop::kCap
             : evolution::PruningStop::kRule;
  if (by == evolution::PruningStop::kByHand)
    return tr(", pruning was ended with generation %1 (--stop-pruning)").arg(state.pruning_stopped_at);
  const bool capped = by == evolution::PruningStop::kCap;
  return capped ? tr(", the cap of %1 generations ended pruning with generation %2")
                      .arg(p.max_generations)
                      .arg(state.pruning_stopped_at)
                : tr(", the stop rule ended pruning with generation %1").arg(state.pruning_stopped_at);
}

void EvolutionRunner::work(evolution::RunState state, biped2d::Params params2d, int threads,
                           std::optional<WrittenFolder> folder, QString what) {
  bool completed = true;
  QString message;
  const std::string out_dir = folder ? folder->folder.dir().string() : std::string();
  try {
    const std::unique_ptr<trial::BatchRunner> runner3d = runner_for(state, threads);
    SignalObserver observer(this);
    while (state.generation < state.config.generations) {
      bool done = false;
      const evolution::GenerationStats stats =
          runner3d ? evolution::run_generation(state, params2d, *runner3d, &observer, &cancel_, &done)
                   : evolution::run_generation(state, params2d, threads, &observer, &cancel_, &done);
      if (!done) {
        completed = false;
        message = tr("cancelled after %1 generations").arg(state.generation);
        // The folder's checkpoint holds the last whole generation.
        if (folder)
          message += tr("; Resume… in this panel, or walklab evolve --resume %1, continues it")
                         .arg(QString::fromStdString(shell_word(out_dir)));
        break;
      }
      if (folder) folder->folder.record(stats, state);
      if (!state.elites.empty()) {
        std::lock_guard lock(mutex_);
        best_ = state.elites.back();
      }
      emit generation_finished(stats, state.config.generations);
    }
    if (completed)
      message = what.arg(state.generation) +
                (out_dir.empty() ? QString() : tr(" in %1").arg(QString::fromStdString(out_dir)));
    if (completed && state.config.pruning.enabled && !state.elites.empty())
      message +=
          tr(": the best has %1 links").arg(state.elites.back().controller.connection_count()) +
          pruning_end_text(state);
    // Keep the run (between generations, so also when cancelled) for pruning and the tournament.
    std::lock_guard lock(mutex_);
    state_ = std::move(state);
    state_folder_ = out_dir;  // the folder's checkpoint holds it (none: in memory only)
  } catch (const std::exception& e) {
    completed = false;
    message = tr("the run stopped: %1").arg(QString::fromUtf8(e.what()));
  }
  folder.reset();  // lets go of the run folder before the run is said to be over
  running_.store(false);
  emit run_finished(completed, message);
}

void EvolutionRunner::work_tournament(evolution::RunState state, evolution::TournamentSpec spec, std::string folder) {
  bool completed = false;
  QString message;
  int generation = 0, connections = 0, candidate_falls = 0;
  double mean = 0.0;
  trial::EvaluationSummary summary;
  try {
    const int candidate_total = static_cast<int>(state.elites.size()) * spec.candidate_trials;
    const int total = candidate_total + spec.final_trials;
    const std::unique_ptr<trial::BatchRunner> runner3d = runner_for(state, spec.threads);
    std::optional<evolution::TournamentResult> result = evolution::run_tournament(
        state, walker_of(state), spec, runner3d.get(),
        [&](evolution::TournamentPhase phase, int done, int) {
          const bool candidates = phase == evolution::TournamentPhase::kCandidates;
          emit tournament_progress(candidates ? done : candidate_total + done, total);
        },
        &cancel_);
    if (result) {
      completed = true;
      generation = state.elites[static_cast<std::size_t>(result->winner)].generation;
      mean = result->winner_mean;
      candidate_falls = result->candidate_falls[static_cast<std::size_t>(result->winner)];
      summary = result->summary;
      connections = result->champion.connection_count();
      result->champion.provenance.note =
          (folder.empty() ? std::string("tournament winner (desktop): ")
                          : "tournament winner of " + folder + " (desktop): ") +
          evolution::describe_win(*result, spec, generation);
      message = tr("the elite of generation %1 won the tournament of %2 elites")
                    .arg(generation)
                    .arg(state.elites.size());
      // Beside the run's files, as `walklab tournament --run DIR` writes it.
      QString saved, file;
      if (!folder.empty()) {
        const std::string path = (std::filesystem::path(folder) / "winner.json").string();
        try {
          io::save_controller(path, result->champion);
          saved = tr("saved to %1").arg(QString::fromStdString(path));
          file = QString::fromStdString(path);
        } catch (const std::exception& e) {
          saved = tr("could not save it to %1: %2").arg(QString::fromStdString(path), QString::fromUtf8(e.what()));
        }
        message += QStringLiteral("; ") + saved;
      }
      std::lock_guard lock(mutex_);
      tournament_ = std::move(result);
      winner_saved_ = saved;
      winner_file_ = file;
    } else {
      message = tr("tournament cancelled");
    }
  } catch (const std::exception& e) {
    message = tr("the tournament stopped: %1").arg(QString::fromUtf8(e.what()));
  }
  running_.store(false);
  if (completed)
    emit tournament_won(generation, mean, candidate_falls, summary.fall_percent,
                        summary.cmt_trials > 0 ? summary.cmt_mean : std::nan(""),  // none without a distance
                        summary.speed_mean, connections);
  emit run_finished(completed, message);
}

}  // namespace walklab::gui

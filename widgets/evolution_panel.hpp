#pragma once
// The evolution panel (issue 6): set up a short run (topology, optimiser, population, generations, seed,
// threads, trial length, start from the current controller, an optional run folder), start
// and cancel it, watch the fitness chart, progress and ETA, and adopt the best controller.
// After a run, the run in memory can go on as a pruning run (§2.7.5; its generations join the
// chart in their own colours) or hold its tournament (§2.7.3); "adopt" then takes the winner.
// A view: it emits what the user asks for; app/gui's EvolutionRunner does the work and reports
// back through the on_* slots. GUI thread only.
#include <QElapsedTimer>
#include <QWidget>
#include <cstdint>
#include <optional>

#include <vector>

#include "analysis/run_log.hpp"
#include "control/controller.hpp"
#include "trial/trial2d.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace walklab::widgets {

class FitnessChart;
class SeedField;

struct EvolutionSettings {
  control::Topology topology = control::Topology::kLPD;
  bool cmaes = false;         ///< CMA-ES instead of the paper's evolution strategy
  int population = 30;
  int generations = 20;
  std::uint64_t seed = 1;
  int threads = 1;
  double trial_seconds = 20.0;  ///< [s] each evaluation's time cap (TrialConfig::max_time)
  int trials_per_individual = 1;  ///< terrains each individual walks a generation (the paper: 1)
  double roughness = 1.0;
  bool from_current = true;   ///< bootstrap the population from the live controller
  QString out_dir;            ///< write a run folder there when not empty
  int prune_after = 200;      ///< pruning: generations without pruning after the stop rule
  int prune_cap = 854;        ///< pruning: at most this many generations of pruning (the paper's longest phase)
  int candidate_trials = 20;  ///< tournament: new terrains per elite (§2.7.3: 20)
  int final_trials = 100;     ///< tournament: new terrains for the winner (§2.7.3: 1000)
  /// tournament: the fewest falls over the candidate terrains wins rather than the best mean,
  /// which is §2.7.3's rule (evolution::TournamentPick)
  bool pick_fewest_falls = false;
};

/// A run that goes on from its folder's checkpoint (Resume…), as the panel shows it.
struct ResumedRun {
  QString dir;
  int first_generation = 0;       ///< the checkpoint's generation, the first to run
  int total_generations = 0;      ///< the run's target
  int trials_per_generation = 0;  ///< population × terrains each
  bool pruning = false;           ///< a pruning run (§2.7.5)
  int pruning_started_at = -1;    ///< its first pruning generation (-1: not recorded)
  int pruning_stopped_at = -1;    ///< the generation that ended its pruning (-1: not yet)
  int elite_generation = -1;      ///< the newest elite the checkpoint holds (-1: none yet)
  double elite_fitness = 0.0;     ///< [m]
  std::vector<analysis::RunLogRow> history;  ///< the log's generations before the resume
  /// The run's own settings and its trial rules in words, which the panel shows while it goes
  /// (it showed the last run's folder and the window's rules); threads, the start, pruning and
  /// tournament fields stay the user's.
  EvolutionSettings settings;
  QString rules;
  bool three_d = false;  ///< a 3D run: the 2D fields (topology, roughness) keep the user's
};

class EvolutionPanel : public QWidget {
  Q_OBJECT

 public:
  explicit EvolutionPanel(QWidget* parent = nullptr);

  EvolutionSettings settings() const;
  void set_settings(const EvolutionSettings& s);
  /// The 3D walker is live: its runs evolve SIL networks (paper §2.7.3) on the live terrain's r,
  /// so the topology and roughness fields wait, and say so.
  void set_three_d(bool three_d);
  /// The 2D trial rules runs use (the window's Simulation → Trial rules…), shown in words for the
  /// chosen topology; a 3D run keeps the paper's.
  void set_trial_rules(const trial::TrialRules& rules);
  QString trial_rules_text() const;
  /// The live 2D walker a run "from the current controller" starts from. With `take_topology`
  /// (a walker brought in whole, not an edit) the topology field takes its topology when it is
  /// one of the field's, so that a run does not quietly drop its links; a chosen topology that
  /// would switch off links it uses is said under the checkbox.
  void set_live_walker(const control::Controller& controller, bool take_topology);
  /// The warning under "from the current controller": links the run's start switches off or on
  /// (a hand-pruned link back on in a FIL run); empty when it keeps the walker's links.
  QString dropped_links_text() const;
  FitnessChart* chart() const { return chart_; }
  QPushButton* start_button() const { return start_; }
  QPushButton* cancel_button() const { return cancel_; }
  QPushButton* adopt_button() const { return adopt_; }
  QPushButton* prune_button() const { return prune_; }
  QPushButton* tournament_button() const { return tournament_; }
  QPushButton* resume_button() const { return resume_; }
  /// Asks to resume the run in `dir` on the panel's threads, with the Generations field as the
  /// new target of a run that has run all its generations (what Resume… does once a folder is
  /// chosen).
  void request_resume(const QString& dir);
  QString status() const;
  /// Whether pruning and the tournament can work now: an empty text enables the button, any
  /// other text is why not (shown as its tooltip). Both start disabled.
  void set_follow_ups(const QString& prune_refusal, const QString& tournament_refusal);
  /// Why the run's walkers cannot be adopted now (a 3D run while the 2D walker is live), or
  /// empty: the Adopt button is off with this as its tooltip.
  void set_adopt_refusal(const QString& why);

 public slots:
  void on_started(const walklab::widgets::EvolutionSettings& s);
  /// A run resumed from its folder: the chart shows its log so far, marked where it resumed.
  void on_resumed(const walklab::widgets::ResumedRun& run);
  void on_evaluated(int done, int total);
  /// A generation of the run; `connections` (≥ 0) is its best's link count (shown while
  /// pruning), `total_generations` (> 0) the run's target (a pruning run's changes when its stop
  /// rule fires); `pruning_stopped` marks the generation that ended pruning on the chart.
  void on_generation(int generation, double best, double mean, double fall_percent, double elite,
                     int connections = -1, int total_generations = 0, bool pruning_stopped = false);
  /// The run in memory goes on as a pruning run from `first_generation`, at most to
  /// `max_generations` (its target: the pruning cap and the generations after it, until the stop
  /// rule fires), written to `folder` when not empty (then the Run folder field's, so that
  /// Resume… goes on with it).
  void on_pruning_started(int first_generation, int max_generations, int population,
                          const QString& folder = {});
  void on_tournament_started(int candidates, int candidate_trials, int final_trials);
  void on_tournament_progress(int done, int total);
  /// Where the winner just announced was saved (EvolutionRunner::winner_saved), said after it.
  void note_winner_saved(const QString& where);
  void on_tournament_won(int generation, double mean, int candidate_falls, double fall_percent, double cmt,
                         double speed, int connections);
  /// The end of any run, pruning run or tournament.
  void on_finished(bool completed, const QString& message);
  void on_error(const QString& message);

 signals:
  void start_requested(const walklab::widgets::EvolutionSettings& settings);
  void cancel_requested();
  void resume_requested(const QString& dir, int threads, int generations);
  void adopt_requested();
  void prune_requested(const walklab::widgets::EvolutionSettings& settings);
  void tournament_requested(const walklab::widgets::EvolutionSettings& settings);
  /// A line that comes and goes with the settings (what a run would drop of the live walker's
  /// links) came or went: the page's height changed.
  void lines_changed();

 private:
  void update_progress();
  void update_buttons();
  void show_adopt_best();
  void begin_job();

  QComboBox* topology_;
  QComboBox* optimizer_;
  QSpinBox* population_;
  QSpinBox* generations_;
  SeedField* seed_;
  QSpinBox* threads_;
  QDoubleSpinBox* trial_seconds_;
  QSpinBox* trials_per_individual_;
  QDoubleSpinBox* roughness_;
  QCheckBox* from_current_;
  QLabel* rules_;
  static QString topology_tip();
  trial::TrialRules trial_rules_;
  QString resumed_rules_;  ///< a resumed run's rules in words, shown until a new run starts (else empty)
  bool resumed_three_d_ = false;  ///< the resumed run is of the 3D walker
  bool three_d_ = false;
  void show_trial_rules();
  QLineEdit* out_dir_;
  QSpinBox* prune_after_;
  QSpinBox* prune_cap_;
  QSpinBox* candidate_trials_;
  QSpinBox* final_trials_;
  QComboBox* tournament_pick_;
  QPushButton* start_;
  QPushButton* cancel_;
  QPushButton* adopt_;
  QPushButton* prune_;
  QPushButton* tournament_;
  QPushButton* resume_;
  QProgressBar* progress_;
  QLabel* status_;
  FitnessChart* chart_;
  QElapsedTimer clock_;
  // Progress of the job going: generations [first_generation_, total_generations_) of
  // population_size_ individuals, or a tournament's trials.
  int tournament_final_trials_ = 0;
  int tournament_candidate_trials_ = 0;
  int first_generation_ = 0, total_generations_ = 0, population_size_ = 0, generations_done_ = 0,
      evaluated_ = 0;
  enum class Job { kNone, kRun, kPruning, kTournament } job_ = Job::kNone;
  bool after_pruning_ = false;  // the pruning run's stop rule has fired
  bool have_best_ = false, have_champion_ = false;
  QString best_text_;    // the adopt button's text for the newest elite
  QString last_generation_text_;  // the newest generation's numbers, kept in the final line
  QLabel* dropped_links_ = nullptr;      // a run from the live walker would switch off its links
  std::optional<control::Controller> live_walker_;
  void show_dropped_links();
  QLabel* three_d_topology_ = nullptr;   // shown for the topology field while 3D is live
  QLabel* three_d_roughness_ = nullptr;  // ... and for the roughness field
  QString result_text_;  // the tournament's result, shown when it ends
  QString prune_refusal_ = QStringLiteral("run a FIL run first");
  QString adopt_refusal_;
  QString adopt_tooltip_;  // what Adopt puts in, while it may
  QString tournament_refusal_ = QStringLiteral("run first");
};

}  // namespace walklab::widgets

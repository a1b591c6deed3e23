#include "widgets/evolution_panel.hpp"

#include <cmath>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>
#include <QThread>
#include <QToolButton>
#include <QVBoxLayout>

#include "widgets/fitness_chart.hpp"
#include "widgets/form_fields.hpp"

namespace walklab::widgets {
namespace {
QString duration_text(double seconds) {
  if (seconds < 90) return QObject::tr("%1 s").arg(seconds, 0, 'f', 0);
  if (seconds < 5400) return QObject::tr("%1 min").arg(seconds / 60.0, 0, 'f', 0);
  return QObject::tr("%1 h").arg(seconds / 3600.0, 0, 'f', 1);
}
}  // namespace

EvolutionPanel::EvolutionPanel(QWidget* parent) : QWidget(parent) {
  // The progress and the status first, at the panel's full width, where they are seen without
  // scrolling (a refusal to start, a tournament's result); then the settings and the chart
  // side by side, and the buttons under both (so that the chart is as wide as the form leaves,
  // not the wider rows of buttons: at 1280 × 720 nothing scrolls sideways).
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(4, 4, 4, 4);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1);
  progress_->setValue(0);
  outer->addWidget(progress_);
  status_ =
      new QLabel(tr("Set up a run and press Start. The window stays usable while it runs."), this);
  status_->setWordWrap(true);
  outer->addWidget(status_);
  auto* row = new QHBoxLayout;
  row->setContentsMargins(0, 0, 0, 0);
  outer->addLayout(row, 1);
  auto* left = new QVBoxLayout;
  // The run's settings, two to a row so that the panel fits a short bottom dock.
  auto* form = new QGridLayout;
  form->setHorizontalSpacing(6);
  form->setVerticalSpacing(3);  // 6 px in all, for a 1280 × 720 screen
  topology_ = new QComboBox(this);
  topology_->addItem(QStringLiteral("LPD"), static_cast<int>(control::Topology::kLPD));
  topology_->addItem(QStringLiteral("FIL"), static_cast<int>(control::Topology::kFIL));
  topology_->addItem(QStringLiteral("SIL"), static_cast<int>(control::Topology::kSIL));
  topology_->addItem(QStringLiteral("RSIL"), static_cast<int>(control::Topology::kRSIL));
  topology_->setToolTip(topology_tip());
  optimizer_ = new QComboBox(this);
  optimizer_->addItem(tr("paper's ES"), false);
  optimizer_->addItem(QStringLiteral("CMA-ES"), true);
  optimizer_->setToolTip(
      tr("paper's ES: top 20 % as parents, crossover, self-adapting mutation (§2.7.3) · CMA-ES: "
         "samples around a mean that adapts its covariance; no elitism, no pruning"));
  population_ = new QSpinBox(this);
  population_->setRange(2, 2000);
  generations_ = new QSpinBox(this);
  generations_->setRange(1, 100000);
  seed_ = new SeedField(this);
  threads_ = threads_field(this);
  trial_seconds_ = trial_seconds_field(this, tr("Each evaluation"));
  trials_per_individual_ = new QSpinBox(this);
  trials_per_individual_->setRange(1, 10);  // generations × population × 10 still fits the progress bar's int
  trials_per_individual_->setToolTip(
      tr("Terrains each individual walks per generation; it is ranked by their mean distance "
         "(the paper: 1, a new terrain every evaluation)"));
  roughness_ = new QDoubleSpinBox(this);
  roughness_->setRange(0.0, 5.0);
  roughness_->setSingleStep(0.1);
  from_current_ = new QCheckBox(tr("from the current controller"), this);
  from_current_->setToolTip(
      tr("Bootstrap the population from the live controller (needed for FIL and RSIL); "
         "otherwise LPD starts from the paper's random population"));
  out_dir_ = new QLineEdit(this);
  out_dir_->setPlaceholderText(tr("(not saved)"));
  out_dir_->setToolTip(
      tr("A new folder for log.csv, best.json and checkpoint.json, like walklab evolve --out"));
  auto* browse = new QToolButton(this);
  browse->setText(QStringLiteral("…"));
  resume_ = new QPushButton(tr("Resume…"), this);
  resume_->setToolTip(
      tr("Go on with a run in its folder from its checkpoint, as walklab evolve --resume does: "
         "the run's own settings, this panel's threads; a run that has run all its generations "
         "goes on to the Generations field's"));
  auto* out_row = new QHBoxLayout;
  out_row->addWidget(out_dir_, 1);
  out_row->addWidget(browse);
  out_row->addWidget(resume_);
  const auto add = [&](int r, int c, const QString& label, QWidget* field) { add_field(*form, r, c, label, field); };
  add(0, 0, tr("Topology"), topology_);
  add(0, 1, tr("Population"), population_);
  add(1, 0, tr("Generations"), generations_);
  add(1, 1, tr("Seed"), seed_);
  add(2, 0, tr("Threads"), threads_);
  add(2, 1, tr("Trial length"), trial_seconds_);
  add(3, 0, tr("Roughness"), roughness_);
  add(3, 1, tr("Optimiser"), optimizer_);
  add(4, 0, tr("Terrains each"), trials_per_individual_);
  // What a 3D run uses in place of the two 2D fields, shown in their cells while 3D is live.
  // Short, so that the settings leave the chart room in the 3D walker's narrower column.
  three_d_topology_ = new QLabel(tr("SIL (3D)"), this);
  three_d_topology_->setToolTip(tr("The 3D networks' links: SIL, as the 3D controller has (paper §2.7.3)"));
  three_d_roughness_ = new QLabel(tr("live r"), this);
  three_d_roughness_->setToolTip(tr("The live terrain's scale r (the roughness slider)"));
  three_d_topology_->setObjectName(QStringLiteral("three_d_topology"));
  form->addWidget(three_d_topology_, 0, 1);
  form->addWidget(three_d_roughness_, 3, 1);
  three_d_topology_->hide();
  three_d_roughness_->hide();
  dropped_links_ = new QLabel(this);
  dropped_links_->setObjectName(QStringLiteral("dropped_links"));
  dropped_links_->setWordWrap(true);
  dropped_links_->setStyleSheet(QStringLiteral("color: #a15c00"));
  dropped_links_->hide();
  // Beside "Terrains each", which has no second field: a line less for the page to borrow from
  // the scene (at 1280 × 720 a result of two lines scrolled the buttons under the fold). What
  // it would drop of the live walker's links, when it would, under both at the form's width.
  form->addWidget(from_current_, 4, 2, 1, 2);
  form->addWidget(dropped_links_, 5, 0, 1, 4);
  form->addWidget(new QLabel(tr("Run folder"), this), 6, 0);
  form->addLayout(out_row, 6, 1, 1, 3);
  rules_ = new QLabel(this);
  rules_->setWordWrap(true);
  rules_->setToolTip(tr("The trial's budget and rules the runs use: Simulation → Trial rules…"));
  form->addWidget(new QLabel(tr("Trial rules"), this), 7, 0);
  form->addWidget(rules_, 7, 1, 1, 3);
  connect(topology_, &QComboBox::currentIndexChanged, this, &EvolutionPanel::show_trial_rules);
  connect(topology_, &QComboBox::currentIndexChanged, this, &EvolutionPanel::show_dropped_links);
  connect(from_current_, &QCheckBox::toggled, this, &EvolutionPanel::show_dropped_links);
  show_trial_rules();
  form->setColumnStretch(4, 1);  // fields keep their size; the spare width goes to the right
  left->addLayout(form);

  // Buttons, with what follows a run under them: prune it (§2.7.5) or hold its tournament
  // (§2.7.3), on the run in memory; each row's settings then its button.
  auto* buttons = new QGridLayout;
  buttons->setHorizontalSpacing(6);
  buttons->setVerticalSpacing(4);
  start_ = new QPushButton(tr("Start"), this);
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->setEnabled(false);
  adopt_ = new QPushButton(tr("Adopt best"), this);
  adopt_->setEnabled(false);
  // As wide as its longest text from the start, so that the column (and the chart beside it)
  // does not jump when a run's first generation names its elite.
  adopt_->setMinimumWidth(adopt_->fontMetrics().horizontalAdvance(tr("Adopt gen. 000 (00.0 m)")) + 24);
  adopt_tooltip_ = tr("Put the newest elite into the live simulation (undoable)");
  adopt_->setToolTip(adopt_tooltip_);
  prune_after_ = new QSpinBox(this);
  prune_after_->setRange(0, 100000);
  prune_after_->setPrefix(tr("then "));
  prune_after_->setSuffix(tr(" gen."));
  prune_after_->setToolTip(
      tr("Generations without pruning once the stop rule fires (§2.7.5: 200)"));
  prune_cap_ = new QSpinBox(this);
  prune_cap_->setRange(1, 1000000);
  prune_cap_->setPrefix(tr("max "));
  prune_cap_->setSuffix(tr(" gen."));
  prune_cap_->setToolTip(tr("Cap on the pruning phase if the stop rule never fires"));
  prune_ = new QPushButton(tr("Prune"), this);
  candidate_trials_ = new QSpinBox(this);
  candidate_trials_->setRange(1, 100000);
  candidate_trials_->setSuffix(tr(" per elite"));
  candidate_trials_->setToolTip(
      tr("New terrains each of the run's last 50 elites walks (§2.7.3: 20)"));
  final_trials_ = new QSpinBox(this);
  final_trials_->setRange(1, 1000000);
  final_trials_->setSuffix(tr(" for winner"));
  final_trials_->setToolTip(
      tr("New terrains the winner walks for its fall %, Cmt and speed (§2.7.3: 1000)"));
  tournament_pick_ = new QComboBox(this);
  tournament_pick_->addItem(tr("best mean wins"), false);
  tournament_pick_->addItem(tr("fewest falls wins"), true);
  tournament_pick_->setToolTip(
      tr("The paper's tournament picks the elite with the best mean distance (§2.7.3); "
         "or pick the one that fell least on its terrains, ties to the better mean"));
  tournament_ = new QPushButton(tr("Tournament"), this);
  buttons->addWidget(start_, 0, 0);
  buttons->addWidget(cancel_, 0, 1);
  buttons->addWidget(adopt_, 0, 2, 1, 2);
  buttons->addWidget(prune_after_, 1, 0);
  buttons->addWidget(prune_cap_, 1, 1);
  buttons->addWidget(prune_, 1, 2, 1, 2);
  buttons->addWidget(candidate_trials_, 2, 0);
  buttons->addWidget(final_trials_, 2, 1);
  buttons->addWidget(tournament_pick_, 2, 2);
  buttons->addWidget(tournament_, 2, 3);
  left->addStretch(1);
  row->addLayout(left, 0);
  chart_ = new FitnessChart(this);
  // The chart gives way first on a narrow window (its axes still read at 180 px).
  chart_->setMinimumWidth(180);
  row->addWidget(chart_, 1);
  outer->addLayout(buttons);  // under the settings and the chart: the chart has the form's height

  set_settings(EvolutionSettings{});
  connect(start_, &QPushButton::clicked, this, [this] { emit start_requested(settings()); });
  connect(cancel_, &QPushButton::clicked, this, &EvolutionPanel::cancel_requested);
  connect(adopt_, &QPushButton::clicked, this, &EvolutionPanel::adopt_requested);
  connect(prune_, &QPushButton::clicked, this, [this] { emit prune_requested(settings()); });
  connect(tournament_, &QPushButton::clicked, this,
          [this] { emit tournament_requested(settings()); });
  set_follow_ups(tr("pruning continues a FIL run: run one first"),
                 tr("the tournament needs a run with elites: run one first"));
  connect(resume_, &QPushButton::clicked, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Run folder to resume"), out_dir_->text());
    if (!dir.isEmpty()) request_resume(dir);
  });
  connect(browse, &QToolButton::clicked, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Parent folder of the new run"));
    if (!dir.isEmpty()) out_dir_->setText(dir + QStringLiteral("/run-seed%1").arg(seed_->value()));
  });
}

EvolutionSettings EvolutionPanel::settings() const {
  EvolutionSettings s;
  s.topology = static_cast<control::Topology>(topology_->currentData().toInt());
  s.cmaes = optimizer_->currentData().toBool();
  s.population = population_->value();
  s.generations = generations_->value();
  s.seed = seed_->value();
  s.threads = threads_->value();
  s.trial_seconds = trial_seconds_->value();
  s.trials_per_individual = trials_per_individual_->value();
  s.roughness = roughness_->value();
  s.from_current = from_current_->isChecked();
  s.out_dir = out_dir_->text().trimmed();
  s.prune_after = prune_after_->value();
  s.prune_cap = prune_cap_->value();
  s.candidate_trials = candidate_trials_->value();
  s.final_trials = final_trials_->value();
  s.pick_fewest_falls = tournament_pick_->currentData().toBool();
  return s;
}

void EvolutionPanel::set_settings(const EvolutionSettings& s) {
  topology_->setCurrentIndex(std::max(0, topology_->findData(static_cast<int>(s.topology))));
  optimizer_->setCurrentIndex(s.cmaes ? 1 : 0);
  population_->setValue(s.population);
  generations_->setValue(s.generations);
  seed_->setValue(s.seed);
  threads_->setValue(s.threads);
  trial_seconds_->setValue(s.trial_seconds);
  trials_per_individual_->setValue(s.trials_per_individual);
  roughness_->setValue(s.roughness);
  from_current_->setChecked(s.from_current);
  out_dir_->setText(s.out_dir);
  prune_after_->setValue(s.prune_after);
  prune_cap_->setValue(s.prune_cap);
  candidate_trials_->setValue(s.candidate_trials);
  final_trials_->setValue(s.final_trials);
  tournament_pick_->setCurrentIndex(s.pick_fewest_falls ? 1 : 0);
}

QString EvolutionPanel::status() const {
  return status_->text();
}

void EvolutionPanel::set_adopt_refusal(const QString& why) {
  adopt_refusal_ = why;
  update_buttons();
}

void EvolutionPanel::set_follow_ups(const QString& prune_refusal,
                                    const QString& tournament_refusal) {
  prune_refusal_ = prune_refusal;
  tournament_refusal_ = tournament_refusal;
  prune_->setToolTip(prune_refusal.isEmpty()
                         ? tr("Go on with this FIL run, pruning a random link from every "
                              "individual but the elite every 10th generation (§2.7.5); a run "
                              "with a folder prunes into a new one beside it, RUN-prune")
                         : prune_refusal);
  tournament_->setToolTip(tournament_refusal.isEmpty()
                              ? tr("Every remembered elite walks new terrains; the best mean "
                                   "wins and walks more for its figures (§2.7.3)")
                              : tournament_refusal);
  update_buttons();
}

void EvolutionPanel::begin_job() {
  generations_done_ = evaluated_ = 0;
  after_pruning_ = false;
  result_text_.clear();
  last_generation_text_.clear();
  clock_.start();
  update_buttons();
  progress_->setValue(0);
}

void EvolutionPanel::on_started(const EvolutionSettings& s) {
  // A new run walks the window's rules; until it, the resumed run's were those its pruning and
  // tournament walk.
  resumed_rules_.clear();
  show_trial_rules();
  show_dropped_links();
  job_ = Job::kRun;
  first_generation_ = 0;
  total_generations_ = s.generations;
  population_size_ = s.population * s.trials_per_individual;  // trials a generation
  have_best_ = have_champion_ = false;
  best_text_.clear();
  show_adopt_best();
  chart_->clear();
  chart_->set_target(total_generations_);
  begin_job();
  progress_->setRange(0, std::max(1, total_generations_ * population_size_));
  status_->setText(tr("running: generation 1 of %1…").arg(total_generations_));
}

void EvolutionPanel::request_resume(const QString& dir) {
  emit resume_requested(dir, threads_->value(), generations_->value());
}

void EvolutionPanel::on_resumed(const ResumedRun& run) {
  // The fields say what runs: the run's own settings, not the last ones typed.
  EvolutionSettings shown = settings();
  if (!run.three_d) {  // a 3D run's are SIL and r, which the 2D fields do not hold
    shown.topology = run.settings.topology;
    shown.roughness = run.settings.roughness;
  }
  shown.cmaes = run.settings.cmaes;
  shown.population = run.settings.population;
  shown.generations = run.settings.generations;
  shown.seed = run.settings.seed;
  shown.trial_seconds = run.settings.trial_seconds;
  shown.trials_per_individual = run.settings.trials_per_individual;
  shown.out_dir = run.dir;
  set_settings(shown);
  resumed_rules_ = run.rules;
  resumed_three_d_ = run.three_d;
  show_trial_rules();
  show_dropped_links();
  job_ = run.pruning ? Job::kPruning : Job::kRun;
  first_generation_ = run.first_generation;
  total_generations_ = run.total_generations;
  population_size_ = run.trials_per_generation;
  have_champion_ = false;
  have_best_ = run.elite_generation >= 0;
  best_text_ = have_best_ ? tr("Adopt gen. %1 (%2 m)").arg(run.elite_generation).arg(run.elite_fitness, 0, 'f', 1)
                          : QString();
  show_adopt_best();
  // The log so far, from its pruning start in the pruning phase's colours (§2.7.5; where the
  // checkpoint does not say, from the first generation that pruned), then where it resumed.
  chart_->clear();
  bool phase_begun = false;
  for (const analysis::RunLogRow& row : run.history) {
    const int generation = static_cast<int>(row.generation);
    const bool starts = run.pruning_started_at >= 0 ? generation == run.pruning_started_at : row.pruning;
    if (run.pruning && starts && !phase_begun) {
      chart_->begin_phase(tr("pruning"), generation);
      phase_begun = true;
    }
    chart_->add_generation(generation, row.best, row.mean);
    if (generation == run.pruning_stopped_at) chart_->add_marker(generation, tr("pruning stopped"));
  }
  if (run.pruning && !phase_begun) chart_->begin_phase(tr("pruning"), run.first_generation);
  chart_->set_target(run.total_generations);
  chart_->add_marker(run.first_generation, tr("resumed"));
  begin_job();
  after_pruning_ = run.pruning_stopped_at >= 0;
  generations_done_ = run.first_generation;
  progress_->setRange(0, std::max(1, (total_generations_ - first_generation_) * population_size_));
  status_->setText(tr("resumed %1: generation %2 of %3…").arg(run.dir).arg(run.first_generation + 1).arg(total_generations_));
}

void EvolutionPanel::set_trial_rules(const trial::TrialRules& rules) {
  trial_rules_ = rules;
  show_trial_rules();
}

QString EvolutionPanel::trial_rules_text() const { return QString(rules_->text()).replace(QChar(0x00A0), QLatin1Char(' ')); }

namespace {
// A figure and its unit on one line: "1000 N m s" had wrapped as "1000 N" over "m s".
QString units_kept_whole(QString text) {
  static const QRegularExpression figure_unit(QStringLiteral("(\\d) (N m s|J|ms|s)\\b"));
  text.replace(figure_unit, QStringLiteral("\\1\u00A0\\2"));
  return text.replace(QStringLiteral("N m s"), QStringLiteral("N\u00A0m\u00A0s"));
}
}  // namespace

void EvolutionPanel::show_trial_rules() {
  // The resumed run's rules while its walker is live (its pruning and tournament walk them);
  // with the other walker live, what a run of that one would walk (a 3D walker's line read the
  // 2D run's torque budget).
  if (!resumed_rules_.isEmpty() && resumed_three_d_ == three_d_) {
    rules_->setText(units_kept_whole(tr("the resumed run's: %1").arg(resumed_rules_)));
    return;
  }
  if (three_d_) {
    rules_->setText(tr("the paper's (3D)"));
    return;
  }
  const auto topology = static_cast<control::Topology>(topology_->currentData().toInt());
  rules_->setText(units_kept_whole(
      QString::fromStdString(trial::describe_rules(trial::config_with_rules(trial_rules_, topology), topology))));
}

void EvolutionPanel::set_live_walker(const control::Controller& c, bool take_topology) {
  live_walker_ = c;
  if (const int index = topology_->findData(static_cast<int>(c.topology)); take_topology && index >= 0)
    topology_->setCurrentIndex(index);
  show_dropped_links();
}

QString EvolutionPanel::dropped_links_text() const { return dropped_links_->text(); }

void EvolutionPanel::show_dropped_links() {
  // The links of the live walker outside the chosen topology's mask, when the run's bootstrap
  // sets its links to that mask (control::bootstrap_keeps_links; the start named by its links,
  // as MainWindow::launch_run names it): an LPD run keeps the local links alone.
  // A FIL run from a FIL walker pruned by hand switches its pruned links back on: said too.
  const auto topology = static_cast<control::Topology>(topology_->currentData().toInt());
  // A resumed run in view goes on from its checkpoint, not from the live walker.
  const bool from_live = live_walker_ && from_current_->isChecked() && resumed_rules_.isEmpty();
  const int dropped = from_live ? control::links_dropped_by_bootstrap(*live_walker_, topology) : 0;
  const int added = from_live ? control::links_added_by_bootstrap(*live_walker_, topology) : 0;
  QString change;
  if (dropped > 0 && added > 0)
    change = tr("%1 of them switched off and %2 more switched on at weight 0").arg(dropped).arg(added);
  else if (dropped > 0)
    change = tr("%1 of them switched off").arg(dropped);
  else if (added > 0)
    change = tr("%1 more switched on at weight 0").arg(added);
  const QString text_before = dropped_links_->text();
  dropped_links_->setText(change.isEmpty() ? QString()
                                           : tr("The live walker is %1 with %2 links: run as %3, it starts with %4.")
                                                 .arg(QString::fromStdString(control::to_string(live_walker_->topology)))
                                                 .arg(live_walker_->connection_count())
                                                 .arg(topology_->currentText())
                                                 .arg(change));
  const bool was_shown = !dropped_links_->isHidden();
  dropped_links_->setVisible(!change.isEmpty() && !three_d_);
  if (was_shown != !dropped_links_->isHidden() || (was_shown && dropped_links_->text() != text_before))
    emit lines_changed();
}

QString EvolutionPanel::topology_tip() {
  return tr("LPD: local PD links only · FIL: every input to every network · SIL: the links of the walker "
            "it starts from (a pruned one, §2.7.5) · RSIL: the paper's reduced set (Table 3)");
}

void EvolutionPanel::set_three_d(bool three_d) {
  three_d_ = three_d;
  show_trial_rules();
  // The 2D fields keep their values for the next 2D run; a 3D run is SIL on the live r.
  topology_->setVisible(!three_d);
  roughness_->setVisible(!three_d);
  three_d_topology_->setVisible(three_d);
  three_d_roughness_->setVisible(three_d);
  topology_->setEnabled(!three_d);
  roughness_->setEnabled(!three_d);
  topology_->setToolTip(three_d ? tr("3D: SIL networks, as the 3D controller has (paper §2.7.3)")
                                : topology_tip());
  roughness_->setToolTip(three_d ? tr("3D: the live terrain's scale r (the roughness slider)")
                                 : tr("The terrain every evaluation draws anew: 1 is the paper's, 0 flat"));
}

void EvolutionPanel::on_pruning_started(int first_generation, int max_generations, int population,
                                        const QString& folder) {
  job_ = Job::kPruning;
  first_generation_ = first_generation;
  total_generations_ = max_generations;
  population_size_ = population;
  have_champion_ = false;
  show_adopt_best();
  chart_->begin_phase(tr("pruning"), first_generation);
  begin_job();
  generations_done_ = first_generation;
  progress_->setRange(0, std::max(1, (total_generations_ - first_generation_) * population_size_));
  if (!folder.isEmpty()) out_dir_->setText(folder);
  status_->setText(folder.isEmpty() ? tr("pruning from generation %1 (at most %2)…").arg(first_generation + 1).arg(max_generations)
                                    : tr("pruning from generation %1 (at most %2) into %3…")
                                          .arg(first_generation + 1)
                                          .arg(max_generations)
                                          .arg(folder));
}

void EvolutionPanel::on_tournament_started(int candidates, int candidate_trials, int final_trials) {
  job_ = Job::kTournament;
  tournament_final_trials_ = final_trials;
  tournament_candidate_trials_ = candidate_trials;
  have_champion_ = false;
  show_adopt_best();
  begin_job();
  progress_->setRange(0, std::max(1, candidates * candidate_trials + final_trials));
  status_->setText(tr("tournament: %1 elites × %2 terrains, then the winner on %3…")
                       .arg(candidates)
                       .arg(candidate_trials)
                       .arg(final_trials));
}

void EvolutionPanel::on_evaluated(int done, int total) {
  evaluated_ = done;
  population_size_ = total;
  update_progress();
}

void EvolutionPanel::on_generation(int generation, double best, double mean, double fall_percent,
                                   double elite, int connections, int total_generations,
                                   bool pruning_stopped) {
  // The stop rule (§2.7.5) or the cap ended pruning at this generation.
  if (job_ == Job::kPruning && pruning_stopped && !after_pruning_) {
    after_pruning_ = true;
    chart_->add_marker(generation, tr("pruning stopped"));
  }
  if (total_generations > 0 && total_generations != total_generations_) {
    // A pruning run's target moves when its stop rule fires: the chart's axis and, for a run
    // resumed (whose settings the fields show), the Generations field follow it (they kept the
    // cap's, the run squeezed into the axis's first quarter).
    total_generations_ = total_generations;
    progress_->setRange(0,
                        std::max(1, (total_generations_ - first_generation_) * population_size_));
    chart_->set_target(total_generations_);
    if (!resumed_rules_.isEmpty()) generations_->setValue(total_generations_);
  }
  generations_done_ = generation + 1;
  evaluated_ = 0;
  have_best_ = true;
  chart_->add_generation(generation, best, mean);
  update_progress();
  const double elapsed = clock_.elapsed() / 1000.0;
  const int done = generations_done_ - first_generation_;
  const double eta = done > 0 ? elapsed / done * (total_generations_ - generations_done_) : 0.0;
  // A count ("3 of 10 generations"), where a generation's own name counts from 0 as its files do
  // ("the elite of generation 2").
  QString what = tr("%1 of %2 generations").arg(generations_done_).arg(total_generations_);
  if (job_ == Job::kPruning)
    what = (after_pruning_ ? tr("after pruning, %1") : tr("pruning, %1")).arg(what);
  QString links;
  if (connections >= 0 && job_ == Job::kPruning) links = tr(", best has %1 links").arg(connections);
  last_generation_text_ = tr("%1: best %2 m, mean %3 m, %4 % fell%5")
                              .arg(what)
                              .arg(best, 0, 'f', 2)
                              .arg(mean, 0, 'f', 2)
                              .arg(fall_percent, 0, 'f', 0)
                              .arg(links);
  status_->setText(tr("%1 · ETA %2").arg(last_generation_text_, duration_text(eta)));
  // The newest elite, which is what Adopt takes (not the best of all generations: each walked
  // its own terrain).
  best_text_ = tr("Adopt gen. %1 (%2 m)").arg(generation).arg(elite, 0, 'f', 1);
  show_adopt_best();
  update_buttons();
}

void EvolutionPanel::on_tournament_progress(int done, int total) {
  progress_->setRange(0, std::max(1, total));
  progress_->setValue(std::min(done, total));
  const double elapsed = clock_.elapsed() / 1000.0;
  const double eta = done > 0 ? elapsed / done * (total - done) : 0.0;
  status_->setText(
      tr("tournament: %1 of %2 trials · ETA %3").arg(done).arg(total).arg(duration_text(eta)));
}

void EvolutionPanel::on_tournament_won(int generation, double mean, int candidate_falls,
                                       double fall_percent, double cmt, double speed, int connections) {
  have_champion_ = true;
  adopt_->setText(tr("Adopt winner"));
  adopt_tooltip_ = tr("Put the tournament winner, the elite of generation %1, into the live simulation "
                      "(undoable)")
                       .arg(generation);
  const QString walked = fall_percent >= 100.0 ? tr("every trial fell")
                         : !std::isfinite(cmt) ? tr("no Cmt (no trial got forward), %1 m/s").arg(speed, 0, 'f', 2)
                                               : tr("Cmt %1, %2 m/s").arg(cmt, 0, 'f', 3).arg(speed, 0, 'f', 2);
  result_text_ = tr("generation %1 won (%2 m mean, %3 of %4 fell); on %5 more terrains %6 % fell, "
                    "%7; %8 links")
                     .arg(generation)
                     .arg(mean, 0, 'f', 2)
                     .arg(candidate_falls)
                     .arg(tournament_candidate_trials_)
                     .arg(tournament_final_trials_)
                     .arg(fall_percent, 0, 'f', 1)
                     .arg(walked)
                     .arg(connections);
  update_buttons();
}

void EvolutionPanel::note_winner_saved(const QString& where) {
  if (!where.isEmpty() && !result_text_.isEmpty()) result_text_ += QStringLiteral("; ") + where;
}

void EvolutionPanel::on_finished(bool completed, const QString& message) {
  job_ = Job::kNone;
  if (completed) progress_->setValue(progress_->maximum());
  if (completed && !result_text_.isEmpty()) {
    status_->setText(tr("done: %1").arg(result_text_));
  } else {
    // What the run said, and where its last generation left it.
    QString text = (completed ? tr("done: %1") : tr("stopped: %1")).arg(message);
    if (!last_generation_text_.isEmpty()) text += tr(" · last, %1").arg(last_generation_text_);
    status_->setText(text);
  }
  update_buttons();
}

void EvolutionPanel::on_error(const QString& message) {
  status_->setText(tr("cannot start: %1").arg(message));
}

void EvolutionPanel::update_progress() {
  progress_->setValue(
      std::min(progress_->maximum(),
               (generations_done_ - first_generation_) * population_size_ + evaluated_));
}

void EvolutionPanel::show_adopt_best() {
  adopt_->setText(best_text_.isEmpty() ? tr("Adopt best") : best_text_);
  adopt_tooltip_ = tr("Put the newest elite (the best of the newest generation, on its own terrain) "
                      "into the live simulation (undoable)");
  update_buttons();
}

void EvolutionPanel::update_buttons() {
  const bool busy = job_ != Job::kNone;
  start_->setEnabled(!busy);
  resume_->setEnabled(!busy);
  cancel_->setEnabled(busy);
  adopt_->setEnabled((have_best_ || have_champion_) && adopt_refusal_.isEmpty());
  adopt_->setToolTip(adopt_refusal_.isEmpty() ? adopt_tooltip_ : adopt_refusal_);
  // Each row's settings with its button: a setting of an action that cannot run does nothing.
  const bool can_prune = !busy && prune_refusal_.isEmpty();
  for (QWidget* w : std::initializer_list<QWidget*>{prune_, prune_after_, prune_cap_}) w->setEnabled(can_prune);
  const bool can_hold_tournament = !busy && tournament_refusal_.isEmpty();
  for (QWidget* w : std::initializer_list<QWidget*>{tournament_, candidate_trials_, final_trials_, tournament_pick_})
    w->setEnabled(can_hold_tournament);
}

}  // namespace walklab::widgets

#include "widgets/evolution_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QThread>
#include <QToolButton>
#include <QVBoxLayout>

#include "widgets/fitness_chart.hpp"

namespace walklab::widgets {
namespace {
QString duration_text(double seconds) {
  if (seconds < 90) return QObject::tr("%1 s").arg(seconds, 0, 'f', 0);
  if (seconds < 5400) return QObject::tr("%1 min").arg(seconds / 60.0, 0, 'f', 0);
  return QObject::tr("%1 h").arg(seconds / 3600.0, 0, 'f', 1);
}
}  // namespace

EvolutionPanel::EvolutionPanel(QWidget* parent) : QWidget(parent) {
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(4, 4, 4, 4);
  auto* left = new QVBoxLayout;
  auto* form = new QFormLayout;
  form->setFieldGrowthPolicy(QFormLayout::FieldsStayAtSizeHint);
  topology_ = new QComboBox(this);
  topology_->addItem(QStringLiteral("LPD"), static_cast<int>(control::Topology::kLPD));
  topology_->addItem(QStringLiteral("FIL"), static_cast<int>(control::Topology::kFIL));
  topology_->addItem(QStringLiteral("RSIL"), static_cast<int>(control::Topology::kRSIL));
  topology_->setToolTip(
      tr("LPD: local PD links only · FIL: every input to every network · RSIL: the paper's "
         "reduced set (Table 3)"));
  population_ = new QSpinBox(this);
  population_->setRange(2, 2000);
  generations_ = new QSpinBox(this);
  generations_->setRange(1, 100000);
  seed_ = new QSpinBox(this);
  seed_->setRange(0, 2147483647);
  threads_ = new QSpinBox(this);
  threads_->setRange(1, std::max(1, QThread::idealThreadCount()));
  threads_->setToolTip(tr("Evaluation threads; the live simulation needs some of one core"));
  trial_seconds_ = new QDoubleSpinBox(this);
  trial_seconds_->setRange(0.1, 120.0);
  trial_seconds_->setSuffix(QStringLiteral(" s"));
  trial_seconds_->setToolTip(
      tr("Each evaluation ends at this time if the walker has not fallen or spent its budget "
         "(the paper: 120 s)"));
  roughness_ = new QDoubleSpinBox(this);
  roughness_->setRange(0.0, 5.0);
  roughness_->setSingleStep(0.1);
  from_current_ = new QCheckBox(tr("start from the current controller"), this);
  from_current_->setToolTip(
      tr("Bootstrap the population from the live controller (needed for FIL and RSIL); "
         "otherwise LPD starts from the paper's random population"));
  out_dir_ = new QLineEdit(this);
  out_dir_->setPlaceholderText(tr("(not saved)"));
  out_dir_->setToolTip(
      tr("A new folder for log.csv, best.json and checkpoint.json, like walklab evolve --out"));
  auto* browse = new QToolButton(this);
  browse->setText(QStringLiteral("…"));
  auto* out_row = new QHBoxLayout;
  out_row->addWidget(out_dir_, 1);
  out_row->addWidget(browse);
  form->addRow(tr("Topology"), topology_);
  form->addRow(tr("Population"), population_);
  form->addRow(tr("Generations"), generations_);
  form->addRow(tr("Seed"), seed_);
  form->addRow(tr("Threads"), threads_);
  form->addRow(tr("Trial length"), trial_seconds_);
  form->addRow(tr("Roughness"), roughness_);
  form->addRow(QString(), from_current_);
  form->addRow(tr("Run folder"), out_row);
  left->addLayout(form);

  auto* buttons = new QHBoxLayout;
  start_ = new QPushButton(tr("Start"), this);
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->setEnabled(false);
  adopt_ = new QPushButton(tr("Adopt best"), this);
  adopt_->setEnabled(false);
  adopt_->setToolTip(tr("Put the newest elite into the live simulation (undoable)"));
  buttons->addWidget(start_);
  buttons->addWidget(cancel_);
  buttons->addWidget(adopt_);
  left->addLayout(buttons);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1);
  progress_->setValue(0);
  left->addWidget(progress_);
  status_ =
      new QLabel(tr("Set up a run and press Start. The window stays usable while it runs."), this);
  status_->setWordWrap(true);
  left->addWidget(status_);
  left->addStretch(1);
  row->addLayout(left, 0);
  chart_ = new FitnessChart(this);
  row->addWidget(chart_, 1);

  set_settings(EvolutionSettings{});
  connect(start_, &QPushButton::clicked, this, [this] { emit start_requested(settings()); });
  connect(cancel_, &QPushButton::clicked, this, &EvolutionPanel::cancel_requested);
  connect(adopt_, &QPushButton::clicked, this, &EvolutionPanel::adopt_requested);
  connect(browse, &QToolButton::clicked, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Parent folder of the new run"));
    if (!dir.isEmpty()) out_dir_->setText(dir + QStringLiteral("/run-seed%1").arg(seed_->value()));
  });
}

EvolutionSettings EvolutionPanel::settings() const {
  EvolutionSettings s;
  s.topology = static_cast<control::Topology>(topology_->currentData().toInt());
  s.population = population_->value();
  s.generations = generations_->value();
  s.seed = static_cast<std::uint64_t>(seed_->value());
  s.threads = threads_->value();
  s.trial_seconds = trial_seconds_->value();
  s.roughness = roughness_->value();
  s.from_current = from_current_->isChecked();
  s.out_dir = out_dir_->text().trimmed();
  return s;
}

void EvolutionPanel::set_settings(const EvolutionSettings& s) {
  topology_->setCurrentIndex(std::max(0, topology_->findData(static_cast<int>(s.topology))));
  population_->setValue(s.population);
  generations_->setValue(s.generations);
  seed_->setValue(static_cast<int>(s.seed));
  threads_->setValue(s.threads);
  trial_seconds_->setValue(s.trial_seconds);
  roughness_->setValue(s.roughness);
  from_current_->setChecked(s.from_current);
  out_dir_->setText(s.out_dir);
}

QString EvolutionPanel::status() const {
  return status_->text();
}

void EvolutionPanel::on_started(const EvolutionSettings& s) {
  total_generations_ = s.generations;
  population_size_ = s.population;
  generations_done_ = evaluated_ = 0;
  have_best_ = false;
  chart_->clear();
  clock_.start();
  start_->setEnabled(false);
  cancel_->setEnabled(true);
  adopt_->setEnabled(false);
  progress_->setRange(0, std::max(1, total_generations_ * population_size_));
  progress_->setValue(0);
  status_->setText(tr("running: generation 1 of %1…").arg(total_generations_));
}

void EvolutionPanel::on_evaluated(int done, int total) {
  evaluated_ = done;
  population_size_ = total;
  update_progress();
}

void EvolutionPanel::on_generation(int generation, double best, double mean, double fall_percent,
                                   double elite) {
  generations_done_ = generation + 1;
  evaluated_ = 0;
  have_best_ = true;
  adopt_->setEnabled(true);
  chart_->add_generation(generation, best, mean);
  update_progress();
  const double elapsed = clock_.elapsed() / 1000.0;
  const double eta = elapsed / generations_done_ * (total_generations_ - generations_done_);
  status_->setText(tr("generation %1 of %2: best %3 m, mean %4 m, %5 % fell · ETA %6")
                       .arg(generations_done_)
                       .arg(total_generations_)
                       .arg(best, 0, 'f', 2)
                       .arg(mean, 0, 'f', 2)
                       .arg(fall_percent, 0, 'f', 0)
                       .arg(duration_text(eta)));
  adopt_->setText(tr("Adopt best (%1 m)").arg(elite, 0, 'f', 1));
}

void EvolutionPanel::on_finished(bool completed, const QString& message) {
  start_->setEnabled(true);
  cancel_->setEnabled(false);
  adopt_->setEnabled(have_best_);
  if (completed) progress_->setValue(progress_->maximum());
  status_->setText((completed ? tr("done: %1") : tr("stopped: %1")).arg(message));
}

void EvolutionPanel::on_error(const QString& message) {
  status_->setText(tr("cannot start: %1").arg(message));
}

void EvolutionPanel::update_progress() {
  progress_->setValue(
      std::min(progress_->maximum(), generations_done_ * population_size_ + evaluated_));
}

}  // namespace walklab::widgets

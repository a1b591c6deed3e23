#include "app/gui/run_browser.hpp"

#include <QDialogButtonBox>
#include <QFileInfo>
#include <QFile>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QTextStream>
#include <QVBoxLayout>
#include <filesystem>

#include "evolution/run_folder.hpp"
#include "io/controller_json.hpp"
#include "widgets/fitness_chart.hpp"

namespace walklab::gui {

RunBrowser::RunBrowser(QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Run folder"));
  resize(900, 520);
  auto* column = new QVBoxLayout(this);
  summary_ = new QLabel(this);
  summary_->setWordWrap(true);
  column->addWidget(summary_);
  auto* row = new QHBoxLayout;
  table_ = new QTableWidget(0, 3, this);
  table_->setHorizontalHeaderLabels({tr("controller"), tr("fitness [m]"), tr("links")});
  table_->horizontalHeaderItem(1)->setToolTip(
      tr("The distance the elite walked in the generation that made it, on that generation's terrain; "
         "a tournament winner's mean over the tournament's terrains is in its note (point at its name)"));
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->hide();
  row->addWidget(table_, 1);
  chart_ = new widgets::FitnessChart(this);
  row->addWidget(chart_, 1);
  column->addLayout(row, 1);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  QPushButton* load =
      buttons->addButton(tr("Load into the simulation"), QDialogButtonBox::ActionRole);
  QPushButton* ghost = buttons->addButton(tr("Walk beside as a ghost"), QDialogButtonBox::ActionRole);
  ghost->setObjectName(QStringLiteral("as_ghost"));
  ghost->setToolTip(tr("The chosen walker walks beside the live one, on its terrain, as Simulation → Ghost does (a 2D walker beside a 2D one, 3D beside 3D)"));
  connect(ghost, &QPushButton::clicked, this, [this] { choose_as_ghost(table_->currentRow()); });
  resume_ = buttons->addButton(tr("Resume the run"), QDialogButtonBox::ActionRole);
  connect(resume_, &QPushButton::clicked, this, [this] { emit resume_requested(dir_); });
  column->addWidget(buttons);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::close);
  connect(load, &QPushButton::clicked, this, [this] { choose(table_->currentRow()); });
  connect(table_, &QTableWidget::cellDoubleClicked, this, [this](int r, int) { choose(r); });
}

bool RunBrowser::open(const QString& dir, QString* error) {
  std::vector<Entry> entries;
  evolution::RunState state;
  try {
    state = evolution::RunFolder::open(dir.toStdString()).read();  // the run may still be going
    for (const char* name : {"winner.json", "best.json"}) {
      const std::filesystem::path p = std::filesystem::path(dir.toStdString()) / name;
      if (std::filesystem::exists(p))
        entries.push_back({QString::fromLatin1(name), io::load_controller(p), QString::fromStdString(p.string())});
    }
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
  // The newest elites first: the last 50 generations' best (what the tournament compares).
  for (auto it = state.elites.rbegin(); it != state.elites.rend(); ++it)
    entries.push_back({tr("elite of generation %1").arg(it->generation), it->controller, QString()});

  entries_ = std::move(entries);
  table_->setRowCount(static_cast<int>(entries_.size()));
  for (int r = 0; r < static_cast<int>(entries_.size()); ++r) {
    const control::Controller& c = entries_[r].controller;
    auto* name = new QTableWidgetItem(entries_[r].label);
    // What the file says of it: a winner's tournament result (its mean over the tournament's
    // terrains, which the fitness column is not).
    if (!c.provenance.note.empty()) name->setToolTip(QString::fromStdString(c.provenance.note));
    table_->setItem(r, 0, name);
    table_->setItem(r, 1, new QTableWidgetItem(QString::number(c.provenance.fitness, 'f', 2)));
    table_->setItem(r, 2, new QTableWidgetItem(QString::number(c.connection_count())));
  }
  if (!entries_.empty()) table_->selectRow(0);

  // log.csv: generation, best, mean, ... (RunFolder::log_header); the roughness column where the
  // log has one (logs from before it do not).
  chart_->clear();
  QFile log(dir + QStringLiteral("/log.csv"));
  if (log.open(QIODevice::ReadOnly | QIODevice::Text)) {
    QTextStream in(&log);
    const auto roughness = static_cast<int>(in.readLine().split(QLatin1Char(',')).indexOf(QStringLiteral("roughness")));
    while (!in.atEnd()) {
      const QStringList f = in.readLine().split(QLatin1Char(','));
      if (f.size() < 3) continue;
      chart_->add_generation(f[0].toInt(), f[1].toDouble(), f[2].toDouble());
      bool number = false;
      const double r = roughness >= 0 && roughness < f.size() ? f[roughness].toDouble(&number) : 0.0;
      if (number) chart_->add_roughness(f[0].toInt(), r);  // not a cell the running process is still writing
    }
  }
  summary_->setText(tr("<b>%1</b><br>%2 · population %3 · %4 generations · seed %5<br>%6")
                        .arg(dir.toHtmlEscaped(),
                             QString::fromStdString(control::to_string(state.config.topology)))
                        .arg(state.config.population)
                        .arg(state.generation)
                        .arg(state.config.seed)
                        .arg(QString::fromStdString(state.config.command).toHtmlEscaped()));
  setWindowTitle(tr("Run folder %1").arg(dir));
  dir_ = dir;
  // Whether it can go on, as the evolution panel's Resume… would take it.
  const bool at_end = state.generation >= state.config.generations;
  resume_->setEnabled(!at_end);
  resume_->setToolTip(!at_end ? tr("Go on with the run from its checkpoint (generation %1 of %2) in the Evolution tab")
                                    .arg(state.generation)
                                    .arg(state.config.generations)
                      : state.config.pruning.enabled
                          ? tr("Its pruning run has ended")
                          : tr("It has run all %1 of its generations: walklab evolve --resume DIR "
                               "--generations N (N > %1) takes it further")
                                .arg(state.config.generations));
  return true;
}

void RunBrowser::choose(int row) {
  if (row < 0 || row >= static_cast<int>(entries_.size())) return;
  emit controller_chosen(entries_[row].controller, entries_[row].label, entries_[row].path);
}

void RunBrowser::choose_as_ghost(int row) {
  if (row < 0 || row >= static_cast<int>(entries_.size())) return;
  // Named with its run, over its head: "lpd-s1: elite of generation 40".
  emit ghost_chosen(entries_[row].controller, QFileInfo(dir_).fileName() + QStringLiteral(": ") + entries_[row].label);
}

}  // namespace walklab::gui

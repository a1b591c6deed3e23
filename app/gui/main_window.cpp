#include "app/gui/main_window.hpp"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QResizeEvent>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QKeySequence>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QRadioButton>
#include <QScreen>
#include <algorithm>
#include <QRegularExpression>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <cmath>
#include <limits>
#include <numbers>
#include <QSplitter>
#include <QStyle>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTabWidget>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>
#include <filesystem>
#include <fstream>

#include "app/commands/model3d.hpp"
#include "app/gui/evolution_runner.hpp"
#include "app/gui/push_recovery_runner.hpp"
#include "app/gui/roughness_runner.hpp"
#include "app/gui/run_browser.hpp"
#include "core/command_text.hpp"
#include "core/error.hpp"
#include "io/controller_json.hpp"
#include "widgets/connection_matrix.hpp"
#include "widgets/controller_model.hpp"
#include "widgets/evolution_panel.hpp"
#include "widgets/form_fields.hpp"
#include "widgets/history_bar.hpp"
#include "widgets/message_bar.hpp"
#include "widgets/motor_cost_table.hpp"
#include "widgets/network_diagram.hpp"
#include "widgets/pd_tuner.hpp"
#include "widgets/playback_bar.hpp"
#include "widgets/push_panel.hpp"
#include "widgets/roughness_panel.hpp"
#include "widgets/scene_view.hpp"
#include "widgets/scene_view3d.hpp"
#include "widgets/step_chart.hpp"
#include "widgets/trial_rules_dialog.hpp"
#include "widgets/widget_image.hpp"
#include "widgets/telemetry_plot.hpp"

namespace walklab::gui {
namespace {

// The status bar's speed: the requested one and, once measured, what the machine achieves. The
// achieved speed is measured over half a second of running, so after a start or a restart
// there is only the requested one to show (not "running 0.00×"); a trial that has ended runs at
// no speed at all, while it waits for Restart or for its restart a second later.
QString speed_text(const gui::LiveStatus& s) {
  const QString requested =
      s.speed <= 0 ? QObject::tr("max") : QStringLiteral("%1×").arg(s.speed);
  if (s.paused) return QObject::tr("paused");
  if (s.waiting) return QObject::tr("%1 (the trial has ended)").arg(requested);
  if (s.finished && s.viewing < 0) return QObject::tr("%1 (the trial has ended: restarting)").arg(requested);
  if (s.achieved_speed <= 0.0) return requested;
  return QObject::tr("%1 (running %2×)").arg(requested).arg(s.achieved_speed, 0, 'f', 2);
}
constexpr int kRefreshMs = 16;   // the 60 Hz display timer
constexpr int kFrameSteps = 50;  // Step: 10 ms of simulated time at h = 0.2 ms
constexpr int kMaxRecent = 8;
constexpr double kFrameSeconds = 0.01;  // Step, in the 3D walker's 1 ms steps
// 3D: the playback bar's roughness times this is the terrain scale r (Appendix A): 0.2 is the
// paper's slightly rough 0.002, 1 the tournament's 0.01, 2 the roughest 0.02.
constexpr double kR3dPerSlider = 0.01;

// A tab page in a scroll area, so that its form sets no minimum on the window: a 1280x720
// screen shows the whole window, and a small tab scrolls instead.
// A word-wrapped label whose least height is its text wrapped at the width it has, and that
// does not say its height hangs on its width: a scroll area sizes a page of such widgets by
// their preferred heights, which scrolled the Controller page 148 px while a comparison's line
// showed (the PD tuner's note is kept the same way).
class WrappedLabel : public QLabel {
 public:
  using QLabel::QLabel;
  bool hasHeightForWidth() const override { return false; }
  QSize minimumSizeHint() const override {
    return {QLabel::minimumSizeHint().width(), heightForWidth(std::max(width(), QLabel::minimumSizeHint().width()))};
  }
  QSize sizeHint() const override { return {QLabel::sizeHint().width(), minimumSizeHint().height()}; }

 protected:
  void resizeEvent(QResizeEvent* e) override {
    QLabel::resizeEvent(e);
    if (e->size().width() != e->oldSize().width()) updateGeometry();
  }
};

QWidget* scrolling(QWidget* page, QWidget* parent) {
  auto* area = new QScrollArea(parent);
  area->setWidget(page);
  area->setWidgetResizable(true);
  area->setFrameShape(QFrame::NoFrame);
  return area;
}

QWidget* titled(const QString& title, QWidget* content, QWidget* parent) {
  auto* box = new QGroupBox(title, parent);
  auto* layout = new QVBoxLayout(box);
  layout->setContentsMargins(6, 6, 6, 6);
  layout->addWidget(content);
  return box;
}
// The command a desktop run's files record: the `walklab evolve` line that made it, which,
// pasted into a shell with a new --out folder, makes the same run again. `options` (what is
// searched, how), then the terrain, the trial length, the trial rules (numbers that read back
// exactly, paths as single shell words), the start and the folder. The start is the live
// walker, which the runner saves in the run folder (EvolutionRunner::kStartFile); a run
// without a folder lives in memory only and says so.
std::string evolve_command(const QString& options, const widgets::EvolutionSettings& s,
                           double roughness, const std::string& rules) {
  std::string command = "walklab evolve " + options.toStdString() + " --roughness " +
                        round_trip_text(roughness) + " --duration " + round_trip_text(s.trial_seconds) +
                        rules;
  const std::string folder = s.out_dir.toStdString();
  if (s.from_current)
    command += " --from " + shell_word(folder.empty() ? "(the live walker: no run folder, so not saved)"
                                                      : (std::filesystem::path(folder) / EvolutionRunner::kStartFile).string());
  if (!folder.empty()) command += " --out " + shell_word(folder);
  return command;
}

}  // namespace

MainWindow::MainWindow(const biped2d::Params& params, const control::Controller& controller,
                       Options options, QWidget* parent)
    : QMainWindow(parent), options_(std::move(options)) {
  qApp->installEventFilter(new widgets::FieldGuard(this));  // no gain changed by a stray wheel
  if (const std::optional<trial::TrialConfig>& c = options_.trial_config) {  // the dialog shows them
    trial_rules_ = {c->budget_counts_work, c->torque_budget, c->limits_in_budget, c->flight_tolerance,
                    c->max_collision_angle, c->budget_counts_only_positive_work, c->budget_pools_motor_power};
  }
  SimulationThread::Setup setup;
  setup.params = params;
  setup.controller = controller;
  setup.terrain_seed = options_.terrain_seed;
  setup.roughness = options_.roughness;
  setup.config = options_.trial_config;
  setup.start_paused = options_.start_paused;
  setup.auto_restart = options_.auto_restart;
  simulation_ = std::make_unique<SimulationThread>(std::move(setup));
  controller_path_ = QString::fromStdString(options_.controller_path);

  model_ = new widgets::ControllerModel(this);
  model_->reset(controller);
  note_origin(controller_path_.isEmpty() ? tr("the controller the window opened on")
                                         : QFileInfo(controller_path_).fileName(),
              controller_path_, true);

  // Left: messages over the scene, and the plots and evolution under it.
  message_bar_ = new widgets::MessageBar(this);
  scene_ = new widgets::SceneView(this);
  auto* scene_column = new QWidget(this);
  auto* scene_layout = new QVBoxLayout(scene_column);
  scene_layout->setContentsMargins(0, 0, 0, 0);
  scene_layout->setSpacing(4);
  scene_layout->addWidget(message_bar_);
  scene3d_ = new widgets::SceneView3D(this);
  scene_stack_ = new QStackedWidget(this);
  scene_stack_->addWidget(scene_);
  scene_stack_->addWidget(scene3d_);
  scene_layout->addWidget(scene_stack_, 1);
  auto_restart_ = options_.auto_restart;
  history_bar_ = new widgets::HistoryBar(this);
  scene_layout->addWidget(history_bar_);
  bottom_tabs_ = new QTabWidget(this);
  bottom_tabs_->setDocumentMode(true);
  // The tabs along the window's bottom edge: a page taller than its pane borrows height from the
  // scene (fit_bottom_page), and with the tabs on top the bar jumped up under the mouse as the
  // page changed, so that the next click could land in the scene. At the bottom it stays put.
  bottom_tabs_->setTabPosition(QTabWidget::South);
  telemetry_ = new widgets::TelemetryPlot(this);
  bottom_tabs_->addTab(telemetry_, tr("Telemetry"));
  motor_costs_ = new widgets::MotorCostTable(this);
  // Scrolling, so that its whole table does not push the scene smaller on a short window.
  bottom_tabs_->addTab(scrolling(motor_costs_, this), tr("Cost by motor"));
  step_chart_ = new widgets::StepChart(this);
  bottom_tabs_->addTab(step_chart_, tr("Step to step"));
  evolution_ = new EvolutionRunner(params, this);
  evolution_panel_ = new widgets::EvolutionPanel(this);
  evolution_panel_->set_trial_rules(trial_rules_);  // rules given on the command line
  evolution_panel_->set_live_walker(controller, true);
  bottom_tabs_->addTab(scrolling(evolution_panel_, this), tr("Evolution"));
  roughness_runner_ = new RoughnessRunner(params, this);
  push_recovery_ = new PushRecoveryRunner(params, this);
  roughness_panel_ = new widgets::RoughnessPanel(this);
  bottom_tabs_->addTab(scrolling(roughness_panel_, this), tr("Terrain sweep"));
  auto* left = scene_split_ = new QSplitter(Qt::Vertical, this);
  left->addWidget(scene_column);
  left->addWidget(bottom_tabs_);
  // The tabs under the scene get two fifths: the Cost by motor table's seven rows and the
  // evolution chart show whole at 1600×1000 (the scene keeps the rest; the handle moves it).
  left->setStretchFactor(0, 3);
  left->setStretchFactor(1, 2);
  left->setChildrenCollapsible(false);
  // The handle under the History row was a few dotted pixels that a walkthrough could not find:
  // a little wider, and it says what it does.
  left->setHandleWidth(8);
  left->handle(1)->setToolTip(tr("Drag to share the height between the scene and the tabs under it"));
  connect(bottom_tabs_, &QTabWidget::currentChanged, this, [this] { fit_bottom_page(); });
  // A drag of the handle makes the split the user's, as it is.
  connect(left, &QSplitter::splitterMoved, this, [this] { scene_split_borrowed_ = false; });

  // Right: the controller (matrix and PD tuner) and the push tool.
  matrix_ = new widgets::ConnectionMatrix(model_, this);
  connect(matrix_, &widgets::ConnectionMatrix::compare_requested, this, &MainWindow::ask_compare);
  if (const Origin* origin = current_origin()) matrix_->set_reference(origin->controller);
  pd_tuner_ = new widgets::PdTuner(model_, this);
  auto* controller_page = new QWidget(this);
  auto* controller_layout = new QVBoxLayout(controller_page);
  controller_layout->setContentsMargins(4, 4, 4, 4);
  // Above the matrix: which weights it shows, walking or initiation (eq. 3), and for how long the
  // initiation weights act.
  auto* weights_row = new QWidget(this);
  auto* weights_layout = new QHBoxLayout(weights_row);
  weights_layout->setContentsMargins(0, 0, 0, 0);
  auto* walk_weights = new QRadioButton(tr("walking W_walk"), weights_row);
  walk_weights->setObjectName(QStringLiteral("weights_walk"));
  walk_weights->setChecked(true);
  auto* init_weights = new QRadioButton(tr("initiation W_init"), weights_row);
  init_weights->setObjectName(QStringLiteral("weights_init"));
  // How long the start blends from W_init into W_walk (eq. 3): typed or turned, one undo step.
  auto* t_init = new QDoubleSpinBox(weights_row);
  t_init->setObjectName(QStringLiteral("t_init"));
  t_init->setRange(0.0, 2.0);  // paper §2.6
  t_init->setDecimals(2);
  t_init->setSingleStep(0.05);
  t_init->setKeyboardTracking(false);
  t_init->setPrefix(tr("t_init "));
  t_init->setSuffix(tr(" s"));
  t_init->setSpecialValueText(tr("t_init 0: unused"));
  t_init->setToolTip(tr("The gait initiation time (eq. 3): the walker blends from the initiation weights W_init "
                        "into the walking ones over its first t_init seconds (at 0, W_init is unused)"));
  weights_layout->addWidget(walk_weights);
  weights_layout->addWidget(init_weights);
  // Beside the radio buttons, not at the row's right end, and short enough (its text at 0 too)
  // that the row fits a 1024 px screen's side panel with the compact matrix under it.
  weights_layout->addSpacing(8);
  weights_layout->addWidget(t_init);
  weights_layout->addStretch(1);
  connect(init_weights, &QRadioButton::toggled, matrix_, &widgets::ConnectionMatrix::show_initiation);
  const auto show_t_init = [this, weights_row, t_init, walk_weights, init_weights] {
    // The 3D walker starts from a fixed mid-swing state (paper §2.6): no gait initiation, so
    // neither t_init nor W_init means anything there; the matrix shows the walking weights,
    // and the row goes (its room let the 3D page fit 1280×720 with a comparison's line).
    const bool two_d = model_->controller().model == "2d";
    const QSignalBlocker quiet(t_init);
    t_init->setValue(two_d ? model_->controller().t_init : 0.0);
    t_init->setSpecialValueText(two_d ? tr("t_init 0: unused") : tr("no t_init (3D)"));
    t_init->updateGeometry();  // the row measures the box again for its other text
    t_init->setEnabled(two_d);
    if (!two_d && init_weights->isChecked()) walk_weights->setChecked(true);
    init_weights->setEnabled(two_d);
    weights_row->setVisible(two_d);
    init_weights->setToolTip(two_d ? tr("The weights the walker starts with: it blends from them to the walking "
                                        "weights over its first t_init seconds (paper eq. 3)")
                                   : tr("The 3D walker starts in mid-swing (paper §2.6), without a gait "
                                        "initiation: it walks on W_walk alone"));
  };
  connect(model_, &widgets::ControllerModel::changed, t_init, show_t_init);
  auto* t_init_turns = new widgets::WheelTurns(t_init);
  t_init->installEventFilter(t_init_turns);
  connect(t_init, qOverload<double>(&QDoubleSpinBox::valueChanged), model_,
          [this, t_init_turns](double seconds) { model_->set_t_init(seconds, t_init_turns->turning()); });
  show_t_init();
  auto* matrix_column = new QWidget(this);
  auto* matrix_layout = new QVBoxLayout(matrix_column);
  matrix_layout->setContentsMargins(0, 0, 0, 0);
  matrix_layout->addWidget(weights_row);
  comparison_label_ = new WrappedLabel(matrix_column);
  comparison_label_->setObjectName(QStringLiteral("comparison"));
  comparison_label_->setWordWrap(true);
  comparison_label_->setTextFormat(Qt::RichText);
  comparison_label_->hide();
  connect(comparison_label_, &QLabel::linkActivated, this, &MainWindow::stop_comparing);
  const auto show_comparison = [this] {
    const QString text = comparison_text();
    comparison_label_->setText(text.isEmpty() ? QString()
                                              : text.toHtmlEscaped() + QStringLiteral(" · <a href=\"stop\">") +
                                                    tr("stop comparing") + QStringLiteral("</a>"));
    comparison_label_->setVisible(!text.isEmpty());
  };
  connect(model_, &widgets::ControllerModel::changed, comparison_label_, show_comparison);
  connect(model_, &widgets::ControllerModel::comparison_changed, comparison_label_, show_comparison);
  connect(model_, &widgets::ControllerModel::comparison_changed, this, [this] {
    if (model_->comparison_name().isEmpty()) compare_path_.clear();  // stopped, from any menu
  });
  matrix_layout->addWidget(comparison_label_);
  matrix_layout->addWidget(matrix_);
  controller_layout->addWidget(titled(tr("Connections: weights W(n, i)"), matrix_column, this));
  diagram_ = new widgets::NetworkDiagram(model_, this);
  connect(init_weights, &QRadioButton::toggled, diagram_, &widgets::NetworkDiagram::show_initiation);
  connect(init_weights, &QRadioButton::toggled, pd_tuner_, &widgets::PdTuner::show_initiation);
  // Under the matrix, the diagram or the PD gains: the matrix and the diagram together fit a
  // 1600 × 1000 screen, so that a pruned network is read in both at once.
  controller_views_ = new QTabWidget(this);
  controller_views_->setObjectName(QStringLiteral("controller_views"));
  controller_views_->addTab(diagram_, tr("Network diagram"));
  controller_views_->setTabToolTip(0, tr("The controller as the paper's Figure 3: link width = its contribution "
                                         "over the last stride"));
  controller_views_->addTab(pd_tuner_, tr("PD gains (physical units)"));
  controller_views_->setTabToolTip(1, tr("Each network's local angle, rate and bias links as kp, kd and a set point"));
  controller_layout->addWidget(controller_views_, 1);
  push_panel_ = new widgets::PushPanel(this);
  side_tabs_ = new QTabWidget(this);
  side_tabs_->addTab(scrolling(controller_page, this), tr("Controller"));
  side_tabs_->addTab(scrolling(push_panel_, this), tr("Perturb"));
  side_tabs_->setMinimumWidth(340);  // the splitter squeezes it no further (keep_side_least keeps more)

  split_ = new QSplitter(Qt::Horizontal, this);
  split_->addWidget(left);
  split_->addWidget(side_tabs_);
  split_->setStretchFactor(0, 3);
  split_->setStretchFactor(1, 2);
  split_->setChildrenCollapsible(false);
  split_->installEventFilter(this);  // resizeEvent's width before a resize
  connect(split_, &QSplitter::splitterMoved, this, [this] {  // the user's split stays
    side_before_narrowing_ = 0;
    split_dragged_[is_3d() ? 1 : 0] = true;
  });
  setCentralWidget(split_);

  playback_ = new widgets::PlaybackBar(this);
  auto* toolbar = addToolBar(tr("Playback"));
  toolbar->setObjectName(QStringLiteral("playback"));
  toolbar->setMovable(false);
  toolbar->addWidget(playback_);

  build_menus();
  build_status_bar();
  wire();
  update_title();
  // 1600x1000, or as much of a smaller screen as it leaves (a panel, the title bar).
  const QRect available = screen() ? screen()->availableGeometry() : QRect(0, 0, 1600, 1000);
  resize(std::min(1600, available.width() - 20), std::min(1000, available.height() - 40));
  const int side = side_width_for(width());
  split_->setSizes({width() - side, side});
  keep_side_least();
  if (options_.use_settings) {
    QSettings settings;
    // Only a restored geometry: a first start leaves the window to the window manager to place.
    // Placed by its frame's corner (move), sized by its inside (resize), as QWidget takes them.
    if (restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray()) && screen()) {
      const QRect now(pos(), size());
      if (const QRect fitted = fitted_to_screen(now, screen()->availableGeometry()); fitted != now) {
        resize(fitted.size());
        move(fitted.topLeft());
      }
    }
    scene_split_->restoreState(settings.value(QStringLiteral("window/scene_split")).toByteArray());
    video_dir_ = settings.value(QStringLiteral("video/folder")).toString();
  }
  timer_.setInterval(kRefreshMs);
  connect(&timer_, &QTimer::timeout, this, &MainWindow::refresh);
  timer_.start();
  refresh();
}

MainWindow::~MainWindow() {
  // The controller's model and its undo stack outlive the simulations (children go last) and
  // signal as they go: nothing of this window may answer them then.
  disconnect(model_, nullptr, this, nullptr);
  disconnect(model_->undo_stack(), nullptr, this, nullptr);
  timer_.stop();
  evolution_->cancel();
  roughness_runner_->cancel();
  push_recovery_->cancel();
  simulation3d_.reset();
  simulation_.reset();  // joins the simulation thread before the views go
}

bool MainWindow::show_tab(QWidget* page) {
  // Outer tab widgets first: the controller views sit inside the side panel's Controller tab.
  bool found = false;
  for (QTabWidget* tabs : {bottom_tabs_, side_tabs_, controller_views_})
    for (int i = 0; tabs && i < tabs->count(); ++i)
      if (tabs->widget(i) == page || tabs->widget(i)->isAncestorOf(page)) {
        tabs->setCurrentIndex(i);
        found = true;
        break;
      }
  return found;
}

void MainWindow::build_menus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open controller…"), this, [this] {
    if (!may_drop_edits()) return;
    const QString path = QFileDialog::getOpenFileName(this, tr("Open controller"),
                                                      QFileInfo(controller_path_).path(),
                                                      tr("Controllers (*.json);;All files (*)"));
    if (!path.isEmpty()) open_controller(path);
  });
  open->setShortcut(QKeySequence::Open);
  recent_menu_ = file->addMenu(tr("Open &recent"));
  rebuild_recent_menu();
  // Save: into the file the walker came from, where that is the user's; a shipped walker, a
  // run's elite or a new one asks where (Save as).
  QAction* save_here = file->addAction(tr("&Save controller"), this, &MainWindow::save_controller_here);
  save_here->setShortcut(QKeySequence::Save);
  save_here->setObjectName(QStringLiteral("save"));
  QAction* save =
      file->addAction(tr("Save controller &as…"), this, &MainWindow::ask_save_controller);
  // QKeySequence::SaveAs is empty on some desktops (X11 without one): Ctrl+Shift+S there too.
  save->setShortcuts(QKeySequence::keyBindings(QKeySequence::SaveAs).isEmpty()
                         ? QList<QKeySequence>{QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)}
                         : QKeySequence::keyBindings(QKeySequence::SaveAs));
  save->setObjectName(QStringLiteral("save_as"));
  file->addAction(tr("Co&mpare links with…"), this, &MainWindow::ask_compare);
  file->addSeparator();
  file->addAction(tr("Open run &folder…"), this, [this] {
    const QString dir =
        QFileDialog::getExistingDirectory(this, tr("Open a run folder (walklab evolve --out)"));
    if (!dir.isEmpty()) open_run_folder(dir);
  });
  file->addSeparator();
  file->addAction(tr("&Export telemetry (CSV)…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export telemetry"),
                                                      QDir::home().filePath(QStringLiteral("walklab-telemetry.csv")),
                                                      tr("CSV (*.csv)"));
    if (!path.isEmpty()) export_telemetry(path);
  });
  // The controller as figures (also in the two views' context menus), at twice their size.
  QMenu* images = file->addMenu(tr("Save &image of"));
  images->addAction(tr("the &connection matrix…"), this, [this] {
    show_tab(matrix_);  // drawn at its size in the window
    widgets::ask_save_widget_image(*matrix_, QStringLiteral("connection-matrix.png"));
  });
  images->addAction(tr("the &network diagram…"), this, [this] {
    show_tab(diagram_);
    widgets::ask_save_widget_image(*diagram_, QStringLiteral("network-diagram.png"));
  });
  record_action_ = file->addAction(tr("Record &video…"), this, &MainWindow::ask_recording);
  stop_record_action_ = file->addAction(tr("S&top recording"), this, &MainWindow::stop_recording);
  // One key for both: only one of the two is enabled at a time.
  record_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R));
  stop_record_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R));
  stop_record_action_->setEnabled(false);
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = model_->undo_stack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = model_->undo_stack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);

  QMenu* sim = menuBar()->addMenu(tr("&Simulation"));
  // The same as the playback bar's button: on a trial that has ended and waits, Restart.
  run_action_ = sim->addAction(tr("&Run / pause"), this, [this] { playback_->run_button()->click(); });
  run_action_->setObjectName(QStringLiteral("run_pause"));
  run_action_->setShortcut(Qt::Key_Space);
  sim->addAction(tr("&Step 10 ms"), QKeySequence(Qt::Key_Period), this, [this] { post_step(); })
      ->setObjectName(QStringLiteral("step"));
  sim->addAction(tr("R&eset"), QKeySequence(Qt::CTRL | Qt::Key_R), this,
                 [this] { post_live(cmd::Reset{}); });
  sim->addSeparator();
  trial_rules_action_ = sim->addAction(tr("Trial &rules…"), this, [this] {
    if (is_3d()) return;  // the 3D trial keeps the paper's rules
    widgets::TrialRulesDialog dialog(this);
    dialog.set_rules(trial_rules_, trial::paper_torque_budget(model_->controller().topology));
    if (dialog.exec() == QDialog::Accepted) set_trial_rules(dialog.rules());
  });
  trial_rules_action_->setToolTip(tr("The 2D trial's budget and the experiments that are not the paper's rule"));
  ghost_menu_ = sim->addMenu(tr("&Ghost"));
  ghost_menu_->setToolTipsVisible(true);
  ghost_menu_->addAction(tr("Ghost of &this walker"), this, &MainWindow::ghost_of_this_walker)
      ->setToolTip(tr("The weights as they are now walk beside the walker: edit or push it and see how it differs"));
  ghost_menu_->addAction(tr("Ghost from &file…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("A ghost to walk beside the walker"),
                                                      QFileInfo(controller_path_).path(),
                                                      tr("Controllers (*.json);;All files (*)"));
    if (!path.isEmpty()) ghost_from_file(path);
  });
  ghost_menu_->addAction(tr("&No ghost"), this, &MainWindow::clear_ghost);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  QAction* follow = view->addAction(tr("&Follow the walker"));
  follow->setCheckable(true);
  follow->setChecked(true);
  connect(follow, &QAction::toggled, scene_, &widgets::SceneView::set_follow);
  connect(scene_, &widgets::SceneView::view_changed, this, [this, follow] {
    const QSignalBlocker block(follow);
    follow->setChecked(scene_->follow());
  });
  view->addAction(tr("&Reset view"), QKeySequence(Qt::Key_Home), this, [this] {
    scene_->reset_view();
    scene3d_->reset_view();
  });
  QAction* forces = view->addAction(tr("&Contact forces"));
  forces->setCheckable(true);
  forces->setChecked(true);
  connect(forces, &QAction::toggled, this, [this](bool on) {
    scene_->draw_options().contact_forces = on;
    scene_->update();
    scene3d_->draw_options().contact_forces = on;
    scene3d_->update();
  });
  QAction* overlays = view->addAction(tr("&Overlays"));
  overlays->setCheckable(true);
  overlays->setChecked(true);
  connect(overlays, &QAction::toggled, this, [this](bool on) {
    scene_->draw_options().overlays = on;
    scene_->update();
    scene3d_->draw_options().overlays = on;
    scene3d_->update();
  });
}

void MainWindow::build_status_bar() {
  status_time_ = new QLabel(this);
  status_time_->setObjectName(QStringLiteral("status_time"));
  status_speed_ = new QLabel(this);
  status_speed_->setObjectName(QStringLiteral("status_speed"));
  status_controller_ = new QLabel(this);
  status_controller_->setObjectName(QStringLiteral("status_controller"));
  status_controller_->setContentsMargins(16, 0, 0, 0);  // a gap after a message cut off against it
  status_recording_ = new QLabel(this);
  status_recording_->setStyleSheet(QStringLiteral("color: #c0392b; font-weight: bold;"));
  status_recording_->setContentsMargins(16, 0, 0, 0);  // first after a message, when it shows
  status_recording_->hide();
  statusBar()->addPermanentWidget(status_recording_);
  statusBar()->addPermanentWidget(status_controller_);
  status_ghost_ = new QLabel(this);
  status_ghost_->hide();
  statusBar()->addPermanentWidget(status_ghost_);
  statusBar()->addPermanentWidget(status_time_);
  statusBar()->addPermanentWidget(status_speed_);
  // A message longer than the room left is cut off: the bar's tooltip has the whole of it (an
  // opened file's note, where a video went), whatever its length.
  connect(statusBar(), &QStatusBar::messageChanged, this, [this](const QString& message) {
    statusBar()->setToolTip(message);
    status_message_ = message;
    show_status_fields(/*decide=*/true);
  });
}

void MainWindow::show_status_fields(bool decide) {
  if (!status_controller_) return;  // before the bar is built
  const bool time_fits = width() >= kStatusTimeWidth;
  // A message too long to sit beside the walker's name, the ghost's and the time takes their
  // room while it shows; a short one ("restarted after the fall", after every trial of a walker
  // that falls often) leaves them, the name's provenance tooltip with them. Decided when the
  // message comes and on a resize, not as the time's text grows under it (the fields went 131
  // ms after a message that had fitted).
  if (decide) {
    status_crowded_ = false;
    const int gap = statusBar()->layout() ? statusBar()->layout()->spacing() + 4 : 8;
    // The speed's own width, without the gap it takes while crowded.
    int fields = status_controller_->sizeHint().width() +
                 status_speed_->sizeHint().width() - status_speed_->contentsMargins().left() + 2 * gap;
    if (ghost_walks_) fields += status_ghost_->sizeHint().width() + gap;
    if (time_fits) fields += status_time_->sizeHint().width() + gap;
    if (status_recording_->isVisible()) fields += status_recording_->sizeHint().width() + gap;
    const int message = statusBar()->fontMetrics().horizontalAdvance(status_message_) + 24;  // its margin, the grip
    status_crowded_ = !status_message_.isEmpty() && message + fields > statusBar()->width();
  }
  const bool crowded = status_crowded_;
  status_controller_->setVisible(!crowded);
  status_ghost_->setVisible(ghost_walks_ && !crowded);
  status_time_->setVisible(time_fits && !crowded);
  // A message cut off against the speed (the fields before it hidden) keeps the name's gap.
  status_speed_->setContentsMargins(crowded ? 16 : 0, 0, 0, 0);
}

void MainWindow::wire() {
  SimulationThread* sim = simulation_.get();
  // Every controller edit (matrix, tuner, undo, a file, an adopted result) goes to the live trial.
  connect(model_, &widgets::ControllerModel::edited, this,
          [this](const control::Controller& c) {
            take_controller(c);
            evolution_panel_->set_live_walker(c, false);
          });
  connect(model_, &widgets::ControllerModel::changed, this, &MainWindow::update_title);
  connect(model_->undo_stack(), &QUndoStack::cleanChanged, this, &MainWindow::update_title);
  // An edit pushed after an undo drops the history above it, and with it those origins.
  connect(model_, &widgets::ControllerModel::pushed, this, [this] {
    const int index = model_->undo_stack()->index();
    while (!origins_.empty() && origins_.back().undo_index >= index) origins_.pop_back();
  });
  // Back (by undo or redo) at a walker as it came in, the controller takes that walker's name
  // and provenance: the undo history keeps the ones from before a save renamed it.
  connect(model_->undo_stack(), &QUndoStack::indexChanged, this, [this] {
    const Origin* origin = current_origin();
    const control::Controller& c = model_->controller();
    if (origin && control::describe_edits(origin->controller, c).empty() &&
        (c.name != origin->controller.name || c.provenance.note != origin->controller.provenance.note ||
         c.provenance.command != origin->controller.provenance.command))
      model_->set_identity(origin->controller.name, origin->controller.provenance);
  });

  // A walker brought in (opened, loaded, adopted; its undo and redo too) walks a trial of its
  // own on the same terrain: carried on from the other's moment, its distance, budget and cost
  // mixed the two walkers' (an edited weight goes on in the trial instead). A trial that had
  // ended and waited runs, as Restart does (a trial that diverged waits paused too).
  connect(model_, &widgets::ControllerModel::walker_replaced, this, [this] {
    const bool waiting = live_waiting();
    post_live(cmd::Reset{});
    if (waiting) post_live(cmd::Pause{false});
  });
  connect(playback_, &widgets::PlaybackBar::pause_requested, this,
          [this](bool paused) { post_live(cmd::Pause{paused}); });
  connect(playback_, &widgets::PlaybackBar::step_requested, this, [this] { post_step(); });
  connect(playback_, &widgets::PlaybackBar::speed_requested, this,
          [this](double f) { post_live(cmd::SetSpeed{f}); });
  connect(playback_, &widgets::PlaybackBar::reset_requested, this,
          [this] { post_live(cmd::Reset{}); });
  connect(playback_, &widgets::PlaybackBar::new_terrain_requested, this,
          [this](std::uint64_t seed, double roughness) {
            post_live(cmd::NewTerrain{seed, is_3d() ? roughness * kR3dPerSlider : roughness});
          });
  connect(playback_, &widgets::PlaybackBar::auto_restart_requested, this, [this](bool on) {
    auto_restart_ = on;
    post_live(cmd::SetAutoRestart{on});
  });
  sim->post(cmd::SetAutoRestart{options_.auto_restart});

  // The mouse spring: the scene says what is grabbed and where the cursor pulls it.
  connect(scene_, &widgets::SceneView::drag_started, this,
          [this, sim](int segment, double fraction, QPointF target) {
            drag_point_ = BodyPoint{segment, fraction};
            cmd::SetDrag drag;
            drag.point = *drag_point_;
            drag.target = {target.x(), target.y()};
            sim->post(drag);
          });
  connect(scene_, &widgets::SceneView::drag_moved, this, [this, sim](QPointF target) {
    if (!drag_point_) return;
    cmd::SetDrag drag;
    drag.point = *drag_point_;
    drag.target = {target.x(), target.y()};
    sim->post(drag);
  });
  connect(scene_, &widgets::SceneView::drag_finished, this, [this, sim] {
    drag_point_.reset();
    sim->post(cmd::ClearDrag{});
  });
  // The 3D view's spring: the same gesture on the 3D walker's thread.
  connect(scene3d_, &widgets::SceneView3D::drag_started, this,
          [this](int body, const biped3d::Vec3& grab, const biped3d::Vec3& target) {
            if (!simulation3d_) return;
            drag3d_ = cmd::SetDrag3D{};
            drag3d_->body = body;
            drag3d_->grab = grab;
            drag3d_->target = target;
            simulation3d_->post(*drag3d_);
          });
  connect(scene3d_, &widgets::SceneView3D::drag_moved, this, [this](const biped3d::Vec3& target) {
    if (!simulation3d_ || !drag3d_) return;
    drag3d_->target = target;
    simulation3d_->post(*drag3d_);
  });
  connect(scene3d_, &widgets::SceneView3D::drag_finished, this, [this] {
    drag3d_.reset();
    if (simulation3d_) simulation3d_->post(cmd::ClearDrag{});
  });
  connect(push_panel_, &widgets::PushPanel::push_requested, this, &MainWindow::send_push);
  connect(push_panel_, &widgets::PushPanel::cancel_requested, this, [this] {
    if (is_3d())
      simulation3d_->post(cmd::CancelPushes{});
    else
      simulation_->post(cmd::CancelPushes{});
  });
  // The history of whichever walker is live.
  connect(history_bar_, &widgets::HistoryBar::seek_requested, this,
          [this](std::size_t index) { post_live(cmd::Seek{index}); });
  connect(history_bar_, &widgets::HistoryBar::live_requested, this,
          [this] { post_live(cmd::Live{}); });
  connect(history_bar_, &widgets::HistoryBar::branch_requested, this,
          [this](std::size_t index) { post_live(cmd::Branch{index}); });

  // Evolution: the panel asks, the runner works on its own thread and reports back queued.
  connect(evolution_panel_, &widgets::EvolutionPanel::start_requested, this,
          &MainWindow::start_evolution);
  connect(evolution_panel_, &widgets::EvolutionPanel::cancel_requested, evolution_,
          &EvolutionRunner::cancel);
  connect(evolution_panel_, &widgets::EvolutionPanel::adopt_requested, this,
          &MainWindow::adopt_best);
  connect(evolution_panel_, &widgets::EvolutionPanel::resume_requested, this,
          &MainWindow::resume_evolution);
  connect(evolution_, &EvolutionRunner::evaluated, evolution_panel_,
          &widgets::EvolutionPanel::on_evaluated);
  connect(evolution_, &EvolutionRunner::generation_finished, evolution_panel_,
          [this](const evolution::GenerationStats& g, int total) {
            evolution_panel_->on_generation(g.generation, g.best, g.mean, g.fall_percent,
                                            g.elite_fitness, g.connections, total, g.pruning_stopped);
            show_follow_up_refusals();
          });
  // A run of the other model's walkers is kept (its chart, its folder), but not adopted, pruned
  // or held to a tournament until a walker of its model is live again.
  connect(model_, &widgets::ControllerModel::changed, this, &MainWindow::show_follow_up_refusals);
  connect(evolution_, &EvolutionRunner::tournament_won, this, &MainWindow::show_follow_up_refusals);
  // A result or a refusal of two lines makes the page taller: it borrows again (once laid out).
  const auto refit = [this] { QTimer::singleShot(0, this, [this] { fit_bottom_page(/*may_shrink=*/false); }); };
  connect(evolution_, &EvolutionRunner::tournament_won, this, refit);
  connect(evolution_, &EvolutionRunner::run_finished, this, refit);
  connect(roughness_panel_, &widgets::RoughnessPanel::charts_tabbed_changed, this, refit);
  connect(motor_costs_, &widgets::MotorCostTable::lines_changed, this, refit);
  connect(evolution_panel_, &widgets::EvolutionPanel::lines_changed, this, refit);
  // Pruning and the tournament continue the run in memory (§2.7.5, §2.7.3).
  connect(evolution_panel_, &widgets::EvolutionPanel::prune_requested, this,
          &MainWindow::start_pruning);
  connect(evolution_panel_, &widgets::EvolutionPanel::tournament_requested, this,
          &MainWindow::start_tournament);
  connect(evolution_, &EvolutionRunner::tournament_progress, evolution_panel_,
          &widgets::EvolutionPanel::on_tournament_progress);
  connect(evolution_, &EvolutionRunner::tournament_won, evolution_panel_,
          &widgets::EvolutionPanel::on_tournament_won);
  connect(evolution_, &EvolutionRunner::tournament_won, evolution_panel_,
          [this] {
            evolution_panel_->note_winner_saved(evolution_->winner_saved());
            // A winner adopted from the same file earlier is no longer what it holds.
            if (const QString file = evolution_->winner_file(); !file.isEmpty()) file_written(file);
          });
  connect(evolution_, &EvolutionRunner::run_finished, evolution_panel_,
          [this](bool completed, const QString& message) {
            evolution_panel_->on_finished(completed, message);
            show_follow_up_refusals();
          });

  // Terrain sweep: the same pattern, one controller over several roughness values.
  connect(roughness_panel_, &widgets::RoughnessPanel::sweep_requested, this, &MainWindow::start_sweep);
  connect(roughness_panel_, &widgets::RoughnessPanel::cancel_requested, roughness_runner_,
          &RoughnessRunner::cancel);
  connect(roughness_runner_, &RoughnessRunner::progress, roughness_panel_, &widgets::RoughnessPanel::on_progress);
  connect(roughness_runner_, &RoughnessRunner::point_ready, roughness_panel_,
          &widgets::RoughnessPanel::add_point);
  connect(roughness_runner_, &RoughnessRunner::finished, roughness_panel_, &widgets::RoughnessPanel::on_finished);

  // Find the largest push: the same pattern again.
  connect(push_panel_, &widgets::PushPanel::largest_requested, this, &MainWindow::find_largest_push);
  connect(push_panel_, &widgets::PushPanel::largest_cancel_requested, push_recovery_, &PushRecoveryRunner::cancel);
  connect(push_recovery_, &PushRecoveryRunner::progress, push_panel_, &widgets::PushPanel::on_largest_progress);
  connect(push_recovery_, &PushRecoveryRunner::finished, this,
          [this](bool completed, const QString& message, const analysis::PushRecoveryResult& r) {
            if (!completed) {
              push_panel_->on_largest_finished(message);
              return;
            }
            if (r.measured() == 0) {
              push_panel_->on_largest_finished(
                  r.reached == 0 ? tr("no walk reached the push: each fell before its 6th touchdown")
                                 : tr("every walk that reached the push failed its recovery even unpushed"));
              return;
            }
            // Printed as `walklab perturb` prints them (the C library's rounding: QString::arg
            // rounded the tie 5.25 N s up to 5.3 where the command line read 5.2).
            const auto printed = [](const char* format, double v) { return QString::asprintf(format, v); };
            QString text = tr("median %1 N (%2 N s), quartiles %3 to %4 N, over the %5 of %6 terrains that reached "
                              "the push and recovered unpushed")
                               .arg(printed("%.0f", r.force_quartiles[1]), printed("%.1f", r.impulse_median),
                                    printed("%.0f", r.force_quartiles[0]), printed("%.0f", r.force_quartiles[2]))
                               .arg(r.measured())
                               .arg(r.trials.size());
            if (r.censored > 0)
              text += tr("; %1 recovered from every force to %2 N").arg(r.censored).arg(largest_top_, 0, 'f', 0);
            push_panel_->on_largest_finished(text + QLatin1Char('\n') + largest_asked_);
          });
}

void MainWindow::find_largest_push(const widgets::PushSpec& p, int terrains) {
  const control::Controller controller = model_->controller();
  if (p.delay > 1.0) {  // past the step after the touchdown: not the gait phase the search pushes in
    push_panel_->on_largest_finished(
        tr("the search pushes within the step after the 6th touchdown: a delay of at most 1 s, not %1 s")
            .arg(p.delay, 0, 'f', 2));
    return;
  }
  // The result says what was asked, as walklab perturb's header does: a number to copy into
  // notes is worth little without its push, terrains and rules.
  const auto direction_words = [this](double radians, bool three_d) {
    const double degrees = radians * 180.0 / std::numbers::pi;
    return std::abs(degrees) < 0.5                          ? tr("forward")
           : std::abs(std::abs(degrees) - 180.0) < 0.5      ? tr("backward")
           : std::abs(degrees - 90.0) < 0.5                 ? (three_d ? tr("left") : tr("up"))
           : std::abs(degrees + 90.0) < 0.5                 ? (three_d ? tr("right") : tr("down"))
                                                            : tr("%1°").arg(degrees, 0, 'f', 0);
  };
  QString error;
  if (simulation3d_) {
    // The 3D walker: the panel's forward and sideways force give the direction in the ground
    // plane; the search pushes the torso horizontally, at the walker's own scale of forces.
    if (std::hypot(p.force_x, p.force_sideways) < 1e-9) {
      push_panel_->on_largest_finished(
          tr("the 3D search pushes horizontally: give a forward or sideways force for its direction"));
      return;
    }
    // On new terrains of the live one's roughness and from its seed (not the bar's, which may
    // be half typed).
    const auto live = simulation3d_->snapshot();
    analysis::PushRecoverySpec3D spec;
    spec.trials = terrains;
    spec.seed = live->terrain_seed;
    spec.roughness = live->roughness;
    spec.direction = std::atan2(p.force_sideways, p.force_x);
    spec.duration = p.duration;
    spec.delay = p.delay;
    if (!push_recovery_->start_3d(*params3d_, controller, spec, &error)) {
      push_panel_->on_largest_finished(error);
      return;
    }
    largest_top_ = spec.max_force;
    largest_asked_ = tr("%1 pushes on %2; the paper's 3D rules%3")
                         .arg(direction_words(spec.direction, true), QString::fromStdString(analysis::describe(spec)),
                              std::abs(p.force_y) > 1e-9 ? tr(" (the panel's up part left out: the search pushes horizontally)")
                                                         : QString());
    push_panel_->on_largest_started();
    return;
  }
  const auto live = simulation_->snapshot();
  analysis::PushRecoverySpec spec;
  spec.trials = terrains;
  spec.seed = live->terrain_seed;
  spec.roughness = live->roughness;
  spec.config = trial::config_with_rules(trial_rules_, controller.topology);
  spec.config.torque_budget = std::numeric_limits<double>::infinity();  // recovery, not economy
  spec.direction = p.direction;  // the field's, whatever the magnitude
  spec.at_hip = p.fraction <= 0.01;
  spec.duration = p.duration;
  spec.delay = p.delay;
  if (!push_recovery_->start(controller, spec, &error)) {
    push_panel_->on_largest_finished(error);
    return;
  }
  largest_top_ = spec.max_force;
  largest_asked_ = tr("%1 pushes on %2; %3")
                       .arg(direction_words(spec.direction, false), QString::fromStdString(analysis::describe(spec)),
                            QString::fromStdString(trial::describe_rules(spec.config, controller.topology)));
  push_panel_->on_largest_started();
}

void MainWindow::start_sweep(const widgets::SweepSettings& s) {
  // The controller as edited, under the trial rules the live walker and the runs use (2D:
  // Simulation → Trial rules…; 3D: the paper's), as `walklab plot roughness` evaluates it.
  const control::Controller controller = model_->controller();
  trial::EvaluationSpec spec;
  spec.trials = s.trials;
  spec.seed = s.seed;
  spec.threads = s.threads;
  spec.config = simulation3d_ ? trial::default_trial_config_3d()
                              : trial::config_with_rules(trial_rules_, controller.topology);
  spec.config.max_time = s.trial_seconds;
  std::vector<double> roughness = s.values();
  if (simulation3d_)
    for (double& r : roughness) r *= kR3dPerSlider;  // the playback bar's units to Appendix A's r
  QString error;
  if (!roughness_runner_->start(controller, roughness, spec, &error)) {
    roughness_panel_->on_error(error);
    return;
  }
  roughness_panel_->on_started(walker_label(), spec.trials * static_cast<int>(roughness.size()),
                               simulation3d_ ? tr("(the paper's 3D trial)")
                                             : QStringLiteral("(%1)").arg(QString::fromStdString(trial::describe_rules(
                                                   spec.config, controller.topology))));
}

void MainWindow::start_evolution(const widgets::EvolutionSettings& s) {
  if (simulation3d_) {
    start_evolution_3d(s);
    return;
  }
  evolution::RunConfig config;
  config.topology = s.topology;
  config.optimizer = s.cmaes ? evolution::Optimizer::kCmaes : evolution::Optimizer::kPaperEs;
  config.population = s.population;
  config.trials_per_individual = s.trials_per_individual;
  config.generations = s.generations;
  config.seed = s.seed;
  config.roughness = s.roughness;
  config.mutation.sigma = evolution::default_sigma(s.topology, "2d");
  config.trial = trial::config_with_rules(trial_rules_, s.topology);  // Simulation → Trial rules… (the panel shows them)
  config.trial.max_time = s.trial_seconds;
  config.command = evolve_command(QStringLiteral("--topology %1 --optimizer %5 -p %2 -g %3 --seed %4 --trials-per-individual %6")
                                      .arg(QString::fromStdString(control::to_string(s.topology)))
                                      .arg(s.population)
                                      .arg(s.generations)
                                      .arg(s.seed)
                                      .arg(QString::fromStdString(evolution::to_string(config.optimizer)))
                                      .arg(s.trials_per_individual),
                                  s, s.roughness, trial::rules_options(config.trial, s.topology));
  launch_run(config, s);
}

void MainWindow::launch_run(const evolution::RunConfig& config, const widgets::EvolutionSettings& s) {
  std::optional<control::Controller> bootstrap;
  // As a save writes it (walker_as_saved): named by its links (an LPD or FIL walker with a link
  // pruned by hand is a SIL), so that its start.json loads and `--from` it starts the same
  // population, and with its hand edits in its provenance, which every elite's note carries.
  if (s.from_current) bootstrap = walker_as_saved();
  QString error;
  if (evolution_->start(config, bootstrap, s.threads, s.out_dir, &error)) {
    evolution_panel_->on_started(s);
  } else {
    evolution_panel_->on_error(error);
    QTimer::singleShot(0, this, [this] { fit_bottom_page(false); });  // its refusal may wrap
  }
}

void MainWindow::start_evolution_3d(const widgets::EvolutionSettings& s) {
  // As `walklab evolve --model 3d`: SIL networks from the live 3D controller, no elitism, the
  // paper's σ0 = 0.005, the 3D budget, on the live terrain's r (paper §2.7.3, §3.5.1).
  const double roughness = simulation3d_->snapshot()->roughness;
  evolution_->set_params_3d(*params3d_);  // not taken while the previous job ran
  evolution::RunConfig config;
  config.model = "3d";
  config.topology = control::Topology::kSIL;
  config.optimizer = s.cmaes ? evolution::Optimizer::kCmaes : evolution::Optimizer::kPaperEs;
  config.population = s.population;
  config.trials_per_individual = s.trials_per_individual;
  config.generations = s.generations;
  config.seed = s.seed;
  config.elitism = false;
  config.roughness = roughness;
  config.mutation.sigma = evolution::default_sigma(config.topology, config.model);
  config.trial = trial::default_trial_config_3d();
  config.trial.max_time = s.trial_seconds;
  config.command = evolve_command(QStringLiteral("--model 3d --topology SIL --optimizer %1 -p %2 -g %3 --seed %4 --trials-per-individual %5")
                                      .arg(QString::fromStdString(evolution::to_string(config.optimizer)))
                                      .arg(s.population)
                                      .arg(s.generations)
                                      .arg(s.seed)
                                      .arg(s.trials_per_individual),
                                  s, roughness, "");
  launch_run(config, s);
}

void MainWindow::start_pruning(const widgets::EvolutionSettings& s) {
  QString error;
  QString folder;
  if (!evolution_->start_pruning(s.prune_after, s.prune_cap, s.threads, &error, &folder)) {
    evolution_panel_->on_error(error);
    QTimer::singleShot(0, this, [this] { fit_bottom_page(false); });  // its refusal may wrap
    return;
  }
  const std::optional<evolution::RunState> run = evolution_->state();
  evolution_panel_->on_pruning_started(run->generation, run->config.generations,
                                       static_cast<int>(run->population.size()) * run->config.trials_per_individual,
                                       folder);
}

void MainWindow::start_tournament(const widgets::EvolutionSettings& s) {
  QString error;
  const auto pick = s.pick_fewest_falls ? evolution::TournamentPick::kFewestFalls : evolution::TournamentPick::kBestMean;
  if (params3d_) evolution_->set_params_3d(*params3d_);  // a 3D run's elites walk it
  if (!evolution_->start_tournament(s.candidate_trials, s.final_trials, s.threads, &error, pick)) {
    evolution_panel_->on_error(error);
    QTimer::singleShot(0, this, [this] { fit_bottom_page(false); });  // its refusal may wrap
    return;
  }
  evolution_panel_->on_tournament_started(static_cast<int>(evolution_->state()->elites.size()),
                                          s.candidate_trials, s.final_trials);
}

void MainWindow::resume_evolution(const QString& dir, int threads, int generations) {
  // A 3D run walks the 3D model, which may not be loaded while the 2D walker is live.
  QString model_error;
  if (load_params3d(&model_error)) evolution_->set_params_3d(*params3d_);
  QString error;
  EvolutionRunner::Resumed resumed;
  if (!evolution_->resume(dir, threads, &error, &resumed, generations)) {
    evolution_panel_->on_error(model_error.isEmpty() ? error : tr("%1 (%2)").arg(error, model_error));
    QTimer::singleShot(0, this, [this] { fit_bottom_page(false); });  // its refusal may wrap
    return;
  }
  widgets::ResumedRun run;
  run.dir = dir;
  run.first_generation = resumed.generation;
  run.total_generations = resumed.generations;
  run.trials_per_generation = resumed.trials_per_generation;
  run.pruning = resumed.pruning;
  run.pruning_started_at = resumed.pruning_started_at;
  run.pruning_stopped_at = resumed.pruning_stopped_at;
  if (resumed.elite) {
    run.elite_generation = resumed.elite->generation;
    run.elite_fitness = resumed.elite->fitness;
  }
  run.history = std::move(resumed.history);
  const evolution::RunConfig& config = resumed.config;
  run.settings.topology = config.topology;
  run.settings.cmaes = config.optimizer == evolution::Optimizer::kCmaes;
  run.settings.population = config.population;
  run.settings.generations = config.generations;
  run.settings.seed = config.seed;
  run.settings.trial_seconds = config.trial.max_time;
  run.settings.trials_per_individual = config.trials_per_individual;
  run.settings.roughness = config.roughness;
  run.three_d = config.model == "3d";
  run.rules = config.model == "3d" ? tr("the paper's (3D)")
                                   : QString::fromStdString(trial::describe_rules(config.trial, config.topology));
  evolution_panel_->on_resumed(run);
  show_follow_up_refusals();
}

void MainWindow::adopt_best() {
  // After a tournament, the winner; otherwise the newest elite.
  if (const std::optional<evolution::TournamentResult> t = evolution_->tournament()) {
    if (!same_model(t->champion)) return;
    const int generation = t->champion.provenance.generation;
    // Named for where it came from: a run's walkers are named only by their topology.
    control::Controller winner = t->champion;
    winner.name += " winner, gen. " + std::to_string(generation);  // saved with it: not translated
    replace_walker(winner, tr("adopt the tournament winner (generation %1)").arg(generation));
    // Saved in its run's folder, it is a walker as in a file, not one with edits to save (the
    // title said "(edited)" and Open asked to save it).
    const QString file = evolution_->winner_file();
    note_origin(tr("the desktop run's tournament winner (generation %1)").arg(generation), file, !file.isEmpty());
    statusBar()->showMessage(tr("adopted the tournament winner, the elite of generation %1 "
                                "(%2 m mean over %3 terrains)")
                                 .arg(generation)
                                 .arg(t->winner_mean, 0, 'f', 2)
                                 .arg(t->candidate_trials),
                             5000);
    return;
  }
  const std::optional<evolution::Elite> best = evolution_->best();
  if (!best || !same_model(best->controller)) return;
  control::Controller elite = best->controller;
  elite.name += " elite, gen. " + std::to_string(best->generation);
  replace_walker(elite, tr("adopt the best of generation %1").arg(best->generation));
  note_origin(tr("the desktop run's best of generation %1").arg(best->generation));
  statusBar()->showMessage(tr("adopted the best of generation %1 (%2 m in its trial)")
                               .arg(best->generation)
                               .arg(best->fitness, 0, 'f', 2),
                           5000);
}

void MainWindow::send_push(const widgets::PushSpec& spec) {
  // A push of every trial given after its time in this trial first acts in the next one.
  const double now = is_3d() ? simulation3d_->snapshot()->result.time : simulation_->snapshot()->result.time;
  const QString later = spec.every_trial && spec.trigger_leg < 0 && now > spec.delay
                            ? tr(" (this trial is past it: from the next trial)")
                            : QString();
  if (simulation3d_) {
    // The 3D walker: forward, sideways (left) and up, at the torso's centre of mass.
    cmd::Push3D push;
    push.force = biped3d::Vec3(spec.force_x, spec.force_sideways, spec.force_y);
    push.duration = spec.duration;
    push.delay = spec.delay;
    push.trigger_leg = spec.trigger_leg;
    push.every_trial = spec.every_trial;
    simulation3d_->post(push);
    statusBar()->showMessage(tr("push: %1%2").arg(spec.describe(true), later), 4000);
    return;
  }
  cmd::Push push;
  push.point = BodyPoint{spec.segment, spec.fraction};
  push.force = {spec.force_x, spec.force_y};
  push.duration = spec.duration;
  push.delay = spec.delay;
  push.trigger_leg = spec.trigger_leg;
  push.every_trial = spec.every_trial;
  simulation_->post(push);
  statusBar()->showMessage(tr("push: %1%2").arg(spec.describe(), later), 4000);
}

void MainWindow::refresh() {
  if (simulation3d_) {
    refresh3d();
    return;
  }
  std::shared_ptr<const Snapshot> s = simulation_->snapshot();
  if (s == shown_) return;
  shown_ = s;
  read_history();
  scene_->set_drag_line(s->dragging, s->drag_point, s->drag_target);
  scene_->set_scene(s->scene, s->ghost);
  push_panel_->show_pushes_given(s->pending_pushes, s->every_trial_pushes);
  ghost_walks_ = s->ghost.has_value();
  if (s->ghost) status_ghost_->setText(ghost_text());
  show_status_fields();
  playback_->show_state(s->paused, s->terrain_seed, s->roughness,
                        s->waiting && s->viewing < 0);

  // A warning about the trial (a divergence) goes once the trial starts again.
  if (s->trial_revision != shown_trial_ &&
      message_bar_->kind() == widgets::MessageBar::Kind::kWarning)
    message_bar_->hide();
  shown_trial_ = s->trial_revision;
  history_bar_->show_state(s->history_size, s->viewing, History::kSampleInterval, s->result.time);
  show_live_status(*s, seen_message_);
  motor_costs_->show_result(s->result);
  motor_costs_->show_transitions(s->transitions);
  step_chart_->show_steps(s->recent_steps, s->recent_steps_first, simulation_->params());
  // The budget as spent (the scene's overlay shows what is left; the Cost by motor tab calls it Ct).
  status_time_->setText(tr("t %1 s · %2 m · budget spent %3 of %4 %5")
                            .arg(s->result.time, 0, 'f', 2)
                            .arg(s->result.distance, 0, 'f', 2)
                            .arg(s->result.torque_cost, 0, 'f', 0)
                            .arg(s->scene.torque_budget, 0, 'f', 0)
                            .arg(s->scene.budget_counts_work ? tr("J") : tr("N m s")));
  status_speed_->setText(speed_text(*s));
  telemetry_->set_budget_in_joules(s->scene.budget_counts_work);
}

void MainWindow::read_history() {
  // The recorded samples the views have not seen yet; a reset or branch restarts the reading.
  bool restarted = false;
  const std::vector<widgets::SimSample> fresh = simulation_->history().read_new(history_, &restarted);
  if (restarted) {
    telemetry_->clear();
    diagram_->clear();
  }
  telemetry_->append(fresh);
  diagram_->append(fresh);
}

void MainWindow::set_trial_rules(const trial::TrialRules& rules) {
  trial_rules_ = rules;
  evolution_panel_->set_trial_rules(rules);  // the panel's runs walk them too
  simulation_->post(cmd::SetTrialRules{rules});
}

bool MainWindow::compare_with(const QString& path) {
  control::Controller other;
  try {
    other = io::load_controller(path.toStdString());
  } catch (const std::exception& e) {
    show_error(ErrorSource::kCompare, tr("Could not compare with %1: %2").arg(path, QString::fromUtf8(e.what())));
    return false;
  }
  if (const std::string why = control::why_not_comparable(model_->controller(), other); !why.empty()) {
    show_error(ErrorSource::kCompare, tr("Cannot compare %1's links with this walker's: %2.")
                   .arg(QFileInfo(path).fileName(), QString::fromStdString(why)));
    return false;
  }
  model_->set_comparison(other, QFileInfo(path).fileName());
  compare_path_ = path;
  clear_error(ErrorSource::kCompare);  // an earlier refusal no longer applies
  show_tab(diagram_);  // the matrix and the diagram, where the comparison shows
  return true;
}

void MainWindow::ask_compare() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Compare the links with a controller"),
                                                    QFileInfo(controller_path_).path(),
                                                    tr("Controllers (*.json);;All files (*)"));
  if (!path.isEmpty()) compare_with(path);
}

void MainWindow::stop_comparing() {
  model_->clear_comparison();
  compare_path_.clear();
  clear_error(ErrorSource::kCompare);
}

bool MainWindow::ghost_from_file(const QString& path) {
  control::Controller ghost;
  try {
    ghost = io::load_controller(path.toStdString());
  } catch (const std::exception& e) {
    show_error(ErrorSource::kGhost, tr("Could not load the ghost %1: %2").arg(path, QString::fromUtf8(e.what())));
    return false;
  }
  return set_ghost(std::move(ghost), QFileInfo(path).fileName());
}

bool MainWindow::set_ghost(control::Controller ghost, const QString& name) {
  const std::string walker_model = is_3d() ? "3d" : "2d";
  if (ghost.model != walker_model) {
    show_error(ErrorSource::kGhost, tr("%1 is a %2 walker; a ghost walks the %3 walker's terrain.")
                   .arg(name, QString::fromStdString(ghost.model), is_3d() ? tr("3D") : tr("2D")));
    return false;
  }
  post_live(cmd::SetGhost{std::move(ghost), name.toStdString()});
  clear_error(ErrorSource::kGhost);
  return true;
}

void MainWindow::ghost_of_this_walker() {
  post_live(cmd::SetGhost{model_->controller(), controller_name().toStdString() + " as it was"});
}

void MainWindow::clear_ghost() {
  post_live(cmd::SetGhost{});
}

QString MainWindow::ghost_text() const {
  if (is_3d()) {
    if (!shown3d_ || !shown3d_->ghost || !shown3d_->ghost_result) return {};
    return ghost_words(QString::fromStdString(shown3d_->ghost->controller_name),
                       shown3d_->ghost->hip.x() - shown3d_->scene.hip.x(), *shown3d_->ghost_result);
  }
  if (!shown_ || !shown_->ghost || !shown_->ghost_result) return {};
  return ghost_words(QString::fromStdString(shown_->ghost->controller_name),
                     shown_->ghost->hip.x() - shown_->scene.hip.x(), *shown_->ghost_result);
}

QString MainWindow::ghost_words(const QString& name, double gap, const trial::TrialResult& r) const {
  const QString where = std::abs(gap) < 0.005 ? tr("level with the walker")
                        : gap > 0             ? tr("%1 m ahead").arg(gap, 0, 'f', 2)
                                              : tr("%1 m behind").arg(-gap, 0, 'f', 2);
  if (r.end != trial::TrialEnd::kRunning)
    return tr("ghost %1: %2 at %3 m, %4").arg(name, QString::fromStdString(trial::status_words(r))).arg(r.distance, 0, 'f', 2).arg(where);
  return tr("ghost %1: %2").arg(name, where);
}

QString MainWindow::comparison_text() const {
  const control::Controller* other = model_->comparison();
  if (!other) return model_->comparison_name().isEmpty()
                         ? QString()
                         : tr("%1 does not compare with this walker (other networks or inputs)")
                               .arg(model_->comparison_name());
  const control::LinkComparison links = control::compare_links(model_->controller(), *other);
  return tr("Against %1: %2 of its links pruned here, %3 kept here only, %4 in both (◥ in the matrix, "
            "dashed in the diagram)")
      .arg(model_->comparison_name())
      .arg(links.only_there)
      .arg(links.only_here)
      .arg(links.in_both);
}

bool MainWindow::open_controller(const QString& path, bool undoable) {
  control::Controller loaded;
  try {
    loaded = io::load_controller(path.toStdString());
  } catch (const InputError& e) {
    show_error(tr("Could not open the controller: %1").arg(QString::fromUtf8(e.what())));
    return false;
  } catch (const std::exception& e) {
    show_error(tr("Could not open %1: %2").arg(path, QString::fromUtf8(e.what())));
    return false;
  }
  // A 3D controller switches the window to the 3D walker (take_controller): its model first.
  if (QString error; loaded.model == "3d" && !load_params3d(&error)) {
    show_error(error);
    return false;
  }
  if (loaded.model != "2d" && loaded.model != "3d") {
    show_error(tr("%1: model: \"%2\": expected \"2d\" or \"3d\"")
                   .arg(path, QString::fromStdString(loaded.model)));
    return false;
  }
  controller_path_ = path;
  // The file compared with, opened: the walker would be compared with itself ("0 ... 0 ... 78
  // in both"), so the comparison ends, suspended (a 3D walker in between) or not.
  const bool ends_comparison = !model_->comparison_name().isEmpty() && !compare_path_.isEmpty() &&
                               QFileInfo(compare_path_).canonicalFilePath() == QFileInfo(path).canonicalFilePath();
  if (ends_comparison) stop_comparing();
  if (undoable) {
    replace_walker(loaded, tr("open %1").arg(QFileInfo(path).fileName()));
  } else {
    // The walker the window starts from: no history before it, nothing to undo back to.
    model_->reset(loaded);
    origins_.clear();
    take_controller(loaded);
    evolution_panel_->set_live_walker(loaded, true);
  }
  note_origin(QFileInfo(path).fileName(), path, true);
  model_->undo_stack()->setClean();  // the title says "edited" once it differs from the file
  add_recent(path);
  message_bar_->hide();
  // What the file says it is (an edited walker's changes, a winner's run), the start of it.
  QString note = QString::fromStdString(loaded.provenance.note);
  if (const int made_by = note.indexOf(QStringLiteral(" (made by")); made_by > 0) note.truncate(made_by);
  if (note.size() > 160) note = note.left(157) + QStringLiteral("...");
  const QString opened = ends_comparison ? tr("opened %1 (the comparison with it ended)").arg(path) : tr("opened %1").arg(path);
  statusBar()->showMessage(note.isEmpty() ? opened : tr("%1: %2").arg(opened, note), note.isEmpty() ? 4000 : 10000);
  update_title();
  return true;
}

bool MainWindow::open_run_folder(const QString& dir) {
  if (!run_browser_) {
    run_browser_ = new RunBrowser(this);
    connect(run_browser_, &RunBrowser::controller_chosen, this,
            [this](const control::Controller& c, const QString& label, const QString& path) {
              if (!may_drop_edits()) return;
              replace_walker(c, tr("load %1").arg(label));
              note_origin(label, path, !path.isEmpty());  // a run's file: as in it, nothing to save
              statusBar()->showMessage(tr("loaded %1 from the run folder").arg(label), 5000);
            });
    connect(run_browser_, &RunBrowser::ghost_chosen, this, [this](const control::Controller& c, const QString& label) {
      set_ghost(c, label);
    });
    connect(run_browser_, &RunBrowser::resume_requested, this, [this](const QString& dir) {
      show_tab(evolution_panel_);
      evolution_panel_->request_resume(dir);
    });
  }
  QString error;
  if (!run_browser_->open(dir, &error)) {
    show_error(ErrorSource::kRunFolder, tr("Could not open the run folder: %1").arg(error));
    return false;
  }
  clear_error(ErrorSource::kRunFolder);
  run_browser_->show();
  run_browser_->raise();
  return true;
}

void MainWindow::start_recording(cmd::StartRecording spec) {
  video_dir_ = QFileInfo(QString::fromStdString(spec.path)).absolutePath();  // the next take's folder
  if (options_.use_settings) QSettings().setValue(QStringLiteral("video/folder"), video_dir_);  // and the next session's
  if (is_3d()) {
    // The 3D video keeps the view as the user turned it, following the hip.
    cmd::StartRecording3D spec3d;
    static_cast<cmd::VideoSpec&>(spec3d) = spec;  // file, size, rate, slow motion
    if (scene3d_->user_view()) spec3d.camera = scene3d_->camera();
    spec3d.overlays = scene3d_->draw_options().overlays;
    spec3d.contact_forces = scene3d_->draw_options().contact_forces;
    simulation3d_->post(std::move(spec3d));
    return;
  }
  // The 2D video takes the view as it is when recording starts: zoom, pan, following or not.
  spec.metres_across = 4.0 / scene_->zoom();
  spec.pan = scene_->pan();
  if (!scene_->follow()) spec.fixed_centre = scene_->fixed_centre();
  spec.overlays = scene_->draw_options().overlays;
  spec.contact_forces = scene_->draw_options().contact_forces;
  simulation_->post(std::move(spec));
}

void MainWindow::show_live_status(const LiveStatus& s, std::uint64_t& seen_message) {
  // A new message of either walker's thread: an error or a divergence in the message bar, the
  // rest for five seconds in the status bar.
  if (s.message_seq != seen_message) {
    seen_message = s.message_seq;
    const QString text = QString::fromStdString(s.message);
    if (s.message_is_error)
      message_bar_->show_message(text, widgets::MessageBar::Kind::kError);
    else if (s.diverged)
      message_bar_->show_message(text, widgets::MessageBar::Kind::kWarning);
    else
      statusBar()->showMessage(text, 5000);
  }
  show_recording(s);
}

void MainWindow::show_recording(const LiveStatus& s) {
  status_recording_->setVisible(s.recording);
  if (s.recording) status_recording_->setText(tr("● REC %1 frames").arg(s.recorded_frames));
  record_action_->setEnabled(!s.recording);
  trial_rules_action_->setEnabled(!is_3d());  // the 3D trial keeps the paper's rules
  stop_record_action_->setEnabled(s.recording);
}

void MainWindow::stop_recording() {
  if (is_3d())
    simulation3d_->post(cmd::StopRecording{});
  else
    simulation_->post(cmd::StopRecording{});
}

QString MainWindow::proposed_video_path() const {
  // Named after the walker and its terrain (in a file name's characters: "FIL elite, gen. 2"
  // gives FIL-elite-gen.-2), in the folder of the last video (else the home folder), numbered
  // after the takes already there (as .mp4 or its .avi fallback), so that a second take does
  // not overwrite the first.
  QString walker = controller_name();
  walker.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9._-]+")), QStringLiteral("-"));
  const QDir folder(!video_dir_.isEmpty() && QFileInfo(video_dir_).isDir() ? video_dir_ : QDir::homePath());
  const QString stem = folder.filePath(QStringLiteral("%1-terrain%2").arg(walker).arg(playback_->seed()));
  QString proposed = stem + QStringLiteral(".mp4");
  for (int take = 2; QFileInfo::exists(proposed) || QFileInfo::exists(QFileInfo(proposed).path() + QLatin1Char('/') +
                                                                        QFileInfo(proposed).completeBaseName() +
                                                                        QStringLiteral(".avi"));
       ++take)
    proposed = stem + QStringLiteral("-take%1.mp4").arg(take);
  return proposed;
}

void MainWindow::ask_recording() {
  // Where, how big, how fast: then the simulation thread writes a frame per simulated interval.
  QDialog dialog(this);
  dialog.setWindowTitle(tr("Record video"));
  dialog.setMinimumWidth(560);  // the whole path shows
  auto* form = new QFormLayout(&dialog);
  auto* path = new QLineEdit(proposed_video_path(), &dialog);
  auto* browse = new QToolButton(&dialog);
  browse->setText(QStringLiteral("…"));
  auto* path_row = new QHBoxLayout;
  path_row->addWidget(path, 1);
  path_row->addWidget(browse);
  connect(browse, &QToolButton::clicked, &dialog, [&] {
    const QString p = QFileDialog::getSaveFileName(&dialog, tr("Video file"), path->text(),
                                                   tr("Video (*.mp4 *.avi *.webm)"));
    if (!p.isEmpty()) path->setText(p);
  });
  auto* size = new QComboBox(&dialog);
  for (const QSize s : {QSize(1280, 720), QSize(1920, 1080), QSize(854, 480), QSize(720, 720)})
    size->addItem(QStringLiteral("%1 × %2").arg(s.width()).arg(s.height()), s);
  auto* fps = new QComboBox(&dialog);
  for (const int f : {30, 60, 25}) fps->addItem(QStringLiteral("%1 fps").arg(f), f);
  auto* slow = new QComboBox(&dialog);
  slow->addItem(tr("real time"), 1.0);
  slow->addItem(tr("half speed"), 0.5);
  slow->addItem(tr("quarter speed"), 0.25);
  slow->addItem(tr("a tenth"), 0.1);
  form->addRow(tr("File"), path_row);
  form->addRow(tr("Size"), size);
  form->addRow(tr("Frame rate"), fps);
  form->addRow(tr("Playback"), slow);
  auto* note =
      new QLabel(tr("Frames follow simulated time, with the overlays as shown. .mp4 is H.264; "
                    "where no H.264 encoder opens, an MJPG .avi is written instead."),
                 &dialog);
  note->setWordWrap(true);
  form->addRow(note);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Record"));
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  if (dialog.exec() != QDialog::Accepted) return;
  cmd::StartRecording spec;
  spec.path = path->text().toStdString();
  spec.width = size->currentData().toSize().width();
  spec.height = size->currentData().toSize().height();
  spec.fps = fps->currentData().toInt();
  spec.slow_motion = slow->currentData().toDouble();
  start_recording(spec);
}

void MainWindow::file_written(const QString& path) {
  // The file by its canonical name (a link or another spelling of the path is the same file).
  const auto same_file = [](const QString& p) {
    const QFileInfo info(p);
    return info.exists() ? info.canonicalFilePath() : info.absoluteFilePath();
  };
  const QString written = same_file(path);
  for (Origin& o : origins_)
    if (!o.path.isEmpty() && same_file(o.path) == written) o.as_in_file = false;
  update_title();
}

void MainWindow::note_origin(const QString& source, const QString& path, bool as_in_file) {
  const int index = model_->undo_stack()->index();
  // One origin a point of the history: a save replaces what the same point came in as.
  while (!origins_.empty() && origins_.back().undo_index >= index) origins_.pop_back();
  origins_.push_back({index, model_->controller(), source, path, as_in_file});
  update_title();  // what the title and the scene's label measure edits from has changed
}

control::Controller MainWindow::walker_as_saved(bool* edited) const {
  control::Controller c = model_->controller();
  const Origin* origin = current_origin();
  // The note names the links changed, up to a dozen of a kind (the scene's label counts them).
  const std::string edits = origin ? control::describe_edits(origin->controller, c, 12) : std::string();
  // A FIL or LPD walker with a link pruned or added is the SIL it is, so that its file loads.
  // The live walker keeps its label: its trial and budget go on as they were.
  c.topology = control::topology_of_links(c);
  if (!edits.empty())
    c.provenance = control::edited_provenance(c.provenance, "walklab desktop: edited by hand",
                                              edits + " from " + origin->source.toStdString(), true);
  if (edited) *edited = !edits.empty();
  return c;
}

bool MainWindow::save_controller(const QString& path) {
  // A walker edited by hand since it came in is a new walker: its file says what changed and
  // from what, keeps its source's run in the provenance (control::edited_provenance), and takes
  // the file's name. One saved unchanged keeps its name and provenance.
  bool edited = false;
  control::Controller c = walker_as_saved(&edited);
  if (edited) c.name = QFileInfo(path).completeBaseName().toStdString();
  try {
    io::save_controller(path.toStdString(), c);
  } catch (const std::exception& e) {
    show_error(
        tr("Could not save the controller to %1: %2").arg(path, QString::fromUtf8(e.what())));
    return false;
  }
  model_->set_identity(c.name, c.provenance);
  controller_path_ = path;
  // Earlier walkers of the history that came from this file are no longer what it holds.
  // The file by its canonical name (a link or another spelling of the path is the same file).
  file_written(path);
  note_origin(QFileInfo(path).fileName(), path, true);
  model_->undo_stack()->setClean();
  add_recent(path);
  // An LPD walker with a link added by hand is saved as the SIL it is: off the desktop
  // (`walklab evaluate`, `simulate`) it gets SIL's budget, not the live trial's LPD one.
  const control::Topology live = model_->controller().topology;
  // A warning that stays until dismissed: in the status bar it went after a few seconds, and
  // the walker opened again stopped at a third of the distance with its budget spent.
  statusBar()->showMessage(tr("saved %1").arg(path), 4000);
  if (!trial_rules_.budget && c.topology != live &&  // the paper's budgets, not the window's own
      trial::paper_torque_budget(c.topology) != trial::paper_torque_budget(live))
    message_bar_->show_message(
        tr("Saved %1 as %2, by its links: opened again, and in walklab evaluate and simulate, it has %2's "
           "budget, %3 N m s, where the live %4 trial has %5 (Simulation → Trial rules… sets another).")
            .arg(path, QString::fromStdString(control::to_string(c.topology)))
            .arg(trial::paper_torque_budget(c.topology), 0, 'f', 0)
            .arg(QString::fromStdString(control::to_string(live)))
            .arg(trial::paper_torque_budget(live), 0, 'f', 0),
        widgets::MessageBar::Kind::kWarning);
  update_title();
  return true;
}

bool MainWindow::export_telemetry(const QString& path) {
  // The whole recorded trial (up to the history's ten minutes), not just the plot's window.
  std::ofstream out(path.toStdString());
  std::size_t rows = 0;
  double seconds = 0.0;
  const bool budget_in_joules = !is_3d() && simulation_->snapshot()->scene.budget_counts_work;
  const auto write = [&](const auto& history, auto time_of) {
    const auto samples = history.all();
    widgets::TelemetryPlot::write_csv(out, samples, budget_in_joules);
    rows = samples.size();
    if (!samples.empty()) seconds = time_of(samples.back()) - time_of(samples.front());
  };
  if (out) {
    if (is_3d())
      write(simulation3d_->history(), [](const widgets::SimSample3D& s) { return s.sensors.time; });
    else
      write(simulation_->history(), [](const widgets::SimSample& s) { return s.state.time; });
    out.close();
  }
  if (!out) {
    show_error(tr("Could not write the telemetry to %1").arg(path));
    return false;
  }
  statusBar()->showMessage(
      tr("wrote %1 samples (%2 s of the trial) to %3").arg(rows).arg(seconds, 0, 'f', 2).arg(path), 5000);
  return true;
}

void MainWindow::show_error(const QString& text) { show_error(ErrorSource::kOther, text); }

void MainWindow::show_error(ErrorSource source, const QString& text) {
  message_bar_->show_message(text, widgets::MessageBar::Kind::kError);
  error_source_ = source;
}

void MainWindow::clear_error(ErrorSource source) {
  // An error stays until dismissed or until what it refused succeeds (a later compare, ghost,
  // run folder); another's error stays. A warning about the trial goes with the trial, as
  // refresh() does.
  if (message_bar_->kind() == widgets::MessageBar::Kind::kError && error_source_ == source) message_bar_->hide();
}

void MainWindow::add_recent(const QString& path) {
  if (!options_.use_settings) return;
  QSettings settings;
  QStringList recent = settings.value(QStringLiteral("recent")).toStringList();
  const QString absolute = QFileInfo(path).absoluteFilePath();
  recent.removeAll(absolute);
  recent.prepend(absolute);
  while (recent.size() > kMaxRecent) recent.removeLast();
  settings.setValue(QStringLiteral("recent"), recent);
  rebuild_recent_menu();
}

void MainWindow::rebuild_recent_menu() {
  recent_menu_->clear();
  const QStringList recent = options_.use_settings
                                 ? QSettings().value(QStringLiteral("recent")).toStringList()
                                 : QStringList();
  for (const QString& path : recent)
    recent_menu_->addAction(QFileInfo(path).fileName() + QStringLiteral("  (") +
                                QFileInfo(path).path() + QStringLiteral(")"),
                            this, [this, path] { open_controller_asking(path); });
  recent_menu_->setEnabled(!recent.isEmpty());
}

QString MainWindow::walker_label() const {
  const Origin* origin = current_origin();
  const std::string edits = origin ? control::describe_edits(origin->controller, model_->controller()) : std::string();
  return edits.empty() ? controller_name() : tr("%1 (%2)").arg(controller_name(), QString::fromStdString(edits));
}

bool MainWindow::has_unsaved_edits() const {
  if (model_->undo_stack()->isClean()) return false;
  const Origin* origin = current_origin();
  return !(origin && origin->as_in_file && origin->undo_index == model_->undo_stack()->index());
}

const MainWindow::Origin* MainWindow::current_origin() const {
  const int index = model_->undo_stack()->index();
  const Origin* origin = nullptr;
  for (const Origin& o : origins_)
    if (o.undo_index <= index) origin = &o;
  return origin;
}

QString MainWindow::controller_name() const {
  const control::Controller& c = model_->controller();
  return c.name.empty() ? QFileInfo(controller_path_).completeBaseName() : QString::fromStdString(c.name);
}

void MainWindow::update_title() {
  const control::Controller& c = model_->controller();
  const QString name = controller_name();
  // The scene's corner and a video being recorded name the walker and its hand edits.
  if (const Origin* origin = current_origin(); origin && matrix_) matrix_->set_reference(origin->controller);
  if (const QString label = walker_label(); label != posted_label_) {
    posted_label_ = label;
    simulation_->post(cmd::SetLabel{label.toStdString()});
    if (simulation3d_) simulation3d_->post(cmd::SetLabel{label.toStdString()});
  }
  // Unsaved: edited by hand (or its file saved over since), or as it came in from no file: an
  // adopted elite read "(edited)" with no edit made, and its matrix had no edited corner.
  const bool unsaved = has_unsaved_edits();
  const Origin* origin = current_origin();
  const bool edited =
      unsaved && !(origin && origin->path.isEmpty() && control::describe_edits(origin->controller, c).empty());
  // Qt appends the application's display name ("— WalkLab") itself.
  setWindowTitle(tr("%1%2").arg(name, edited ? tr(" (edited)") : unsaved ? tr(" (not saved)") : QString()));
  if (status_controller_) {
    status_controller_->setText(
        tr("%1 · %2 · %3 links")
            .arg(name, QString::fromStdString(control::to_string(c.topology)))
            .arg(c.connection_count()));
    status_controller_->setToolTip(provenance_text(c.provenance));
  }
}

QString MainWindow::provenance_text(const control::Provenance& p) {
  // What the file says of where the walker came from (its provenance), for the status bar's
  // walker label: the note first, as it says what was done, then the command that made it.
  QStringList lines;
  if (!p.note.empty()) lines << QString::fromStdString(p.note);
  if (!p.command.empty()) lines << tr("made by: %1").arg(QString::fromStdString(p.command));
  QStringList facts;
  if (p.seed != 0 || p.generation >= 0) facts << tr("seed %1").arg(p.seed);
  if (p.generation >= 0) facts << tr("generation %1").arg(p.generation);
  if (p.fitness != 0.0) facts << tr("fitness %1 m").arg(p.fitness, 0, 'f', 2);
  if (!facts.isEmpty()) lines << facts.join(QStringLiteral(", "));
  return lines.isEmpty() ? tr("no provenance recorded") : lines.join(QLatin1Char('\n'));
}

bool MainWindow::save_controller_here() {
  const Origin* origin = current_origin();
  const QString from = origin ? origin->path : controller_path_;
  // proposed_save_path() offers the walker's own file only where it is the user's; a file in a
  // run's folder (its winner.json, best.json) is the run's, and is asked about too.
  const QDir folder = QFileInfo(from).dir();
  const bool in_a_run = folder.exists(QStringLiteral("checkpoint.json")) ||
                        folder.exists(QStringLiteral("checkpoint.json.gz")) || folder.exists(QStringLiteral("log.csv"));
  if (from.isEmpty() || proposed_save_path() != from || in_a_run) return ask_save_controller();
  return save_controller(from);
}

bool MainWindow::ask_save_controller() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save controller"), proposed_save_path(),
                                                    tr("Controllers (*.json)"));
  return !path.isEmpty() && save_controller(path);
}

QString MainWindow::proposed_save_path() const {
  // A walker that came from the bundled assets is not offered for saving over them (one Enter
  // would replace a shipped controller): a file of its name in the home folder instead.
  // The file of the walker as it came in at this point of the history: after an undone Open,
  // the earlier walker's, not the file opened since (nor any file for a run's elite).
  const Origin* origin = current_origin();
  const QString from = origin ? origin->path : controller_path_;
  const QString bundled = QDir(QString::fromStdString(app::asset_path(""))).canonicalPath();
  const QString current = QFileInfo(from).canonicalFilePath();
  if (from.isEmpty() || (!bundled.isEmpty() && current.startsWith(bundled + QLatin1Char('/'))))
    return QDir::home().filePath(controller_name() + QStringLiteral(".json"));
  return from;
}

bool MainWindow::may_drop_edits() {
  if (!has_unsaved_edits()) return true;
  QMessageBox box(QMessageBox::Question, tr("Unsaved edits"),
                  model_->undo_stack()->undoText().isEmpty()
                      ? tr("The controller has edits that are not saved. Save it first?")
                      : tr("The controller has edits that are not saved (the last: %1). Save it first?")
                            .arg(model_->undo_stack()->undoText()),
                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
  box.setObjectName(QStringLiteral("unsaved_edits"));
  box.setDefaultButton(QMessageBox::Save);
  switch (box.exec()) {
    case QMessageBox::Save:
      return save_controller_here();  // as File → Save: in place where the file is the user's
    case QMessageBox::Discard:
      return true;
    default:
      return false;
  }
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  // Before the splitter shares out its new width: the side's width as it was.
  if (watched == split_ && event->type() == QEvent::Resize && split_->count() == 2) {
    const QList<int> sizes = split_->sizes();
    side_width_before_resize_ = sizes.value(1);
    split_total_before_resize_ = sizes.value(0) + sizes.value(1);
  }
  return QMainWindow::eventFilter(watched, event);
}

void MainWindow::resizeEvent(QResizeEvent* e) {
  QMainWindow::resizeEvent(e);
  // Under 1400 px the time, distance and budget go from the status bar (the scene's overlay
  // shows them), so that its messages are not cut off where its fields begin: at 1280 px a
  // fall's message lost the end, where a video it ended went.
  show_status_fields(/*decide=*/true);
  // A page that borrowed height borrows anew for the new size, once the splitter has it.
  if (scene_split_borrowed_) QTimer::singleShot(0, this, [this] { fit_bottom_page(); });
  // The splitter shares a change of width by its stretch factors, 3 : 2, so a window made
  // narrower would hide the matrix's last columns behind a scroll bar while the scene still had
  // width to give. Give the side what it lost back from the scene, up to the matrix's whole
  // width (a side dragged narrower stays so) and down to what the scene keeps when the window
  // is laid out (600 px; 480 for the 3D walker's wider matrix, as side_width_for keeps).
  if (!split_ || e->oldSize().width() <= 0 || e->size().width() == e->oldSize().width()) return;
  if (!split_is_dragged()) return lay_out_split();
  // The user's split: the splitter's shares, but no column of the matrix lost while the scene
  // has width to give.
  const QList<int> sizes = split_->sizes();
  if (sizes.size() != 2) return;
  if (e->size().width() > e->oldSize().width()) {
    // Made wider again, the splitter would share the new width 3 : 2 too, and the side would
    // keep what it was given when narrower: the same size would not give the same layout. The
    // side goes back to no more than it had before the window was made narrower.
    // Past the width it had then, the side keeps its share of the splitter, as the splitter
    // would have kept it from there.
    if (side_before_narrowing_ > 0) {
      const int beyond = std::max(0, e->size().width() - width_before_narrowing_);
      const int total = sizes[0] + sizes[1];
      const int cap = beyond > 0 && split_total_before_narrowing_ > 0
                          ? static_cast<int>(std::lround(double(side_before_narrowing_) * total / split_total_before_narrowing_))
                          : side_before_narrowing_;
      if (sizes[1] > cap) split_->setSizes({sizes[0] + sizes[1] - cap, cap});
      if (beyond > 0 || e->size().width() == width_before_narrowing_) side_before_narrowing_ = 0;
    }
    return;
  }
  if (side_width_before_resize_ <= 0) return;
  if (side_before_narrowing_ == 0) {
    side_before_narrowing_ = side_width_before_resize_;
    width_before_narrowing_ = e->oldSize().width();
    split_total_before_narrowing_ = split_total_before_resize_;
  }
  const int need = matrix_->readable_size().width() + kSidePanelMargins;
  const int scene_keeps = is_3d() ? kSceneKeeps3D : kSceneKeeps2D;
  const int give = std::min({side_width_before_resize_ - sizes[1], need - sizes[1], sizes[0] - scene_keeps});
  if (give > 0) split_->setSizes({sizes[0] - give, sizes[1] + give});
  keep_side_least();
}

QRect fitted_to_screen(const QRect& window, const QRect& available) {
  constexpr int kFrameWidth = 20, kFrameHeight = 40;  // the frame's share, the title bar's in it
  const int width = std::min(window.width(), available.width() - kFrameWidth);
  const int height = std::min(window.height(), available.height() - kFrameHeight);
  const int x = std::clamp(window.x(), available.left(), std::max(available.left(), available.right() + 1 - kFrameWidth - width));
  const int y = std::clamp(window.y(), available.top(), std::max(available.top(), available.bottom() + 1 - kFrameHeight - height));
  return {x, y, std::max(1, width), std::max(1, height)};
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!may_drop_edits()) {
    e->ignore();
    return;
  }
  if (options_.use_settings) {
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    // The user's split, not the one a tall page borrowed.
    if (scene_split_borrowed_) scene_split_->setSizes(scene_split_before_fit_);
    settings.setValue(QStringLiteral("window/scene_split"), scene_split_->saveState());
  }
  e->accept();
}

void MainWindow::showEvent(QShowEvent* e) {
  QMainWindow::showEvent(e);
  fit_bottom_page();  // a page chosen before the window had its size
  // A window sized before it showed (a restored geometry) has its split only once laid out.
  QTimer::singleShot(0, this, [this] {
    if (!split_is_dragged()) lay_out_split();
    keep_side_least();
  });
}

void MainWindow::fit_bottom_page(bool may_shrink) {
  if (!scene_split_ || scene_split_->count() != 2) return;
  const bool grow_only = !may_shrink && scene_split_borrowed_;
  // Leaving a page that borrowed height: the split the user had, in proportion if the window
  // has been resized since.
  if (!grow_only && scene_split_borrowed_ && scene_split_before_fit_.size() == 2) {
    const QList<int> now = scene_split_->sizes();
    const double before_total = scene_split_before_fit_[0] + scene_split_before_fit_[1];
    const int total = now.value(0) + now.value(1);
    const int scene = before_total > 0 ? static_cast<int>(std::lround(total * scene_split_before_fit_[0] / before_total)) : now.value(0);
    scene_split_->setSizes({scene, total - scene});
  }
  if (!grow_only) scene_split_borrowed_ = false;
  const auto* area = qobject_cast<const QScrollArea*>(bottom_tabs_->currentWidget());
  if (!area || !area->widget() || !isVisible()) return;
  const QList<int> sizes = scene_split_->sizes();
  const int total = sizes[0] + sizes[1];
  if (total <= 0) return;
  // The page's height at the viewport's width (its wrapped lines), and the tab bar's.
  const QWidget* page = area->widget();
  const QSize hint = page->sizeHint();
  const int width = std::max(hint.width(), area->viewport()->width());
  // Its least height too, which a page's hint can undercut (the Terrain sweep's charts side
  // by side hinted 189 px and needed 268: the page scrolled at 1600x1000).
  int wanted = std::max({hint.height(), page->minimumSizeHint().height(),
                         page->hasHeightForWidth() ? page->heightForWidth(width) : 0}) +
               (bottom_tabs_->height() - area->height());
  if (hint.width() > area->viewport()->width())  // a horizontal scroll bar takes a line
    wanted += area->horizontalScrollBar()->sizeHint().height();
  // The scene keeps 30 % of the column and at least its own minimum (its pane's, with the
  // history bar): still a walker to watch.
  const int scene_least = scene_split_->widget(0)->minimumSizeHint().height();
  const int bottom = std::min(wanted, total - std::max(scene_least, total * 30 / 100));
  if (bottom <= sizes[1]) return;
  if (!scene_split_borrowed_) scene_split_before_fit_ = sizes;  // the user's, given back on leaving
  scene_split_->setSizes({total - bottom, bottom});
  scene_split_borrowed_ = true;
}

// ---- The 3D walker -----------------------------------------------------------------------------

bool MainWindow::load_params3d(QString* error) {
  if (params3d_) return true;
  try {
    params3d_ = app::load_model3d_params("");
    return true;
  } catch (const std::exception& e) {
    if (error)
      *error = tr("Could not load the 3D walker's model: %1").arg(QString::fromUtf8(e.what()));
    return false;
  }
}

void MainWindow::take_controller(const control::Controller& c) {
  // The live simulation follows the controller's model: a 3D one runs the 3D walker.
  const bool want3d = c.model == "3d";
  if (want3d && !simulation3d_) {
    QString error;
    if (!load_params3d(&error)) {
      show_error(error);
      return;
    }
    enter_3d(c);
    return;
  }
  if (!want3d && simulation3d_) leave_3d();
  post_live(cmd::SetController{c});
}

void MainWindow::enter_3d(const control::Controller& c) {
  // The 2D trial waits, paused where it is; the 3D walker takes over playback as it was.
  const bool paused = live_paused();
  status_ghost_->hide();  // a 2D ghost waits with its walker; the 3D walker starts alone
  simulation_->post(cmd::StopRecording{});
  simulation_->post(cmd::ClearDrag{});
  simulation_->post(cmd::Pause{true});
  SimulationThread3D::Setup setup;
  setup.params = *params3d_;
  setup.controller = c;
  setup.terrain_seed = seed3d_;
  setup.roughness = roughness3d_;
  setup.start_paused = paused;
  setup.speed = playback_->speed();
  setup.auto_restart = auto_restart_;
  simulation3d_ = std::make_unique<SimulationThread3D>(std::move(setup));
  simulation3d_->post(cmd::SetLabel{posted_label_.toStdString()});
  shown3d_.reset();
  seen_message3d_ = shown_trial3d_ = 0;
  history3d_ = {};
  telemetry_->set_three_d(true);
  evolution_->set_params_3d(*params3d_);
  roughness_runner_->set_params_3d(*params3d_);
  scene3d_->reset_view();
  scene_stack_->setCurrentWidget(scene3d_);
  set_2d_tools_enabled(false);
  refresh();
}

void MainWindow::leave_3d() {
  const std::shared_ptr<const Snapshot3D> s = simulation3d_->snapshot();
  seed3d_ = s->terrain_seed;
  roughness3d_ = s->roughness;
  if (s->recording)
    statusBar()->showMessage(tr("recording stopped with the 3D walker: %1 (%2 frames)")
                                 .arg(QString::fromStdString(s->recording_path))
                                 .arg(s->recorded_frames),
                             8000);
  simulation3d_.reset();  // joins the 3D thread, and ends its recording
  drag3d_.reset();
  shown3d_.reset();
  diagram_->clear();  // the 2D trial's samples fill it again
  telemetry_->set_three_d(false);
  history_ = {};  // and the telemetry reads the 2D history from its start
  scene_stack_->setCurrentWidget(scene_);
  set_2d_tools_enabled(true);
  // The 2D trial goes on from where it waited, with the playback settings made meanwhile.
  simulation_->post(cmd::SetSpeed{playback_->speed()});
  simulation_->post(cmd::SetAutoRestart{auto_restart_});
  simulation_->post(cmd::Pause{s->paused});
  shown_.reset();  // the next refresh shows the 2D trial again
}

void MainWindow::keep_side_least() {
  // The side no narrower than its pages at their least (the compact matrix, the PD gains),
  // with room for a vertical scroll bar, where the scene keeps 400 px: a window made narrower
  // in one step (1580 to 1004 px), or opened on the 3D walker at 1004 px, left it 400 px wide
  // and the Controller page scrolling sideways. (Not the splitter's minimum: a larger one
  // changed how the splitter shares a wider window.)
  int page = 0;
  for (int i = 0; i < side_tabs_->count(); ++i)
    if (const auto* area = qobject_cast<const QScrollArea*>(side_tabs_->widget(i)); area && area->widget())
      page = std::max(page, area->widget()->minimumSizeHint().width());
  const QStyle* style = side_tabs_->style();
  const int least = page + 2 * style->pixelMetric(QStyle::PM_DefaultFrameWidth, nullptr, side_tabs_) +
                    style->pixelMetric(QStyle::PM_ScrollBarExtent, nullptr, side_tabs_) + 2;
  constexpr int kSceneLeast = 400;
  const QList<int> sizes = split_->sizes();
  if (sizes.size() != 2 || sizes[1] >= least) return;
  const int give = std::min(least - sizes[1], sizes[0] - kSceneLeast);
  if (give > 0) split_->setSizes({sizes[0] - give, sizes[1] + give});
}

int MainWindow::side_width_for(int split_width) const {
  const int need = matrix_->readable_size().width() + kSidePanelMargins;
  if (is_3d() && split_width - need >= kSceneKeeps3D) return need;
  return std::max(std::min(620, split_width * 42 / 100), std::min(need, split_width - kSceneKeeps2D));
}

void MainWindow::lay_out_split() {
  const QList<int> sizes = split_->sizes();
  if (sizes.size() != 2) return;
  const int total = sizes[0] + sizes[1];
  if (const int side = side_width_for(total); side != sizes[1]) split_->setSizes({total - side, side});
  keep_side_least();
}

void MainWindow::set_2d_tools_enabled(bool enabled) {
  // Pushes, telemetry, the history, the PD tuner, evolution and the mouse spring work on both
  // walkers; some take the 3D walker's own settings.
  push_panel_->set_three_d(!enabled);
  evolution_panel_->set_three_d(!enabled);
  roughness_panel_->set_three_d(!enabled);  // clears the curves of the other walker's scale
  roughness_runner_->cancel();               // and a sweep of the walker that went
  push_recovery_->forget();                  // and its push search, whose answer would land in the other's panel
  // The 3D walker's matrix has 25 inputs to the 2D walker's 15: each walker has its own split,
  // laid out for its matrix (side_width_for) until the user drags it, and a dragged one comes
  // back as its walker left it. The walker now live is is_3d()'s, the one that went the other.
  const int coming = is_3d() ? 1 : 0, going = 1 - coming;
  if (split_dragged_[going]) dragged_split_[going] = split_->sizes();
  if (split_dragged_[coming] && dragged_split_[coming].size() == 2) {
    // A window resized since: the splitter's shares of the new width, then, as a resize does
    // (resizeEvent), the side takes back from the scene what keeps the matrix whole, up to the
    // width it was dragged to (a 3D side dragged to 747 px at 1580 came back at 1280 with 605,
    // the matrix compact beside a 671 px scene).
    const QList<int> was = dragged_split_[coming], now = split_->sizes();
    const int was_total = was[0] + was[1], total = now.value(0) + now.value(1);
    int side = was_total > 0 ? static_cast<int>(std::lround(double(was[1]) * total / was_total)) : was[1];
    const int need = matrix_->readable_size().width() + kSidePanelMargins;
    const int scene_keeps = is_3d() ? kSceneKeeps3D : kSceneKeeps2D;
    const int give = std::min({was[1] - side, need - side, total - side - scene_keeps});
    if (give > 0) side += give;
    split_->setSizes({total - side, side});
  } else {
    lay_out_split();
  }
  // The other walker's matrix and gains, once their sizes are measured again.
  QTimer::singleShot(0, this, &MainWindow::keep_side_least);
  side_before_narrowing_ = 0;  // the other walker's layout is the one to keep
  // Step to step measures the 2D walker's strikes (analysis::TransitionTracker): 2D only.
  const int steps_tab = bottom_tabs_->indexOf(step_chart_);
  bottom_tabs_->setTabEnabled(steps_tab, enabled);
  bottom_tabs_->setTabToolTip(steps_tab, enabled ? QString() : tr("2D only: the 3D walker's steps are not measured"));
  // The roughness slider means the 3D terrain's scale r while the 3D walker runs.
  playback_->set_roughness_label_factor(enabled ? 1.0 : kR3dPerSlider);
  QWidget* roughness = playback_->roughness_slider();
  if (!enabled && !tooltips_2d_.contains(roughness)) {
    tooltips_2d_.insert(roughness, roughness->toolTip());
    roughness->setToolTip(
        tr("3D: the terrain scale r is 0.01 × this (0.2: r = 0.002, slightly "
           "rough; 1: 0.01, the tournament terrain; 2: 0.02, the roughest)"));
  } else if (enabled && tooltips_2d_.contains(roughness)) {
    roughness->setToolTip(tooltips_2d_.take(roughness));
  }
}

void MainWindow::read_history3d() {
  // As read_history: the 3D trial's samples the telemetry has not seen; a new trial starts over.
  bool restarted = false;
  const std::vector<widgets::SimSample3D> fresh = simulation3d_->history().read_new(history3d_, &restarted);
  if (restarted) telemetry_->clear();
  telemetry_->append(fresh);
}

void MainWindow::refresh3d() {
  read_history3d();
  std::shared_ptr<const Snapshot3D> s = simulation3d_->snapshot();
  if (s == shown3d_) return;
  shown3d_ = s;
  scene3d_->set_drag_line(s->dragging, s->drag_point, s->drag_target);
  scene3d_->set_scene(s->scene, s->ghost);
  push_panel_->show_pushes_given(s->pending_pushes, s->every_trial_pushes);
  ghost_walks_ = s->ghost.has_value();
  if (s->ghost) status_ghost_->setText(ghost_text());
  show_status_fields();
  if (s->trial_revision != shown_trial3d_) diagram_->clear();
  diagram_->append_inputs(s->time, s->inputs);
  playback_->show_state(s->paused, s->terrain_seed, s->roughness / kR3dPerSlider,
                        s->waiting && s->viewing < 0);
  history_bar_->show_state(s->history_size, s->viewing, History3D::kSampleInterval, s->result.time);
  // A warning about the trial (a divergence) goes once the trial starts again.
  if (s->trial_revision != shown_trial3d_ &&
      message_bar_->kind() == widgets::MessageBar::Kind::kWarning)
    message_bar_->hide();
  shown_trial3d_ = s->trial_revision;
  show_live_status(*s, seen_message3d_);
  motor_costs_->show_result(s->result);
  motor_costs_->show_transitions({});  // 2D only
  step_chart_->show_steps({}, 1, simulation_->params());
  status_time_->setText(tr("3D · t %1 s · %2 m · budget spent %3 of %4 N m s · r %5")
                            .arg(s->result.time, 0, 'f', 2)
                            .arg(s->result.distance, 0, 'f', 2)
                            .arg(s->result.torque_cost, 0, 'f', 0)
                            .arg(s->scene.torque_budget, 0, 'f', 0)
                            .arg(s->roughness, 0, 'f', 3));
  status_speed_->setText(speed_text(*s));
}

void MainWindow::post_live(Command3D command) {
  if (simulation3d_)
    simulation3d_->post(std::move(command));
  else
    std::visit(
        [this](auto& c) {
          // The commands both walkers take go to the 2D trial; a 3D-only one has nowhere to go.
          if constexpr (std::is_constructible_v<Command, std::decay_t<decltype(c)>>)
            simulation_->post(std::move(c));
        },
        command);
}

void MainWindow::post_step() {
  if (live_waiting()) {  // an ended trial has no next step (the bar's Step is off then too)
    statusBar()->showMessage(tr("the trial has ended: Restart (Space) starts it again"), 4000);
    return;
  }
  if (simulation3d_)
    simulation3d_->post(cmd::Step{std::max(
        1, static_cast<int>(std::lround(kFrameSeconds / simulation3d_->params().time_step)))});
  else
    simulation_->post(cmd::Step{kFrameSteps});
}

void MainWindow::show_follow_up_refusals() {
  const std::string run_model = evolution_->adoptable_model();
  const std::string& live = model_->controller().model;
  evolution_panel_->set_adopt_refusal(
      run_model.empty() || run_model == live
          ? QString()
          : tr("The run's walkers are %1 and the live walker is %2: open a %1 controller to adopt them")
                .arg(QString::fromStdString(run_model), QString::fromStdString(live)));
  // Pruning and the tournament of the run in memory, with the walker it walks live: the panel's
  // fields and rules are the live walker's (a 2D run pruned while the 3D walker was live read
  // "SIL (3D)" and "the paper's (3D)", and made a folder).
  QString prune_refusal = evolution_->pruning_refusal();
  QString tournament_refusal = evolution_->tournament_refusal();
  if (const std::string kept = evolution_->run_model(); !kept.empty() && kept != live && !evolution_->running()) {
    const QString other = tr("The run in memory walks the %1 walker and the live walker is %2: open a %1 controller to %3")
                              .arg(QString::fromStdString(kept).toUpper(), QString::fromStdString(live).toUpper());
    if (prune_refusal.isEmpty()) prune_refusal = other.arg(tr("prune it"));
    if (tournament_refusal.isEmpty()) tournament_refusal = other.arg(tr("hold its tournament"));
  }
  evolution_panel_->set_follow_ups(prune_refusal, tournament_refusal);
}

bool MainWindow::same_model(const control::Controller& c) {
  if (c.model == model_->controller().model) return true;
  statusBar()->showMessage(tr("the run's walkers are %1 and the live walker is %2: open a %1 controller first")
                               .arg(QString::fromStdString(c.model),
                                    QString::fromStdString(model_->controller().model)),
                           5000);
  return false;
}

void MainWindow::replace_walker(const control::Controller& c, const QString& undo_text) {
  model_->replace(c, undo_text);  // its walker_replaced starts the walker's own trial
  evolution_panel_->set_live_walker(model_->controller(), true);
}

bool MainWindow::open_controller_asking(const QString& path) {
  return may_drop_edits() && open_controller(path);
}

bool MainWindow::live_waiting() const {
  if (simulation3d_) {
    const auto s = shown3d_ ? shown3d_ : simulation3d_->snapshot();
    return s->waiting && s->viewing < 0;
  }
  return shown_ && shown_->waiting && shown_->viewing < 0;
}

bool MainWindow::live_paused() const {
  if (simulation3d_) return shown3d_ ? shown3d_->paused : simulation3d_->snapshot()->paused;
  return shown_ && shown_->paused;
}

}  // namespace walklab::gui

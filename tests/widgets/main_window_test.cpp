// The main window end to end: what the user does reaches the simulation thread's trial, and
// what the trial does reaches the screen (issue 6 § Tests).
#include "main_window_test.hpp"

#include <QScrollArea>
#include <QScrollBar>
#include <QSplitter>
#include <QTabBar>
#include <QtCharts/QChart>
#include <QtCharts/QLegend>
#include <QAction>
#include <QSlider>
#include <QSpinBox>
#include <QStackedWidget>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLayout>
#include <QListWidget>
#include <QStatusBar>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QRadioButton>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolTip>
#include <QToolButton>
#include <QUndoStack>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <fstream>

#include "analysis/push_recovery.hpp"
#include "app/gui/evolution_runner.hpp"
#include "gui_fixture.hpp"
#include "widgets/evolution_panel.hpp"
#include "widgets/fitness_chart.hpp"
#include "widgets/history_bar.hpp"
#include "widgets/connection_matrix.hpp"
#include "widgets/controller_model.hpp"
#include "widgets/link_labels.hpp"
#include "widgets/message_bar.hpp"
#include "widgets/motor_cost_table.hpp"
#include "widgets/network_diagram.hpp"
#include "widgets/pd_tuner.hpp"
#include "widgets/playback_bar.hpp"
#include "widgets/push_panel.hpp"
#include "widgets/scene_view.hpp"
#include "widgets/step_chart.hpp"
#include "widgets/telemetry_plot.hpp"
#include "widgets/trial_rules_dialog.hpp"

namespace walklab::test {

namespace inputs = control::biped2d_inputs;
using biped2d::kHipX;

namespace {
// The index of the bottom tab whose scroll area holds `panel`, or -1.
int bottom_page_of(const gui::MainWindow& w, const QWidget* panel) {
  const QTabWidget* tabs = w.bottom_tabs();
  for (int i = 0; i < tabs->count(); ++i)
    if (const auto* area = qobject_cast<const QScrollArea*>(tabs->widget(i)); area && area->widget() == panel) return i;
  return -1;
}

// The test walker on a torque budget of 40 N m s, spent within a second of walking.
gui::MainWindow::Options short_budget_options(bool auto_restart) {
  gui::MainWindow::Options options;
  options.controller_path = test_walker_path();
  options.auto_restart = auto_restart;
  options.use_settings = false;
  trial::TrialConfig rules;
  rules.torque_budget = 40.0;
  options.trial_config = rules;
  return options;
}
// Answers the unsaved-edits question once it shows (polling: a missed one would leave the
// caller waiting), and notes that it was asked. The poll, to stop if no question came.
QTimer* answer_unsaved_edits(QMessageBox::StandardButton button, bool* asked) {
  auto* poll = new QTimer;
  poll->setInterval(10);
  QObject::connect(poll, &QTimer::timeout, poll, [poll, button, asked] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (!box || box->objectName() != QStringLiteral("unsaved_edits")) return;
    *asked = true;
    box->button(button)->click();
    poll->deleteLater();
  });
  poll->start();
  return poll;
}
}  // namespace

void MainWindowTest::scene_is_drawn_and_moves() {
  auto w = make_window();
  w->show();
  QVERIFY(QTest::qWaitForWindowExposed(w.get()));
  reset_and_step(*w, 1500);  // 0.3 s: the walker has started its first step
  w->refresh();
  const QImage first = w->scene_view()->grab().toImage();
  const render::Vec2 knee_before = w->simulation().snapshot()->scene.legs[1].knee;
  QVERIFY(first.width() > 100 && first.height() > 100);
  QVERIFY2(distinct_colours(first) > 20, "the scene is blank");

  apply(*w, gui::cmd::Step{2500});  // 0.5 s more
  w->refresh();
  const QImage second = w->scene_view()->grab().toImage();
  QCOMPARE(second.size(), first.size());
  const double moved = (w->simulation().snapshot()->scene.legs[1].knee - knee_before).norm();
  QVERIFY2(moved > 0.05, "the walker did not move");
  QVERIFY2(differing_pixels(first, second) > 500, "the image did not change as the walker moved");
}

void MainWindowTest::matrix_click_toggles_link_in_simulation() {
  auto w = make_window();
  w->show();
  auto* matrix = w->matrix();
  const int n = inputs::kUpperBodyNetwork, i = inputs::kStanceThighAngle;  // pruned in LPD
  QVERIFY(!w->simulation().snapshot()->controller.networks[n].mask[i]);
  QTest::mouseClick(matrix, Qt::LeftButton, {}, matrix->cell_rect(n, i).center());
  QTRY_VERIFY(w->simulation().snapshot()->controller.networks[n].mask[i]);
  QVERIFY(w->controller_model().controller().networks[n].mask[i]);

  // Pruning it again, then undo and redo: each step reaches the simulation.
  QTest::mouseClick(matrix, Qt::LeftButton, {}, matrix->cell_rect(n, i).center());
  QTRY_VERIFY(!w->simulation().snapshot()->controller.networks[n].mask[i]);
  w->controller_model().undo_stack()->undo();
  QTRY_VERIFY(w->simulation().snapshot()->controller.networks[n].mask[i]);
  w->controller_model().undo_stack()->redo();
  QTRY_VERIFY(!w->simulation().snapshot()->controller.networks[n].mask[i]);

  // A local link is not prunable: a click leaves it connected.
  const int local = inputs::kBodyAngle;
  const auto revision = w->simulation().snapshot()->controller_revision;
  QTest::mouseClick(matrix, Qt::LeftButton, {}, matrix->cell_rect(n, local).center());
  QTest::qWait(QApplication::doubleClickInterval() + 100);
  QVERIFY(w->simulation().snapshot()->controller.networks[n].mask[local]);
  QCOMPARE(w->simulation().snapshot()->controller_revision, revision);
  QVERIFY(matrix->tooltip_text(n, local).contains(QStringLiteral("not prunable")));
  // ... and says why where it was clicked.
  QTRY_VERIFY(QToolTip::isVisible());
  QVERIFY2(QToolTip::text().contains(QStringLiteral("not prunable")), qPrintable(QToolTip::text()));
  QVERIFY(matrix->tooltip_text(n, i).contains(QStringLiteral("upper body")));
  QVERIFY(matrix->tooltip_text(n, i).contains(QStringLiteral("stance_thigh_angle")));
}

void MainWindowTest::weight_edit_changes_next_torque() {
  auto w = make_window();
  w->show();
  const int n = inputs::kUpperBodyNetwork, bias = inputs::kBias;
  const int stance = biped2d::kRight;  // the starting stance (SPEC §4)
  const auto before = reset_and_step(*w, 1);
  const double old_bias = w->controller_model().controller().networks[n].walk[bias];

  // Type a new bias weight into the matrix: +100 N m on network 1.
  auto* matrix = w->matrix();
  QTest::mouseDClick(matrix, Qt::LeftButton, {}, matrix->cell_rect(n, bias).center());
  QLineEdit* editor = matrix->editor();
  QVERIFY(editor != nullptr);
  editor->selectAll();
  QTest::keyClicks(editor, QString::number(old_bias + 100.0, 'g', 17));
  // The editor shows the typed weight whole (it once showed "1.05101" of "101.05101"), inside the
  // matrix though the bias is its last column.
  QVERIFY(editor->width() >= editor->fontMetrics().horizontalAdvance(QString::number(old_bias + 100.0, 'f', 6)) + 8);
  QVERIFY(matrix->rect().contains(editor->geometry()));
  QTest::keyClick(editor, Qt::Key_Return);
  QTRY_COMPARE(w->simulation().snapshot()->controller.networks[n].walk[bias], old_bias + 100.0);

  const auto after = reset_and_step(*w, 1);
  // Eq. 6: the stance hip applies τ1 - τ2, so network 1's bias moves it by exactly the change.
  QVERIFY(std::abs(after->last_step.applied.hip[stance] - before->last_step.applied.hip[stance] -
                   100.0) < 1e-6);

  // The PD tuner shows the same controller: its set point moved by 100 / kp.
  const inputs::PdGains g = inputs::pd_gains(w->controller_model().controller(), n);
  QVERIFY(std::abs(w->pd_tuner()->spin_box(n, widgets::PdTuner::kSetPoint)->value() - g.set_point) <
          1e-3);
}

// A wheel notch on a cell turns its weight by 2 % of the row's largest weight, in the 2D
// walker's torque weights and in the 3D walker's desired-angle weights alike; Shift a tenth.
void MainWindowTest::a_wheel_notch_turns_a_weight_by_a_share_of_its_row() {
  widgets::ControllerModel model;
  widgets::ConnectionMatrix matrix(&model);
  for (const char* file : {"sil.json", "3d-sil.json"}) {
    model.reset(io::load_controller(asset(std::string("controllers/") + file)));
    matrix.resize(matrix.sizeHint());
    const control::Controller& c = model.controller();
    const int n = 0, i = c.bias_input();
    double row_max = 0.0;
    for (int k = 0; k < c.input_count; ++k)
      if (c.networks[n].mask[k]) row_max = std::max(row_max, std::abs(c.networks[n].walk[k]));
    const QPointF at = matrix.cell_rect(n, i).center();
    for (const Qt::KeyboardModifiers modifiers : {Qt::KeyboardModifiers(Qt::NoModifier), Qt::KeyboardModifiers(Qt::ShiftModifier)}) {
      const double before = model.controller().networks[n].walk[i];
      QWheelEvent wheel(at, matrix.mapToGlobal(at), QPoint(), QPoint(0, -120), Qt::NoButton, modifiers,
                        Qt::NoScrollPhase, false);
      QApplication::sendEvent(&matrix, &wheel);
      const double expected = (modifiers & Qt::ShiftModifier ? 0.002 : 0.02) * row_max;
      const double turned = before - model.controller().networks[n].walk[i];
      QVERIFY2(std::abs(turned - expected) < 1e-9 * row_max,
               qPrintable(QStringLiteral("%1: turned by %2, expected %3").arg(file).arg(turned).arg(expected)));
      row_max = 0.0;  // the bias may have been the row's largest
      for (int k = 0; k < c.input_count; ++k)
        if (c.networks[n].mask[k]) row_max = std::max(row_max, std::abs(c.networks[n].walk[k]));
    }
  }
}

void MainWindowTest::wheel_and_drag_change_weight_in_one_undo_step() {
  auto w = make_window();
  w->show();
  QVERIFY(QTest::qWaitForWindowExposed(w.get()));
  QTest::qWait(50);  // the split as the shown window lays it out (the cells move with it)
  auto* matrix = w->matrix();
  widgets::ControllerModel& model = w->controller_model();
  const int n = inputs::kStanceKneeNetwork, i = inputs::kBias;
  const double start = model.controller().networks[n].walk[i];
  const int steps_before = model.undo_stack()->count();
  const QPointF at = matrix->cell_rect(n, i).center();
  for (int k = 0; k < 3; ++k) {
    QWheelEvent wheel(at, matrix->mapToGlobal(at), QPoint(), QPoint(0, 120), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(matrix, &wheel);
  }
  const double turned = model.controller().networks[n].walk[i];
  QVERIFY(turned > start);
  QCOMPARE(model.undo_stack()->count(), steps_before + 1);
  // Over the headers above the cells the wheel is not the matrix's: it goes on to the panel
  // (its scroll area) and edits nothing.
  const QPointF header(matrix->cell_rect(0, 0).center().x(), matrix->cell_rect(0, 0).top() - 4);
  QWheelEvent off_cells(header, matrix->mapToGlobal(header), QPoint(), QPoint(0, 120), Qt::NoButton,
                        Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(matrix, &off_cells);
  QVERIFY(!off_cells.isAccepted());
  QCOMPARE(model.undo_stack()->count(), steps_before + 1);
  QTRY_COMPARE(w->simulation().snapshot()->controller.networks[n].walk[i], turned);

  // A drag upwards raises the weight further, again as one undo step, and toggles nothing.
  const QPoint p = matrix->cell_rect(n, i).center();  // where the cell is now
  QTest::mousePress(matrix, Qt::LeftButton, {}, p);
  for (int dy = 5; dy <= 40; dy += 5) {
    QMouseEvent move(QEvent::MouseMove, QPointF(p.x(), p.y() - dy),
                     matrix->mapToGlobal(QPointF(p.x(), p.y() - dy)), Qt::NoButton, Qt::LeftButton,
                     {});
    QApplication::sendEvent(matrix, &move);
  }
  QTest::mouseRelease(matrix, Qt::LeftButton, {}, QPoint(p.x(), p.y() - 40));
  QVERIFY(model.controller().networks[n].walk[i] > turned);
  QCOMPARE(model.undo_stack()->count(), steps_before + 2);
  QTest::qWait(QApplication::doubleClickInterval() + 50);
  QVERIFY(model.controller().networks[n].mask[i]);
  model.undo_stack()->undo();
  model.undo_stack()->undo();
  QCOMPARE(model.controller().networks[n].walk[i], start);
  QTRY_COMPARE(w->simulation().snapshot()->controller.networks[n].walk[i], start);
}

void MainWindowTest::pd_tuner_changes_matrix_and_simulation() {
  auto w = make_window();
  w->show();
  const int n = inputs::kStanceKneeNetwork;
  QDoubleSpinBox* kp = w->pd_tuner()->spin_box(n, widgets::PdTuner::kKp);
  const double old_kp = inputs::pd_gains(w->controller_model().controller(), n).kp;
  kp->setValue(old_kp + 150.0);
  const double new_kp = kp->value();  // as the spin box rounds it
  const control::Controller& c = w->controller_model().controller();
  const double expected = -new_kp / c.normalisation.scale[c.networks[n].local_angle];
  QVERIFY(std::abs(c.networks[n].walk[c.networks[n].local_angle] - expected) < 1e-9);
  QTRY_VERIFY(
      std::abs(w->simulation().snapshot()->controller.networks[n].walk[c.networks[n].local_angle] -
               expected) < 1e-9);
  // The new kp is the network's mutation scale g_n, as `controller from-pd` makes it (SPEC §6).
  QCOMPARE(c.mutation_scale[n], new_kp);
  // Undo brings the tuner back.
  w->controller_model().undo_stack()->undo();
  QVERIFY(std::abs(kp->value() - old_kp) < 0.05);
  // A kp of 0 holds no set point (greyed out, not typed), and the one it had comes back with
  // the next kp: typing 0 on the way to another gain loses nothing.
  QDoubleSpinBox* set = w->pd_tuner()->spin_box(n, widgets::PdTuner::kSetPoint);
  const double old_set = inputs::pd_gains(w->controller_model().controller(), n).set_point;
  kp->setValue(0.0);
  QVERIFY(!set->isEnabled());
  kp->setValue(old_kp);
  QVERIFY(set->isEnabled());
  QVERIFY(std::abs(inputs::pd_gains(w->controller_model().controller(), n).set_point - old_set) < 1e-9);
  QVERIFY(w->pd_tuner()->spin_box(n, widgets::PdTuner::kSetPoint)->styleSheet().isEmpty());
  // Session 17's sil.json (a fixed file: the shipped one may be replaced) has a swing knee kp
  // of 1 N m/rad and a set point beyond the knee's range: the set point is greyed and says why.
  QVERIFY(w->open_controller(QString::fromStdString(asset("runs/cmaes-sil72-work-flight-k3-s55/winner-400.json"))));
  QDoubleSpinBox* set_point = w->pd_tuner()->spin_box(inputs::kSwingKneeNetwork, widgets::PdTuner::kSetPoint);
  QVERIFY(!set_point->styleSheet().isEmpty());
  QVERIFY2(set_point->toolTip().startsWith(QStringLiteral("No set point")), qPrintable(set_point->toolTip()));
  QVERIFY(w->pd_tuner()->spin_box(inputs::kStanceAnkleNetwork, widgets::PdTuner::kSetPoint)->styleSheet().isEmpty());
}

// A wheel turned over a gain field that has not been clicked scrolls the panel and leaves the
// gain; in a clicked field one notch moves the gain by about a tenth of its size, and Ctrl+Z
// there undoes it through the window's history.
void MainWindowTest::stray_wheel_leaves_gains_and_undo_reaches_the_window() {
  auto w = make_window();
  w->show();
  QVERIFY(QTest::qWaitForWindowExposed(w.get()));
  w->activateWindow();
  const int n = inputs::kSwingKneeNetwork;
  QDoubleSpinBox* kp = w->pd_tuner()->spin_box(n, widgets::PdTuner::kKp);
  w->show_tab(w->pd_tuner());
  kp->setValue(3.1);
  const int steps = w->controller_model().undo_stack()->count();
  const auto notch = [kp] {
    const QPointF at(kp->width() / 2.0, kp->height() / 2.0);
    QWheelEvent wheel(at, kp->mapToGlobal(at), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(kp, &wheel);
  };
  QVERIFY(!kp->hasFocus());
  notch();
  QCOMPARE(kp->value(), 3.1);
  QCOMPARE(w->controller_model().undo_stack()->count(), steps);
  QCOMPARE(kp->focusPolicy(), Qt::StrongFocus);
  kp->setFocus();
  QTRY_VERIFY(kp->hasFocus());
  notch();
  QVERIFY2(kp->value() > 3.15 && kp->value() < 3.5, qPrintable(QString::number(kp->value())));
  QCOMPARE(w->controller_model().undo_stack()->count(), steps + 1);
  // The next notch of the same turn joins that undo step, as a wheel turn on a matrix cell does.
  const double one_notch = kp->value();
  notch();
  QVERIFY(kp->value() > one_notch);
  QCOMPARE(w->controller_model().undo_stack()->count(), steps + 1);
  QTest::keyClick(QApplication::focusWidget(), Qt::Key_Z, Qt::ControlModifier);
  QTRY_COMPARE(kp->value(), 3.1);
  QCOMPARE(w->controller_model().undo_stack()->index(), steps);
}

// Closing the window (File → Quit) with unsaved edits asks first: Cancel keeps the window and
// the edit, Discard closes it. Without edits it closes at once.
void MainWindowTest::closing_with_edits_asks_first() {
  const auto answer = answer_unsaved_edits;
  {
    auto w = make_window();
    w->show();
    QVERIFY(w->close());  // nothing edited: no question
  }
  auto w = make_window();
  w->show();
  QDoubleSpinBox* kp = w->pd_tuner()->spin_box(inputs::kStanceKneeNetwork, widgets::PdTuner::kKp);
  kp->setValue(kp->value() + 50.0);
  QVERIFY(w->windowTitle().contains(QStringLiteral("edited")));
  bool asked = false;
  answer(QMessageBox::Cancel, &asked);
  QVERIFY(!w->close());
  QVERIFY(asked);
  QVERIFY(w->isVisible());
  QVERIFY(!w->controller_model().undo_stack()->isClean());
  asked = false;
  answer(QMessageBox::Discard, &asked);
  QVERIFY(w->close());
  QVERIFY(asked);
  QVERIFY(!w->isVisible());
}

// Opening another walker over unsaved edits asks first: Cancel keeps the edits and the walker,
// Discard opens the file. A walker from the bundled assets is offered for saving in the home
// folder rather than over its shipped file; one saved elsewhere, at its own file.
void MainWindowTest::opening_over_edits_asks_and_shipped_files_are_kept() {
  auto w = make_window();
  w->show();
  const QString proposed = w->proposed_save_path();
  QVERIFY2(proposed.startsWith(QDir::homePath() + QLatin1Char('/')) && proposed.endsWith(QStringLiteral(".json")),
           qPrintable(proposed));
  QDoubleSpinBox* kp = w->pd_tuner()->spin_box(inputs::kStanceKneeNetwork, widgets::PdTuner::kKp);
  kp->setValue(kp->value() + 50.0);
  const control::Controller edited = w->controller_model().controller();
  const QString sil = QString::fromStdString(asset("controllers/sil.json"));
  bool asked = false;
  answer_unsaved_edits(QMessageBox::Cancel, &asked);
  QVERIFY(!w->open_controller_asking(sil));
  QVERIFY(asked);
  QVERIFY(!w->controller_model().undo_stack()->isClean());
  QCOMPARE(w->controller_model().controller().topology, edited.topology);
  asked = false;
  answer_unsaved_edits(QMessageBox::Discard, &asked);
  QVERIFY(w->open_controller_asking(sil));
  QVERIFY(asked);
  QCOMPARE(w->controller_model().controller().topology, control::Topology::kSIL);
  QVERIFY(w->controller_model().undo_stack()->isClean());
  // Nothing edited now: no question.
  asked = false;
  QTimer* unused = answer_unsaved_edits(QMessageBox::Cancel, &asked);
  QVERIFY(w->open_controller_asking(QString::fromStdString(test_walker_path())));
  QVERIFY(!asked);
  delete unused;
  QTemporaryDir dir;
  const QString mine = dir.filePath(QStringLiteral("mine.json"));
  QVERIFY(w->save_controller(mine));
  QCOMPARE(w->proposed_save_path(), mine);
  // Another file opened, then the opening undone: the walker back is mine.json's, and so is
  // the file a save proposes, not the one opened since.
  const QString other = dir.filePath(QStringLiteral("other.json"));
  QVERIFY(QFile::copy(mine, other));
  QVERIFY(w->open_controller_asking(other));
  QCOMPARE(w->proposed_save_path(), other);
  w->controller_model().undo_stack()->undo();
  QCOMPARE(w->proposed_save_path(), mine);
  // That walker is mine.json's as saved: nothing unsaved, and another Open asks nothing.
  QVERIFY2(!w->windowTitle().contains(QStringLiteral("edited")), qPrintable(w->windowTitle()));
  asked = false;
  unused = answer_unsaved_edits(QMessageBox::Cancel, &asked);
  QVERIFY(w->open_controller_asking(other));
  QVERIFY(!asked);
  delete unused;
  w->controller_model().undo_stack()->undo();
  // Saved over since, a file no longer holds the walker that came from it: an edit saved to
  // mine.json, then undone, leaves an edit unsaved.
  QVERIFY(w->controller_model().set_link(inputs::kStanceAnkleNetwork, inputs::kInterLegAngle,
                                         !w->controller_model().controller().networks[inputs::kStanceAnkleNetwork].mask[inputs::kInterLegAngle]));
  QVERIFY(w->save_controller(mine));
  w->controller_model().undo_stack()->undo();
  QVERIFY2(w->windowTitle().contains(QStringLiteral("edited")), qPrintable(w->windowTitle()));
  w->controller_model().undo_stack()->redo();
  QVERIFY2(!w->windowTitle().contains(QStringLiteral("edited")), qPrintable(w->windowTitle()));
  // An LPD walker with a link added is saved as the SIL it is, and the save says what budget
  // that gives it off the desktop.
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/lpd.json"))));
  QVERIFY(w->controller_model().set_link(inputs::kStanceAnkleNetwork, inputs::kInterLegAngle, true));
  QVERIFY(w->save_controller(dir.filePath(QStringLiteral("lpd-plus.json"))));
  // A warning that stays until dismissed (in the status bar it went after a few seconds).
  const QString said = w->message_bar()->text();
  QVERIFY2(w->message_bar()->isVisible() && w->message_bar()->kind() == widgets::MessageBar::Kind::kWarning &&
               said.contains(QStringLiteral("as SIL")) && said.contains(QStringLiteral("1000 N m s")) &&
               said.contains(QStringLiteral("3000")),
           qPrintable(said));
  // Ctrl+S saves a user's file where it is, without asking: the edit is in it and the window
  // clean again.
  const double before = w->controller_model().controller().networks[0].walk[0];
  w->controller_model().set_weight(0, 0, before + 1.5);
  QVERIFY(w->windowTitle().contains(QStringLiteral("edited")));
  QAction* save_here = w->findChild<QAction*>(QStringLiteral("save"));
  QVERIFY(save_here);
  QCOMPARE(save_here->shortcut(), QKeySequence(QKeySequence::Save));
  save_here->trigger();
  QVERIFY2(!w->windowTitle().contains(QStringLiteral("edited")), qPrintable(w->windowTitle()));
  QCOMPARE(io::load_controller(dir.filePath(QStringLiteral("lpd-plus.json")).toStdString()).networks[0].walk[0], before + 1.5);
  // Opened again, the file says what was done to it, and the walker's label in the status bar
  // holds the whole of its provenance on pointing.
  QVERIFY(w->open_controller(dir.filePath(QStringLiteral("lpd-plus.json"))));
  const QString opened = w->statusBar()->currentMessage();
  // The newest change first; the earlier ones (the link added) in the label's tooltip.
  QVERIFY2(opened.contains(QStringLiteral("lpd-plus.json: 1 weight changed (upper_body.body_angle)")), qPrintable(opened));
  QLabel* walker = nullptr;
  for (QLabel* label : w->statusBar()->findChildren<QLabel*>())
    if (label->text().contains(QStringLiteral(" links"))) walker = label;
  QVERIFY(walker);
  QVERIFY2(walker->toolTip().contains(QStringLiteral("stance_ankle.inter_leg_angle")) &&
               walker->toolTip().contains(QStringLiteral("made by: walklab desktop")),
           qPrintable(walker->toolTip()));
}

// A trial that has ended and waits (no restart when a trial ends) turns Run/Pause into Restart,
// which stands the walker up again; then it is Pause again.
void MainWindowTest::ended_trial_offers_a_restart() {
  gui::MainWindow w(model_params(), default_controller(), short_budget_options(/*auto_restart=*/false));
  w.show();
  QToolButton* run = w.playback()->run_button();
  QTRY_VERIFY_WITH_TIMEOUT(w.simulation().snapshot()->result.end != trial::TrialEnd::kRunning, 20000);
  w.refresh();
  QCOMPARE(run->text(), QStringLiteral("Restart"));
  // Told from Reset beside it without its word (the compact bar), and its tooltip says so.
  QVERIFY(run->icon().pixmap(16).toImage() != w.playback()->reset_button()->icon().pixmap(16).toImage());
  QVERIFY2(run->toolTip().contains(QStringLiteral("ended")), qPrintable(run->toolTip()));
  // The status bar says it has ended, not that it runs at the speed it ran at.
  const auto speed_said = [&w] {
    QString said;
    for (const QLabel* label : w.statusBar()->findChildren<QLabel*>())
      if (label->text().contains(QStringLiteral("×")) || label->text().contains(QStringLiteral("max"))) said += label->text();
    return said;
  };
  QVERIFY2(speed_said().contains(QStringLiteral("the trial has ended")) && !speed_said().contains(QStringLiteral("running")),
           qPrintable(speed_said()));
  // An ended trial has no next step: Step is off, and its key says what to do instead.
  QVERIFY(!w.playback()->step_button()->isEnabled());
  const double waiting_at = w.simulation().snapshot()->result.time;
  auto* step_key = w.findChild<QAction*>(QStringLiteral("step"));
  QVERIFY(step_key);
  step_key->trigger();
  QVERIFY2(w.statusBar()->currentMessage().contains(QStringLiteral("Restart")), qPrintable(w.statusBar()->currentMessage()));
  QCOMPARE(w.simulation().snapshot()->result.time, waiting_at);
  // Space (Simulation → Run / pause) restarts it as the button does, rather than pausing it.
  auto* space = w.findChild<QAction*>(QStringLiteral("run_pause"));
  QVERIFY(space);
  QCOMPARE(space->shortcut(), QKeySequence(Qt::Key_Space));
  double ended_at = w.simulation().snapshot()->result.time;
  space->trigger();
  QTRY_VERIFY(w.simulation().snapshot()->result.end == trial::TrialEnd::kRunning &&
              w.simulation().snapshot()->result.time < ended_at);
  QVERIFY(!w.simulation().snapshot()->paused);
  w.refresh();
  QCOMPARE(run->text(), QStringLiteral("Pause"));
  QVERIFY(w.playback()->step_button()->isEnabled());
  // It ends again; the button restarts it too.
  QTRY_VERIFY_WITH_TIMEOUT(w.simulation().snapshot()->result.end != trial::TrialEnd::kRunning, 20000);
  w.refresh();
  QCOMPARE(run->text(), QStringLiteral("Restart"));
  ended_at = w.simulation().snapshot()->result.time;
  run->click();
  QTRY_VERIFY(w.simulation().snapshot()->result.end == trial::TrialEnd::kRunning &&
              w.simulation().snapshot()->result.time < ended_at);
  w.refresh();
  QCOMPARE(run->text(), QStringLiteral("Pause"));
}

// The bar shows the terrain walked: the seed's arrows, a click on the roughness slider's track
// and a typed seed on Enter each make the new terrain; a seed half typed makes none.
void MainWindowTest::terrain_controls_make_the_terrain_they_show() {
  auto w = make_window();
  w->show();
  widgets::PlaybackBar* bar = w->playback();
  QTRY_VERIFY(w->simulation().snapshot()->terrain_seed == bar->seed());
  const std::uint64_t seed = bar->seed();
  const double roughness = w->simulation().snapshot()->roughness;
  bar->seed_box()->stepBy(1);  // the up arrow
  QTRY_COMPARE(w->simulation().snapshot()->terrain_seed, seed + 1);
  bar->roughness_slider()->triggerAction(QAbstractSlider::SliderPageStepSub);  // a click left of the handle
  QTRY_VERIFY(w->simulation().snapshot()->roughness < roughness - 1e-9);
  QCOMPARE(w->simulation().snapshot()->roughness, bar->roughness());
  QCOMPARE(w->simulation().snapshot()->terrain_seed, seed + 1);
  // Typed: nothing until Enter.
  bar->seed_box()->setFocus();
  bar->seed_box()->selectAll();
  QTest::keyClicks(bar->seed_box(), QStringLiteral("17"));
  QTest::qWait(100);
  QCOMPARE(w->simulation().snapshot()->terrain_seed, seed + 1);
  QTest::keyClick(bar->seed_box(), Qt::Key_Return);
  QTRY_COMPARE(w->simulation().snapshot()->terrain_seed, std::uint64_t{17});
  // A seed typed and then New terrain clicked (the button takes no focus): the typed seed.
  bar->seed_box()->selectAll();
  QTest::keyClicks(bar->seed_box(), QStringLiteral("23"));
  QTest::mouseClick(bar->new_terrain_button(), Qt::LeftButton);
  QTRY_COMPARE(w->simulation().snapshot()->terrain_seed, std::uint64_t{23});
  // A snapshot from before a new roughness does not move the slider back.
  const int tick = bar->roughness_slider()->value();
  bar->roughness_slider()->triggerAction(QAbstractSlider::SliderSingleStepAdd);
  bar->show_state(false, 23, roughness, false);  // the old terrain's roughness, late
  QCOMPARE(bar->roughness_slider()->value(), tick + 1);
  QTRY_VERIFY(std::abs(w->simulation().snapshot()->roughness - bar->roughness()) < 1e-12);
  // After the seed's arrows (the field keeps the focus, its seed selected) Space runs or pauses
  // as everywhere in the window: it had typed over the seed, blanking it, and the walker walked on.
  w->activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(w.get()));
  bar->seed_box()->setFocus();
  bar->seed_box()->stepBy(1);
  QTRY_COMPARE(w->simulation().snapshot()->terrain_seed, std::uint64_t{24});
  QVERIFY(bar->seed_box()->hasFocus());
  // (The bar shown as running above, by the late snapshot, shows the trial as it is again.)
  QTRY_VERIFY((w->refresh(), bar->run_button()->text() == QStringLiteral("Run")));
  QVERIFY(w->simulation().snapshot()->paused);
  QTest::keyClick(bar->seed_box(), Qt::Key_Space);
  QTRY_VERIFY(!w->simulation().snapshot()->paused);
  QTRY_VERIFY((w->refresh(), bar->run_button()->text() == QStringLiteral("Pause")));
  QTest::keyClick(bar->seed_box(), Qt::Key_Space);
  QTRY_VERIFY(w->simulation().snapshot()->paused);
  QCOMPARE(bar->seed_box()->text(), QStringLiteral("24"));
  QCOMPARE(bar->seed(), std::uint64_t{24});
}

// The matrix shows the walking weights, or, chosen above it, the initiation weights the walker
// starts from (eq. 3); a wheel notch then turns an initiation weight and leaves the walking one.
void MainWindowTest::matrix_shows_and_edits_the_initiation_weights() {
  auto w = make_window();
  w->show();
  QVERIFY(w->open_controller(QString::fromStdString(asset("runs/cmaes-sil72-work-flight-k3-s55/winner-400.json"))));
  auto* init = w->findChild<QRadioButton*>(QStringLiteral("weights_init"));
  auto* t_init = w->findChild<QDoubleSpinBox*>(QStringLiteral("t_init"));
  QVERIFY(init && t_init);
  const control::Controller before = w->controller_model().controller();
  QVERIFY(before.t_init > 0.0);
  QCOMPARE(t_init->text(), QStringLiteral("t_init %1 s").arg(before.t_init, 0, 'f', 2));
  // t_init itself is edited there, one undo step, and reaches the simulation.
  t_init->setValue(0.5);
  QCOMPARE(w->controller_model().controller().t_init, 0.5);
  QTRY_COMPARE(w->simulation().snapshot()->controller.t_init, 0.5);
  // A second typed value is a step of its own, however soon it follows.
  t_init->setValue(0.6);
  w->controller_model().undo_stack()->undo();
  QCOMPARE(w->controller_model().controller().t_init, 0.5);
  w->controller_model().undo_stack()->undo();
  QCOMPARE(w->controller_model().controller().t_init, before.t_init);
  QCOMPARE(t_init->value(), std::round(before.t_init * 100) / 100);
  widgets::ConnectionMatrix* matrix = w->matrix();
  const int n = inputs::kStanceAnkleNetwork, i = inputs::kBias;
  QVERIFY(before.networks[n].init[i] != before.networks[n].walk[i]);
  QCOMPARE(matrix->shown_weight(n, i), before.networks[n].walk[i]);
  init->click();
  QVERIFY(matrix->showing_initiation());
  QVERIFY(w->network_diagram()->showing_initiation());  // the diagram draws what the matrix shows
  QVERIFY2(w->network_diagram()->scale_text().startsWith(QStringLiteral("initiation weights")),
           qPrintable(w->network_diagram()->scale_text()));
  QCOMPARE(matrix->shown_weight(n, i), before.networks[n].init[i]);
  const QPointF at = matrix->cell_rect(n, i).center();
  QWheelEvent wheel(at, matrix->mapToGlobal(at), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                    Qt::NoScrollPhase, false);
  QApplication::sendEvent(matrix, &wheel);
  const control::Controller after = w->controller_model().controller();
  QVERIFY(after.networks[n].init[i] > before.networks[n].init[i]);
  QCOMPARE(after.networks[n].walk[i], before.networks[n].walk[i]);
  QTRY_COMPARE(w->simulation().snapshot()->controller.networks[n].init[i], after.networks[n].init[i]);
  // The PD tuner follows: it shows the initiation weights' PD controller, and a set point typed
  // there moves the initiation bias and leaves the walking weights as they were.
  widgets::PdTuner* tuner = w->pd_tuner();
  QVERIFY(tuner->showing_initiation());
  QDoubleSpinBox* set_point = tuner->spin_box(n, widgets::PdTuner::kSetPoint);
  const inputs::PdGains init_gains = inputs::pd_gains(after, n, false);
  QVERIFY(std::abs(inputs::pd_gains(after, n, true).set_point - init_gains.set_point) > 0.01);
  QVERIFY(std::abs(set_point->value() - init_gains.set_point) < 0.001);
  set_point->setValue(init_gains.set_point + 0.05);
  const control::Controller tuned = w->controller_model().controller();
  QVERIFY(std::abs(inputs::pd_gains(tuned, n, false).set_point - set_point->value()) < 1e-9);
  QVERIFY(tuned.networks[n].walk == after.networks[n].walk);
  QVERIFY(tuned.networks[n].init[i] != after.networks[n].init[i]);
  QVERIFY(w->controller_model().undo_stack()->undoText().startsWith(QStringLiteral("initiation PD gains")));
  // Back on the walking weights, it shows theirs again.
  w->findChild<QRadioButton*>(QStringLiteral("weights_walk"))->click();
  QVERIFY(!tuner->showing_initiation());
  QVERIFY(std::abs(set_point->value() - inputs::pd_gains(tuned, n, true).set_point) < 0.001);
}

// File → Compare links with…: a pruned walker held against the FIL walker it came from marks, in
// the matrix and the diagram, exactly the links it has pruned, and counts them over the matrix;
// a prune by hand shows at once; a walker of other networks is refused with the reason.
void MainWindowTest::comparison_marks_the_links_only_one_walker_keeps() {
  auto w = make_window();
  w->show();
  // Session 17's 72-link SIL (a fixed file) against the FIL it was pruned from.
  QVERIFY(w->open_controller(QString::fromStdString(asset("runs/cmaes-sil72-work-flight-k3-s55/winner-400.json"))));
  const QString fil = QString::fromStdString(asset("controllers/fil-work-flight.json"));
  QVERIFY(w->comparison_text().isEmpty());
  QVERIFY(w->compare_with(fil));
  const control::Controller sil = w->controller_model().controller();
  const control::Controller other = io::load_controller(fil.toStdString());
  int pruned = 0, kept = 0;
  for (int n = 0; n < sil.network_count; ++n)
    for (int i = 0; i < sil.input_count; ++i) {
      if (!sil.prunable(n, i)) continue;
      (sil.networks[n].mask[i] ? kept : pruned) += 1;
      QCOMPARE(w->matrix()->differs_from_comparison(n, i), !sil.networks[n].mask[i]);
    }
  QVERIFY(pruned > 0 && kept > 0);
  QCOMPARE(w->comparison_text(),
           QStringLiteral("Against fil-work-flight.json: %1 of its links pruned here, 0 kept here only, %2 in both "
                          "(◥ in the matrix, dashed in the diagram)")
               .arg(pruned)
               .arg(kept));
  auto* label = w->findChild<QLabel*>(QStringLiteral("comparison"));
  QVERIFY(label && label->isVisible());
  QVERIFY(w->network_diagram()->scale_text().contains(QStringLiteral("dashed: kept by fil-work-flight.json only")));
  // A pruned cell's tooltip gives the other walker's weight.
  int n = -1, i = -1;
  for (int a = 0; a < sil.network_count && n < 0; ++a)
    for (int b = 0; b < sil.input_count; ++b)
      if (sil.prunable(a, b) && !sil.networks[a].mask[b]) {
        n = a, i = b;
        break;
      }
  const QString tip = w->matrix()->tooltip_text(n, i);
  QVERIFY2(tip.contains(QStringLiteral("kept there, pruned here")) &&
               tip.contains(QString::number(other.networks[n].walk[i], 'g', 6)),
           qPrintable(tip));
  // Restored, a link whose weight went with its pruning takes the other walker's weights (it
  // came back at 0, doing nothing); undone, it is pruned at 0 again.
  QCOMPARE(sil.networks[n].walk[i], 0.0);
  QVERIFY(other.networks[n].walk[i] != 0.0);
  QVERIFY(w->controller_model().set_link(n, i, true));
  QCOMPARE(w->controller_model().controller().networks[n].walk[i], other.networks[n].walk[i]);
  QCOMPARE(w->controller_model().controller().networks[n].init[i], other.networks[n].init[i]);
  QVERIFY2(w->controller_model().undo_stack()->undoText().contains(QStringLiteral("with fil-work-flight.json's weight")),
           qPrintable(w->controller_model().undo_stack()->undoText()));
  w->controller_model().undo_stack()->undo();
  QVERIFY(!w->controller_model().controller().networks[n].mask[i]);
  QCOMPARE(w->controller_model().controller().networks[n].walk[i], 0.0);
  // A link pruned by hand is one more.
  int kn = -1, ki = -1;
  for (int a = 0; a < sil.network_count && kn < 0; ++a)
    for (int b = 0; b < sil.input_count; ++b)
      if (sil.prunable(a, b) && sil.networks[a].mask[b]) {
        kn = a, ki = b;
        break;
      }
  QVERIFY(w->controller_model().set_link(kn, ki, false));
  QVERIFY(w->matrix()->differs_from_comparison(kn, ki));
  QVERIFY(label->text().contains(QStringLiteral("%1 of its links pruned here").arg(pruned + 1)));
  // A 3D walker's file does not compare, and the comparison stays as it was.
  QVERIFY(!w->compare_with(QString::fromStdString(asset("controllers/3d-sil.json"))));
  QVERIFY2(w->message_bar()->text().contains(QStringLiteral("one is a 2d walker, the other a 3d walker")),
           qPrintable(w->message_bar()->text()));
  QVERIFY(w->controller_model().comparison());
  // A compare that works takes the refusal away (it stayed up until dismissed).
  QVERIFY(w->compare_with(fil));
  QVERIFY2(w->message_bar()->text().isEmpty(), qPrintable(w->message_bar()->text()));
  QVERIFY(!w->compare_with(QString::fromStdString(asset("controllers/3d-sil.json"))));
  QVERIFY(!w->message_bar()->text().isEmpty());
  // Stopping clears every mark, and the refusal.
  w->stop_comparing();
  QVERIFY(w->message_bar()->text().isEmpty());
  QVERIFY(w->comparison_text().isEmpty());
  // Another error stays when a compare works: only what refused it is undone.
  QVERIFY(!w->ghost_from_file(QString::fromStdString(asset("controllers/3d-sil.json"))));
  const QString ghost_refused = w->message_bar()->text();
  QVERIFY2(ghost_refused.contains(QStringLiteral("a ghost walks")), qPrintable(ghost_refused));
  QVERIFY(w->compare_with(fil));
  QCOMPARE(w->message_bar()->text(), ghost_refused);
  w->stop_comparing();
  QCOMPARE(w->message_bar()->text(), ghost_refused);
  // A ghost that walks takes the ghost's refusal away.
  QVERIFY(w->ghost_from_file(fil));
  QVERIFY2(w->message_bar()->text().isEmpty(), qPrintable(w->message_bar()->text()));
  QVERIFY(!label->isVisible());
  QVERIFY(!w->matrix()->differs_from_comparison(n, i));
  QVERIFY(!w->network_diagram()->scale_text().contains(QStringLiteral("dashed")));
  // Opening the file compared with ends the comparison (the walker was compared with itself,
  // "0 ... 0 ... 78 in both"); opening another keeps it.
  QVERIFY(w->compare_with(fil));
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/sil.json"))));
  QVERIFY(w->controller_model().comparison());
  QVERIFY(w->open_controller(fil));
  QVERIFY(!w->controller_model().comparison());
  QVERIFY(w->comparison_text().isEmpty());
  QVERIFY2(w->statusBar()->currentMessage().contains(QStringLiteral("(the comparison with it ended)")),
           qPrintable(w->statusBar()->currentMessage()));
  // Suspended by a 3D walker in between, it ends all the same.
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/sil.json"))));
  QVERIFY(w->compare_with(fil));
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/3d-sil.json"))));
  QVERIFY(!w->controller_model().comparison());
  QVERIFY(!w->controller_model().comparison_name().isEmpty());
  QVERIFY(w->open_controller(fil));
  QVERIFY(w->controller_model().comparison_name().isEmpty());
}

// Simulation → Ghost: a file's walker walks beside the live one from a new trial and is drawn
// behind it (the view's image changes), the status bar says where it is, scrubbing the history
// shows it where it was, a 3D file is refused, and No ghost takes it away.
void MainWindowTest::ghost_walks_beside_the_walker() {
  auto w = make_window();
  w->show();
  QVERIFY(QTest::qWaitForWindowExposed(w.get()));
  reset_and_step(*w, 2500);
  w->refresh();
  QVERIFY(!w->scene_view()->ghost());
  const QImage alone = w->scene_view()->grab().toImage();
  QVERIFY(w->ghost_from_file(QString::fromStdString(asset("controllers/fil-cmaes.json"))));
  apply(*w, gui::cmd::Step{2500});  // the same 0.5 s of the new trial, the ghost beside it
  w->refresh();
  const auto s = w->simulation().snapshot();
  QCOMPARE(s->state.time, 0.5);
  QVERIFY(w->scene_view()->ghost().has_value());
  QCOMPARE(w->scene_view()->ghost()->controller_name, std::string("fil-cmaes.json"));
  QVERIFY(s->ghost_result && s->ghost_result->time == s->state.time);
  // Another walker from the same start: by 0.5 s the two stand apart, and the ghost shows.
  QVERIFY((s->ghost->legs[0].knee - s->scene.legs[0].knee).norm() > 0.01);
  QVERIFY2(differing_pixels(alone, w->scene_view()->grab().toImage()) > 100, "the ghost is not drawn");
  QVERIFY2(w->ghost_text().startsWith(QStringLiteral("ghost fil-cmaes.json: ")), qPrintable(w->ghost_text()));
  // Scrubbing back shows the ghost where it was then.
  apply(*w, gui::cmd::Seek{10});
  w->refresh();
  const auto back = w->simulation().snapshot();
  QVERIFY(back->ghost.has_value());
  QCOMPARE(back->ghost_result->time, back->state.time);
  QVERIFY(back->ghost->hip.x() < s->ghost->hip.x() || back->ghost->legs[0].knee != s->ghost->legs[0].knee);
  apply(*w, gui::cmd::Live{});
  // A 3D walker cannot be the ghost; the ghost there stays.
  QVERIFY(!w->ghost_from_file(QString::fromStdString(asset("controllers/3d-sil.json"))));
  QVERIFY2(w->message_bar()->text().contains(QStringLiteral("a ghost walks the 2D walker's terrain")),
           qPrintable(w->message_bar()->text()));
  w->clear_ghost();
  apply(*w, gui::cmd::Step{1});
  w->refresh();
  QVERIFY(!w->scene_view()->ghost());
  QVERIFY(w->ghost_text().isEmpty());
}

// The push panel's Find the largest push: the button stops the search while it runs, and the
// result is analysis::push_recovery's for the walker, the fields' push and the live terrains.
void MainWindowTest::find_the_largest_push_reports_the_search() {
  auto w = make_window();
  w->show();
  auto* panel = w->push_panel();
  widgets::PushSpec spec;
  spec.force_x = -300.0;  // backward, 0.1 s, 0.05 s after the touchdown
  spec.duration = 0.1;
  spec.delay = 0.05;
  panel->set_spec(spec);
  panel->largest_terrains()->setValue(2);
  QTest::mouseClick(panel->find_largest_button(), Qt::LeftButton);
  QCOMPARE(panel->find_largest_button()->text(), QStringLiteral("Stop"));
  QTRY_VERIFY_WITH_TIMEOUT(panel->largest_label()->text().startsWith(QStringLiteral("median")), 120000);
  QCOMPARE(panel->find_largest_button()->text(), QStringLiteral("Find the largest push"));
  analysis::PushRecoverySpec expected;
  expected.trials = 2;
  expected.seed = w->simulation().snapshot()->terrain_seed;
  expected.roughness = w->simulation().snapshot()->roughness;
  const control::Controller walker = w->controller_model().controller();
  expected.config = trial::config_with_rules(w->trial_rules(), walker.topology);
  expected.config.torque_budget = std::numeric_limits<double>::infinity();
  expected.direction = std::atan2(0.0, -300.0);
  expected.duration = 0.1;
  expected.delay = 0.05;
  const analysis::PushRecoveryResult r = analysis::push_recovery(w->simulation().params(), walker, expected);
  QVERIFY(r.measured() > 0);
  QVERIFY2(panel->largest_label()->text().startsWith(
               QStringLiteral("median %1 N (").arg(r.force_quartiles[1], 0, 'f', 0)),
           qPrintable(panel->largest_label()->text()));
  // Its second line says what was asked: the push, the terrains and the rules.
  const QString asked = panel->largest_label()->text().section(QLatin1Char('\n'), 1);
  QVERIFY2(asked.startsWith(QStringLiteral("backward pushes on ") + QString::fromStdString(analysis::describe(expected))),
           qPrintable(asked));
  QVERIFY2(asked.endsWith(QString::fromStdString(trial::describe_rules(expected.config, walker.topology))),
           qPrintable(asked));
  // Stop ends a long search between terrains and says so.
  panel->largest_terrains()->setValue(200);
  QTest::mouseClick(panel->find_largest_button(), Qt::LeftButton);
  QTest::mouseClick(panel->find_largest_button(), Qt::LeftButton);  // now "Stop"
  QTRY_VERIFY_WITH_TIMEOUT(panel->largest_label()->text().startsWith(QStringLiteral("stopped after")), 60000);
  QCOMPARE(panel->find_largest_button()->text(), QStringLiteral("Find the largest push"));
  // A search of a walker that goes (to the 3D walker) is dropped, and says so; the button is
  // free for the next.
  QTest::mouseClick(panel->find_largest_button(), Qt::LeftButton);
  QCOMPARE(panel->find_largest_button()->text(), QStringLiteral("Stop"));
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/3d-sil.json"))));
  QCOMPARE(panel->find_largest_button()->text(), QStringLiteral("Find the largest push"));
  QCOMPARE(panel->largest_label()->text(), QStringLiteral("search dropped: the walker changed"));
  QTest::mouseClick(panel->find_largest_button(), Qt::LeftButton);
  QCOMPARE(panel->find_largest_button()->text(), QStringLiteral("Stop"));
  QTest::mouseClick(panel->find_largest_button(), Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(panel->largest_label()->text().startsWith(QStringLiteral("stopped after")), 120000);
  QVERIFY(w->open_controller(QString::fromStdString(test_walker_path())));
  QVERIFY(panel->largest_label()->text().isEmpty());  // the 3D walker's answer went with it
  // A delay past the step after the touchdown is refused with the reason.
  spec.every_trial = false;
  spec.trigger_leg = 0;
  spec.delay = 1.5;
  panel->set_spec(spec);
  QTest::mouseClick(panel->find_largest_button(), Qt::LeftButton);
  QVERIFY2(panel->largest_label()->text().contains(QStringLiteral("a delay of at most 1 s")),
           qPrintable(panel->largest_label()->text()));
  // With the field showing a trial time of every trial, the search takes the delay kept for
  // after a touchdown, not the 12 s shown (it was refused as "a delay of 12 s").
  spec.delay = 0.1;
  panel->set_spec(spec);
  spec.every_trial = true;
  spec.trigger_leg = -1;
  spec.delay = 12.0;
  panel->set_spec(spec);
  QTest::mouseClick(panel->find_largest_button(), Qt::LeftButton);
  QCOMPARE(panel->find_largest_button()->text(), QStringLiteral("Stop"));
  QVERIFY2(!panel->largest_label()->text().contains(QStringLiteral("a delay of")), qPrintable(panel->largest_label()->text()));
  QTest::mouseClick(panel->find_largest_button(), Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(panel->largest_label()->text().startsWith(QStringLiteral("stopped after")), 120000);
}

// Narrower than its names and values need (a 1024 px screen's side panel), the matrix goes
// compact rather than hiding columns: every cell inside the widget and right of the row headers,
// the rows named by their joint's symbol (the name on hover), the key whole under the cells;
// wider again, the names come back. 2D (16 inputs) and 3D (26).
void MainWindowTest::a_narrow_matrix_goes_compact_and_shows_every_column() {
  widgets::ControllerModel model;
  widgets::ConnectionMatrix matrix(&model);
  matrix.show();
  for (const char* name : {"sil.json", "3d-sil.json"}) {
    model.reset(io::load_controller(asset(std::string("controllers/") + name)));
    const control::Controller& c = model.controller();
    QVERIFY2(matrix.minimumSizeHint().width() < matrix.readable_size().width() - 100, name);
    matrix.resize(matrix.minimumSizeHint());
    QVERIFY2(matrix.compact(), name);
    QFont bold = matrix.font();
    bold.setBold(true);
    const QFontMetrics fm(bold);
    for (int n = 0; n < c.network_count; ++n) {
      const QString label = matrix.row_label(n);
      // What the network sets: in 2D its torque, τ with its own angle's subscript ("3 τk,st"
      // under a "φk,st" column); in 3D its angle's desired value, starred ("7 φad*"; it read τ).
      const QString own = widgets::input_symbol(c.input_names[c.networks[n].local_angle]);
      QCOMPARE(label, c.model == "3d" ? QStringLiteral("%1 %2*").arg(n + 1).arg(own)
                                      : QStringLiteral("%1 τ%2").arg(n + 1).arg(own.mid(1)));
      QVERIFY2(4 + fm.horizontalAdvance(label) <= matrix.cell_rect(n, 0).left() - 6, qPrintable(label));
      for (int i = 0; i < c.input_count; ++i)
        QVERIFY2(matrix.rect().contains(matrix.cell_rect(n, i)),
                 qPrintable(QStringLiteral("%1: cell (%2, %3) at %4 in a %5 px matrix").arg(name).arg(n).arg(i)
                                .arg(matrix.cell_rect(n, i).right()).arg(matrix.width())));
    }
    // The compact key, wrapped at this width, fits between the last row and the bottom.
    QFont small = matrix.font();
    small.setPointSizeF(std::max(6.5, matrix.font().pointSizeF() * 0.85));
    const int last = matrix.cell_rect(c.network_count - 1, 0).bottom();
    const QString key = QStringLiteral("red +, blue −, shaded by row · ◤ local/bias · ⬚ pruned · ◢ edited\n"
                                       "hover: weight · click: prune · wheel, drag: turn · double click: type");
    const int key_height = QFontMetrics(small).boundingRect(QRect(0, 0, matrix.width() - 8, 1000), Qt::TextWordWrap, key).height();
    QVERIFY2(last + 4 + key_height <= matrix.height(),
             qPrintable(QStringLiteral("%1: the key needs %2 px under row %3's bottom at %4, the matrix is %5 px tall")
                            .arg(name).arg(key_height).arg(c.network_count).arg(last).arg(matrix.height())));
    // A row header's tooltip names the network.
    const QPoint header(matrix.cell_rect(2, 0).left() / 2, matrix.cell_rect(2, 0).center().y());
    QHelpEvent help(QEvent::ToolTip, header, matrix.mapToGlobal(header));
    QApplication::sendEvent(&matrix, &help);
    QTRY_VERIFY(QToolTip::isVisible());
    QVERIFY2(QToolTip::text().contains(QStringLiteral("stance&nbsp;knee")), qPrintable(QToolTip::text()));  // on one line
    QToolTip::hideText();
    matrix.resize(matrix.readable_size());
    QVERIFY2(!matrix.compact(), name);
    QCOMPARE(matrix.row_label(2), QStringLiteral("3 stance knee"));
  }
}

// The matrix's least height never grows with its width, at any font: where it grew (the long
// key a line taller than the compact one where the matrix turns readable), a scroll bar that
// took the width back made it shorter again, for ever, and a plain scroll area recursed to a
// crash at 10 and 11 pt.
void MainWindowTest::the_matrix_least_height_never_grows_with_its_width() {
  widgets::ControllerModel model;
  widgets::ConnectionMatrix matrix(&model);
  for (const char* name : {"sil.json", "3d-sil.json"})
    for (const double points : {8.0, 9.0, 10.0, 11.0, 12.0, 14.0}) {
      model.reset(io::load_controller(asset(std::string("controllers/") + name)));
      QFont f = matrix.font();
      f.setPointSizeF(points);
      matrix.setFont(f);
      int before = std::numeric_limits<int>::max();
      const int from = matrix.minimumSizeHint().width(), to = matrix.readable_size().width() + 200;
      for (int width = from; width <= to; width += 3) {
        matrix.resize(width, 300);
        const int least = matrix.minimumSizeHint().height();
        QVERIFY2(least <= before, qPrintable(QStringLiteral("%1 at %2 pt: %3 px tall at %4 px wide, %5 just narrower")
                                                 .arg(name).arg(points).arg(least).arg(width).arg(before)));
        before = least;
      }
    }
}

// Where the panel scrolls, a wheel turned over the matrix scrolls it until the matrix has been
// clicked (it edited the weight under the pointer); over a pruned link the wheel and a drag
// never turn the weight, which is not applied. A column header says its input in words.
void MainWindowTest::the_wheel_scrolls_a_scrolling_panel_and_leaves_pruned_links() {
  widgets::ControllerModel model;
  model.reset(io::load_controller(asset("controllers/sil.json")));
  QScrollArea area;
  auto* matrix = new widgets::ConnectionMatrix(&model);
  area.setWidget(matrix);
  area.setWidgetResizable(true);
  area.resize(matrix->readable_size().width() + 40, matrix->minimumSizeHint().height() / 2);
  area.show();
  QVERIFY(QTest::qWaitForWindowExposed(&area));
  QTRY_VERIFY(area.verticalScrollBar()->maximum() > 0);
  const control::Controller& c = model.controller();
  int live_n = -1, live_i = -1, pruned_n = -1, pruned_i = -1;
  for (int n = 0; n < c.network_count; ++n)
    for (int i = 0; i < c.input_count; ++i) {
      if (c.networks[n].mask[i] && c.prunable(n, i) && live_n < 0) live_n = n, live_i = i;
      if (!c.networks[n].mask[i] && pruned_n < 0) pruned_n = n, pruned_i = i;
    }
  QVERIFY(live_n >= 0 && pruned_n >= 0);
  const auto wheel_on = [&](int n, int i) {
    const QPointF at = matrix->cell_rect(n, i).center();
    QWheelEvent wheel(at, matrix->mapToGlobal(at), QPoint(), QPoint(0, -120), Qt::NoButton, Qt::NoModifier,
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(matrix, &wheel);
    return wheel.isAccepted();
  };
  const double live_before = c.networks[live_n].walk[live_i];
  QVERIFY(!matrix->hasFocus());
  QVERIFY(!wheel_on(live_n, live_i));  // down a notch: left to the panel, the weight as it was
  QCOMPARE(model.controller().networks[live_n].walk[live_i], live_before);
  QTest::qWait(450);  // that turn of the wheel over (a turn left to the panel stays with it)
  matrix->setFocus();
  QTRY_VERIFY(matrix->hasFocus());
  QVERIFY(wheel_on(live_n, live_i));
  QVERIFY(model.controller().networks[live_n].walk[live_i] != live_before);
  const double pruned_before = model.controller().networks[pruned_n].walk[pruned_i];
  QVERIFY(!wheel_on(pruned_n, pruned_i));
  const QPoint press = matrix->cell_rect(pruned_n, pruned_i).center();
  QTest::mousePress(matrix, Qt::LeftButton, Qt::NoModifier, press);
  QTest::mouseMove(matrix, press - QPoint(0, 40));
  QTest::mouseRelease(matrix, Qt::LeftButton, Qt::NoModifier, press - QPoint(0, 40));
  QCOMPARE(model.controller().networks[pruned_n].walk[pruned_i], pruned_before);
  QTest::qWait(QApplication::doubleClickInterval() + 100);  // past the wait that makes a click a toggle
  QVERIFY(!model.controller().networks[pruned_n].mask[pruned_i]);  // a drag is not a click: still pruned
  // The DS column's header.
  const int ds = c.input_count - 2;
  const QPoint header(matrix->cell_rect(0, ds).center().x(), matrix->cell_rect(0, ds).top() / 2);
  QHelpEvent help(QEvent::ToolTip, header, matrix->mapToGlobal(header));
  QApplication::sendEvent(matrix, &help);
  QTRY_VERIFY(QToolTip::isVisible());
  QVERIFY2(QToolTip::text().contains(QStringLiteral("double stance")), qPrintable(QToolTip::text()));
  QToolTip::hideText();
}

// Every shipped 2D walker's weights read in their cells, at the matrix's narrowest and at its
// size: no exponent,
// no "-0.00", nothing wider than the cell, and the number is the weight to its shown precision
// (rsil.json has a weight of -1233, which read "23e+" in a cell).
void MainWindowTest::matrix_cells_show_every_weight_readably() {
  widgets::ControllerModel model;
  widgets::ConnectionMatrix matrix(&model);
  for (const char* name : {"rsil.json", "fil.json", "fil-cmaes.json", "sil.json"})
  for (const bool narrowest : {true, false}) {
    model.reset(io::load_controller(asset(std::string("controllers/") + name)));
    matrix.resize(narrowest ? matrix.readable_size() : matrix.sizeHint());
    const control::Controller& c = model.controller();
    QFont small = matrix.font();
    small.setPointSizeF(std::max(6.5, matrix.font().pointSizeF() * 0.85));
    const QFontMetrics fm(small);
    int shown = 0;
    for (int n = 0; n < c.network_count; ++n)
      for (int i = 0; i < c.input_count; ++i) {
        const QString text = matrix.cell_text(n, i);
        // A live link's cell is never blank where a cell has room for text: blank is a pruned
        // link's look (a -0.01 once read as one in a narrow window).
        if (c.networks[n].mask[i] && matrix.cell_rect(n, i).width() >= 28)
          QVERIFY2(!text.isEmpty(), qPrintable(QStringLiteral("%1 (%2, %3): blank for %4").arg(name).arg(n).arg(i).arg(c.networks[n].walk[i])));
        if (text.isEmpty() || !c.networks[n].mask[i]) continue;
        ++shown;
        const double w = c.networks[n].walk[i];
        const QString where = QStringLiteral("%1 (%2, %3): \"%4\" for %5").arg(name).arg(n).arg(i).arg(text).arg(w);
        QVERIFY2(!text.contains(QLatin1Char('e')) && text != QStringLiteral("-0.00"), qPrintable(where));
        QVERIFY2(fm.horizontalAdvance(text) <= matrix.cell_rect(n, i).width() - 4, qPrintable(where));
        // Within half a unit of its last digit.
        const bool thousands = text.endsWith(QLatin1Char('k'));
        const QString number = thousands ? text.chopped(1) : text;
        const auto point = number.indexOf(QLatin1Char('.'));
        const double unit = std::pow(10.0, point < 0 ? 0 : -(number.size() - point - 1)) * (thousands ? 1000.0 : 1.0);
        QVERIFY2(std::abs(number.toDouble() * (thousands ? 1000.0 : 1.0) - w) <= 0.5 * unit + 1e-9, qPrintable(where));
      }
    QVERIFY2(shown > 0, name);
  }
  model.reset(io::load_controller(asset("controllers/rsil.json")));
  matrix.resize(matrix.sizeHint());
  const int local = model.controller().networks[0].local_angle;
  model.set_weight(0, local, -0.003);
  QCOMPARE(matrix.cell_text(0, local), QStringLiteral("-0.003"));
  // At the narrowest with values, a small weight drops its leading zero, and one too small for
  // that reads "~0": a live link, not an empty cell.
  matrix.resize(matrix.readable_size());
  model.set_weight(0, local, -0.013);
  const QString small_weight = matrix.cell_text(0, local);
  QVERIFY2(small_weight == QStringLiteral("-0.01") || small_weight == QStringLiteral("-.01") || small_weight == QStringLiteral("~0"),
           qPrintable(small_weight));
}

// The kept pushes' list holds six rows, then scrolls: six rows of the font it has, after a
// change of font too (it was measured once, at start).
void MainWindowTest::kept_pushes_list_holds_six_rows_of_its_font() {
  widgets::PushPanel panel;
  auto* list = panel.findChild<QListWidget*>();
  QVERIFY(list);
  const auto six_rows = [list] { return 6 * (list->fontMetrics().lineSpacing() + 2) + 2 * list->frameWidth(); };
  QCOMPARE(list->maximumHeight(), six_rows());
  const int before = list->maximumHeight();
  QFont larger = panel.font();
  larger.setPointSizeF(panel.font().pointSizeF() * 2.0);
  panel.setFont(larger);
  QCoreApplication::processEvents();
  QCOMPARE(list->maximumHeight(), six_rows());
  QVERIFY2(list->maximumHeight() > before + 30, qPrintable(QStringLiteral("%1 px, %2 before").arg(list->maximumHeight()).arg(before)));
}

void MainWindowTest::push_changes_velocity() {
  auto w = make_window();
  w->show();
  const auto plain = reset_and_step(*w, 500);
  apply(*w, gui::cmd::Reset{});
  auto* panel = w->push_panel();
  widgets::PushSpec spec;
  spec.force_x = 300.0;  // forward, 0.1 s: 30 N s on 70 kg, about 0.4 m/s
  spec.duration = 0.1;
  spec.fraction = 0.316 / 0.6;
  panel->set_spec(spec);
  QTest::mouseClick(panel->push_button(), Qt::LeftButton);
  // While it acts, the scene shows it where it acts (the upper body's centre of mass) and as
  // large as it is; once over, not.
  apply(*w, gui::cmd::Step{100});
  const auto during = w->simulation().snapshot();
  QCOMPARE(during->scene.pushes.size(), std::size_t{1});
  QCOMPARE(during->scene.pushes[0].force.x(), 300.0);
  QVERIFY((during->scene.pushes[0].point - during->scene.body_com).norm() < 0.01);
  QCOMPARE(during->scene.pushes_waiting, 0);
  apply(*w, gui::cmd::Step{400});
  const auto pushed = w->simulation().snapshot();
  QVERIFY(pushed->scene.pushes.empty());
  const double dv = pushed->state.qd[kHipX] - plain->state.qd[kHipX];
  QVERIFY2(dv > 0.15, qPrintable(QStringLiteral("hip speed changed by %1 m/s").arg(dv)));
  // The telemetry records the push: 300 N while it acts, nothing at the start or after it.
  const auto& channels = widgets::TelemetryPlot::channels();
  const auto push_channel = static_cast<int>(
      std::find_if(channels.begin(), channels.end(), [](const auto& c) { return c.part == widgets::TelemetryPlot::Part::kPush; }) -
      channels.begin());
  QVERIFY(push_channel < static_cast<int>(channels.size()));
  apply(*w, gui::cmd::Step{100});
  const gui::History& history = w->simulation().history();
  int acting = 0;
  for (std::size_t i = 0; i < history.size(); ++i) {
    const auto sample = history.at(i);
    const double force = widgets::TelemetryPlot::channel_value(push_channel, *sample);
    const double t = sample->state.time;
    if (i == 0 || t > 0.1 + 1e-3) {
      QVERIFY2(force == 0.0, qPrintable(QStringLiteral("%1 N at %2 s").arg(force).arg(t)));
    } else if (t < 0.1 - 1e-3) {
      QVERIFY2(std::abs(force - 300.0) < 1e-9, qPrintable(QStringLiteral("%1 N at %2 s").arg(force).arg(t)));
      ++acting;
    }
  }
  QCOMPARE(acting, 9);  // 10 ms to 90 ms
  // A push still to come is said in the scene's status.
  spec.delay = 5.0;
  panel->set_spec(spec);
  QTest::mouseClick(panel->push_button(), Qt::LeftButton);
  apply(*w, gui::cmd::Step{10});
  const auto waiting = w->simulation().snapshot();
  QCOMPARE(waiting->scene.pushes_waiting, 1);
  QVERIFY(waiting->scene.pushes.empty());
  QVERIFY2(QString::fromStdString(waiting->scene.status).contains(QStringLiteral("a push to come")),
           waiting->scene.status.c_str());
}

void MainWindowTest::mouse_drag_pulls_walker() {
  auto w = make_window();
  w->show();
  QVERIFY(QTest::qWaitForWindowExposed(w.get()));
  const auto plain = reset_and_step(*w, 500);
  apply(*w, gui::cmd::Reset{});
  w->refresh();
  widgets::SceneView* view = w->scene_view();
  // Grab the upper body at its centre of mass and pull it 0.5 m backwards.
  const render::Scene2D& scene = view->scene();
  const QPointF grab = view->world_to_widget(scene.body_com);
  int segment;
  double fraction;
  QVERIFY(view->pick(grab, &segment, &fraction));
  QCOMPARE(segment, static_cast<int>(biped2d::kBodyAngle));
  const QPointF target = view->world_to_widget(scene.body_com - render::Vec2(0.5, 0.0));
  QMouseEvent press(QEvent::MouseButtonPress, grab, view->mapToGlobal(grab), Qt::LeftButton,
                    Qt::LeftButton, {});
  QApplication::sendEvent(view, &press);
  QMouseEvent move(QEvent::MouseMove, target, view->mapToGlobal(target), Qt::NoButton,
                   Qt::LeftButton, {});
  QApplication::sendEvent(view, &move);
  QTRY_VERIFY(w->simulation().snapshot()->dragging);
  apply(*w, gui::cmd::Step{500});
  const auto dragged = w->simulation().snapshot();
  w->refresh();
  QMouseEvent release(QEvent::MouseButtonRelease, target, view->mapToGlobal(target), Qt::LeftButton,
                      Qt::NoButton, {});
  QApplication::sendEvent(view, &release);
  QTRY_VERIFY(!w->simulation().snapshot()->dragging);
  const double dv = dragged->state.qd[kHipX] - plain->state.qd[kHipX];
  QVERIFY2(dv < -0.1, qPrintable(QStringLiteral("hip speed changed by %1 m/s").arg(dv)));
  // A drag whose release never came (the button let go over another window): the next move
  // without the button ends it, and the spring lets go.
  w->refresh();
  const QPointF again = view->world_to_widget(view->scene().body_com);
  QVERIFY(view->pick(again, &segment, &fraction));
  QMouseEvent press_again(QEvent::MouseButtonPress, again, view->mapToGlobal(again), Qt::LeftButton,
                          Qt::LeftButton, {});
  QApplication::sendEvent(view, &press_again);
  QApplication::sendEvent(view, &move);
  QTRY_VERIFY(w->simulation().snapshot()->dragging);
  QMouseEvent hover(QEvent::MouseMove, again, view->mapToGlobal(again), Qt::NoButton, Qt::NoButton, {});
  QApplication::sendEvent(view, &hover);
  QTRY_VERIFY(!w->simulation().snapshot()->dragging);
}

void MainWindowTest::bad_file_changes_nothing() {
  auto w = make_window();
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  const control::Controller before = w->controller_model().controller();
  const auto revision = w->simulation().snapshot()->controller_revision;
  const int undo_count = w->controller_model().undo_stack()->count();

  // Not JSON at all, and JSON with a bad field: each names the problem and changes nothing.
  const QString garbage = dir.filePath(QStringLiteral("garbage.json"));
  std::ofstream(garbage.toStdString()) << "{ this is not json";
  QVERIFY(!w->open_controller(garbage));
  QVERIFY(w->message_bar()->text().contains(QStringLiteral("garbage.json")));

  const QString bad_field = dir.filePath(QStringLiteral("bad-topology.json"));
  std::ifstream in(asset("controllers/lpd.json"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("\"LPD\"");
  QVERIFY(at != std::string::npos);
  text.replace(at, 5, "\"XYZ\"");
  std::ofstream(bad_field.toStdString()) << text;
  QVERIFY(!w->open_controller(bad_field));
  const QString message = w->message_bar()->text();
  QVERIFY2(message.contains(QStringLiteral("bad-topology.json")) &&
               message.contains(QStringLiteral("topology")),
           qPrintable(message));

  QVERIFY(!w->open_controller(dir.filePath(QStringLiteral("missing.json"))));

  QTest::qWait(50);
  QCOMPARE(w->controller_model().undo_stack()->count(), undo_count);
  QCOMPARE(w->simulation().snapshot()->controller_revision, revision);
  for (int n = 0; n < before.network_count; ++n)
    for (int i = 0; i < before.input_count; ++i) {
      QCOMPARE(w->controller_model().controller().networks[n].walk[i], before.networks[n].walk[i]);
      QCOMPARE(w->simulation().snapshot()->controller.networks[n].mask[i],
               before.networks[n].mask[i]);
    }

  // A good file does load.
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/lpd-bootstrap.json"))));
  QTRY_VERIFY(w->simulation().snapshot()->controller_revision > revision);
}

void MainWindowTest::divergence_pauses_and_says_so() {
  auto w = make_window(/*paused=*/false);
  // A stance knee torque far beyond anything physical blows the state up within a step (an
  // edit, which goes on in the trial; a walker brought in starts a trial of its own).
  w->controller_model().set_weight(inputs::kStanceKneeNetwork, inputs::kBias, 1e12);
  QTRY_VERIFY2_WITH_TIMEOUT(
      w->simulation().snapshot()->diverged,
      qPrintable(QStringLiteral("%1 / %2 / steps %3 / t %4 / paused %5 / seq %6 / bias %7")
                     .arg(QString::fromStdString(w->simulation().snapshot()->message))
                     .arg(QString::fromStdString(
                         trial::to_string(w->simulation().snapshot()->result.fall_reason)))
                     .arg(w->simulation().snapshot()->total_steps)
                     .arg(w->simulation().snapshot()->state.time)
                     .arg(w->simulation().snapshot()->paused)
                     .arg(w->simulation().snapshot()->applied_seq)
                     .arg(w->simulation().snapshot()->controller.networks[2].walk[15])),
      10000);
  QTRY_VERIFY(w->simulation().snapshot()->paused);
  w->refresh();
  QVERIFY2(w->message_bar()->text().contains(QStringLiteral("diverged")),
           qPrintable(w->message_bar()->text()));
}

// The Cost by motor tab: six motors and their total, which is the trial's torque cost; as the
// walker walks on, the numbers grow.
void MainWindowTest::cost_tab_shows_where_the_budget_goes() {
  auto w = make_window();
  w->show();
  widgets::MotorCostTable* costs = w->motor_costs();
  QVERIFY(w->show_tab(costs));
  reset_and_step(*w, 2500);  // 0.5 s
  w->refresh();
  using Table = widgets::MotorCostTable;
  QCOMPARE(costs->rows(), 7);
  const int total = 6;
  const double budget_spent = w->simulation().snapshot()->result.torque_cost;
  QVERIFY(budget_spent > 1.0);
  QVERIFY2(std::abs(costs->value(total, Table::kTorqueCost) - budget_spent) < 0.051,
           qPrintable(QString::number(costs->value(total, Table::kTorqueCost))));
  double shares = 0.0, sum = 0.0;
  for (int role = 0; role < total; ++role) {
    shares += costs->value(role, Table::kShare);
    sum += costs->value(role, Table::kTorqueCost);
  }
  QVERIFY(std::abs(sum - budget_spent) < 0.5);
  QVERIFY2(std::abs(shares - 100.0) <= 3.0, qPrintable(QString::number(shares)));

  const double before = costs->value(total, Table::kPositiveWork);
  apply(*w, gui::cmd::Step{5000});  // 1 s more: on its way
  w->refresh();
  QVERIFY(costs->value(total, Table::kPositiveWork) > before);
  QVERIFY2(costs->summary().contains(QStringLiteral("Cmt 0.")), qPrintable(costs->summary()));

  // After a few steps the transitions show: the snapshot's, as text with the simplest walker.
  QVERIFY(costs->transitions_text().isEmpty() || w->simulation().snapshot()->transitions.steps > 0);
  apply(*w, gui::cmd::Step{15000});  // 3 s more
  w->refresh();
  const int steps = w->simulation().snapshot()->transitions.steps;
  QVERIFY2(steps >= 2, qPrintable(QString::number(steps)));
  QVERIFY2(costs->transitions_text().startsWith(QStringLiteral("%1 whole steps").arg(steps)),
           qPrintable(costs->transitions_text()));
  QVERIFY(costs->transitions_text().contains(QStringLiteral("simplest walker")));
  // Where W⁺ went, after a dozen steps: the ground and the braking motors took some of it.
  const QString went = costs->work_destination_text();
  const QRegularExpression went_shares(QStringLiteral("^Where W⁺ went: ground (\\d+) % .* motors braking (\\d+) %"));
  const QRegularExpressionMatch m = went_shares.match(went);
  QVERIFY2(m.hasMatch(), qPrintable(went));
  QVERIFY2(m.captured(1).toInt() > 5 && m.captured(2).toInt() > 5, qPrintable(went));
  maybe_save_shot(costs, QStringLiteral("cost-by-motor"));
  // A reset starts them again.
  reset_and_step(*w, 500);
  w->refresh();
  QVERIFY2(costs->transitions_text().isEmpty(), qPrintable(costs->transitions_text()));
}

// At 1280 x 720 the Cost by motor page borrowed its height while its lines under the table were
// hidden (no step yet), and then "Where W⁺ went" sat below the pane, behind a scroll bar. A line
// that comes makes the page borrow again.
void MainWindowTest::the_cost_page_borrows_for_its_lines_at_1280x720() {
  auto w = make_window();
  w->resize(1280, 720);
  w->show();
  QVERIFY(QTest::qWaitForWindowExposed(w.get()));
  QTRY_COMPARE(w->width(), 1280);
  widgets::MotorCostTable* costs = w->motor_costs();
  reset_and_step(*w, 1);
  w->refresh();
  QVERIFY(w->show_tab(costs));
  auto* area = qobject_cast<QScrollArea*>(w->bottom_tabs()->currentWidget());
  QVERIFY(area);
  apply(*w, gui::cmd::Step{20000});  // 4 s: steps, and where their work went
  w->refresh();
  QVERIFY(!costs->work_destination_text().isEmpty());
  QTRY_VERIFY2(!area->verticalScrollBar()->isVisible(),
               qPrintable(QStringLiteral("the page %1 px in a %2 px viewport")
                              .arg(costs->height()).arg(area->viewport()->height())));
}

// The Step to step tab plots each whole step of the live trial: the snapshot's steps, numbered
// from the trial's first; each strike loses energy in the ground, and the simplest walker's
// strike costs more than its pre-emptive push-off (4 cos⁴α > 1). A reset empties the chart.
void MainWindowTest::step_chart_plots_each_heel_strike() {
  auto w = make_window();
  w->show();
  widgets::StepChart* chart = w->step_chart();
  QVERIFY(w->show_tab(chart));
  reset_and_step(*w, 20000);  // 4 s: a few steps
  w->refresh();
  const std::shared_ptr<const gui::Snapshot> s = w->simulation().snapshot();
  const int steps = static_cast<int>(s->recent_steps.size());
  QVERIFY2(steps >= 3, qPrintable(QString::number(steps)));
  QCOMPARE(steps, std::min(s->transitions.steps, static_cast<int>(gui::Snapshot::kRecentSteps)));
  QCOMPARE(chart->step_count(), steps);
  using Chart = widgets::StepChart;
  for (int i = 0; i < steps; ++i) {
    const analysis::Transition& t = s->recent_steps[static_cast<std::size_t>(i)];
    QCOMPARE(chart->point(Chart::kPushOffBefore, i).x(), static_cast<double>(s->recent_steps_first + i));
    QCOMPARE(chart->point(Chart::kPushOffBefore, i).y(), t.stance_ankle_work_before_strike);
    QCOMPARE(chart->point(Chart::kPushOffAfter, i).y(), t.stance_ankle_work_after_strike);
    QCOMPARE(chart->point(Chart::kStrikeLoss, i).y(), -t.ground_work_double_support);
    QVERIFY2(chart->point(Chart::kStrikeLoss, i).y() > 1.0, qPrintable(QString::number(t.ground_work_double_support)));
    QCOMPARE(chart->point(Chart::kPointMassLoss, i).y(), t.point_mass_strike_loss(w->simulation().params().total_mass()));
    // The simplest walker's references at the step's mean speed, as `plot transitions` draws them.
    const analysis::SimplestWalkerWork simplest = analysis::simplest_walker_work(t, w->simulation().params());
    QCOMPARE(chart->point(Chart::kSimplestStrikeLoss, i).y(), simplest.heel_strike_first);
    QCOMPARE(chart->point(Chart::kSimplestPushOff, i).y(), simplest.pre_emptive_push_off);
  }
  reset_and_step(*w, 500);
  w->refresh();
  QCOMPARE(chart->step_count(), 0);
}

// On a 1024 px screen the Step to step chart's names stand whole beside it: the legend has the
// width they want (one had read "simplest walker: strike loss (dash…").
void MainWindowTest::step_chart_names_stand_whole_on_a_small_screen() {
  auto w = make_window();
  w->resize(1004, 728);
  w->show();
  QVERIFY(QTest::qWaitForWindowExposed(w.get()));
  QTabWidget* tabs = w->bottom_tabs();
  for (int i = 0; i < tabs->count(); ++i)
    if (tabs->tabText(i) == QStringLiteral("Step to step")) tabs->setCurrentIndex(i);
  widgets::StepChart* chart = w->step_chart();
  QTRY_VERIFY(chart->isVisible());
  QTest::qWait(50);
  const QLegend* legend = chart->chart()->legend();
  QVERIFY2(legend->geometry().width() + 0.5 >= legend->effectiveSizeHint(Qt::PreferredSize).width(),
           qPrintable(QStringLiteral("the legend has %1 of the %2 px its names want, in a %3 px chart")
                          .arg(legend->geometry().width()).arg(legend->effectiveSizeHint(Qt::PreferredSize).width()).arg(chart->width())));
}

// The chart on its own: steps numbered from the first number given; the same steps again
// change nothing, a newer step replaces them.
void MainWindowTest::step_chart_numbers_the_newest_steps() {
  widgets::StepChart chart;
  std::vector<analysis::Transition> steps(3);
  for (int i = 0; i < 3; ++i) {
    analysis::Transition& t = steps[static_cast<std::size_t>(i)];
    t.start_time = 0.5 * i;
    t.toe_off_time = t.start_time + 0.5;
    t.com_advance = 0.7;
    t.stance_ankle_work_before_strike = 5.0 * (i + 1);
  }
  const biped2d::Params params;
  chart.show_steps(steps, 7, params);
  using Chart = widgets::StepChart;
  QCOMPARE(chart.step_count(), 3);
  QCOMPARE(chart.point(Chart::kPushOffBefore, 0), QPointF(7.0, 5.0));
  QCOMPARE(chart.point(Chart::kPushOffBefore, 2), QPointF(9.0, 15.0));
  // One step on: the window slides by one.
  steps.erase(steps.begin());
  analysis::Transition next = steps.back();
  next.start_time += 0.5;
  next.toe_off_time += 0.5;
  next.stance_ankle_work_before_strike = 40.0;
  steps.push_back(next);
  chart.show_steps(steps, 8, params);
  QCOMPARE(chart.point(Chart::kPushOffBefore, 0), QPointF(8.0, 10.0));
  QCOMPARE(chart.point(Chart::kPushOffBefore, 2), QPointF(10.0, 40.0));
  chart.show_steps({}, 1, params);
  QCOMPARE(chart.step_count(), 0);
}

// Simulation → Trial rules: a work budget of 600 J ends the walk once 600 J of |τ φ̇| dt are
// spent, and the overlay counts joules; a steepest strike of 0° ends it at the second touchdown
// with its own reason; the paper's rules come back. The dialog gives back what it was shown.
void MainWindowTest::trial_rules_set_the_budget_and_the_falls() {
  auto w = make_window();
  trial::TrialRules work;
  work.work_budget = true;
  work.budget = 600.0;
  w->set_trial_rules(work);
  apply(*w, gui::cmd::Step{1});
  std::shared_ptr<const gui::Snapshot> s = w->simulation().snapshot();
  QVERIFY2(QString::fromStdString(s->message).contains(QStringLiteral("work budget 600 J")), s->message.c_str());
  apply(*w, gui::cmd::Step{50000});  // 10 s: more than the budget lasts
  s = w->simulation().snapshot();
  QCOMPARE(s->result.end, trial::TrialEnd::kBudgetSpent);
  QVERIFY2(s->result.torque_cost >= 600.0 && s->result.torque_cost < 601.0, qPrintable(QString::number(s->result.torque_cost)));
  QVERIFY(s->scene.budget_counts_work);
  QCOMPARE(s->scene.torque_budget, 600.0);
  // The telemetry's cost channel holds joules now, and says so on screen and in the export.
  const auto& channels = widgets::TelemetryPlot::channels();
  const int cost = static_cast<int>(
      std::find_if(channels.begin(), channels.end(), [](const auto& c) { return c.part == widgets::TelemetryPlot::Part::kCost; }) -
      channels.begin());
  auto* telemetry_list = w->telemetry()->findChild<QListWidget*>();
  QVERIFY(telemetry_list && cost < telemetry_list->count());
  w->refresh();
  QCOMPARE(telemetry_list->item(cost)->text(), QStringLiteral("budget spent (work) [J]"));
  const QString csv = QDir(QDir::tempPath()).filePath(QStringLiteral("walklab-work-telemetry.csv"));
  QVERIFY(w->export_telemetry(csv));
  QFile exported(csv);
  QVERIFY(exported.open(QIODevice::ReadOnly));
  const QString header = QString::fromUtf8(exported.readLine());
  QVERIFY2(header.contains(QStringLiteral(",budget spent (work) [J],")), qPrintable(header));
  exported.remove();

  trial::TrialRules strict;
  strict.max_collision_angle = 0.0;
  w->set_trial_rules(strict);
  apply(*w, gui::cmd::Step{50000});
  s = w->simulation().snapshot();
  QCOMPARE(s->result.fall_reason, trial::FallReason::kCollisionAngle);
  QCOMPARE(s->result.heel_strikes, 2);
  QVERIFY(!s->scene.budget_counts_work);
  w->refresh();
  QCOMPARE(telemetry_list->item(cost)->text(), QStringLiteral("torque cost [N m s]"));

  w->set_trial_rules({});
  apply(*w, gui::cmd::Step{1});
  s = w->simulation().snapshot();
  QCOMPARE(s->scene.torque_budget, trial::paper_torque_budget(control::Topology::kLPD));
  QVERIFY2(QString::fromStdString(s->message).contains(QStringLiteral("(the paper's)")), s->message.c_str());

  widgets::TrialRulesDialog dialog;
  trial::TrialRules shown;
  shown.work_budget = true;
  shown.budget = 2500.0;
  shown.flight_tolerance = 0.03;
  shown.max_collision_angle = 40.0 * std::numbers::pi / 180.0;
  dialog.set_rules(shown, 1000.0);
  const trial::TrialRules back = dialog.rules();
  QVERIFY(back.work_budget);
  QCOMPARE(*back.budget, 2500.0);
  QCOMPARE(back.flight_tolerance, 0.03);
  QVERIFY(std::abs(back.max_collision_angle - shown.max_collision_angle) < 1e-12);
  trial::TrialRules papers_size;  // a work budget the size of the paper's torque budget stays
  papers_size.work_budget = true;
  papers_size.budget = 1000.0;
  dialog.set_rules(papers_size, 1000.0);
  QCOMPARE(*dialog.rules().budget, 1000.0);
  QVERIFY(dialog.rules().work_budget);
  dialog.budget_kind()->setCurrentIndex(widgets::TrialRulesDialog::kPapers);  // the paper's: no size of its own
  QVERIFY(!dialog.rules().budget.has_value());
  QVERIFY(!dialog.budget()->isEnabled());
  dialog.max_collision_angle()->setValue(90.0);
  QCOMPARE(dialog.rules().max_collision_angle, trial::TrialConfig::kCollisionAngleOff);
  // A positive-work budget: shown as such, read back as a work budget on W⁺ alone.
  trial::TrialRules positive;
  positive.work_budget = true;
  positive.positive_work_only = true;
  positive.budget = 900.0;
  dialog.set_rules(positive, 1000.0);
  QCOMPARE(dialog.budget_kind()->currentIndex(), int(widgets::TrialRulesDialog::kPositiveWork));
  QVERIFY(dialog.rules().work_budget && dialog.rules().positive_work_only);
  QCOMPARE(*dialog.rules().budget, 900.0);
  dialog.budget_kind()->setCurrentIndex(widgets::TrialRulesDialog::kWork);
  QVERIFY(dialog.rules().work_budget && !dialog.rules().positive_work_only);
  // Pooled: shown as such, read back with the motors' powers summed, and so to a trial's config.
  positive.pooled_power = true;
  dialog.set_rules(positive, 1000.0);
  QCOMPARE(dialog.budget_kind()->currentIndex(), int(widgets::TrialRulesDialog::kPooledPositiveWork));
  QVERIFY(dialog.rules().positive_work_only && dialog.rules().pooled_power);
  QCOMPARE(dialog.unit()->text(), QStringLiteral("J"));
  QVERIFY(trial::config_with_rules(dialog.rules(), control::Topology::kFIL).budget_pools_motor_power);
  dialog.budget_kind()->setCurrentIndex(widgets::TrialRulesDialog::kPositiveWork);
  QVERIFY(!dialog.rules().pooled_power);
}

// The side panel's pages fit it whole: no scrolling sideways to the matrix's last columns (DS,
// bias) or the diagram's outputs, nor down to the PD gains' note (the note's wrapping once made
// the page ask its preferred height), on either view under the matrix.
void expect_side_panel_fits(gui::MainWindow& w, const QString& what) {
  auto* controller_views = w.findChild<QTabWidget*>(QStringLiteral("controller_views"));
  QVERIFY(controller_views);
  for (int i = 0; i < w.side_tabs()->count(); ++i)
    for (int view = 0; view < controller_views->count(); ++view) {
      w.side_tabs()->setCurrentIndex(i);
      controller_views->setCurrentIndex(view);
      auto* area = qobject_cast<QScrollArea*>(w.side_tabs()->widget(i));
      QVERIFY(area);
      QTest::qWait(50);
      QCoreApplication::processEvents();
      QVERIFY2(area->horizontalScrollBar()->maximum() == 0 && area->verticalScrollBar()->maximum() == 0,
               qPrintable(QStringLiteral("%1, %2 (%3): the page needs %4x%5 px, its view has %6x%7 (window %8x%9)")
                              .arg(what, w.side_tabs()->tabText(i), controller_views->tabText(view))
                              .arg(area->widget()->minimumSizeHint().width()).arg(area->widget()->minimumSizeHint().height())
                              .arg(area->viewport()->width()).arg(area->viewport()->height())
                              .arg(w.width()).arg(w.height())));
    }
  w.side_tabs()->setCurrentIndex(0);
  controller_views->setCurrentIndex(0);
}

// A 1024 px wide screen and a 1280x720 one, less a panel: the whole window fits on them, on the
// 2D walker and on the 3D one, with every tab's content reachable (the window's minimum size is
// no larger). The playback bar alone needed 1198 px: narrower, it drops its buttons' words, and
// every control stays inside the bar.
void MainWindowTest::window_fits_a_small_screen() {
  auto w = make_window();
  w->show();
  QVERIFY(QTest::qWaitForWindowExposed(w.get()));
  const QSize screen(1004, 680);
  const auto fits = [&](const char* walker) {
    const QSize minimum = w->minimumSizeHint().expandedTo(w->minimumSize());
    QVERIFY2(minimum.width() <= screen.width() && minimum.height() <= screen.height(),
             qPrintable(QStringLiteral("%1: the window needs at least %2x%3")
                            .arg(walker).arg(minimum.width()).arg(minimum.height())));
    for (QTabWidget* tabs : {w->bottom_tabs(), w->side_tabs()})
      for (int i = 0; i < tabs->count(); ++i) {
        tabs->setCurrentIndex(i);
        const QSize again = w->minimumSizeHint();
        QVERIFY2(again.width() <= screen.width() && again.height() <= screen.height(),
                 qPrintable(QStringLiteral("%1, tab %2: the window needs at least %3x%4")
                                .arg(walker, tabs->tabText(i)).arg(again.width()).arg(again.height())));
      }
  };
  fits("2D");
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/3d-bootstrap.json"))));
  QVERIFY(w->is_3d());
  fits("3D");
  w->resize(screen);
  QTRY_VERIFY(w->width() <= screen.width() && w->height() <= screen.height());
  widgets::PlaybackBar* bar = w->playback();
  // Laid out (the compact layout's own pass too), every control of the bar has its least width
  // and lies inside it: at this screen's width and at the narrowest the window allows.
  const auto whole_bar = [&](int width) {
    w->resize(width, screen.height());
    QTRY_VERIFY(w->width() <= width);
    QTest::qWait(50);
    QCoreApplication::processEvents();
    QVERIFY(bar->compact());
    QCOMPARE(bar->run_button()->toolButtonStyle(), Qt::ToolButtonIconOnly);
    QVERIFY(!bar->run_button()->toolTip().isEmpty());
    QVERIFY2(bar->width() >= bar->layout()->minimumSize().width(),
             qPrintable(QStringLiteral("the bar has %1 px of the %2 it needs").arg(bar->width()).arg(bar->layout()->minimumSize().width())));
    for (QWidget* control : bar->findChildren<QWidget*>(Qt::FindDirectChildrenOnly)) {
      if (!control->isVisible()) continue;
      QVERIFY2(bar->rect().contains(control->geometry()) && control->width() >= control->minimumSizeHint().width(),
               qPrintable(QStringLiteral("%1 at %2..%3 (%4 px of %5) in a bar of %6 px, window %7 px")
                              .arg(control->metaObject()->className())
                              .arg(control->geometry().left()).arg(control->geometry().right())
                              .arg(control->width()).arg(control->minimumSizeHint().width())
                              .arg(bar->width()).arg(w->width())));
    }
  };
  const auto side_fits = [&](const char* walker) { expect_side_panel_fits(*w, walker); };
  side_fits("3D");
  whole_bar(screen.width());
  whole_bar(w->minimumSizeHint().width());
  w->resize(screen);
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/default.json"))));
  QTRY_VERIFY(w->width() <= screen.width());
  side_fits("2D");
  QVERIFY(w->matrix()->compact());
  w->resize(1260, 680);  // a 1280×720 screen's
  QTRY_COMPARE(w->width(), 1260);
  side_fits("2D at 1280x720");
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/3d-sil.json"))));
  side_fits("3D at 1280x720");
  w->resize(1580, 960);
  QTRY_VERIFY(!bar->compact());
  QCOMPARE(bar->run_button()->toolButtonStyle(), Qt::ToolButtonTextBesideIcon);
}

// Opened on a 1024×768 or 1280×720 screen, or made that small in one step from 1580 px, the
// side panel fits its pages whole for either walker: the 3D walker's opened 10 px short at
// 1004 px, and a one-step narrowing left the side 400 px wide (the splitter had no least).
void MainWindowTest::a_small_window_fits_the_side_panel_for_each_walker() {
  for (const char* file : {"default.json", "3d-sil.json"})
    for (const QSize size : {QSize(1004, 728), QSize(1004, 680), QSize(1260, 680)})
      for (const bool from_large : {false, true}) {
        auto w = make_window();
        w->resize(from_large ? QSize(1580, 960) : size);
        w->show();
        QVERIFY(QTest::qWaitForWindowExposed(w.get()));
        QVERIFY(w->open_controller(QString::fromStdString(asset(std::string("controllers/") + file))));
        if (from_large) w->resize(size);
        QTRY_COMPARE(w->size(), size);
        expect_side_panel_fits(*w, QStringLiteral("%1 at %2x%3%4").arg(file).arg(size.width()).arg(size.height())
                                       .arg(from_large ? QStringLiteral(" from 1580x960") : QString()));
        if (QTest::currentTestFailed()) return;
        // And with the line a comparison adds over the matrix (it wraps), on the 1280×720 screen
        // (the 3D page scrolled 23 px while the row of W_walk and W_init it has no use for showed).
        if (size != QSize(1260, 680) || from_large) continue;
        QVERIFY(w->compare_with(QString::fromStdString(asset(w->is_3d() ? "controllers/3d-sil-rough.json" : "controllers/sil.json"))));
        expect_side_panel_fits(*w, QStringLiteral("%1 compared, at 1260x680").arg(file));
        if (QTest::currentTestFailed()) return;
      }
}

// Opened narrow and made wider, a compact matrix gets its names and values back from the scene
// as a window opened at the wider size has them (it kept the splitter's shares, and stayed
// compact until the split was dragged), and a window sized before it showed (a restored
// geometry) too, for either walker; all or nothing (a 3D window at 1100 px made 10 px wider
// once gave the side 156 px and stayed compact); and a split the user dragged stays theirs.
void MainWindowTest::a_wider_window_gives_a_compact_matrix_its_names_back() {
  for (const char* file : {"default.json", "3d-sil.json"}) {
    const QString name = QString::fromLatin1(file);
    const auto open_at = [&](QSize size) {
      auto w = make_window();
      w->resize(size);
      w->show();
      if (QTest::qWaitForWindowExposed(w.get())) w->open_controller(QString::fromStdString(asset(std::string("controllers/") + file)));
      QTest::qWait(50);  // the deferred keep_side_least
      return w;
    };
    auto direct = open_at({1260, 680});
    QVERIFY2(!direct->matrix()->compact(), qPrintable(name));
    auto w = open_at({1004, 680});
    QTRY_VERIFY2(w->matrix()->compact(), qPrintable(name));
    w->resize(1260, 680);
    QTRY_COMPARE(w->width(), 1260);
    QTRY_VERIFY2(!w->matrix()->compact(), qPrintable(name + QStringLiteral(" widened to 1260 px")));
    QVERIFY2(std::abs(w->side_tabs()->width() - direct->side_tabs()->width()) <= 4,
             qPrintable(QStringLiteral("%1: side %2 px widened, %3 opened at 1260 px").arg(name)
                            .arg(w->side_tabs()->width()).arg(direct->side_tabs()->width())));
  }
  // All or nothing: where the scene cannot spare the whole matrix, the splitter's share alone.
  auto w = make_window();
  w->resize(1100, 680);
  w->show();
  QVERIFY(QTest::qWaitForWindowExposed(w.get()));
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/3d-sil.json"))));
  QTest::qWait(50);
  QVERIFY(w->matrix()->compact());
  const int side_at_1100 = w->side_tabs()->width();
  w->resize(1110, 680);
  QTRY_COMPARE(w->width(), 1110);
  QCoreApplication::processEvents();
  QVERIFY2(w->side_tabs()->width() - side_at_1100 <= 10 + 2,  // no more than the window gained
           qPrintable(QStringLiteral("side %1 px at 1100, %2 at 1110").arg(side_at_1100).arg(w->side_tabs()->width())));
  // A dragged split stays (setSizes and the signal a drag of the handle gives).
  auto* split = qobject_cast<QSplitter*>(w->side_tabs()->parentWidget());
  QVERIFY(split);
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/default.json"))));
  w->resize(1004, 680);
  QTRY_COMPARE(w->width(), 1004);
  QCoreApplication::processEvents();
  const int total = split->sizes().value(0) + split->sizes().value(1);
  split->setSizes({total - 440, 440});
  emit split->splitterMoved(total - 440, 1);
  w->resize(1260, 680);
  QTRY_COMPARE(w->width(), 1260);
  QCoreApplication::processEvents();
  QVERIFY2(w->matrix()->compact(), qPrintable(QStringLiteral("dragged to 440 px, widened: side %1 px").arg(w->side_tabs()->width())));
  QVERIFY(w->side_tabs()->width() - 440 <= 256 / 2);  // the splitter's share of the 256 px (about 2/5)
  // The user's split through a change of walker and back (the 3D walker's wider matrix widens it).
  const int dragged_side = w->side_tabs()->width();
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/3d-sil.json"))));
  QTRY_VERIFY(!w->matrix()->compact());
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/default.json"))));
  QTRY_VERIFY2(std::abs(w->side_tabs()->width() - dragged_side) <= 2,
               qPrintable(QStringLiteral("side %1 px, %2 before the 3D walker").arg(w->side_tabs()->width()).arg(dragged_side)));
}

// Each walker has its own split: one dragged for the 3D walker's wide matrix is not the 2D
// walker's (it came back with the 2D walker, its scene squeezed), and each dragged one comes
// back with its walker.
void MainWindowTest::a_split_dragged_for_one_walker_is_not_the_others() {
  auto w = make_window();
  w->resize(1260, 680);
  w->show();
  QVERIFY(QTest::qWaitForWindowExposed(w.get()));
  QTest::qWait(50);  // the deferred layout
  auto* split = qobject_cast<QSplitter*>(w->side_tabs()->parentWidget());
  QVERIFY(split);
  const int side_2d = split->sizes().value(1);
  const int total = split->sizes().value(0) + split->sizes().value(1);
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/3d-sil.json"))));
  QCoreApplication::processEvents();
  split->setSizes({420, total - 420});  // the scene dragged as far left as it goes
  const int dragged_3d = split->sizes().value(1);
  QVERIFY(dragged_3d > side_2d + 100);
  emit split->splitterMoved(total - dragged_3d, 1);
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/default.json"))));
  QTRY_VERIFY2(std::abs(split->sizes().value(1) - side_2d) <= 2,
               qPrintable(QStringLiteral("2D side %1 px after a 3D drag, %2 before").arg(split->sizes().value(1)).arg(side_2d)));
  // The 2D walker's own drag, then each walker's comes back with it.
  split->setSizes({total - (side_2d - 60), side_2d - 60});
  const int dragged_2d = split->sizes().value(1);
  QVERIFY(dragged_2d < side_2d);
  emit split->splitterMoved(total - dragged_2d, 1);
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/3d-sil.json"))));
  QTRY_VERIFY2(std::abs(split->sizes().value(1) - dragged_3d) <= 2,
               qPrintable(QStringLiteral("3D side %1 px, dragged to %2").arg(split->sizes().value(1)).arg(dragged_3d)));
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/default.json"))));
  QTRY_VERIFY2(std::abs(split->sizes().value(1) - dragged_2d) <= 2,
               qPrintable(QStringLiteral("2D side %1 px, dragged to %2").arg(split->sizes().value(1)).arg(dragged_2d)));
  // A dragged split back after the window was made narrower meanwhile: the side takes from the
  // scene what keeps the matrix whole, as a resize with its walker live does (the splitter's
  // shares alone left the 3D matrix compact beside a scene with room to give).
  w->resize(1580, 900);
  QTRY_COMPARE(w->width(), 1580);
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/3d-sil.json"))));
  QCoreApplication::processEvents();
  const int need = w->matrix()->readable_size().width() + 64;  // kSidePanelMargins
  const int wide_total = split->sizes().value(0) + split->sizes().value(1);
  split->setSizes({wide_total - (need + 40), need + 40});
  emit split->splitterMoved(wide_total - (need + 40), 1);
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/default.json"))));
  w->resize(1280, 900);
  QTRY_COMPARE(w->width(), 1280);
  QCoreApplication::processEvents();
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/3d-sil.json"))));
  QTest::qWait(50);
  QVERIFY2(!w->matrix()->compact() && split->sizes().value(1) <= need + 40,
           qPrintable(QStringLiteral("3D side %1 px back at 1280, the matrix needs %2").arg(split->sizes().value(1)).arg(need)));
}

// The key under the matrix draws its marks in the colours the cells draw them in: its ◢
// (edited) and ◥ (kept by one walker only) were grey beside the cells' amber and teal.
void MainWindowTest::the_matrix_key_draws_its_marks_in_the_cells_colours() {
  auto w = make_window();
  w->resize(1580, 960);
  w->show();
  QVERIFY(QTest::qWaitForWindowExposed(w.get()));
  widgets::ConnectionMatrix* matrix = w->matrix();
  const auto key_pixels = [&](auto is_colour) {
    const QImage image = matrix->grab().toImage();
    const int key_top = matrix->cell_rect(default_controller().network_count - 1, 0).bottom() + 2;
    int found = 0;
    for (int y = key_top; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) found += is_colour(image.pixelColor(x, y)) ? 1 : 0;
    return found;
  };
  const auto amber = [](const QColor& c) { return c.red() > 220 && c.green() > 130 && c.green() < 200 && c.blue() < 80; };
  const auto teal = [](const QColor& c) { return c.red() < 60 && c.green() > 110 && c.green() < 170 && std::abs(c.green() - c.blue()) < 30; };
  QVERIFY2(key_pixels(amber) > 0, "no amber in the key");
  QCOMPARE(key_pixels(teal), 0);  // no comparison yet: the key does not name ◥
  QVERIFY(w->compare_with(QString::fromStdString(asset("controllers/sil.json"))));
  QTRY_VERIFY2(key_pixels(teal) > 0, "no teal in the key of a comparison");
}

// With the split dragged as far left as it goes, on a 1280×720 screen and a 1024×768 one, the
// History slider keeps room to scrub (it shrank to its handle and read as an unchecked box) and
// the tabs under the scene stay whole (they scrolled, "Evoluti◂▸").
void MainWindowTest::a_split_dragged_far_left_leaves_history_and_tabs_whole() {
  for (const QSize size : {QSize(1260, 680), QSize(1004, 680)}) {
    auto w = make_window();
    w->resize(size);
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w.get()));
    auto* split = qobject_cast<QSplitter*>(w->side_tabs()->parentWidget());
    QVERIFY(split);
    const int total = split->sizes().value(0) + split->sizes().value(1);
    split->setSizes({0, total});  // the splitter keeps the left column's least
    emit split->splitterMoved(0, 1);
    QCoreApplication::processEvents();
    const QString at = QStringLiteral("%1 px window, scene column %2 px").arg(size.width()).arg(split->sizes().value(0));
    QVERIFY2(w->history_bar()->slider()->width() >= widgets::HistoryBar::kSliderLeast, qPrintable(at));
    const QTabBar* tabs = w->bottom_tabs()->tabBar();
    for (int i = 0; i < tabs->count(); ++i)
      QVERIFY2(tabs->rect().contains(tabs->tabRect(i)),
               qPrintable(at + QStringLiteral(": tab '%1' outside the bar").arg(tabs->tabText(i))));
  }
}

// A walker opened while another's trial is under way walks a trial of its own on the same
// terrain: it carried on from the other's moment (8.67 s, 14.60 m, 197 of 1000 N m s left), its
// distance, budget and cost the two walkers' mixed. An edited weight goes on in the trial.
void MainWindowTest::a_walker_opened_mid_trial_walks_a_trial_of_its_own() {
  auto w = make_window();
  w->show();
  QVERIFY(QTest::qWaitForWindowExposed(w.get()));
  reset_and_step(*w, 2500);  // 0.5 s
  auto s = w->simulation().snapshot();
  QVERIFY(s->state.time > 0.4 && s->result.torque_cost > 0.0);
  const std::uint64_t terrain = s->terrain_seed;
  const int n = inputs::kUpperBodyNetwork;
  w->controller_model().set_weight(n, inputs::kBias, w->controller_model().controller().networks[n].walk[inputs::kBias] + 1.0);
  QTRY_COMPARE(w->simulation().snapshot()->controller.networks[n].walk[inputs::kBias],
               w->controller_model().controller().networks[n].walk[inputs::kBias]);
  QVERIFY(w->simulation().snapshot()->state.time > 0.4);  // the edit goes on in the trial
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/lpd.json"))));
  QTRY_VERIFY(w->simulation().snapshot()->state.time < 1e-9);
  s = w->simulation().snapshot();
  QCOMPARE(s->result.torque_cost, 0.0);
  QCOMPARE(s->terrain_seed, terrain);
  QCOMPARE(s->controller.topology, control::Topology::kLPD);
  // Undone and redone, the open brings each walker in with a trial of its own too.
  for (const bool undo : {true, false}) {
    apply(*w, gui::cmd::Step{2500});
    QVERIFY(w->simulation().snapshot()->state.time > 0.4);
    if (undo)
      w->controller_model().undo_stack()->undo();
    else
      w->controller_model().undo_stack()->redo();
    QTRY_VERIFY(w->simulation().snapshot()->state.time < 1e-9);
    QCOMPARE(w->simulation().snapshot()->controller.name, w->controller_model().controller().name);
    QCOMPARE(w->controller_model().controller().name == "lpd", !undo);
  }
}

// Made narrower, the window takes the width from the scene first: the side panel keeps the
// matrix's whole width where the scene has more than 600 px to give (the splitter alone would
// take two fifths from the side and hide its last columns).
void MainWindowTest::a_narrower_window_keeps_the_matrix_whole() {
  auto w = make_window();
  w->resize(1580, 960);
  w->show();
  QVERIFY(QTest::qWaitForWindowExposed(w.get()));
  const int need = w->matrix()->readable_size().width();
  QTRY_VERIFY(w->side_tabs()->width() >= need);
  const int side_before = w->side_tabs()->width();
  w->resize(1280, 720);
  QTRY_COMPARE(w->width(), 1280);
  QCoreApplication::processEvents();
  QVERIFY2(w->side_tabs()->width() >= need,
           qPrintable(QStringLiteral("side %1 px, the matrix needs %2").arg(w->side_tabs()->width()).arg(need)));
  QVERIFY(w->side_tabs()->width() <= side_before);  // given back what it lost, no more
  QVERIFY(w->scene_stack()->width() >= 600);
  // Wider again: the same layout as before (the side kept 145 px more, the scene lost them).
  w->resize(1580, 960);
  QTRY_COMPARE(w->width(), 1580);
  QCoreApplication::processEvents();
  QVERIFY2(std::abs(w->side_tabs()->width() - side_before) <= 2,
           qPrintable(QStringLiteral("side %1 px, before %2").arg(w->side_tabs()->width()).arg(side_before)));
  // Narrower, then wider than ever (a maximise): the side as a window made that wide at once has
  // it, not held at its old width.
  auto direct = make_window();
  direct->resize(1580, 960);
  direct->show();
  QVERIFY(QTest::qWaitForWindowExposed(direct.get()));
  direct->resize(1900, 960);
  QTRY_COMPARE(direct->width(), 1900);
  w->resize(1280, 720);
  QTRY_COMPARE(w->width(), 1280);
  w->resize(1900, 960);
  QTRY_COMPARE(w->width(), 1900);
  QCoreApplication::processEvents();
  QVERIFY2(std::abs(w->side_tabs()->width() - direct->side_tabs()->width()) <= 4,
           qPrintable(QStringLiteral("side %1 px, made wide at once %2").arg(w->side_tabs()->width()).arg(direct->side_tabs()->width())));
}

// Under 1400 px the status bar leaves out the time, distance and budget (the overlay has them),
// so that a message has room: at 1280 px a fall's message lost where its video went. While a
// trial that ended waits its second for the restart, the speed says so (it read "running").
void MainWindowTest::the_status_bar_leaves_room_and_says_a_restart_is_coming() {
  gui::MainWindow w(model_params(), default_controller(), short_budget_options(/*auto_restart=*/true));
  w.resize(1280, 720);
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
  auto* time = w.statusBar()->findChild<QLabel*>(QStringLiteral("status_time"));
  auto* speed = w.statusBar()->findChild<QLabel*>(QStringLiteral("status_speed"));
  QVERIFY(time && speed);
  QTRY_VERIFY(!time->isVisible());
  QTRY_VERIFY_WITH_TIMEOUT(speed->text().contains(QStringLiteral("the trial has ended: restarting")), 20000);
  QVERIFY2(!speed->text().contains(QStringLiteral("running")), qPrintable(speed->text()));
  // While a message shows, the walker's name gives it its room (a message was cut off where
  // the name began); a message longer still is whole in the bar's tooltip.
  auto* name = w.statusBar()->findChild<QLabel*>(QStringLiteral("status_controller"));
  QVERIFY(name);
  w.statusBar()->clearMessage();  // the trial's end may have said something
  QVERIFY(name->isVisible());
  const QString long_message = QStringLiteral("opened x.json: ") + QString(300, QLatin1Char('a'));
  w.statusBar()->showMessage(long_message);
  QCOMPARE(w.statusBar()->toolTip(), long_message);
  QVERIFY(!name->isVisible());
  // Cut off against the speed, it keeps the name's gap (it ran into "1×": "…aa1×").
  QVERIFY(speed->contentsMargins().left() >= name->contentsMargins().left());
  QVERIFY(name->contentsMargins().left() >= 8);
  w.resize(1580, 960);
  QTRY_COMPARE(w.width(), 1580);
  QVERIFY(!time->isVisible());  // and the time, at a width that has it
  w.statusBar()->clearMessage();
  QTRY_VERIFY(time->isVisible());
  QVERIFY(name->isVisible());
  w.statusBar()->showMessage(long_message, 50);  // a message that times out
  QVERIFY(!name->isVisible());
  QTRY_VERIFY(name->isVisible() && time->isVisible());
  // A short message leaves them (a restart's, after every trial of a walker that falls often,
  // had kept the name and its provenance out of sight), and the name still ends clear of it.
  w.statusBar()->showMessage(QStringLiteral("restarted after the fall (the hip too low)"));
  QVERIFY(name->isVisible() && time->isVisible());
  QCoreApplication::processEvents();
  const int message_end = w.statusBar()->fontMetrics().horizontalAdvance(w.statusBar()->currentMessage());
  QVERIFY2(name->mapTo(w.statusBar(), QPoint(0, 0)).x() > message_end,
           qPrintable(QStringLiteral("the name at %1 px, the message to %2").arg(name->mapTo(w.statusBar(), QPoint(0, 0)).x()).arg(message_end)));
  w.resize(1280, 720);  // narrower, where that message and the fields no longer fit together
  QTRY_COMPARE(w.width(), 1280);
  w.statusBar()->showMessage(QStringLiteral("restarted after the fall (the hip too low); ") + QString(150, QLatin1Char('b')));
  QVERIFY(!name->isVisible());
}

// On a 1280 × 720 screen the Evolution panel was 180 px of a taller page, its Start button,
// progress bar and status (where "cannot start: ..." is said) reached only by scrolling, its
// chart cut off sideways. Chosen, it now takes the height it needs from the scene (which keeps
// at least 180 px) and nothing scrolls; the user's split comes back with the next page.
void MainWindowTest::the_evolution_panel_shows_whole_at_1280x720() {
  auto w = make_window();
  w->resize(1280, 720);
  w->show();
  QVERIFY(QTest::qWaitForWindowExposed(w.get()));
  QTRY_COMPARE(w->width(), 1280);
  QTabWidget* tabs = w->bottom_tabs();
  tabs->setCurrentIndex(0);  // the telemetry
  QCoreApplication::processEvents();
  const QList<int> split = w->scene_split()->sizes();
  // Where the tab bar is on the window: it stays there as the page borrows height, so that the
  // next tab is where it was (with the tabs on top, the bar jumped up under the mouse).
  const QTabBar* bar = tabs->tabBar();
  const int bar_top = bar->mapTo(w.get(), QPoint(0, 0)).y();
  const int page = bottom_page_of(*w, w->evolution_panel());
  QVERIFY(page >= 0);
  tabs->setCurrentIndex(page);
  const auto* area = qobject_cast<QScrollArea*>(tabs->widget(page));
  QTRY_VERIFY(w->scene_split()->sizes() != split);
  QCoreApplication::processEvents();
  QVERIFY2(area->verticalScrollBar()->maximum() == 0,
           qPrintable(QStringLiteral("scrolls %1 px down").arg(area->verticalScrollBar()->maximum())));
  QVERIFY2(area->horizontalScrollBar()->maximum() == 0,
           qPrintable(QStringLiteral("scrolls %1 px sideways").arg(area->horizontalScrollBar()->maximum())));
  QVERIFY(w->scene_stack()->height() >= 150);
  QVERIFY(w->scene_split()->sizes().value(0) >= 200);
  QCOMPARE(bar->mapTo(w.get(), QPoint(0, 0)).y(), bar_top);
  tabs->setCurrentIndex(0);
  QCOMPARE(w->scene_split()->sizes(), split);
  // A window resized while the page shows: the page still fits, and leaving it still gives the
  // scene back its share (the borrowed split was kept for good once a resize changed it).
  tabs->setCurrentIndex(page);
  QTRY_VERIFY(w->scene_split()->sizes() != split);
  w->resize(1280, 760);
  QTRY_COMPARE(w->height(), 760);
  QTest::qWait(50);
  QVERIFY2(area->verticalScrollBar()->maximum() == 0,
           qPrintable(QStringLiteral("scrolls %1 px down").arg(area->verticalScrollBar()->maximum())));
  const int scene_on_page = w->scene_split()->sizes().value(0);
  tabs->setCurrentIndex(0);
  QVERIFY2(w->scene_split()->sizes().value(0) > scene_on_page + 50,
           qPrintable(QStringLiteral("scene %1 px on the page, %2 after").arg(scene_on_page).arg(w->scene_split()->sizes().value(0))));
}

// The Evolution page borrows height for its lines, and holds it while they change: a result
// line one line shorter than the last gave height back, and the panel's buttons moved 55 px
// under the mouse. An error's bar over the scene leaves it whole.
void MainWindowTest::the_evolution_page_holds_still_as_its_lines_change() {
  auto w = make_window();
  w->resize(1280, 720);
  w->show();
  QVERIFY(QTest::qWaitForWindowExposed(w.get()));
  QTabWidget* tabs = w->bottom_tabs();
  const int page = bottom_page_of(*w, w->evolution_panel());
  QVERIFY(page >= 0);
  tabs->setCurrentIndex(page);
  const auto* area = qobject_cast<QScrollArea*>(tabs->widget(page));
  QTest::qWait(50);
  const auto fits = [&] { return area->verticalScrollBar()->maximum() == 0; };
  QTRY_VERIFY(fits());
  // The error bar comes and goes: the page fits all the while.
  QTemporaryDir dir;
  const QString garbage = dir.filePath(QStringLiteral("garbage.json"));
  std::ofstream(garbage.toStdString()) << "{ this is not json";
  QVERIFY(!w->open_controller(garbage));
  QVERIFY(w->message_bar()->isVisible());
  QTest::qWait(50);
  QTRY_VERIFY2(fits(), qPrintable(QStringLiteral("scrolls %1 px with the bar").arg(area->verticalScrollBar()->maximum())));
  w->message_bar()->hide();
  QTest::qWait(50);
  QTRY_VERIFY(fits());
  // A result of three lines, then one of one: the page grows for the first and holds.
  emit w->evolution().run_finished(false, QStringLiteral(" a long result").repeated(24));
  QTest::qWait(50);
  QTRY_VERIFY(fits());
  const QList<int> tall = w->scene_split()->sizes();
  const int start_y = w->evolution_panel()->start_button()->mapTo(w.get(), QPoint(0, 0)).y();
  emit w->evolution().run_finished(false, QStringLiteral("short"));
  QTest::qWait(50);
  QCOMPARE(w->scene_split()->sizes(), tall);
  QCOMPARE(w->evolution_panel()->start_button()->mapTo(w.get(), QPoint(0, 0)).y(), start_y);
  // Another page and back: the user's split, and the page as it needs.
  tabs->setCurrentIndex(0);
  tabs->setCurrentIndex(page);
  QTRY_VERIFY(fits());
}

// On a 1280 × 720 screen (a 1280 × 680 window under its title bar) a result of two lines
// scrolled the Evolution page, its Prune and Tournament rows under the fold: the page is a line
// shorter ("from the current controller" beside "Terrains each", the chart without a title),
// and its chart's plot no smaller; with the dropped links' line too, the scene gives down to
// its 180 px.
void MainWindowTest::a_two_line_result_fits_a_1280x720_screen() {
  auto w = make_window();
  w->resize(1280, 680);
  w->show();
  QVERIFY(QTest::qWaitForWindowExposed(w.get()));
  QTRY_COMPARE(w->height(), 680);
  QTabWidget* tabs = w->bottom_tabs();
  const int page = bottom_page_of(*w, w->evolution_panel());
  QVERIFY(page >= 0);
  tabs->setCurrentIndex(page);
  const auto* area = qobject_cast<QScrollArea*>(tabs->widget(page));
  QTest::qWait(50);
  QTRY_VERIFY(area->verticalScrollBar()->maximum() == 0);
  // The line saying what a run would drop of the live walker's links, when it comes, borrows
  // its height too (it came without it, and the page scrolled); then a result of two lines.
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/sil.json"))));
  QTest::qWait(50);
  widgets::EvolutionSettings fil = w->evolution_panel()->settings();  // SIL, the walker's
  fil.topology = control::Topology::kFIL;
  fil.from_current = true;
  w->evolution_panel()->set_settings(fil);
  QTRY_VERIFY(!w->evolution_panel()->dropped_links_text().isEmpty());
  QTest::qWait(50);
  QTRY_VERIFY2(area->verticalScrollBar()->maximum() == 0,
               qPrintable(QStringLiteral("scrolls %1 px with the dropped links' line").arg(area->verticalScrollBar()->maximum())));
  // With it, a result of two lines (both at once had scrolled the page 8 px: the scene kept
  // 200 px).
  emit w->evolution().run_finished(false, QStringLiteral(" a long result").repeated(12));
  QTest::qWait(50);
  const QLabel* status = nullptr;
  for (const QLabel* label : w->evolution_panel()->findChildren<QLabel*>())
    if (label->text().contains(QStringLiteral("a long result"))) status = label;
  QVERIFY(status);
  QVERIFY2(status->height() >= 2 * status->fontMetrics().lineSpacing(), "the result is not two lines");
  QVERIFY2(status->height() < 3 * status->fontMetrics().lineSpacing(), "the result is more than two lines");
  QTRY_VERIFY2(area->verticalScrollBar()->maximum() == 0,
               qPrintable(QStringLiteral("scrolls %1 px").arg(area->verticalScrollBar()->maximum())));
  QVERIFY(!w->evolution_panel()->dropped_links_text().isEmpty());
  QVERIFY2(w->scene_view()->height() >= 180, qPrintable(QString::number(w->scene_view()->height())));
  const QRectF plot = w->evolution_panel()->chart()->chart()->plotArea();
  QVERIFY2(plot.height() >= 60, qPrintable(QStringLiteral("the plot is %1 px tall").arg(plot.height())));
}

// A size saved on a larger screen comes back fitted to the screen there is: a walkthrough's
// 1198 × 728 from a 1024 × 768 session reopened on a 1280 × 720 screen at y = 40, its status
// bar under the screen's edge.
void MainWindowTest::a_saved_geometry_is_fitted_to_a_smaller_screen() {
  const QRect screen(0, 0, 1280, 720);
  const QRect fitted = gui::fitted_to_screen(QRect(10, 40, 1198, 728), screen);
  QCOMPARE(fitted.size(), QSize(1198, 680));
  QCOMPARE(fitted.y(), 0);  // the frame's top on the screen's
  QVERIFY(fitted.y() + fitted.height() + 40 <= screen.height());  // and its bottom edge on it
  // A window that fits stays where it is, as it is.
  QCOMPARE(gui::fitted_to_screen(QRect(100, 50, 1000, 600), screen), QRect(100, 50, 1000, 600));
  // Off the right edge of the screen: moved back in, whole.
  QCOMPARE(gui::fitted_to_screen(QRect(1500, 50, 800, 600), screen), QRect(460, 50, 800, 600));
  // A second screen to the right of the first: fitted inside that one.
  const QRect second(1280, 0, 1024, 768);
  QCOMPARE(gui::fitted_to_screen(QRect(1300, 100, 1600, 1000), second), QRect(1280, 0, 1004, 728));
}

}  // namespace walklab::test

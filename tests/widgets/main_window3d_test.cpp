// The main window with a 3D controller, end to end: opening one switches to the 3D thread and
// the orbit view, playback and the connection matrix reach the 3D trial, a drag orbits the
// camera, and a 2D controller brings the 2D walker back.
#include "main_window3d_test.hpp"

#include <QRadioButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QTabWidget>
#include <QLabel>
#include <QSlider>
#include <QStackedWidget>
#include <QTemporaryDir>
#include <QToolButton>
#include <QUndoStack>
#include <cmath>
#include <numbers>
#include <filesystem>

#include "analysis/push_recovery3d.hpp"
#include "gui_fixture.hpp"
#include "widgets/connection_matrix.hpp"
#include "widgets/history_bar.hpp"
#include "widgets/controller_model.hpp"
#include "widgets/evolution_panel.hpp"
#include "widgets/network_diagram.hpp"
#include "widgets/playback_bar.hpp"
#include "widgets/pd_tuner.hpp"
#include "widgets/push_panel.hpp"
#include "widgets/motor_cost_table.hpp"
#include "widgets/telemetry_plot.hpp"

#include <QDoubleSpinBox>
#include <QPushButton>
#include <QStatusBar>
#include "widgets/scene_view.hpp"
#include "widgets/scene_view3d.hpp"

namespace walklab::test {

namespace {
QString controller_3d() {
  return QString::fromStdString(asset("controllers/3d-bootstrap.json"));
}
QString controller_2d() {
  return QString::fromStdString(asset("controllers/lpd.json"));
}

/// Posts a command to the 3D thread and waits until it is applied (and published).
void apply3d(gui::MainWindow& w, gui::Command3D c) {
  QVERIFY(w.simulation3d() != nullptr);
  const auto seq = w.simulation3d()->post(std::move(c));
  QVERIFY(w.simulation3d()->wait_applied(seq));
}
}  // namespace

void MainWindow3DTest::opening_3d_controller_shows_moving_3d_frame() {
  auto w = make_window();
  w->show();
  QVERIFY(QTest::qWaitForWindowExposed(w.get()));
  QVERIFY(!w->is_3d());
  QVERIFY(w->open_controller(controller_3d()));
  QVERIFY(w->is_3d());
  QCOMPARE(w->scene_stack()->currentWidget(), static_cast<QWidget*>(w->scene_view3d()));
  QCOMPARE(w->controller_model().controller().model, std::string("3d"));
  QCOMPARE(w->simulation3d()->snapshot()->controller.model, std::string("3d"));
  QVERIFY(w->simulation3d()->snapshot()->paused);  // as the 2D trial was
  // Every tool works on the 3D walker: the push panel sideways too, the evolution panel, and the
  // PD tuner on the angle-mode networks' gains.
  QVERIFY(w->push_panel()->isEnabled());
  QVERIFY(w->push_panel()->sideways()->isEnabled());
  QVERIFY(w->evolution_panel()->isEnabled());
  QVERIFY(w->pd_tuner()->isEnabled());
  {
    const double kp0 = w->controller_model().controller().networks[0].kp;
    QVERIFY(std::abs(w->pd_tuner()->spin_box(0, widgets::PdTuner::kKp)->value() - kp0) < 0.01);
    w->pd_tuner()->spin_box(0, widgets::PdTuner::kKp)->setValue(kp0 + 7.0);
    const double kp = w->controller_model().controller().networks[0].kp;
    QTRY_COMPARE(w->simulation3d()->snapshot()->controller.networks[0].kp, kp);
    w->pd_tuner()->spin_box(0, widgets::PdTuner::kSetPoint)->setValue(0.25);
    const int bias = w->controller_model().controller().bias_input();
    QCOMPARE(w->controller_model().controller().networks[0].walk[bias], 0.25);
    // The 3D walker has no gait initiation (t_init 0, not editable): its unused W_init moves
    // with W_walk.
    QCOMPARE(w->controller_model().controller().t_init, 0.0);
    QVERIFY(!w->findChild<QDoubleSpinBox*>(QStringLiteral("t_init"))->isEnabled());
    QCOMPARE(w->controller_model().controller().networks[0].init[bias], 0.25);
    QTRY_COMPARE(w->simulation3d()->snapshot()->controller.networks[0].walk[bias], 0.25);
    w->controller_model().undo_stack()->undo();
    w->controller_model().undo_stack()->undo();
    QTRY_COMPARE(w->simulation3d()->snapshot()->controller.networks[0].kp, kp0);
  }
  settle_layout(w->scene_view3d());  // around the 3D matrix (seven networks, 26 inputs)

  apply3d(*w, gui::cmd::Step{200});  // 0.2 s
  w->refresh();
  const QImage first = w->scene_view3d()->grab().toImage();
  const auto s0 = w->simulation3d()->snapshot();
  QVERIFY(first.width() > 100 && first.height() > 100);
  QVERIFY2(distinct_colours(first) > 20, "the 3D scene is blank");
  QVERIFY(!w->scene_view3d()->frame().isNull());

  // The playback bar's Step: 10 ms, ten 1-ms steps of the 3D walker.
  QTest::mouseClick(w->playback()->step_button(), Qt::LeftButton);
  QTRY_COMPARE(w->simulation3d()->snapshot()->total_steps, s0->total_steps + 10);

  // Cost by motor: the 3D walker's seven motors, hip adduction the last, and their total.
  w->refresh();
  QCOMPARE(w->motor_costs()->rows(), 8);
  QVERIFY(w->motor_costs()->value(7, widgets::MotorCostTable::kTorqueCost) > 0.0);

  // Telemetry: the 3D walker's channels, filled from its record as it steps.
  QVERIFY(w->telemetry()->isEnabled());
  QVERIFY(w->telemetry()->three_d());
  QCOMPARE(static_cast<int>(w->telemetry()->shown_channels().size()), 5);
  w->refresh();
  w->telemetry()->redraw();
  const int right_knee = 1;  // TelemetryPlot::channels_3d() order
  QVERIFY2(w->telemetry()->point_count(right_knee) >= 20,
           qPrintable(QString::number(w->telemetry()->point_count(right_knee))));
  widgets::SimSample3D sample;
  sample.sensors.q[biped3d::kRightKnee] = -0.4;
  sample.sensors.q[biped3d::kHipY] = 0.12;
  sample.step.motor.hip_adduction = 3.5;
  sample.external_force = 40.0;
  QCOMPARE(widgets::TelemetryPlot::channel_value_3d(right_knee, sample), -0.4);
  const int channels = static_cast<int>(widgets::TelemetryPlot::channels_3d().size());
  QCOMPARE(widgets::TelemetryPlot::channel_value_3d(channels - 2, sample), 0.12);  // hip sideways
  QCOMPARE(widgets::TelemetryPlot::channel_value_3d(channels - 1, sample), 40.0);  // push / drag force
  QCOMPARE(widgets::TelemetryPlot::channel_value_3d(17, sample), 3.5);  // hip adduction torque
  // Export: the 3D walker's channels, a row a recorded sample.
  {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("telemetry3d.csv"));
    QVERIFY(w->export_telemetry(path));
    const std::vector<QStringList> rows = read_csv(path);
    QVERIFY(rows.size() >= 21);
    QCOMPARE(rows[0].size(), static_cast<qsizetype>(channels + 1));
    const auto last = w->simulation3d()->history().at(rows.size() - 2);
    QVERIFY(last.has_value());
    QVERIFY(std::abs(rows.back()[right_knee + 1].toDouble() -
                     widgets::TelemetryPlot::channel_value_3d(right_knee, *last)) < 1e-6);
  }

  // The history bar scrubs the 3D trial: a recorded moment, then back to live.
  QVERIFY(w->history_bar()->isEnabled());
  QVERIFY(w->history_bar()->slider()->maximum() >= 20);
  w->history_bar()->slider()->setValue(5);
  QTRY_COMPARE(w->simulation3d()->snapshot()->viewing, 5LL);
  w->refresh();
  QTest::mouseClick(w->history_bar()->live_button(), Qt::LeftButton);
  QTRY_COMPARE(w->simulation3d()->snapshot()->viewing, -1LL);
  w->refresh();

  // Push: a sideways push from the panel reaches the 3D trial and acts in its next steps.
  QVERIFY(w->show_tab(w->push_panel()));
  w->push_panel()->sideways()->setValue(150);
  QTest::mouseClick(w->push_panel()->push_button(), Qt::LeftButton);
  QTRY_COMPARE(w->simulation3d()->snapshot()->pending_pushes, 1);
  apply3d(*w, gui::cmd::Step{20});
  QVERIFY(w->simulation3d()->snapshot()->pushing);
  // Where the 3D walker is pushed, whatever the 2D field says (it may be left at "hip").
  QVERIFY2(w->statusBar()->currentMessage().contains(QStringLiteral("150 N to the left on the torso")),
           qPrintable(w->statusBar()->currentMessage()));

  apply3d(*w, gui::cmd::Step{400});
  w->refresh();
  const QImage second = w->scene_view3d()->grab().toImage();
  QCOMPARE(second.size(), first.size());
  const auto s1 = w->simulation3d()->snapshot();
  const double moved = (s1->scene.hip - s0->scene.hip).norm();
  QVERIFY2(moved > 0.02, "the walker did not move");
  QVERIFY2(differing_pixels(first, second) > 500, "the image did not change as the walker moved");

  // The roughness beside the slider is Appendix A's r of the live terrain.
  QCOMPARE(w->playback()->roughness_label()->text(),
           QStringLiteral("r = %1").arg(s1->roughness, 0, 'f', 3));
  // The network diagram reads the 3D inputs: the torso pitch swung between the two frames, and
  // the hip adduction network's roll link gets a width; a pruned link has none.
  widgets::NetworkDiagram* diagram = w->network_diagram();
  QVERIFY(diagram->isEnabled());
  const control::Controller& c3 = s1->controller;
  const auto input = [&](const char* name) {
    return static_cast<int>(std::find(c3.input_names.begin(),
                                      c3.input_names.begin() + c3.input_count, std::string(name)) -
                            c3.input_names.begin());
  };
  QVERIFY2(diagram->input_spread(input("body_angle")) > 0.0,
           "no torso pitch spread over two frames");
  const int adduction = c3.network_count - 1, roll = input("body_roll_angle");
  QVERIFY(c3.networks[adduction].mask[roll] && c3.networks[adduction].walk[roll] != 0.0);
  QVERIFY(diagram->input_spread(roll) > 0.0);
  QVERIFY(std::abs(diagram->contribution(adduction, roll) -
                   std::abs(c3.networks[adduction].walk[roll]) * diagram->input_spread(roll)) <
          1e-12);
  for (int i = 0; i < s1->controller.input_count; ++i)
    if (!s1->controller.networks[0].mask[i]) QCOMPARE(diagram->contribution(0, i), 0.0);
  // Its networks put out desired angles, not torques; and it has no gait initiation, so the
  // matrix offers no initiation weights.
  QVERIFY2(diagram->scale_text().endsWith(QStringLiteral(" rad")), qPrintable(diagram->scale_text()));
  auto* init_weights = w->findChild<QRadioButton*>(QStringLiteral("weights_init"));
  QVERIFY(init_weights && !init_weights->isEnabled() && !init_weights->isChecked() && !init_weights->isVisible());

  // WALKLAB_SCREENSHOT=file.png: the whole window with an evolved 3D walker walking (this test's
  // pushed walker falls), for the README's picture.
  if (const QString shot = qEnvironmentVariable("WALKLAB_SCREENSHOT"); !shot.isEmpty()) {
    auto fresh = make_window();
    fresh->resize(1600, 1000);
    fresh->show();
    QVERIFY(QTest::qWaitForWindowExposed(fresh.get()));
    QVERIFY(fresh->open_controller(QString::fromStdString(asset("controllers/3d-sil.json"))));
    for (int frame = 0; frame < 60; ++frame) {  // 3 s, refreshed as the window's timer would
      apply3d(*fresh, gui::cmd::Step{50});
      fresh->refresh();
    }
    QTest::qWait(50);  // the status bar lays out its new text
    QVERIFY(fresh->grab().save(shot));
  }
}

void MainWindow3DTest::drag_orbits_wheel_zooms_double_click_resets() {
  auto w = make_window();
  w->show();
  QVERIFY(QTest::qWaitForWindowExposed(w.get()));
  QVERIFY(w->open_controller(controller_3d()));
  settle_layout(w->scene_view3d());
  apply3d(*w, gui::cmd::Step{100});
  w->refresh();
  widgets::SceneView3D* view = w->scene_view3d();
  const render::OrbitCamera start = view->camera();
  const QImage before = view->grab().toImage();

  // Drag on the sky (above the walker): a drag on a body would pull it instead.
  const QPoint centre = view->rect().center();
  const QPoint sky(view->width() / 8, view->height() / 8);
  QVERIFY(!view->pick(sky));
  QTest::mousePress(view, Qt::LeftButton, {}, sky);
  QTest::mouseMove(view, sky + QPoint(40, 0));
  QTest::mouseMove(view, sky + QPoint(80, 10));
  QTest::mouseRelease(view, Qt::LeftButton, {}, sky + QPoint(80, 10));
  const render::OrbitCamera turned = view->camera();
  QVERIFY2(std::abs(turned.azimuth - start.azimuth) > 0.3, "the drag did not orbit");
  QVERIFY(turned.elevation > start.elevation);             // dragged down: the camera rose
  QVERIFY((turned.target - start.target).norm() < 1e-12);  // still on the hip
  const QImage after = view->grab().toImage();
  QVERIFY2(differing_pixels(before, after) > 1000, "the orbit did not change the frame");

  // The wheel zooms in; following the walker keeps the user's view.
  QWheelEvent wheel(QPointF(centre), view->mapToGlobal(QPointF(centre)), QPoint(), QPoint(0, 240),
                    Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(view, &wheel);
  QVERIFY(view->camera().distance < turned.distance);
  apply3d(*w, gui::cmd::Step{200});
  w->refresh();
  QCOMPARE(view->camera().azimuth, turned.azimuth);
  QVERIFY((view->camera().target - start.target).norm() > 1e-4);  // it followed the hip

  // A double click: the default view again.
  QTest::mouseDClick(view, Qt::LeftButton, {}, centre);
  QVERIFY(!view->user_view());
  QCOMPARE(view->camera().azimuth, start.azimuth);
  QCOMPARE(view->camera().distance, start.distance);
}

// Pressing on the torso grabs it (the view picks the body under the cursor) and moving the
// cursor sideways pulls the walker that way through the 3D thread, with the spring drawn;
// releasing lets go, and the camera never orbited.
void MainWindow3DTest::drag_on_body_pulls_3d_walker() {
  auto w = make_window();
  w->show();
  QVERIFY(QTest::qWaitForWindowExposed(w.get()));
  QVERIFY(w->open_controller(controller_3d()));
  settle_layout(w->scene_view3d());
  w->refresh();
  widgets::SceneView3D* view = w->scene_view3d();
  const biped3d::Vec3 torso = view->scene().shapes[biped3d::kTorso].centre;
  const QPointF grab = view->world_to_widget(torso);
  const std::optional<biped3d::SceneHit> hit = view->pick(grab);
  QVERIFY(hit.has_value());
  QCOMPARE(hit->shape, static_cast<int>(biped3d::kTorso));
  // The same trial without the pull, from the same start.
  apply3d(*w, gui::cmd::Step{200});
  const biped3d::Vec3 plain_hip = w->simulation3d()->snapshot()->scene.hip;
  apply3d(*w, gui::cmd::Reset{});
  w->refresh();
  const QImage before = view->grab().toImage();

  const QPointF aside = grab + QPointF(view->width() / 20.0, 0.0);
  QMouseEvent press(QEvent::MouseButtonPress, grab, view->mapToGlobal(grab), Qt::LeftButton,
                    Qt::LeftButton, {});
  QApplication::sendEvent(view, &press);
  QMouseEvent move(QEvent::MouseMove, aside, view->mapToGlobal(aside), Qt::NoButton,
                   Qt::LeftButton, {});
  QApplication::sendEvent(view, &move);
  // The press and the move reach the thread as two commands: wait for a snapshot after both.
  const auto pull_length = [&w] {
    const auto s = w->simulation3d()->snapshot();
    return s->dragging ? (s->drag_target - s->drag_point).norm() : 0.0;
  };
  QTRY_VERIFY(pull_length() > 0.1);
  const auto held = w->simulation3d()->snapshot();
  const biped3d::Vec3 pull = held->drag_target - held->drag_point;
  QVERIFY2(pull.norm() > 0.1 && pull.norm() < 0.3, qPrintable(QString::number(pull.norm())));
  w->refresh();
  QVERIFY2(differing_pixels(before, view->grab().toImage()) > 50, "no spring drawn");
  apply3d(*w, gui::cmd::Step{200});
  const auto pulled = w->simulation3d()->snapshot();
  QMouseEvent release(QEvent::MouseButtonRelease, aside, view->mapToGlobal(aside), Qt::LeftButton,
                      Qt::NoButton, {});
  QApplication::sendEvent(view, &release);
  QTRY_VERIFY(!w->simulation3d()->snapshot()->dragging);
  QVERIFY(!pulled->scene.fell);
  const double moved = (pulled->scene.hip - plain_hip).dot(pull.normalized());
  QVERIFY2(moved > 0.01, qPrintable(QStringLiteral("the hip moved %1 m along the pull").arg(moved)));
  QVERIFY(!view->user_view());  // a drag on a body pulls, it does not orbit
}

void MainWindow3DTest::opening_2d_controller_returns_to_2d_view() {
  auto w = make_window();
  w->resize(1600, 1000);
  w->show();
  QVERIFY(QTest::qWaitForWindowExposed(w.get()));
  const int side_2d = w->side_tabs()->width();
  QVERIFY(w->open_controller(controller_3d()));
  settle_layout(w->scene_view3d());
  QVERIFY(w->is_3d());
  // The 3D matrix (twice the inputs) shows whole: the side panel widened, no sideways scrolling.
  QScrollArea* area = nullptr;
  for (QWidget* p = w->matrix(); p && !area; p = p->parentWidget()) area = qobject_cast<QScrollArea*>(p);
  QVERIFY(area);
  QTRY_VERIFY(w->side_tabs()->width() >= w->matrix()->readable_size().width());
  QTRY_COMPARE(area->horizontalScrollBar()->maximum(), 0);
  QVERIFY(!w->matrix()->compact());  // and with room for its names, not the 1024 px layout
  // Step to step measures the 2D walker's strikes: its tab is off in 3D, and says why.
  QTabWidget* tabs = w->bottom_tabs();
  int steps_tab = -1;
  for (int i = 0; i < tabs->count(); ++i)
    if (tabs->tabText(i) == QStringLiteral("Step to step")) steps_tab = i;
  QVERIFY(steps_tab >= 0);
  QVERIFY(!tabs->isTabEnabled(steps_tab));
  QVERIFY(tabs->tabToolTip(steps_tab).startsWith(QStringLiteral("2D only")));
  // New terrain in 3D: the roughness means r (0.01 × the slider).
  apply3d(*w, gui::cmd::NewTerrain{5, 0.01});
  w->refresh();

  QVERIFY(w->open_controller(controller_2d()));
  QVERIFY(!w->is_3d());
  QVERIFY(tabs->isTabEnabled(steps_tab));
  QTRY_COMPARE(w->side_tabs()->width(), side_2d);  // the 2D layout back
  QVERIFY(w->simulation3d() == nullptr);
  QCOMPARE(w->scene_stack()->currentWidget(), static_cast<QWidget*>(w->scene_view()));
  QVERIFY(w->push_panel()->isEnabled());
  QVERIFY(!w->push_panel()->sideways()->isEnabled());  // a planar walker has no sideways
  QVERIFY(!w->telemetry()->three_d());
  QVERIFY(w->evolution_panel()->isEnabled());
  QVERIFY(w->pd_tuner()->isEnabled());
  QTRY_COMPARE(w->simulation().snapshot()->controller.model, std::string("2d"));

  // The 2D walker steps and draws again.
  const auto s = reset_and_step(*w, 1500);
  QVERIFY(s->result.time > 0.29);
  w->refresh();
  const QImage image = w->scene_view()->grab().toImage();
  QVERIFY2(distinct_colours(image) > 20, "the 2D scene is blank");

  // Undo goes back to the 3D controller, and so to the 3D walker.
  w->controller_model().undo_stack()->undo();
  QVERIFY(w->is_3d());
  QCOMPARE(w->simulation3d()->snapshot()->controller.model, std::string("3d"));
}

void MainWindow3DTest::record_writes_3d_video() {
  auto w = make_window();
  QVERIFY(w->open_controller(controller_3d()));
  QTemporaryDir dir;
  gui::cmd::StartRecording spec;
  spec.path = dir.filePath(QStringLiteral("walk3d.mp4")).toStdString();
  spec.width = 320;
  spec.height = 240;
  spec.fps = 30;
  w->start_recording(spec);
  QTRY_VERIFY(w->simulation3d()->snapshot()->recording);
  const std::string written = w->simulation3d()->snapshot()->recording_path;
  apply3d(*w, gui::cmd::Step{600});  // 0.6 s: 18 frames at 30 fps of simulated time
  QVERIFY(w->simulation3d()->snapshot()->recorded_frames >= 17);
  w->refresh();
  QVERIFY(w->stop_record_action()->isEnabled());
  w->stop_recording();
  QTRY_VERIFY(!w->simulation3d()->snapshot()->recording);
  QVERIFY(std::filesystem::file_size(written) > 1000);
  w->refresh();
  QVERIFY(w->record_action()->isEnabled());
  QVERIFY(w->is_3d());
}

void MainWindow3DTest::matrix_click_toggles_link_in_3d_simulation() {
  auto w = make_window();
  w->show();
  QVERIFY(QTest::qWaitForWindowExposed(w.get()));
  QVERIFY(w->open_controller(controller_3d()));
  settle_layout(w->scene_view3d());
  const control::Controller& c = w->controller_model().controller();
  QCOMPARE(c.input_count, 26);
  // A prunable link of the hip adduction network (the seventh, 3D only), and one of network 1.
  auto* matrix = w->matrix();
  for (const int n : {6, 0}) {
    int i = 0;
    while (i < c.input_count && !c.prunable(n, i)) ++i;
    QVERIFY(i < c.input_count);
    const bool was = w->simulation3d()->snapshot()->controller.networks[n].mask[i];
    const QRect cell = matrix->cell_rect(n, i);
    QVERIFY2(matrix->rect().contains(cell.center()), "the 3D matrix does not fit its widget");
    QTest::mouseClick(matrix, Qt::LeftButton, {}, cell.center());
    QTRY_COMPARE(w->simulation3d()->snapshot()->controller.networks[n].mask[i], !was);
    QCOMPARE(w->controller_model().controller().networks[n].mask[i], !was);
    QVERIFY(w->is_3d());
  }
  // A weight typed into the matrix reaches the 3D trial too.
  const int bias = c.bias_input();
  const double old_bias = c.networks[0].walk[bias];
  w->controller_model().set_weight(0, bias, old_bias + 0.25);
  QTRY_COMPARE(w->simulation3d()->snapshot()->controller.networks[0].walk[bias], old_bias + 0.25);
}

// Simulation → Ghost in 3D: another 3D walker walks beside the live one, drawn in the view and
// named in the status bar; a 2D file is refused; No ghost takes it away.
void MainWindow3DTest::ghost_walks_beside_the_3d_walker() {
  auto w = make_window();
  w->show();
  QVERIFY(QTest::qWaitForWindowExposed(w.get()));
  QVERIFY(w->open_controller(controller_3d()));
  apply3d(*w, gui::cmd::Step{300});
  w->refresh();
  const QImage alone = w->scene_view3d()->grab().toImage();
  QVERIFY(!w->scene_view3d()->ghost());
  QVERIFY(w->ghost_from_file(QString::fromStdString(asset("controllers/3d-sil.json"))));
  apply3d(*w, gui::cmd::Step{300});  // the same 0.3 s of the new trial, the ghost beside it
  w->refresh();
  const auto s = w->simulation3d()->snapshot();
  QVERIFY(s->ghost.has_value());
  QVERIFY(w->scene_view3d()->ghost().has_value());
  QCOMPARE(w->scene_view3d()->ghost()->controller_name, std::string("3d-sil.json"));
  QVERIFY(s->ghost_result && std::abs(s->ghost_result->time - s->time) < 1e-9);
  QVERIFY2(differing_pixels(alone, w->scene_view3d()->grab().toImage()) > 100, "the ghost is not drawn");
  QVERIFY2(w->ghost_text().startsWith(QStringLiteral("ghost 3d-sil.json: ")), qPrintable(w->ghost_text()));
  // A 2D walker cannot be the 3D walker's ghost; the ghost there stays.
  QVERIFY(!w->ghost_from_file(controller_2d()));
  QVERIFY(w->simulation3d()->snapshot()->ghost.has_value());
  w->clear_ghost();
  apply3d(*w, gui::cmd::Step{1});
  w->refresh();
  QVERIFY(!w->scene_view3d()->ghost());
  QVERIFY(w->ghost_text().isEmpty());
}

// In a 1580 × 960 window (a 1600 × 1000 screen's) the 3D walker's matrix and diagram show
// together without scrolling, and still do while its links are compared with another 3D
// walker's (the comparison's line above the matrix pushed the diagram below the fold).
void MainWindow3DTest::comparing_keeps_the_matrix_and_diagram_in_view() {
  auto w = make_window();
  w->resize(1580, 960);
  w->show();
  QVERIFY(QTest::qWaitForWindowExposed(w.get()));
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/3d-sil.json"))));
  QTRY_VERIFY(w->is_3d());
  const auto* area = qobject_cast<QScrollArea*>(w->side_tabs()->widget(0));
  QVERIFY(area);
  const auto scrolls = [area] {
    QCoreApplication::processEvents();
    return area->verticalScrollBar()->maximum();
  };
  QTRY_COMPARE(scrolls(), 0);
  QVERIFY(w->compare_with(QString::fromStdString(asset("controllers/3d-sil-rough.json"))));
  QTRY_VERIFY(!w->comparison_text().isEmpty());
  QCOMPARE(scrolls(), 0);
  QVERIFY(w->network_diagram()->visibleRegion().boundingRect().height() >= 250);
}

// The push panel's Find the largest push in 3D: the fields' forward and sideways force give the
// direction in the ground plane, and the answer is analysis::push_recovery_3d's for the walker
// as edited on the live terrains.
void MainWindow3DTest::find_the_largest_sideways_push() {
  auto w = make_window();
  w->show();
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/3d-sil-rough.json"))));
  auto* panel = w->push_panel();
  widgets::PushSpec spec;
  spec.force_sideways = -30.0;  // to the right, 0.1 s, 0.1 s after the touchdown
  spec.duration = 0.1;
  spec.delay = 0.1;
  panel->set_spec(spec);
  panel->largest_terrains()->setValue(1);
  QVERIFY(panel->find_largest_button()->isEnabled());
  QTest::mouseClick(panel->find_largest_button(), Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(panel->largest_label()->text().startsWith(QStringLiteral("median")), 120000);
  analysis::PushRecoverySpec3D expected;
  expected.trials = 1;
  expected.seed = w->simulation3d()->snapshot()->terrain_seed;
  expected.roughness = w->simulation3d()->snapshot()->roughness;
  expected.direction = -0.5 * std::numbers::pi;
  expected.duration = 0.1;
  expected.delay = 0.1;
  const analysis::PushRecoveryResult r =
      analysis::push_recovery_3d(w->simulation3d()->params(), w->controller_model().controller(), expected);
  QVERIFY(r.measured() == 1);
  QVERIFY2(panel->largest_label()->text().startsWith(QStringLiteral("median %1 N (").arg(r.force_quartiles[1], 0, 'f', 0)),
           qPrintable(panel->largest_label()->text()));
  QVERIFY2(panel->largest_label()->text().contains(QStringLiteral("right pushes on ") +
                                                   QString::fromStdString(analysis::describe(expected))),
           qPrintable(panel->largest_label()->text()));
  // Up alone is no direction in the ground plane: refused with the reason.
  spec.force_sideways = 0.0;
  spec.force_y = 50.0;
  panel->set_spec(spec);
  QTest::mouseClick(panel->find_largest_button(), Qt::LeftButton);
  QVERIFY2(panel->largest_label()->text().contains(QStringLiteral("pushes horizontally")),
           qPrintable(panel->largest_label()->text()));
}

}  // namespace walklab::test

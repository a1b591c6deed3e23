// History (telemetry, scrubbing, branching), the network diagram, video recording and files.
#include "history_files_test.hpp"

#include <QFileInfo>
#include <QListWidget>
#include <QScrollBar>
#include <QMouseEvent>
#include <QComboBox>
#include <QPushButton>
#include <QSlider>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtCharts/QChartView>
#include <QtCharts/QLegend>
#include <QtCharts/QValueAxis>
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "app/gui/evolution_runner.hpp"
#include "app/gui/run_browser.hpp"
#include "evolution/run_folder.hpp"
#include "render/draw2d.hpp"
#include "gui_fixture.hpp"
#include "widgets/connection_matrix.hpp"
#include "widgets/controller_model.hpp"
#include "widgets/evolution_panel.hpp"
#include "widgets/fitness_chart.hpp"
#include "widgets/history_bar.hpp"
#include "widgets/link_labels.hpp"
#include "widgets/message_bar.hpp"
#include "widgets/network_diagram.hpp"
#include "widgets/push_panel.hpp"
#include "widgets/telemetry_plot.hpp"
#include "widgets/widget_image.hpp"

namespace walklab::test {

namespace inputs = control::biped2d_inputs;

void HistoryFilesTest::telemetry_plots_recorded_history() {
  auto w = make_window();
  reset_and_step(*w, 1000);  // 0.2 s: 21 samples at 10 ms
  w->refresh();
  widgets::TelemetryPlot* plot = w->telemetry();
  const int right_knee = 1;  // TelemetryPlot::channels() order
  plot->set_channel_shown(right_knee, true);
  plot->redraw();
  QVERIFY2(plot->point_count(right_knee) >= 20,
           qPrintable(QString::number(plot->point_count(right_knee))));
  // The value axis ends on round ticks (1, 2, 2.5 or 5 × 10^k apart) around every value shown.
  const QValueAxis& y = plot->value_axis();
  const double tick = y.tickInterval();
  const double mantissa = tick / std::pow(10.0, std::floor(std::log10(tick)));
  QVERIFY2(std::abs(mantissa - 1.0) < 1e-9 || std::abs(mantissa - 2.0) < 1e-9 ||
               std::abs(mantissa - 2.5) < 1e-9 || std::abs(mantissa - 5.0) < 1e-9,
           qPrintable(QString::number(tick)));
  for (const double end : {y.min(), y.max()})
    QVERIFY2(std::abs(end / tick - std::round(end / tick)) < 1e-6, qPrintable(QString::number(end)));
  const double ticks = (y.max() - y.min()) / tick;
  QVERIFY2(ticks >= 1.99 && ticks <= 6.01, qPrintable(QString::number(ticks)));  // span / 4 <= tick <= span / 2
  double knee_lo = 1e300, knee_hi = -1e300;
  const gui::History& recorded = w->simulation().history();
  for (std::size_t i = 0; i < recorded.size(); ++i)
    if (const auto s = recorded.at(i)) {
      knee_lo = std::min(knee_lo, widgets::TelemetryPlot::channel_value(right_knee, *s));
      knee_hi = std::max(knee_hi, widgets::TelemetryPlot::channel_value(right_knee, *s));
    }
  QVERIFY(y.min() <= knee_lo && knee_hi <= y.max());
  QCOMPARE(plot->time_axis().tickType(), QValueAxis::TicksDynamic);
  // The value axis names the unit the shown channels share, and says when they mix.
  QCOMPARE(y.titleText(), QStringLiteral("[rad]"));
  const int right_knee_torque = 8;  // TelemetryPlot::channels() order
  QCOMPARE(widgets::TelemetryPlot::channels()[right_knee_torque].unit, QStringLiteral("N m"));
  // The legend then names the channel alone (the axis has its unit), with its unit once they mix.
  QCOMPARE(plot->legend_name(right_knee), QStringLiteral("right knee angle"));
  plot->set_channel_shown(right_knee_torque, true);
  plot->redraw();
  // A second unit has the right axis: the angles keep their range on the left.
  QCOMPARE(y.titleText(), QStringLiteral("[rad]"));
  const QValueAxis& y2 = plot->second_value_axis();
  QVERIFY(y2.isVisible());
  QCOMPARE(y2.titleText(), QStringLiteral("[N m]"));
  QVERIFY(y.min() <= knee_lo && knee_hi <= y.max());
  QVERIFY2(y.max() - y.min() < 10.0, qPrintable(QStringLiteral("%1 to %2").arg(y.min()).arg(y.max())));
  double torque_lo = 1e300, torque_hi = -1e300;
  for (std::size_t i = 0; i < recorded.size(); ++i)
    if (const auto s = recorded.at(i)) {
      torque_lo = std::min(torque_lo, widgets::TelemetryPlot::channel_value(right_knee_torque, *s));
      torque_hi = std::max(torque_hi, widgets::TelemetryPlot::channel_value(right_knee_torque, *s));
    }
  QVERIFY(y2.min() <= torque_lo && torque_hi <= y2.max());
  QCOMPARE(plot->legend_name(right_knee), QStringLiteral("right knee angle [rad]"));
  QCOMPARE(plot->legend_name(right_knee_torque), QStringLiteral("right knee torque [N m]"));
  plot->set_channel_shown(right_knee_torque, false);
  plot->redraw();
  QCOMPARE(y.titleText(), QStringLiteral("[rad]"));
  QVERIFY(!y2.isVisible());
  QCOMPARE(plot->legend_name(right_knee), QStringLiteral("right knee angle"));
  // Torque channels read the recorded motor torques.
  const auto sample = w->simulation().history().at(w->simulation().history().size() - 1);
  QVERIFY(sample.has_value());
  QCOMPARE(widgets::TelemetryPlot::channel_value(8, *sample),
           sample->applied.knee[biped2d::kRight]);
  // The contact channels read their own heel or toe: a sample with only the left toe down.
  widgets::SimSample toe_down = *sample;
  for (biped2d::ContactMemory& c : toe_down.state.contacts) c.touching = false;
  toe_down.state.contacts[biped2d::kLeftToe].touching = true;
  const auto& channels = widgets::TelemetryPlot::channels();
  int left_toe = -1;
  for (std::size_t c = 0; c < channels.size(); ++c)
    if (channels[c].name == "left toe contact") left_toe = static_cast<int>(c);
  QVERIFY(left_toe >= 3);
  for (int c = left_toe - 3; c <= left_toe; ++c)
    QCOMPARE(widgets::TelemetryPlot::channel_value(c, toe_down), c == left_toe ? 1.0 : 0.0);
  // A reset starts the plot again.
  apply(*w, gui::cmd::Reset{});
  w->refresh();
  plot->redraw();
  QVERIFY(plot->point_count(right_knee) <= 1);
}

// File → Export telemetry: a header of every channel, then one row per recorded sample with the
// values the plot shows; an unwritable path says so and returns false.
void HistoryFilesTest::telemetry_exports_the_whole_trial_as_csv() {
  auto w = make_window();
  reset_and_step(*w, 1000);  // 0.2 s: 21 samples at 10 ms
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("telemetry.csv"));
  QVERIFY(w->export_telemetry(path));
  const std::vector<QStringList> rows = read_csv(path);
  const auto& channels = widgets::TelemetryPlot::channels();
  const gui::History& history = w->simulation().history();
  QCOMPARE(rows.size(), history.size() + 1);
  QCOMPARE(rows[0].size(), static_cast<qsizetype>(channels.size() + 1));
  QCOMPARE(rows[0][0], QStringLiteral("time [s]"));
  QCOMPARE(rows[0][2], QStringLiteral("right knee angle [rad]"));
  for (const std::size_t i : {std::size_t{0}, std::size_t{10}, history.size() - 1}) {
    const auto sample = history.at(i);
    QVERIFY(sample.has_value());
    const QStringList& row = rows[i + 1];
    QCOMPARE(row.size(), rows[0].size());
    QVERIFY(std::abs(row[0].toDouble() - sample->state.time) < 1e-4);
    for (int c = 0; c < static_cast<int>(channels.size()); ++c) {
      const double want = widgets::TelemetryPlot::channel_value(c, *sample);
      QVERIFY2(std::abs(row[c + 1].toDouble() - want) <= 1e-7 * std::max(1.0, std::abs(want)),
               qPrintable(QStringLiteral("sample %1, channel %2: %3 against %4").arg(i).arg(c).arg(row[c + 1]).arg(want)));
    }
  }
  // No "-0" (a zero force read "-0" in a spreadsheet).
  for (const QStringList& row : rows)
    for (const QString& cell : row) QVERIFY2(cell != QStringLiteral("-0"), qPrintable(row.join(QLatin1Char(','))));
  QVERIFY(!w->export_telemetry(dir.filePath(QStringLiteral("no-such-folder/t.csv"))));
  QVERIFY2(w->message_bar()->text().contains(QStringLiteral("Could not write")), qPrintable(w->message_bar()->text()));
}

void HistoryFilesTest::scrub_then_branch_with_edited_weight() {
  auto w = make_window();
  w->show();
  reset_and_step(*w, 2000);  // 0.4 s: samples 0..40
  w->refresh();
  const gui::History& history = w->simulation().history();
  QVERIFY(history.size() >= 40);
  const auto original_20 = history.at(20);

  // Scrub with the slider: the simulation shows the recorded moment.
  QSlider* slider = w->history_bar()->slider();
  slider->setValue(10);
  QTRY_COMPARE(w->simulation().snapshot()->viewing, 10LL);
  const auto sample_10 = history.at(10);
  QVERIFY(std::abs(w->simulation().snapshot()->state.time - sample_10->state.time) < 1e-12);
  QVERIFY((w->simulation().snapshot()->scene.hip -
           render::Vec2(sample_10->state.q[0], sample_10->state.q[1]))
              .norm() < 1e-12);
  w->refresh();
  QVERIFY(w->history_bar()->branch_button()->isEnabled());

  // Edit a weight, branch there: the trial continues from 0.1 s with the new weight.
  const int n = inputs::kUpperBodyNetwork;
  w->controller_model().set_weight(
      n, inputs::kBias, w->controller_model().controller().networks[n].walk[inputs::kBias] + 60);
  QTest::mouseClick(w->history_bar()->branch_button(), Qt::LeftButton);
  QTRY_COMPARE(w->simulation().snapshot()->viewing, -1LL);
  auto s = w->simulation().snapshot();
  QCOMPARE(s->history_size, std::size_t{11});
  QVERIFY(std::abs(s->state.time - sample_10->state.time) < 1e-12);
  QVERIFY(std::abs(s->result.torque_cost - sample_10->torque_cost) < 1e-9);
  apply(*w, gui::cmd::Step{500});
  s = w->simulation().snapshot();
  QVERIFY(std::abs(s->state.time - original_20->state.time) < 1e-9);
  QVERIFY2((s->state.q - original_20->state.q).norm() > 1e-4, "the edited weight changed nothing");
  QVERIFY(s->result.torque_cost > sample_10->torque_cost);
  QCOMPARE(w->simulation().history().size(), std::size_t{21});
}

// A scrub pauses the trial; Live and Branch here run it on again if it ran before the scrub
// (both left it paused, and Space had to start it), and leave a paused one paused.
void HistoryFilesTest::live_and_branch_run_on_a_trial_that_ran() {
  auto w = make_window();
  w->show();
  reset_and_step(*w, 2000);  // 0.4 s recorded, paused
  w->refresh();
  QSlider* slider = w->history_bar()->slider();
  // Paused before the scrub: paused after Live.
  slider->setValue(10);
  QTRY_COMPARE(w->simulation().snapshot()->viewing, 10LL);
  w->refresh();  // the bar enables Live for the moment shown
  QTest::mouseClick(w->history_bar()->live_button(), Qt::LeftButton);
  QTRY_COMPARE(w->simulation().snapshot()->viewing, -1LL);
  QVERIFY(w->simulation().snapshot()->paused);
  // Running before the scrub: the scrub pauses it, Live runs it on.
  apply(*w, gui::cmd::Pause{false});
  QTRY_VERIFY(!w->simulation().snapshot()->paused);
  w->refresh();
  slider->setValue(5);
  QTRY_COMPARE(w->simulation().snapshot()->viewing, 5LL);
  QVERIFY(w->simulation().snapshot()->paused);
  w->refresh();  // the bar enables Live for the moment shown
  QTest::mouseClick(w->history_bar()->live_button(), Qt::LeftButton);
  QTRY_VERIFY(w->simulation().snapshot()->viewing == -1 && !w->simulation().snapshot()->paused);
  // And Branch here.
  w->refresh();
  slider->setValue(8);
  QTRY_COMPARE(w->simulation().snapshot()->viewing, 8LL);
  w->refresh();
  QTest::mouseClick(w->history_bar()->branch_button(), Qt::LeftButton);
  QTRY_VERIFY(w->simulation().snapshot()->viewing == -1 && !w->simulation().snapshot()->paused);
  const double t = w->simulation().snapshot()->state.time;
  QTRY_VERIFY(w->simulation().snapshot()->state.time > t);  // it walks on
  // A Reset while scrubbing a running trial (a walker opened, Reset) leaves the history as Live
  // does, and the new trial runs; a Live after it changes nothing (the scrub's flag stayed, and a
  // late Live ran a trial the user had paused since).
  w->refresh();
  slider->setValue(3);
  QTRY_COMPARE(w->simulation().snapshot()->viewing, 3LL);
  apply(*w, gui::cmd::Reset{});
  QTRY_VERIFY(w->simulation().snapshot()->viewing == -1 && !w->simulation().snapshot()->paused);
  apply(*w, gui::cmd::Pause{true});
  apply(*w, gui::cmd::Live{});
  QVERIFY(w->simulation().snapshot()->paused);
}

void HistoryFilesTest::network_diagram_widths_follow_contributions() {
  auto w = make_window();
  reset_and_step(*w, 5000);  // 1 s of walking
  w->refresh();
  widgets::NetworkDiagram* d = w->network_diagram();
  const control::Controller& c = w->controller_model().controller();
  const int n = inputs::kStanceKneeNetwork, local = c.networks[n].local_angle;
  QVERIFY(d->input_spread(local) > 0.01);
  QVERIFY(std::abs(d->contribution(n, local) -
                   std::abs(c.networks[n].walk[local]) * d->input_spread(local)) < 1e-9);
  QCOMPARE(d->contribution(n, c.bias_input()), std::abs(c.networks[n].walk[c.bias_input()]));
  QCOMPARE(d->contribution(n, inputs::kDoubleStance), 0.0);  // pruned in LPD
  QVERIFY(!d->grab().toImage().isNull());
  // Pointing at a network's node picks it: its links alone, strongest first. An LPD network has
  // three: its local angle, local rate and bias.
  const auto point_at = [d](QPointF at) {
    QMouseEvent move(QEvent::MouseMove, at, d->mapToGlobal(at), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(d, &move);
  };
  point_at(d->network_point(n));
  QCOMPARE(d->focus_network(), n);
  QCOMPARE(d->focus_input(), -1);
  const QString summary = d->focus_summary();
  QVERIFY2(summary.contains(QStringLiteral("3 links")), qPrintable(summary));
  QCOMPARE(summary.count(QStringLiteral("<br>")), 3);
  // Pointing at an input picks it: one link to each network it reaches (LPD: its own).
  point_at(d->input_point(local));
  QCOMPARE(d->focus_input(), local);
  QVERIFY2(d->focus_summary().contains(QStringLiteral(": 1 link<br>")), qPrintable(d->focus_summary()));
  // The widths' scale is said: one for all networks, the thickest link's contribution in N m,
  // or each network's own.
  double thickest = 0.0;
  for (int k = 0; k < c.network_count; ++k)
    for (int i = 0; i < c.input_count; ++i) thickest = std::max(thickest, d->contribution(k, i));
  QCOMPARE(d->scale_text(), QStringLiteral("widths: one scale, the thickest %1 N m").arg(thickest, 0, 'f', 1));
  d->set_shared_scale(false);
  QVERIFY2(d->scale_text().contains(QStringLiteral("each network")), qPrintable(d->scale_text()));

  // Save image: the diagram as drawn, at twice its size; a path that cannot be written says so.
  QTemporaryDir dir;
  d->resize(400, 300);
  const QString path = dir.filePath(QStringLiteral("diagram.png"));
  QString error;
  QVERIFY2(widgets::save_widget_image(*d, path, &error), qPrintable(error));
  const QImage image(path);
  QCOMPARE(image.size(), QSize(800, 600));
  int drawn = 0;  // pixels not the background's, on a grid over the picture
  for (int y = 0; y < image.height(); y += 4)
    for (int x = 0; x < image.width(); x += 4) drawn += image.pixelColor(x, y) != image.pixelColor(0, 0);
  QVERIFY2(drawn > 200, qPrintable(QString::number(drawn)));
  QVERIFY(!widgets::save_widget_image(*d, dir.filePath(QStringLiteral("no-such-folder/d.png")), &error));
  QVERIFY2(error.contains(QStringLiteral("no-such-folder")), qPrintable(error));
}

// The 3D walker's 26 inputs in the height the diagram has on a 1280 × 720 screen (about 230 px):
// the labels stagger into columns rather than shrink to 5 pt. Each label sits on its dot's row,
// its symbol fits its box, no two boxes of a column overlap, and the font keeps at least three
// quarters of the widget's size. A tall diagram (and the 2D walker's 16 inputs) keeps one column
// at full size.
void HistoryFilesTest::network_diagram_labels_stay_readable_in_a_short_diagram() {
  widgets::ControllerModel model;
  widgets::NetworkDiagram d(&model);
  const auto check = [&](const char* file, QSize size, int columns_at_most) {
    model.reset(io::load_controller(asset(std::string("controllers/") + file)));
    d.resize(size);
    const control::Controller& c = model.controller();
    const QFont font = d.input_label_font();
    const QString where = QStringLiteral("%1 at %2×%3").arg(file).arg(size.width()).arg(size.height());
    QVERIFY2(font.pointSizeF() >= 0.75 * d.font().pointSizeF(),
             qPrintable(where + QStringLiteral(": %1 pt").arg(font.pointSizeF())));
    const QFontMetricsF fm(font);
    std::vector<double> column_rights;
    for (int i = 0; i < c.input_count; ++i) {
      const QRectF box = d.input_label_rect(i);
      QVERIFY2(std::abs(box.center().y() - d.input_point(i).y()) < 1e-9, qPrintable(where));
      QVERIFY2(box.right() < d.input_point(i).x(), qPrintable(where));
      QVERIFY2(fm.horizontalAdvance(widgets::input_symbol(c.input_names[i])) <= box.width(),
               qPrintable(where + QStringLiteral(": input %1").arg(i)));
      QVERIFY2(fm.height() <= box.height() + 0.5, qPrintable(where + QStringLiteral(": %1 px rows").arg(box.height())));
      if (std::find(column_rights.begin(), column_rights.end(), box.right()) == column_rights.end())
        column_rights.push_back(box.right());
      for (int k = 0; k < i; ++k) {
        const QRectF other = d.input_label_rect(k);
        if (other.right() == box.right())
          QVERIFY2(!other.intersects(box.adjusted(0, 0.01, 0, -0.01)),
                   qPrintable(where + QStringLiteral(": inputs %1 and %2").arg(k).arg(i)));
      }
    }
    QVERIFY2(static_cast<int>(column_rights.size()) <= columns_at_most,
             qPrintable(where + QStringLiteral(": %1 columns").arg(column_rights.size())));
  };
  check("3d-sil.json", QSize(690, 230), 3);
  // Pointing at a staggered label's text, above or below its own row, picks its input.
  for (const int i : {1, 2, 13}) {
    const QRectF box = d.input_label_rect(i);
    for (const double dy : {-0.4, 0.4}) {
      const QPointF at(box.right() - 4, box.center().y() + dy * box.height());
      QMouseEvent move(QEvent::MouseMove, at, d.mapToGlobal(at), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
      QApplication::sendEvent(&d, &move);
      QCOMPARE(d.focus_input(), i);
    }
  }
  check("3d-sil.json", QSize(690, 900), 1);
  check("sil.json", QSize(690, 700), 1);
}

void HistoryFilesTest::record_writes_video() {
  auto w = make_window();
  QTemporaryDir dir;
  gui::cmd::StartRecording spec;
  spec.path = dir.filePath(QStringLiteral("gait.mp4")).toStdString();
  spec.width = 320;
  spec.height = 240;
  spec.fps = 30;
  w->start_recording(spec);
  QTRY_VERIFY(w->simulation().snapshot()->recording);
  const std::string written = w->simulation().snapshot()->recording_path;
  apply(*w, gui::cmd::Step{3000});  // 0.6 s: 18 frames at 30 fps of simulated time
  QVERIFY(w->simulation().snapshot()->recorded_frames >= 17);
  w->stop_recording();
  QTRY_VERIFY(!w->simulation().snapshot()->recording);
  QVERIFY(std::filesystem::file_size(written) > 1000);
  QVERIFY(w->simulation().snapshot()->message.find("frames") != std::string::npos);
  // The next take is proposed in the same folder (it was always the home folder), named in a
  // file name's characters after the walker, and numbered after a take already there.
  w->controller_model().set_identity("FIL elite, gen. 2", w->controller_model().controller().provenance);
  const QString first = w->proposed_video_path();
  QCOMPARE(QFileInfo(first).absolutePath(), QFileInfo(dir.path()).absoluteFilePath());
  QVERIFY2(QFileInfo(first).fileName().startsWith(QStringLiteral("FIL-elite-gen.-2-terrain")), qPrintable(first));
  QFile(first).open(QIODevice::WriteOnly);
  QVERIFY2(w->proposed_video_path().endsWith(QStringLiteral("-take2.mp4")), qPrintable(w->proposed_video_path()));

  // A video that cannot be written says so and records nothing.
  spec.path = "/nonexistent-folder/x.mp4";
  w->start_recording(spec);
  QTRY_VERIFY(w->simulation().snapshot()->message.find("could not record") != std::string::npos);
  QVERIFY(!w->simulation().snapshot()->recording);
  w->refresh();
  QVERIFY(w->message_bar()->text().contains(QStringLiteral("could not record")));
}

void HistoryFilesTest::run_folder_browser_loads_controller() {
  auto w = make_window();
  QTemporaryDir dir;
  const QString run = dir.filePath(QStringLiteral("run"));
  evolution::RunConfig config;
  config.population = 4;
  config.generations = 2;
  config.trial.max_time = 0.3;
  config.roughness = 0.0;  // along a schedule, so that the browser charts the terrain too
  config.roughness_end = 1.0;
  config.roughness_generations = 1;
  QString error;
  QVERIFY2(w->evolution().start(config, default_controller(), 1, run, &error), qPrintable(error));
  // Until the run's last signals have reached the panel too (its generations join the chart).
  QTRY_VERIFY_WITH_TIMEOUT(!w->evolution().running() &&
                               w->evolution_panel()->status().startsWith(QStringLiteral("done")),
                           30000);

  QVERIFY(!w->open_run_folder(dir.filePath(QStringLiteral("nothing-here"))));
  QVERIFY(w->message_bar()->text().contains(QStringLiteral("run folder")));
  QVERIFY(w->open_run_folder(run));
  gui::RunBrowser* browser = w->run_browser();
  QVERIFY(browser->controller_count() >= 3);  // best.json and two elites
  QCOMPARE(browser->chart()->point_count(), 2);
  QVERIFY(browser->chart()->roughness_shown());
  const control::Controller best =
      io::load_controller((run + QStringLiteral("/best.json")).toStdString());
  browser->choose(0);
  QTRY_VERIFY(w->simulation().snapshot()->controller.networks[0].walk == best.networks[0].walk);
  // Loaded from its file, it is the walker in it: nothing to save (the title said "(edited)").
  QVERIFY2(!w->windowTitle().contains(QStringLiteral("edited")), qPrintable(w->windowTitle()));
  // Any of its walkers walks beside the live one as a ghost, named with its run.
  browser->choose_as_ghost(1);
  QTRY_VERIFY(w->simulation().snapshot()->ghost.has_value());
  QVERIFY2(QString::fromStdString(w->simulation().snapshot()->ghost->controller_name)
               .startsWith(QFileInfo(run).fileName() + QStringLiteral(": ")),
           w->simulation().snapshot()->ghost->controller_name.c_str());

  // A run at its target cannot be resumed; given a new one (evolve --resume --generations), the
  // browser's Resume goes on with it in the Evolution tab.
  QVERIFY(!browser->resume_button()->isEnabled());
  QVERIFY2(browser->resume_button()->toolTip().contains(QStringLiteral("all 2 of its generations")),
           qPrintable(browser->resume_button()->toolTip()));
  const evolution::RunFolder folder = evolution::RunFolder::open(run.toStdString());
  evolution::RunState state = folder.read();
  state.config.generations = 3;
  folder.checkpoint(state);
  QVERIFY(w->open_run_folder(run));
  QVERIFY(browser->resume_button()->isEnabled());
  QTest::mouseClick(browser->resume_button(), Qt::LeftButton);
  widgets::EvolutionPanel* panel = w->evolution_panel();
  QVERIFY2(panel->status().startsWith(QStringLiteral("resumed")), qPrintable(panel->status()));
  QTRY_VERIFY_WITH_TIMEOUT(!w->evolution().running() && panel->start_button()->isEnabled(), 30000);
  QVERIFY2(panel->status().startsWith(QStringLiteral("done")), qPrintable(panel->status()));
  QCOMPARE(folder.read().generation, 3);
  QCOMPARE(panel->chart()->point_count(), 3);
}

void HistoryFilesTest::save_then_open_round_trip() {
  auto w = make_window();
  QTemporaryDir dir;
  const int n = inputs::kSwingAnkleNetwork;
  w->controller_model().set_weight(n, inputs::kBias, 42.5);
  const QString path = dir.filePath(QStringLiteral("mine.json"));
  QVERIFY(w->save_controller(path));
  w->controller_model().undo_stack()->undo();
  QVERIFY(w->controller_model().controller().networks[n].walk[inputs::kBias] != 42.5);
  QVERIFY(w->open_controller(path));
  QCOMPARE(w->controller_model().controller().networks[n].walk[inputs::kBias], 42.5);
  QTRY_COMPARE(w->simulation().snapshot()->controller.networks[n].walk[inputs::kBias], 42.5);
  QVERIFY(!w->save_controller(QStringLiteral("/nonexistent-folder/x.json")));
  QVERIFY(w->message_bar()->text().contains(QStringLiteral("x.json")));
}

// At 1280 px the 3D walker's telemetry cut its legend's names ("right knee a...") and its list
// scrolled sideways under its last rows; nine channels ticked showed six names and half of
// another. Narrow, the legend writes R and L; the list keeps every word (a long name loses its
// middle, the whole of it in its tooltip), a stroke of each line's pen before it; where the
// shown names do not fit the chart's height, the legend goes and the list is the legend.
// Ticked in any order, the channels are listed in the legend as in the list (the legend had
// listed them in the order they were ticked).
void HistoryFilesTest::the_telemetry_legend_reads_in_the_lists_order() {
  widgets::TelemetryPlot plot;
  plot.resize(1200, 600);
  for (int c = 0; c < plot.channel_list().count(); ++c) plot.set_channel_shown(c, false);
  const int last = plot.channel_list().count() - 1;
  for (const int c : {last, 3, 0, 5}) plot.set_channel_shown(c, true);
  plot.redraw();
  QStringList expected;
  for (const int c : {0, 3, 5, last}) expected << plot.legend_name(c);
  QCOMPARE(plot.legend_names(), expected);
  plot.set_channel_shown(3, false);
  plot.set_channel_shown(3, true);
  QCOMPARE(plot.legend_names(), expected);
  QCOMPARE(plot.shown_channels(), (std::vector<int>{0, 3, 5, last}));
}

void HistoryFilesTest::a_narrow_telemetry_shortens_its_legend_not_its_list() {
  widgets::TelemetryPlot plot;
  plot.set_three_d(true);
  const int right_knee = static_cast<int>(std::find_if(widgets::TelemetryPlot::channels_3d().begin(),
                                                       widgets::TelemetryPlot::channels_3d().end(),
                                                       [](const auto& c) { return c.name == QStringLiteral("right knee angle"); }) -
                                          widgets::TelemetryPlot::channels_3d().begin());
  QVERIFY(right_knee < static_cast<int>(widgets::TelemetryPlot::channels_3d().size()));
  plot.resize(540, 200);
  plot.show();
  QVERIFY(QTest::qWaitForWindowExposed(&plot));
  QTRY_COMPARE(plot.legend_name(right_knee), QStringLiteral("R knee angle"));
  QVERIFY(!plot.channel_list().horizontalScrollBar()->isVisible());
  const QListWidgetItem* knee = plot.channel_list().item(right_knee);
  QCOMPARE(knee->text(), QStringLiteral("right knee angle [rad]"));  // the list keeps the words
  QCOMPARE(knee->toolTip(), knee->text());
  QVERIFY(!knee->icon().isNull());
  plot.resize(720, 200);  // at 540 px the names are wider than a side legend may be (below)
  QTRY_VERIFY(plot.legend_shown());  // the default five fit
  QCOMPARE(plot.legend_name(right_knee), QStringLiteral("R knee angle"));
  for (int c = 0; c < plot.channel_list().count(); ++c) plot.set_channel_shown(c, true);  // angles, torques, ...
  plot.redraw();
  QVERIFY(!plot.legend_shown());
  QVERIFY2(plot.second_value_axis().titleText().contains(QStringLiteral("list")),
           qPrintable(plot.second_value_axis().titleText()));
  for (int c = 0; c < plot.channel_list().count(); ++c) plot.set_channel_shown(c, c == right_knee);
  plot.resize(1200, 600);
  plot.redraw();
  QTRY_COMPARE(plot.legend_name(right_knee), QStringLiteral("right knee angle"));
  QTRY_VERIFY(plot.legend_shown());
  // Shown, the legend has the whole width its names want (Qt Charts gives a side legend at most
  // 0.4 of the chart, and cut the names short with dots at the 3D walker's 300 px chart);
  // narrower, it goes. The default channels at every width from 420 to 760 px, then three
  // angles and a torque (whose second unit lengthens the names) resized without a redraw.
  int torque = -1;
  for (int c = 0; c < plot.channel_list().count() && torque < 0; ++c)
    if (plot.channel_list().item(c)->text().contains(QStringLiteral("torque"))) torque = c;
  QVERIFY(torque >= 0);
  int hidden = 0, shown = 0;
  for (const bool with_torque : {false, true})
  for (int width = 420; width <= 760; width += 20) {
    if (width == 420) {
      for (int c = 0; c < plot.channel_list().count(); ++c)
        plot.set_channel_shown(c, with_torque ? (c < 3 || c == torque) : c < 5);
      plot.redraw();
    }
    plot.resize(width, 240);
    if (!with_torque) plot.redraw();
    QTest::qWait(20);
    QCoreApplication::processEvents();
    const QChart* chart = plot.findChild<QChartView*>()->chart();
    const QLegend* legend = chart->legend();
    if (!with_torque) {
      // The time axis's labels have room: no "…" (at four intervals under some 240 px of plot).
      const auto* time = qobject_cast<const QValueAxis*>(chart->axes(Qt::Horizontal).value(0));
      QVERIFY(time);
      const int labels = static_cast<int>(std::floor((time->max() - time->min()) / time->tickInterval() + 1e-9)) + 1;
      const int label_width = QFontMetrics(time->labelsFont()).horizontalAdvance(QStringLiteral("10.0"));
      QVERIFY2(labels * (label_width + 4) <= chart->plotArea().width(),
               qPrintable(QStringLiteral("at %1 px: %2 time labels of %3 px on %4 px of plot")
                              .arg(width).arg(labels).arg(label_width).arg(chart->plotArea().width())));
    }
    if (!plot.legend_shown()) {
      ++hidden;
      continue;
    }
    ++shown;
    QVERIFY2(legend->geometry().width() + 0.5 >= legend->effectiveSizeHint(Qt::PreferredSize).width(),
             qPrintable(QStringLiteral("at %1 px the legend has %2 of the %3 px its names want")
                            .arg(width).arg(legend->geometry().width()).arg(legend->effectiveSizeHint(Qt::PreferredSize).width())));
  }
  QVERIFY2(hidden > 0 && shown > 0, qPrintable(QStringLiteral("hidden at %1 widths, shown at %2").arg(hidden).arg(shown)));
}

// No two channels of a walker are drawn alike, a leg's pair differs only in its pen (left
// dashed), and a joint's torque is its angle's hue, darker.

void HistoryFilesTest::telemetry_channels_are_told_apart() {
  using widgets::TelemetryPlot;
  for (const auto* list : {&TelemetryPlot::channels(), &TelemetryPlot::channels_3d()}) {
    for (std::size_t a = 0; a < list->size(); ++a)
      for (std::size_t b = a + 1; b < list->size(); ++b) {
        const QPen pa = TelemetryPlot::channel_pen((*list)[a]), pb = TelemetryPlot::channel_pen((*list)[b]);
        QVERIFY2(pa.color() != pb.color() || pa.style() != pb.style(),
                 qPrintable((*list)[a].name + QStringLiteral(" and ") + (*list)[b].name + QStringLiteral(" look alike")));
      }
  }
  using Part = TelemetryPlot::Part;
  using Side = TelemetryPlot::Side;
  const auto pen = [](Part part, Side side, bool torque = false) {
    return TelemetryPlot::channel_pen({QStringLiteral("any name"), {}, part, side, torque});
  };
  QCOMPARE(pen(Part::kKnee, Side::kRight).color(), pen(Part::kKnee, Side::kLeft).color());
  QVERIFY(pen(Part::kKnee, Side::kRight).style() == Qt::SolidLine &&
          pen(Part::kKnee, Side::kLeft).style() == Qt::DashLine);
  QVERIFY(pen(Part::kKnee, Side::kRight).color() != pen(Part::kHip, Side::kRight).color());
  QVERIFY(pen(Part::kKnee, Side::kRight, true).color().lightness() <
          pen(Part::kKnee, Side::kRight).color().lightness());
  // A joint's hue is none of the scene's leg colours (stance blue, swing orange), so that a blue
  // line is not read as the stance leg.
  const render::WalkerColours legs;
  for (const cv::Scalar& leg : {legs.stance_leg, legs.swing_leg})
    for (const Part part : {Part::kHip, Part::kKnee, Part::kAnkle}) {
      const QColor hue = pen(part, Side::kRight).color();
      const double apart = std::abs(hue.red() - leg[2]) + std::abs(hue.green() - leg[1]) + std::abs(hue.blue() - leg[0]);
      QVERIFY2(apart > 90, qPrintable(hue.name()));
    }
  // The look comes from what a channel measures, not from its name: a translated name (here a
  // German one) draws as the English one does.
  TelemetryPlot::Channel translated = TelemetryPlot::channels()[1];
  translated.name = QStringLiteral("Kniewinkel rechts");
  QCOMPARE(TelemetryPlot::channel_pen(translated), TelemetryPlot::channel_pen(TelemetryPlot::channels()[1]));
}

// A walker edited by hand and saved is a new walker: its file takes the file's name, says what
// changed and from what, keeps the source run's seed and generation but not its fitness, and a
// pruned FIL is saved as the SIL it is, so that the file opens again. Saved unchanged, a walker
// keeps its name and provenance.
void HistoryFilesTest::saving_an_edited_walker_says_what_changed() {
  auto w = make_window();
  QTemporaryDir dir;
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/fil-cmaes.json"))));
  const control::Controller source = w->controller_model().controller();
  QVERIFY(source.topology == control::Topology::kFIL && source.provenance.fitness > 0.0);
  const QString copy = dir.filePath(QStringLiteral("copy.json"));
  QVERIFY(w->save_controller(copy));
  const control::Controller same = io::load_controller(copy.toStdString());
  QCOMPARE(same.name, source.name);
  QCOMPARE(same.provenance.command, source.provenance.command);

  w->controller_model().set_weight(inputs::kSwingAnkleNetwork, inputs::kBias, 42.5);
  QTRY_COMPARE(w->simulation().snapshot()->controller.networks[inputs::kSwingAnkleNetwork].walk[inputs::kBias], 42.5);
  const std::uint64_t trial = w->simulation().snapshot()->trial_revision;
  QVERIFY(w->controller_model().toggle_link(inputs::kStanceAnkleNetwork, inputs::kInterLegAngle));
  // The live walker keeps its label, its trial and its budget; the file will say SIL.
  QVERIFY(w->controller_model().controller().topology == control::Topology::kFIL);
  QTRY_VERIFY(!w->simulation().snapshot()->controller.networks[inputs::kStanceAnkleNetwork].mask[inputs::kInterLegAngle]);
  QCOMPARE(w->simulation().snapshot()->trial_revision, trial);
  // The matrix marks the two edited links, and only them.
  widgets::ConnectionMatrix* matrix = w->matrix();
  QVERIFY(matrix->is_edited(inputs::kSwingAnkleNetwork, inputs::kBias));
  QVERIFY(matrix->is_edited(inputs::kStanceAnkleNetwork, inputs::kInterLegAngle));
  QVERIFY(!matrix->is_edited(inputs::kStanceAnkleNetwork, inputs::kBias));
  // The scene (and a video) names the walker with its hand edits.
  QTRY_COMPARE(w->simulation().snapshot()->scene.controller_name,
               source.name + " (1 weight changed, 1 link pruned)");
  const QString path = dir.filePath(QStringLiteral("fil-tuned.json"));
  QVERIFY(w->save_controller(path));
  QTRY_COMPARE(w->simulation().snapshot()->scene.controller_name, std::string("fil-tuned"));
  QVERIFY(!matrix->is_edited(inputs::kSwingAnkleNetwork, inputs::kBias));  // saved: the new reference
  const control::Controller tuned = io::load_controller(path.toStdString());  // it loads: a SIL
  QVERIFY(tuned.topology == control::Topology::kSIL);
  QCOMPARE(tuned.name, std::string("fil-tuned"));
  QVERIFY(tuned.provenance.command.find("desktop") != std::string::npos);
  // The file names the links, as `walklab controller edit` does; the scene above only counts them.
  QVERIFY2(tuned.provenance.note.rfind("1 weight changed (swing_ankle.bias), 1 link pruned "
                                       "(stance_ankle.inter_leg_angle) from copy.json", 0) == 0,
           tuned.provenance.note.c_str());
  QCOMPARE(tuned.provenance.seed, source.provenance.seed);
  QCOMPARE(tuned.provenance.generation, source.provenance.generation);
  QCOMPARE(tuned.provenance.fitness, 0.0);
  QVERIFY(w->windowTitle().contains(QStringLiteral("fil-tuned")));
  // Saved again unchanged, it stays what the last save made it.
  const QString again = dir.filePath(QStringLiteral("again.json"));
  QVERIFY(w->save_controller(again));
  const control::Controller kept = io::load_controller(again.toStdString());
  QCOMPARE(kept.name, std::string("fil-tuned"));
  QCOMPARE(kept.provenance.note, tuned.provenance.note);
  // Undone past the save and redone, the walker is the saved one again, name and provenance.
  QUndoStack* history = w->controller_model().undo_stack();
  history->undo();
  QCOMPARE(w->controller_model().controller().name, source.name);
  history->redo();
  QCOMPARE(w->controller_model().controller().name, std::string("fil-tuned"));
  QCOMPARE(w->controller_model().controller().provenance.note, tuned.provenance.note);
  // Undone to before the first open and edited, what changed is measured from the walker the
  // window opened on, not from the file whose history the edit dropped.
  while (history->canUndo()) history->undo();
  w->controller_model().set_weight(inputs::kSwingAnkleNetwork, inputs::kBias, 7.0);
  const QString other = dir.filePath(QStringLiteral("other.json"));
  QVERIFY(w->save_controller(other));
  const std::string note = io::load_controller(other.toStdString()).provenance.note;
  QVERIFY2(note.find("1 weight changed (swing_ankle.bias) from winner.json") == 0, note.c_str());
}

void HistoryFilesTest::pushes_save_load_and_replay() {
  auto w = make_window();
  widgets::PushPanel* panel = w->push_panel();
  widgets::PushSpec a;
  a.force_x = -200;
  a.duration = 0.2;
  widgets::PushSpec b;
  b.force_y = 150;
  b.trigger_leg = 1;
  b.delay = 0.05;
  widgets::PushSpec c;  // at 12 s of every trial: past a gait phase's 5 s
  c.force_x = 250;
  c.delay = 12.0;
  c.every_trial = true;
  // The fields show it as given, and give it back.
  panel->set_spec(c);
  QVERIFY(panel->spec().every_trial && panel->spec().delay == 12.0 && panel->spec().trigger_leg == -1);
  QVERIFY2(c.describe().endsWith(QStringLiteral("at 12.00 s of every trial")), qPrintable(c.describe()));
  // The field is the delay after a touchdown or the trial time, each mode keeping its own: the
  // trial time had become the delay, and the push search (which pushes after a touchdown)
  // refused "a delay of 12 s".
  panel->set_spec(b);
  QCOMPARE(panel->spec().delay, 0.05);
  panel->set_spec(c);
  QCOMPARE(panel->spec().delay, 12.0);
  QCOMPARE(panel->search_spec().delay, 0.05);
  auto* when = panel->findChild<QComboBox*>(QStringLiteral("push_when"));
  QVERIFY(when && when->count() == 4 && when->currentIndex() == 3);
  when->setCurrentIndex(0);  // "now": the delay it had
  QCOMPARE(panel->spec().delay, 0.05);
  when->setCurrentIndex(3);  // and the trial time back
  QCOMPARE(panel->spec().delay, 12.0);
  // Cancel waits for a push given.
  QVERIFY(!panel->cancel_button()->isEnabled());
  panel->show_pushes_given(0, 1);
  QVERIFY(panel->cancel_button()->isEnabled());
  panel->show_pushes_given(0, 0);
  // Replay and Save list wait for a kept push.
  auto* replay = panel->findChild<QPushButton*>(QStringLiteral("replay"));
  auto* save = panel->findChild<QPushButton*>(QStringLiteral("save_list"));
  QVERIFY(replay && save);
  QVERIFY(!replay->isEnabled() && !save->isEnabled());
  panel->keep(a);
  QVERIFY(replay->isEnabled() && save->isEnabled());
  panel->keep(b);
  panel->keep(c);
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("pushes.json"));
  QString error;
  QVERIFY2(panel->save_pushes(path, &error), qPrintable(error));
  panel->keep(a);
  QVERIFY2(panel->load_pushes(path, &error), qPrintable(error));
  QCOMPARE(panel->saved().size(), std::size_t{3});
  QVERIFY(panel->saved()[2].every_trial && !panel->saved()[1].every_trial);
  QCOMPARE(panel->saved()[1].trigger_leg, 1);
  QCOMPARE(panel->saved()[1].force_y, 150.0);
  QCOMPARE(panel->saved()[0].duration, 0.2);
  // A bad file names itself and the field, and keeps the list.
  const QString bad = dir.filePath(QStringLiteral("bad.json"));
  QFile f(bad);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write(R"({"format": "walklab-pushes", "pushes": [{"force": [1]}]})");
  f.close();
  QVERIFY(!panel->load_pushes(bad, &error));
  QVERIFY2(error.contains(QStringLiteral("bad.json")) &&
               error.contains(QStringLiteral("pushes[0].force")),
           qPrintable(error));
  QCOMPARE(panel->saved().size(), std::size_t{3});
}

}  // namespace walklab::test

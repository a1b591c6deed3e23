// The terrain sweep tab end to end: a sweep started from the GUI evaluates the live controller
// at each roughness exactly as the engine's sweep does (the same terrains, the window's trial
// rules), adds one curve per sweep, stops when cancelled, and takes the 3D walker's scale r.
#include "roughness_sweep_test.hpp"

#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QTabWidget>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QValueAxis>
#include <QtCharts/QXYSeries>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <algorithm>
#include <cmath>

#include "app/gui/roughness_runner.hpp"
#include "control/biped2d_inputs.hpp"
#include "gui_fixture.hpp"
#include "trial/trial3d.hpp"
#include "widgets/roughness_panel.hpp"

namespace walklab::test {

namespace {
namespace inputs = control::biped2d_inputs;

// Two roughness values, two short trials each, one thread.
widgets::SweepSettings tiny_sweep() {
  widgets::SweepSettings s;
  s.max_roughness = 0.6;
  s.points = 2;
  s.trials = 2;
  s.seed = 5;
  s.threads = 1;
  s.trial_seconds = 3.0;
  return s;
}

// Six roughness values of `trials` 2 s trials each: a sweep long enough to stop on the way.
widgets::SweepSettings long_sweep(int trials) {
  widgets::SweepSettings s = tiny_sweep();
  s.points = 6;
  s.trials = trials;
  s.trial_seconds = 2.0;
  return s;
}

// Waits until the sweep going has stopped and the Sweep button is back.
bool sweep_stopped(gui::MainWindow& w) {
  return QTest::qWaitFor(
      [&] { return !w.roughness_runner().running() && w.roughness_panel()->sweep_button()->isEnabled(); }, 30000);
}

// Clicks Sweep and waits for the sweep to end; "" or what went wrong.
QString sweep_to_end(gui::MainWindow& w) {
  widgets::RoughnessPanel* panel = w.roughness_panel();
  if (!panel->sweep_button()->isEnabled()) return QStringLiteral("Sweep is disabled");
  QTest::mouseClick(panel->sweep_button(), Qt::LeftButton);
  if (!QTest::qWaitFor(
          [&] { return !w.roughness_runner().running() && panel->sweep_button()->isEnabled(); },
          60000))
    return QStringLiteral("still running: ") + panel->status();
  if (!panel->status().startsWith(QStringLiteral("swept"))) return panel->status();
  return {};
}
#define SWEEP_TO_END(w)                                 \
  do {                                                  \
    const QString problem_ = sweep_to_end(w);           \
    QVERIFY2(problem_.isEmpty(), qPrintable(problem_)); \
  } while (0)

// The engine's sweep of `c` with tiny_sweep()'s settings under `config`.
analysis::RoughnessCurve engine_sweep(const control::Controller& c, trial::TrialConfig config) {
  const widgets::SweepSettings s = tiny_sweep();
  trial::EvaluationSpec spec;
  spec.trials = s.trials;
  spec.seed = s.seed;
  spec.threads = 1;
  spec.config = config;
  spec.config.max_time = s.trial_seconds;
  return analysis::sweep_roughness(model_params(), c, s.values(), spec);
}
}  // namespace

void RoughnessSweepTest::sweep_from_gui_matches_the_engine_under_the_windows_rules() {
  auto w = make_window();
  widgets::RoughnessPanel* panel = w->roughness_panel();
  QVERIFY(w->show_tab(panel));
  w->show();
  QVERIFY(QTest::qWaitForWindowExposed(w.get()));
  panel->set_settings(tiny_sweep());
  QVERIFY(!panel->clear_button()->isEnabled());
  SWEEP_TO_END(*w);
  QCOMPARE(panel->curve_count(), 1);
  const control::Controller c = default_controller();
  const analysis::RoughnessCurve paper =
      engine_sweep(c, trial::config_with_rules({}, c.topology));  // the paper's rules
  const QList<QPointF> falls = panel->fall_points(0), cmt = panel->cmt_points(0);
  QCOMPARE(falls.size(), 2);
  QCOMPARE(falls[0].x(), 0.0);
  QCOMPARE(falls[1].x(), 0.6);
  for (int i = 0; i < 2; ++i) {
    const trial::EvaluationSummary& s = paper.points[static_cast<std::size_t>(i)].summary;
    QCOMPARE(falls[i].y(), s.fall_percent);
    QVERIFY(s.walked() > 0);  // 3 s: the walker is still going
  }
  QCOMPARE(cmt.size(), 2);
  QCOMPARE(cmt[1].y(), paper.points[1].summary.cmt_mean);

  // A second sweep under other rules (a budget on work): a second curve, numbered, whose
  // points are the engine's under those rules, with a cost that differs.
  trial::TrialRules work;
  work.work_budget = true;
  work.budget = 1500.0;  // [J]: spent within the 3 s, so the budget, not the time, ends a trial
  w->set_trial_rules(work);
  SWEEP_TO_END(*w);
  QCOMPARE(panel->curve_count(), 2);
  QCOMPARE(panel->curve_name(1), panel->curve_name(0) + QStringLiteral(" (2)"));
  const analysis::RoughnessCurve on_work =
      engine_sweep(c, trial::config_with_rules(work, c.topology));
  QCOMPARE(panel->fall_points(1)[1].y(), on_work.points[1].summary.fall_percent);
  QCOMPARE(panel->cmt_points(1)[1].y(), on_work.points[1].summary.cmt_mean);
  QVERIFY(on_work.points[1].summary.distance_mean < paper.points[1].summary.distance_mean);
  QVERIFY(panel->cmt_points(1)[1].y() != panel->cmt_points(0)[1].y());
  maybe_save_shot(panel, QStringLiteral("terrain-sweep"));

  // Both charts' axes tick on round values to one past the data (0.6 in steps of 0.2, not
  // Qt's 0, 0.15, 0.3, ...), with room past the first and last points for their whole markers
  // (the plot had cut them in half), and the cost axis holds the dearest point.
  QCOMPARE(panel->findChildren<QChartView*>().size(), 2);
  w->resize(1600, 1000);
  const QList<QChartView*> views{panel->falls_view(), panel->cmt_view()};
  for (QChartView* view : views) {
    const auto x_axes = view->chart()->axes(Qt::Horizontal), y_axes = view->chart()->axes(Qt::Vertical);
    auto* x = qobject_cast<QValueAxis*>(x_axes.value(0));
    QVERIFY(x);
    QVERIFY2(x->max() > 0.6 && x->max() < 0.8 && x->min() < 0.0 && x->min() > -0.2,
             qPrintable(QStringLiteral("%1 to %2").arg(x->min()).arg(x->max())));
    QCOMPARE(x->tickAnchor(), 0.0);
    QCOMPARE(x->tickInterval(), 0.2);
    QCOMPARE(x->tickType(), QValueAxis::TicksDynamic);
    for (QAbstractSeries* series : view->chart()->series()) {
      auto* line = qobject_cast<QXYSeries*>(series);
      QVERIFY(line && line->pointsVisible());
      const qreal radius = 1.5 * line->pen().widthF();  // the dots Qt 6.4's LineChartItem draws
      QTRY_VERIFY(view->chart()->plotArea().width() > 150.0);  // laid out at the window's size
      const QRectF plot = view->chart()->plotArea();
      for (const QPointF& p : line->points()) {
        const QPointF at = view->chart()->mapToPosition(p, line);
        QVERIFY2(plot.adjusted(radius, radius, -radius, -radius).contains(at),
                 qPrintable(QStringLiteral("the marker of (%1, %2) at (%3, %4) ± %5 px, the plot %6 to %7 by %8 to %9")
                                .arg(p.x()).arg(p.y()).arg(at.x()).arg(at.y()).arg(radius)
                                .arg(plot.left()).arg(plot.right()).arg(plot.top()).arg(plot.bottom())));
      }
    }
    auto* y = qobject_cast<QValueAxis*>(y_axes.value(0));
    QVERIFY(y);
    if (view == views[0]) {  // falls: 0 % and 100 % drawn clear of the plot's edges, ticks on round percentages
      QVERIFY(y->min() < 0.0 && y->max() > 100.0);
      QCOMPARE(y->tickAnchor(), 0.0);
      QCOMPARE(y->tickInterval(), 50.0);
    } else {
      QCOMPARE(y->min(), 0.0);
    }
  }
  auto* cost_axis = qobject_cast<QValueAxis*>(views[1]->chart()->axes(Qt::Vertical).value(0));
  const double dearest = std::max({cmt[0].y(), cmt[1].y(), panel->cmt_points(1)[0].y(), panel->cmt_points(1)[1].y()});
  QVERIFY(cost_axis->max() >= dearest);
  const double ticks = cost_axis->max() / cost_axis->tickInterval();
  QVERIFY2(std::abs(ticks - std::round(ticks)) < 1e-6 && ticks >= 2 && ticks <= 6, qPrintable(QString::number(ticks)));

  // Save CSV: the rows `plot roughness --csv` writes for these two curves.
  QVERIFY(panel->save_button()->isEnabled());
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("sweeps.csv"));
  QString error;
  QVERIFY2(panel->save_csv(path, &error), qPrintable(error));
  analysis::RoughnessCurve first = paper, second = on_work;
  first.name = panel->curve_name(0).toStdString();
  second.name = panel->curve_name(1).toStdString();
  QFile saved(path);
  QVERIFY(saved.open(QIODevice::ReadOnly));
  QCOMPARE(saved.readAll().toStdString(), analysis::roughness_csv({first, second}));
  QVERIFY(!panel->save_csv(dir.filePath(QStringLiteral("no/such/folder/sweeps.csv")), &error));
  QVERIFY2(error.contains(QStringLiteral("cannot write")), qPrintable(error));

  // A walker edited by hand: its curve says what changed.
  w->controller_model().set_weight(inputs::kSwingAnkleNetwork, inputs::kBias, 1.5);
  SWEEP_TO_END(*w);
  QCOMPARE(panel->curve_count(), 3);
  QCOMPARE(panel->curve_name(2), panel->curve_name(0) + QStringLiteral(" (1 weight changed)"));

  QVERIFY(panel->clear_button()->isEnabled());
  QTest::mouseClick(panel->clear_button(), Qt::LeftButton);
  QCOMPARE(panel->curve_count(), 0);
  QVERIFY(!panel->clear_button()->isEnabled());
  QVERIFY(!panel->save_button()->isEnabled());
}

void RoughnessSweepTest::cancel_stops_the_sweep() {
  auto w = make_window();
  widgets::RoughnessPanel* panel = w->roughness_panel();
  panel->set_settings(long_sweep(20));
  QSignalSpy points(&w->roughness_runner(), &gui::RoughnessRunner::point_ready);
  QTest::mouseClick(panel->sweep_button(), Qt::LeftButton);
  QVERIFY(w->roughness_runner().running());  // start() marks it running before it returns
  QVERIFY(panel->cancel_button()->isEnabled());
  QVERIFY(!panel->sweep_button()->isEnabled());
  // Cancelled once the first roughness is done: the points done so far stay, the rest never come.
  QVERIFY(points.wait(60000));
  QTest::mouseClick(panel->cancel_button(), Qt::LeftButton);
  QVERIFY(sweep_stopped(*w));
  QVERIFY2(panel->status().startsWith(QStringLiteral("sweep cancelled")),
           qPrintable(panel->status()));
  QCOMPARE(panel->curve_count(), 1);
  const qsizetype kept = panel->fall_points(0).size();
  QVERIFY2(kept >= 1 && kept < 6, qPrintable(QString::number(kept)));
  QVERIFY(panel->save_button()->isEnabled());

  // Cancelled before its first point: no empty curve is left.
  QTest::mouseClick(panel->sweep_button(), Qt::LeftButton);
  QTest::mouseClick(panel->cancel_button(), Qt::LeftButton);
  QVERIFY(sweep_stopped(*w));
  QCOMPARE(panel->curve_count(), 1);
}

void RoughnessSweepTest::changing_walker_drops_the_sweep() {
  auto w = make_window();
  widgets::RoughnessPanel* panel = w->roughness_panel();
  panel->set_settings(long_sweep(200));
  QTest::mouseClick(panel->sweep_button(), Qt::LeftButton);
  QVERIFY(w->roughness_runner().running());
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/3d-sil.json"))));
  // The 2D sweep stops, its curve (in the 2D walker's roughness) goes, and it says why.
  QVERIFY(sweep_stopped(*w));
  QCOMPARE(panel->curve_count(), 0);
  QVERIFY2(panel->status().contains(QStringLiteral("dropped")), qPrintable(panel->status()));
  // Back to a 2D walker with no sweep going: the last words about the other walker's sweep go.
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/default.json"))));
  QVERIFY2(panel->status().startsWith(QStringLiteral("Sweep the current controller")), qPrintable(panel->status()));
}

void RoughnessSweepTest::three_d_sweeps_walk_appendix_a_scale() {
  auto w = make_window();
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/3d-sil.json"))));
  QVERIFY(w->is_3d());
  widgets::RoughnessPanel* panel = w->roughness_panel();
  widgets::SweepSettings s = tiny_sweep();
  s.max_roughness = 1.0;
  s.trials = 1;
  s.trial_seconds = 1.0;
  panel->set_settings(s);
  SWEEP_TO_END(*w);
  const QList<QPointF> falls = panel->fall_points(0);
  QCOMPARE(falls.size(), 2);
  QCOMPARE(falls[1].x(), 0.01);  // 1 on the playback bar's scale: the tournament's r (Appendix A)
  QVERIFY2(panel->status().startsWith(QStringLiteral("swept 2 terrain scales")), qPrintable(panel->status()));
  // Back to the 2D walker, with the 3D sweep's summary gone: the 3D curve, in r, does not share
  // the 2D axis.
  QVERIFY(w->open_controller(QString::fromStdString(test_walker_path())));
  QVERIFY(!w->is_3d());
  QCOMPARE(panel->curve_count(), 0);
  QVERIFY2(panel->status().contains(QStringLiteral("3D walker's curves went")), qPrintable(panel->status()));
}

// At 1280 x 720 the falls and Cmt charts side by side needed 920 px of a 630 px page: the Cmt
// chart sat behind a horizontal scroll bar. There they share one place as tabs, the page
// scrolls neither way, and each chart is whole when chosen; on a wide window, side by side.
void RoughnessSweepTest::both_charts_show_at_1280x720() {
  auto w = make_window();
  w->resize(1280, 720);
  w->show();
  QVERIFY(QTest::qWaitForWindowExposed(w.get()));
  widgets::RoughnessPanel* panel = w->roughness_panel();
  QTabWidget* pages = w->bottom_tabs();
  auto* area = qobject_cast<QScrollArea*>(pages->widget(pages->count() - 1));
  QVERIFY(area && area->widget() == panel);
  pages->setCurrentIndex(pages->count() - 1);
  QTRY_VERIFY(panel->charts_tabbed());
  QCOMPARE(panel->chart_tabs()->count(), 2);
  // Half the ticks on a chart of some 200 px: 0, 0.5, 1 ("0.25" read "0....").
  auto* x = qobject_cast<QValueAxis*>(panel->falls_view()->chart()->axes(Qt::Horizontal).value(0));
  QVERIFY(x);
  QVERIFY(x->max() > 1.0 && x->max() < 1.5);
  QCOMPARE(x->tickInterval(), 0.5);
  const auto whole = [&](QChartView* chart) {
    const QRect in_viewport(chart->mapTo(area->viewport(), QPoint(0, 0)), chart->size());
    return chart->isVisible() && area->viewport()->rect().contains(in_viewport);
  };
  for (int tab = 0; tab < 2; ++tab) {
    panel->chart_tabs()->setCurrentIndex(tab);
    QChartView* chart = tab == 0 ? panel->falls_view() : panel->cmt_view();
    QTRY_VERIFY2(whole(chart) && !area->horizontalScrollBar()->isVisible() && !area->verticalScrollBar()->isVisible(),
                 qPrintable(QStringLiteral("chart %1: %2x%3 at %4,%5 of a %6x%7 viewport")
                                .arg(tab).arg(chart->width()).arg(chart->height())
                                .arg(chart->mapTo(area->viewport(), QPoint(0, 0)).x())
                                .arg(chart->mapTo(area->viewport(), QPoint(0, 0)).y())
                                .arg(area->viewport()->width()).arg(area->viewport()->height())));
  }
  panel->chart_tabs()->setCurrentIndex(1);  // kept through a spell side by side
  // Side by side the page borrows the height it needs, as the others do (at 1580x960 it
  // scrolled 5 px, the charts' axis titles under the fold).
  w->resize(1580, 960);
  QTRY_COMPARE(w->width(), 1580);
  QTRY_VERIFY(!panel->charts_tabbed());
  QTest::qWait(100);
  QTRY_VERIFY2(area->verticalScrollBar()->maximum() == 0 && whole(panel->falls_view()) && whole(panel->cmt_view()),
               qPrintable(QStringLiteral("scrolls %1 px").arg(area->verticalScrollBar()->maximum())));
  w->resize(1600, 1000);
  QTRY_VERIFY2(!panel->charts_tabbed(), qPrintable(QStringLiteral("panel %1 px, minimum %2").arg(panel->width()).arg(panel->minimumSizeHint().width())));
  QTRY_VERIFY(whole(panel->falls_view()) && whole(panel->cmt_view()));
  QVERIFY(!panel->chart_tabs()->isVisible());
  QCOMPARE(x->tickInterval(), 0.25);
  w->resize(1280, 720);
  QTRY_VERIFY(panel->charts_tabbed());
  QCOMPARE(panel->chart_tabs()->currentIndex(), 1);
}

}  // namespace walklab::test

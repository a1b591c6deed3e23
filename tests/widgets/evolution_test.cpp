// The evolution panel end to end: a run started from the GUI reports each generation, finishes,
// and "adopt best" puts its result into the live simulation (issue 6 § Tests).
#include "evolution_test.hpp"

#include <QPushButton>
#include <QTemporaryDir>
#include <QUndoStack>
#include <filesystem>

#include "app/gui/evolution_runner.hpp"
#include "gui_fixture.hpp"
#include "widgets/controller_model.hpp"
#include "widgets/evolution_panel.hpp"
#include "widgets/fitness_chart.hpp"

namespace walklab::test {

namespace {
// A tiny run: 4 individuals, short trials, one thread.
widgets::EvolutionSettings tiny_run(int generations) {
  widgets::EvolutionSettings s;
  s.population = 4;
  s.generations = generations;
  s.seed = 7;
  s.threads = 1;
  s.trial_seconds = 0.5;
  s.from_current = true;
  return s;
}
}  // namespace

void EvolutionTest::two_generations_from_gui_then_adopt_best() {
  auto w = make_window();
  w->show();
  QTemporaryDir dir;
  widgets::EvolutionSettings s = tiny_run(2);
  s.out_dir = dir.filePath(QStringLiteral("run"));
  widgets::EvolutionPanel* panel = w->evolution_panel();
  panel->set_settings(s);
  QTest::mouseClick(panel->start_button(), Qt::LeftButton);
  QVERIFY2(w->evolution().running() || w->evolution().best(), qPrintable(panel->status()));
  QTRY_VERIFY_WITH_TIMEOUT(!w->evolution().running() && panel->start_button()->isEnabled(), 30000);
  QVERIFY2(panel->status().startsWith(QStringLiteral("done")), qPrintable(panel->status()));
  QCOMPARE(panel->chart()->point_count(), 2);
  QVERIFY(std::filesystem::exists((s.out_dir + QStringLiteral("/best.json")).toStdString()));

  const std::optional<evolution::Elite> best = w->evolution().best();
  QVERIFY(best.has_value());
  QCOMPARE(best->generation, 1);
  QVERIFY(panel->adopt_button()->isEnabled());
  QTest::mouseClick(panel->adopt_button(), Qt::LeftButton);
  const control::Controller& c = best->controller;
  QTRY_VERIFY(w->simulation().snapshot()->controller.networks[0].walk == c.networks[0].walk);
  for (int n = 0; n < c.network_count; ++n) {
    QVERIFY(w->simulation().snapshot()->controller.networks[n].walk == c.networks[n].walk);
    QVERIFY(w->simulation().snapshot()->controller.networks[n].mask == c.networks[n].mask);
  }
  QCOMPARE(w->simulation().snapshot()->controller.t_init, c.t_init);
  // Adopting is one undo step.
  w->controller_model().undo_stack()->undo();
  QTRY_VERIFY(w->simulation().snapshot()->controller.networks[0].walk ==
              default_controller().networks[0].walk);
}

void EvolutionTest::cancel_stops_run() {
  auto w = make_window();
  widgets::EvolutionPanel* panel = w->evolution_panel();
  widgets::EvolutionSettings s = tiny_run(100000);
  s.trial_seconds = 5.0;
  panel->set_settings(s);
  QTest::mouseClick(panel->start_button(), Qt::LeftButton);
  QVERIFY(w->evolution().running());
  QVERIFY(panel->cancel_button()->isEnabled());
  QTest::mouseClick(panel->cancel_button(), Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(!w->evolution().running() && panel->start_button()->isEnabled(), 20000);
  QVERIFY2(panel->status().startsWith(QStringLiteral("stopped")), qPrintable(panel->status()));
}

void EvolutionTest::fil_without_bootstrap_is_refused() {
  auto w = make_window();
  widgets::EvolutionPanel* panel = w->evolution_panel();
  widgets::EvolutionSettings s = tiny_run(2);
  s.topology = control::Topology::kFIL;
  s.from_current = false;
  panel->set_settings(s);
  QTest::mouseClick(panel->start_button(), Qt::LeftButton);
  QVERIFY(!w->evolution().running());
  QVERIFY2(panel->status().contains(QStringLiteral("LPD")), qPrintable(panel->status()));
}

}  // namespace walklab::test

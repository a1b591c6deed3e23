// The evolution panel end to end: a run started from the GUI reports each generation, finishes,
// and "adopt best" puts its result into the live simulation (issue 6 § Tests).
#include "evolution_test.hpp"

#include <QDir>
#include <QFileInfo>
#include <QFontMetricsF>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtCharts/QChart>
#include <QtCharts/QLegend>
#include <QtCharts/QLegendMarker>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "app/gui/evolution_runner.hpp"
#include "app/gui/run_browser.hpp"
#include "app/gui/simulation_thread3d.hpp"
#include "control/biped2d_inputs.hpp"
#include "evolution/run_folder.hpp"
#include "evolution/tournament.hpp"
#include "gui_fixture.hpp"
#include "io/controller_json.hpp"
#include "widgets/controller_model.hpp"
#include "widgets/evolution_panel.hpp"
#include "widgets/fitness_chart.hpp"
#include "widgets/form_fields.hpp"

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

// Clicks `button` and waits until the job it starts has finished; "" or what went wrong.
QString run_to_end(gui::MainWindow& w, QPushButton* button, int timeout_ms = 60000) {
  widgets::EvolutionPanel* panel = w.evolution_panel();
  if (!button->isEnabled()) return QStringLiteral("disabled: ") + button->toolTip();
  const QString before = panel->status();
  QTest::mouseClick(button, Qt::LeftButton);
  // A short job may be over already (a busy machine); one that started changed the status.
  if (!w.evolution().running() && panel->status() == before) return QStringLiteral("did not start: ") + panel->status();
  if (!QTest::qWaitFor(
          [&] { return !w.evolution().running() && panel->start_button()->isEnabled(); },
          timeout_ms))
    return QStringLiteral("still running: ") + panel->status();
  if (!panel->status().startsWith(QStringLiteral("done"))) return panel->status();
  return {};
}
#define RUN_TO_END(...)                                 \
  do {                                                  \
    const QString problem_ = run_to_end(__VA_ARGS__);   \
    QVERIFY2(problem_.isEmpty(), qPrintable(problem_)); \
  } while (0)

// The live simulation runs `c` (every network's weights and masks, and t_init).
bool simulation_runs(gui::MainWindow& w, const control::Controller& c) {
  const control::Controller& live = w.simulation().snapshot()->controller;
  if (live.network_count != c.network_count || live.t_init != c.t_init) return false;
  for (int n = 0; n < c.network_count; ++n)
    if (live.networks[n].walk != c.networks[n].walk ||
        live.networks[n].mask != c.networks[n].mask || live.networks[n].init != c.networks[n].init)
      return false;
  return true;
}
}  // namespace

void EvolutionTest::two_generations_from_gui_then_adopt_best() {
  auto w = make_window();
  w->show();
  QTemporaryDir dir;
  widgets::EvolutionSettings s = tiny_run(2);
  s.out_dir = dir.filePath(QStringLiteral("run"));
  // Tuned by hand before the run: its start says so, as a saved file would.
  const int bias = default_controller().bias_input();
  w->controller_model().set_weight(0, bias, default_controller().networks[0].walk[bias] + 1.0);
  const control::Controller tuned = w->controller_model().controller();
  widgets::EvolutionPanel* panel = w->evolution_panel();
  panel->set_settings(s);
  QTest::mouseClick(panel->start_button(), Qt::LeftButton);
  QVERIFY2(w->evolution().running() || w->evolution().best(), qPrintable(panel->status()));
  QTRY_VERIFY_WITH_TIMEOUT(!w->evolution().running() && panel->start_button()->isEnabled(), 30000);
  QVERIFY2(panel->status().startsWith(QStringLiteral("done")), qPrintable(panel->status()));
  QCOMPARE(panel->chart()->point_count(), 2);
  QVERIFY(std::filesystem::exists((s.out_dir + QStringLiteral("/best.json")).toStdString()));
  // The folder keeps the walker the run started from, and the files' command names it, so that
  // `walklab evolve` can make the run again; the elite's note is its own.
  const std::string start_path = (s.out_dir + QStringLiteral("/start.json")).toStdString();
  QVERIFY(std::filesystem::exists(start_path));
  const control::Controller start = io::load_controller(start_path);
  QVERIFY(io::to_json(start)["networks"] == io::to_json(tuned)["networks"]);
  QVERIFY2(start.provenance.note.rfind("1 weight changed (" + tuned.network_names[0] + ".bias) from ", 0) == 0,
           start.provenance.note.c_str());
  const control::Controller saved_best = io::load_controller((s.out_dir + QStringLiteral("/best.json")).toStdString());
  const QString command = QString::fromStdString(saved_best.provenance.command);
  QVERIFY2(command.startsWith(QStringLiteral("walklab evolve --topology LPD")), qPrintable(command));
  QVERIFY2(command.contains(QStringLiteral(" --roughness 1 --duration 0.5")), qPrintable(command));
  QVERIFY2(command.endsWith(QStringLiteral(" --from %1 --out %2").arg(QString::fromStdString(start_path), s.out_dir)),
           qPrintable(command));
  QVERIFY2(QString::fromStdString(saved_best.provenance.note).startsWith(QStringLiteral("the best individual of generation 1")),
           saved_best.provenance.note.c_str());

  const std::optional<evolution::Elite> best = w->evolution().best();
  QVERIFY(best.has_value());
  QCOMPARE(best->generation, 1);
  QVERIFY(panel->adopt_button()->isEnabled());
  // The button names what it adopts: the newest elite, and the end keeps the run's numbers.
  QVERIFY2(panel->adopt_button()->text().startsWith(QStringLiteral("Adopt gen. 1 (")),
           qPrintable(panel->adopt_button()->text()));
  QVERIFY2(panel->status().contains(QStringLiteral("last, 2 of 2 generations: best ")), qPrintable(panel->status()));
  QTest::mouseClick(panel->adopt_button(), Qt::LeftButton);
  const control::Controller& c = best->controller;
  QTRY_VERIFY(w->simulation().snapshot()->controller.networks[0].walk == c.networks[0].walk);
  for (int n = 0; n < c.network_count; ++n) {
    QVERIFY(w->simulation().snapshot()->controller.networks[n].walk == c.networks[n].walk);
    QVERIFY(w->simulation().snapshot()->controller.networks[n].mask == c.networks[n].mask);
  }
  QCOMPARE(w->simulation().snapshot()->controller.t_init, c.t_init);
  // It is named for where it came from, on the scene too (not just "LPD").
  QCOMPARE(w->controller_model().controller().name, std::string("LPD elite, gen. 1"));
  QTRY_COMPARE(w->simulation().snapshot()->scene.controller_name, std::string("LPD elite, gen. 1"));
  // Not saved, but not edited either (the title read "(edited)" with no edit made); an edit
  // makes it so.
  QVERIFY2(w->windowTitle().contains(QStringLiteral("(not saved)")), qPrintable(w->windowTitle()));
  w->controller_model().set_weight(0, 0, w->controller_model().controller().networks[0].walk[0] + 0.5);
  QVERIFY2(w->windowTitle().contains(QStringLiteral("(edited)")), qPrintable(w->windowTitle()));
  w->controller_model().undo_stack()->undo();
  QVERIFY2(w->windowTitle().contains(QStringLiteral("(not saved)")), qPrintable(w->windowTitle()));
  // Adopting is one undo step.
  w->controller_model().undo_stack()->undo();
  QTRY_VERIFY(w->simulation().snapshot()->controller.networks[0].walk == tuned.networks[0].walk);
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

// Resume… goes on with a run in its folder from its checkpoint, as `walklab evolve --resume`:
// refused (the folder untouched) at its target or while another run writes the folder, then
// its next generations join its log and the chart after its history.
void EvolutionTest::resume_a_run_folder_from_gui() {
  auto w = make_window();
  QTemporaryDir tmp;
  widgets::EvolutionSettings s = tiny_run(1);
  s.out_dir = tmp.filePath(QStringLiteral("run"));
  widgets::EvolutionPanel* panel = w->evolution_panel();
  panel->set_settings(s);
  RUN_TO_END(*w, panel->start_button());
  const std::filesystem::path dir = s.out_dir.toStdString();
  auto log_rows = [&] {
    std::ifstream in(dir / "log.csv");
    return static_cast<int>(std::count(std::istreambuf_iterator<char>(in), {}, '\n')) - 1;
  };
  QCOMPARE(log_rows(), 1);

  panel->request_resume(s.out_dir);
  QVERIFY(!w->evolution().running());
  QVERIFY2(panel->status().contains(QStringLiteral("has run all 1 of its generations: set Generations above 1")),
           qPrintable(panel->status()));

  // The Generations field gives it a new target, as `evolve --resume DIR --generations 3` does.
  s.generations = 3;
  panel->set_settings(s);
  const evolution::RunFolder folder = evolution::RunFolder::open(dir);
  {
    const evolution::RunFolderLock other = folder.lock_for_writing();  // another run writes it
    panel->request_resume(s.out_dir);
    QVERIFY(!w->evolution().running());
    QVERIFY2(panel->status().contains(QStringLiteral("another run is writing")), qPrintable(panel->status()));
  }
  // The fields and rules typed since for another run; the panel shows the resumed run's own
  // while it goes (it showed the other folder and the window's rules), the window's after.
  widgets::EvolutionSettings other = s;
  other.out_dir = tmp.filePath(QStringLiteral("another"));
  other.seed = s.seed + 90;
  other.population = s.population + 3;
  panel->set_settings(other);
  trial::TrialRules work;
  work.work_budget = true;
  work.budget = 200.0;
  w->set_trial_rules(work);
  panel->request_resume(s.out_dir);
  QVERIFY2(panel->status().startsWith(QStringLiteral("resumed")), qPrintable(panel->status()));
  QCOMPARE(panel->settings().out_dir, s.out_dir);
  QCOMPARE(panel->settings().seed, s.seed);
  QCOMPARE(panel->settings().population, s.population);
  QCOMPARE(panel->settings().generations, 3);
  QVERIFY2(panel->trial_rules_text().startsWith(QStringLiteral("the resumed run's: torque budget 3000 N m s")),
           qPrintable(panel->trial_rules_text()));
  QVERIFY(!panel->resume_button()->isEnabled() || !w->evolution().running());
  QTRY_VERIFY_WITH_TIMEOUT(!w->evolution().running() && panel->start_button()->isEnabled(), 30000);
  QVERIFY2(panel->status().startsWith(QStringLiteral("done")), qPrintable(panel->status()));
  // After it, its pruning and tournament walk its rules, which the panel says until a new run.
  QVERIFY2(panel->trial_rules_text().startsWith(QStringLiteral("the resumed run's: torque budget 3000 N m s")),
           qPrintable(panel->trial_rules_text()));
  QCOMPARE(log_rows(), 3);
  QCOMPARE(folder.read().generation, 3);
  QCOMPARE(panel->chart()->point_count(), 3);  // generation 0 from the log, then 1 and 2
  QCOMPARE(panel->chart()->marker_count(), 1);  // "resumed"
  QCOMPARE(panel->chart()->x_end(), 3.0);  // the run's target
  QCOMPARE(w->evolution().best()->generation, 2);
  QVERIFY2(panel->adopt_button()->text().startsWith(QStringLiteral("Adopt gen. 2")),
           qPrintable(panel->adopt_button()->text()));
  const std::string command = io::load_controller(dir / "best.json").provenance.command;
  QVERIFY2(QString::fromStdString(command).endsWith(
               QStringLiteral(" && walklab evolve --resume %1 --generations 3").arg(s.out_dir)),
           command.c_str());
  QVERIFY_THROWS_NO_EXCEPTION((void)folder.lock_for_writing());  // let go once the run is over
  // Its tournament's winner goes beside its files, as `walklab tournament --run DIR` writes it
  // (it was lost with the window), and the panel says where.
  other.candidate_trials = 2;
  other.final_trials = 2;
  other.out_dir = s.out_dir;
  panel->set_settings(other);
  RUN_TO_END(*w, panel->tournament_button());
  QVERIFY(panel->trial_rules_text().startsWith(QStringLiteral("the resumed run's")));
  const auto won = w->evolution().tournament();
  QVERIFY(won.has_value());
  QVERIFY(std::filesystem::exists(dir / "winner.json"));
  const control::Controller winner = io::load_controller(dir / "winner.json");
  QCOMPARE(winner.provenance.generation, won->champion.provenance.generation);
  QVERIFY2(QString::fromStdString(winner.provenance.note).startsWith(QStringLiteral("tournament winner of %1").arg(s.out_dir)),
           winner.provenance.note.c_str());
  QVERIFY2(panel->status().contains(QStringLiteral("saved to %1").arg(QString::fromStdString((dir / "winner.json").string()))),
           qPrintable(panel->status()));
  // A new run walks the window's rules, and the panel says them again.
  other.out_dir.clear();
  other.generations = 1;
  panel->set_settings(other);
  RUN_TO_END(*w, panel->start_button());
  QVERIFY2(panel->trial_rules_text().startsWith(QStringLiteral("work budget 200 J")), qPrintable(panel->trial_rules_text()));
}

// A resumed 3D run shows its own population and seed, but leaves the 2D fields it has no value
// for: its roughness is the 3D terrain's r (0.01 put into the 2D field made the next 2D run's
// terrain nearly flat) and its topology SIL.
void EvolutionTest::a_resumed_3d_run_leaves_the_2d_fields() {
  widgets::EvolutionPanel panel;
  widgets::EvolutionSettings mine = tiny_run(5);
  mine.topology = control::Topology::kFIL;
  mine.roughness = 0.8;
  panel.set_settings(mine);
  widgets::ResumedRun run;
  run.dir = QStringLiteral("run3d");
  run.first_generation = 2;
  run.total_generations = 10;
  run.trials_per_generation = 7;
  run.three_d = true;
  run.settings.topology = control::Topology::kSIL;
  run.settings.roughness = 0.01;
  run.settings.population = 7;
  run.settings.seed = 42;
  run.rules = QStringLiteral("the paper's (3D)");
  panel.on_resumed(run);
  QCOMPARE(panel.settings().topology, control::Topology::kFIL);
  QCOMPARE(panel.settings().roughness, 0.8);
  QCOMPARE(panel.settings().population, 7);
  QCOMPARE(panel.settings().seed, std::uint64_t{42});
  QCOMPARE(panel.settings().out_dir, QStringLiteral("run3d"));
  // Nor does a resumed run say what it would drop of the live walker's links: it goes on from
  // its checkpoint (a 2D run resumed as FIL said an LPD live walker's links would come back).
  control::Controller lpd = io::load_controller(asset("controllers/lpd.json"));
  panel.set_live_walker(lpd, false);
  QVERIFY2(panel.dropped_links_text().isEmpty(), qPrintable(panel.dropped_links_text()));
}

// The command line takes any 64-bit seed; the panel's Seed field, an int, showed
// 12345678901234567890 as -350287150 and a run started after it used another seed.
void EvolutionTest::a_resumed_run_shows_its_64_bit_seed() {
  widgets::EvolutionPanel panel;
  panel.set_settings(tiny_run(5));
  widgets::ResumedRun run;
  run.dir = QStringLiteral("run-big-seed");
  run.first_generation = 2;
  run.total_generations = 10;
  run.trials_per_generation = 4;
  run.settings.population = 4;
  run.settings.seed = 12345678901234567890ULL;
  run.rules = QStringLiteral("torque budget 1000 N m s (the paper's)");
  panel.on_resumed(run);
  // A figure and its unit stay on one line ("1000 N" over "m s" at 1280 px).
  bool whole = false;
  for (const QLabel* label : panel.findChildren<QLabel*>())
    whole = whole || label->text().contains(QStringLiteral("1000\u00A0N\u00A0m\u00A0s"));
  QVERIFY(whole);
  QCOMPARE(panel.trial_rules_text(), QStringLiteral("the resumed run's: torque budget 1000 N m s (the paper's)"));
  QCOMPARE(panel.settings().seed, std::uint64_t{12345678901234567890ULL});
  auto* field = panel.findChild<widgets::SeedField*>();
  QVERIFY(field);
  QCOMPARE(field->text(), QStringLiteral("12345678901234567890"));
}

// Typed, stepped and at the ends of its range, the seed field keeps a 64-bit seed whole.
void EvolutionTest::the_seed_field_takes_any_64_bit_seed() {
  widgets::SeedField field;
  field.setKeyboardTracking(false);
  field.show();
  QVERIFY(QTest::qWaitForWindowExposed(&field));
  std::vector<std::uint64_t> changes;
  connect(&field, &widgets::SeedField::valueChanged, &field, [&](std::uint64_t s) { changes.push_back(s); });
  field.setFocus();
  field.selectAll();
  QTest::keyClicks(&field, QStringLiteral("18446744073709551615"));  // 2⁶⁴ − 1
  QVERIFY(changes.empty());  // not before Enter, with keyboard tracking off
  QTest::keyClick(&field, Qt::Key_Return);
  QCOMPARE(changes, std::vector<std::uint64_t>{18446744073709551615ULL});
  field.stepBy(1);  // the top: no wrap to 0
  QCOMPARE(field.value(), std::uint64_t{18446744073709551615ULL});
  field.stepBy(-5);
  QCOMPARE(field.value(), std::uint64_t{18446744073709551610ULL});
  QCOMPARE(field.text(), QStringLiteral("18446744073709551610"));
  // A digit past 64 bits and a letter are refused as they are typed.
  field.selectAll();
  QTest::keyClicks(&field, QStringLiteral("184467440737095516159x"));
  QCOMPARE(field.text(), QStringLiteral("18446744073709551615"));
  QTest::keyClick(&field, Qt::Key_Return);
  QCOMPARE(field.value(), std::uint64_t{18446744073709551615ULL});
  field.setValue(0);
  field.stepBy(-1);  // the bottom: no wrap to 2⁶⁴ − 1
  QCOMPARE(field.value(), std::uint64_t{0});
  // A seed typed, then an arrow: one change, from the typed seed (the typed one was signalled
  // too: two terrains for one arrow); a typed "007" entered reads "7", as a QSpinBox's does.
  changes.clear();
  field.selectAll();
  QTest::keyClicks(&field, QStringLiteral("12"));
  field.stepBy(1);
  QCOMPARE(changes, std::vector<std::uint64_t>{13});
  field.selectAll();
  QTest::keyClicks(&field, QStringLiteral("007"));
  QTest::keyClick(&field, Qt::Key_Return);
  QCOMPARE(field.value(), std::uint64_t{7});
  QCOMPARE(field.text(), QStringLiteral("7"));
}

// A resumed pruning run's chart: its pruning phase from the generation it began (the log marks
// only the generations that removed a link), the stop where the checkpoint says, then the resume;
// its next generations are after pruning.
void EvolutionTest::resumed_pruning_run_shows_its_phases() {
  widgets::EvolutionPanel panel;
  widgets::ResumedRun run;
  run.dir = QStringLiteral("sil-run");
  run.first_generation = 10;
  run.total_generations = 20;
  run.trials_per_generation = 4;
  run.pruning = true;
  run.pruning_started_at = 5;
  run.pruning_stopped_at = 8;
  run.elite_generation = 9;
  run.elite_fitness = 3.2;
  run.settings.generations = 20;
  run.rules = QStringLiteral("the paper's");
  for (int g = 0; g < 10; ++g) {
    analysis::RunLogRow row;
    row.generation = g;
    row.best = 1.0 + g;
    row.mean = 0.5;
    row.pruning = g == 5;
    run.history.push_back(row);
  }
  panel.on_resumed(run);
  QCOMPARE(panel.chart()->point_count(), 10);
  QCOMPARE(panel.chart()->phase_count(), 2);
  QCOMPARE(panel.chart()->marker_count(), 3);  // pruning began, pruning stopped, resumed
  QCOMPARE(panel.chart()->best_point(5), QPointF(5, 6.0));
  QVERIFY2(panel.status().startsWith(QStringLiteral("resumed sil-run: generation 11 of 20")), qPrintable(panel.status()));
  QVERIFY(panel.adopt_button()->isEnabled());
  QVERIFY2(panel.adopt_button()->text().startsWith(QStringLiteral("Adopt gen. 9 (3.2")),
           qPrintable(panel.adopt_button()->text()));
  QVERIFY(!panel.start_button()->isEnabled() && !panel.resume_button()->isEnabled());
  panel.on_generation(10, 12.0, 6.0, 25.0, 12.0, 40, 20, true);
  QCOMPARE(panel.chart()->marker_count(), 3);  // the stop is marked once
  QVERIFY2(panel.status().startsWith(QStringLiteral("after pruning, 11 of 20 generations")), qPrintable(panel.status()));
  QCOMPARE(panel.chart()->x_end(), 20.0);
  // A target that moves (a resumed pruning run's stop rule fired): the axis and the Generations
  // field, which show the run's settings, follow it (they kept 20).
  panel.on_generation(11, 12.0, 6.0, 25.0, 12.0, 40, 15, false);
  QVERIFY2(panel.status().startsWith(QStringLiteral("after pruning, 12 of 15 generations")), qPrintable(panel.status()));
  QVERIFY2(panel.chart()->x_end() >= 15.0 && panel.chart()->x_end() < 20.0, qPrintable(QString::number(panel.chart()->x_end())));
  QCOMPARE(panel.settings().generations, 15);
  // The line of rules says the resumed 2D run's while a 2D walker is live, and a 3D run's with
  // the 3D walker live (it kept the 2D run's torque budget there).
  QVERIFY2(panel.trial_rules_text().startsWith(QStringLiteral("the resumed run's")), qPrintable(panel.trial_rules_text()));
  panel.set_three_d(true);
  QCOMPARE(panel.trial_rules_text(), QStringLiteral("the paper's (3D)"));
  panel.set_three_d(false);
  QVERIFY2(panel.trial_rules_text().startsWith(QStringLiteral("the resumed run's")), qPrintable(panel.trial_rules_text()));
  // A new run afterwards starts a chart of its own: none of the resumed run's phases or marks
  // (a fresh 3D run showed its "resumed" and "pruning" labels, clamped into the plot), and its
  // trial rules line says the window's rules, not the resumed run's.
  panel.on_finished(true, QStringLiteral("done"));
  widgets::EvolutionSettings fresh = panel.settings();
  fresh.generations = 2;
  panel.on_started(fresh);
  QCOMPARE(panel.chart()->marker_count(), 0);
  QCOMPARE(panel.chart()->phase_count(), 1);
  QCOMPARE(panel.chart()->point_count(), 0);
  QVERIFY(panel.chart()->marker_label_rects().isEmpty());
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

// The Topology offers SIL: a run that evolves the live walker's own links, as `walklab evolve
// --topology SIL --from F` (as LPD the panel switched 47 of a SIL's links off, as FIL it brought
// 31 back at 0). A pruned walker opened chooses it; an LPD walker is refused.
void EvolutionTest::sil_run_from_gui_keeps_the_walkers_links() {
  auto w = make_window();
  widgets::EvolutionPanel* panel = w->evolution_panel();
  widgets::EvolutionSettings s = tiny_run(1);
  s.topology = control::Topology::kSIL;
  panel->set_settings(s);
  QTest::mouseClick(panel->start_button(), Qt::LeftButton);  // the test walker is LPD
  QVERIFY(!w->evolution().running());
  QVERIFY2(panel->status().contains(QStringLiteral("pruned walker")), qPrintable(panel->status()));
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/sil.json"))));
  QCOMPARE(panel->settings().topology, control::Topology::kSIL);
  QVERIFY(panel->dropped_links_text().isEmpty());
  s = panel->settings();
  s.population = 4;
  s.generations = 1;
  s.trial_seconds = 0.5;
  s.threads = 1;
  panel->set_settings(s);
  RUN_TO_END(*w, panel->start_button());
  const control::Controller& sil = w->controller_model().controller();
  const auto best = w->evolution().best();
  QVERIFY(best);
  QCOMPARE(best->controller.connection_count(), sil.connection_count());
  for (int n = 0; n < sil.network_count; ++n)
    for (int i = 0; i < sil.input_count; ++i) QCOMPARE(best->controller.networks[n].mask[i], sil.networks[n].mask[i]);
}

// The optimiser combo: a CMA-ES run from the current controller, whose follow-ups are the
// tournament but not pruning (its links are fixed), with the reason on the prune button.
void EvolutionTest::cmaes_run_from_gui_then_no_pruning() {
  auto w = make_window();
  widgets::EvolutionPanel* panel = w->evolution_panel();
  widgets::EvolutionSettings s = tiny_run(2);
  s.topology = control::Topology::kFIL;
  s.cmaes = true;
  panel->set_settings(s);
  QCOMPARE(panel->settings().cmaes, true);
  RUN_TO_END(*w, panel->start_button());
  const std::optional<evolution::RunState> run = w->evolution().state();
  QVERIFY(run.has_value());
  QVERIFY(run->config.optimizer == evolution::Optimizer::kCmaes);
  QVERIFY(run->cmaes.has_value());
  QCOMPARE(run->cmaes->state.updates, 2);
  QCOMPARE(run->population.front().connection_count(), 96);
  QCOMPARE(panel->chart()->point_count(), 2);
  QVERIFY(panel->tournament_button()->isEnabled());
  QVERIFY(!panel->prune_button()->isEnabled());
  QVERIFY2(panel->prune_button()->toolTip().contains(QStringLiteral("CMA-ES")),
           qPrintable(panel->prune_button()->toolTip()));
  // Each row's settings go with its button: the pruning row's are off, the tournament's on.
  const auto same_row = [&](QPushButton* button) {
    QGridLayout* grid = nullptr;
    for (QGridLayout* g : panel->findChildren<QGridLayout*>())
      if (g->indexOf(button) >= 0) grid = g;
    int row = -1, column = 0, row_span = 0, column_span = 0;
    QVERIFY(grid);
    grid->getItemPosition(grid->indexOf(button), &row, &column, &row_span, &column_span);
    for (int c = 0; c < grid->columnCount(); ++c)
      if (QLayoutItem* item = grid->itemAtPosition(row, c); item && item->widget())
        QVERIFY2(item->widget()->isEnabled() == button->isEnabled(), qPrintable(button->text()));
  };
  same_row(panel->prune_button());
  same_row(panel->tournament_button());
}

// "Terrains each": every individual walks that many terrains a generation; the run's log counts
// every trial and the run's config carries the count.
void EvolutionTest::several_terrains_per_individual_from_gui() {
  auto w = make_window();
  widgets::EvolutionPanel* panel = w->evolution_panel();
  widgets::EvolutionSettings s = tiny_run(2);
  s.trials_per_individual = 3;
  panel->set_settings(s);
  QCOMPARE(panel->settings().trials_per_individual, 3);
  RUN_TO_END(*w, panel->start_button());
  const std::optional<evolution::RunState> run = w->evolution().state();
  QVERIFY(run.has_value());
  QCOMPARE(run->config.trials_per_individual, 3);
  QCOMPARE(run->evaluations, 2LL * 3 * s.population);
}

// A walker brought in sets the panel's topology to its own, so that a run from it keeps its
// links; a topology chosen that would switch some off says how many, and edits keep the choice.
void EvolutionTest::topology_follows_the_walker_and_dropped_links_are_said() {
  auto w = make_window();
  w->show();
  widgets::EvolutionPanel* panel = w->evolution_panel();
  QVERIFY(w->show_tab(panel));
  QCOMPARE(panel->settings().topology, control::Topology::kLPD);  // the test walker is LPD
  QVERIFY(panel->dropped_links_text().isEmpty());
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/fil-cmaes.json"))));
  QCOMPARE(panel->settings().topology, control::Topology::kFIL);
  QVERIFY(panel->dropped_links_text().isEmpty());
  widgets::EvolutionSettings s = panel->settings();
  s.topology = control::Topology::kLPD;
  panel->set_settings(s);
  const control::Controller fil = w->controller_model().controller();
  const int lpd_links = control::biped2d_inputs::make_controller(control::Topology::kLPD).connection_count();
  const QString text = panel->dropped_links_text();
  QVERIFY2(text.contains(QStringLiteral("FIL with %1 links").arg(fil.connection_count())), qPrintable(text));
  QVERIFY2(text.contains(QStringLiteral("%1 of them switched off").arg(fil.connection_count() - lpd_links)),
           qPrintable(text));
  auto* label = panel->findChild<QLabel*>(QStringLiteral("dropped_links"));
  QVERIFY(label && label->isVisible());
  // FIL, the walker's own topology, drops none.
  s.topology = control::Topology::kFIL;
  panel->set_settings(s);
  QVERIFY(panel->dropped_links_text().isEmpty());
  // A link pruned by hand: a FIL run would switch it back on, and says so.
  QVERIFY(w->controller_model().set_link(control::biped2d_inputs::kStanceAnkleNetwork,
                                         control::biped2d_inputs::kInterLegAngle, false));
  QTRY_VERIFY2(panel->dropped_links_text().contains(QStringLiteral("1 more switched on at weight 0")),
               qPrintable(panel->dropped_links_text()));
  QCOMPARE(panel->settings().topology, control::Topology::kFIL);  // the edit kept the choice
  QVERIFY(w->controller_model().set_link(control::biped2d_inputs::kStanceAnkleNetwork,
                                         control::biped2d_inputs::kInterLegAngle, true));
  QTRY_VERIFY(panel->dropped_links_text().isEmpty());
  // Not from the live walker: nothing is dropped.
  s.topology = control::Topology::kLPD;
  s.from_current = false;
  panel->set_settings(s);
  QVERIFY(panel->dropped_links_text().isEmpty());
  QVERIFY(!label->isVisible());
}

// Simulation → Trial rules… apply to the panel's runs: the panel says which, the run's trials
// spend a work budget, and the run's command records it; the paper's rules come back, per
// topology.
void EvolutionTest::runs_walk_the_windows_trial_rules() {
  auto w = make_window();
  widgets::EvolutionPanel* panel = w->evolution_panel();
  QVERIFY2(panel->trial_rules_text().contains(QStringLiteral("torque budget 3000 N m s (the paper's)")),
           qPrintable(panel->trial_rules_text()));
  trial::TrialRules work;
  work.work_budget = true;
  work.budget = 200.0;
  work.flight_tolerance = 0.02;
  w->set_trial_rules(work);
  QVERIFY2(panel->trial_rules_text().startsWith(QStringLiteral("work budget 200 J, flights up to 0.02 s")),
           qPrintable(panel->trial_rules_text()));
  widgets::EvolutionSettings s = tiny_run(1);
  s.trial_seconds = 20.0;  // long enough for the budget to end some trials
  panel->set_settings(s);
  RUN_TO_END(*w, panel->start_button());
  const std::optional<evolution::RunState> run = w->evolution().state();
  QVERIFY(run.has_value());
  QVERIFY(run->config.trial.budget_counts_work);
  QCOMPARE(run->config.trial.torque_budget, 200.0);
  QCOMPARE(run->config.trial.flight_tolerance, 0.02);
  QVERIFY2(QString::fromStdString(run->config.command).contains(QStringLiteral(" --duration 20 --work-budget --budget 200 --flight-tolerance 0.02")),
           run->config.command.c_str());

  // A budget on positive work alone reaches the run too.
  work.positive_work_only = true;
  w->set_trial_rules(work);
  QVERIFY2(panel->trial_rules_text().startsWith(QStringLiteral("positive-work budget 200 J")),
           qPrintable(panel->trial_rules_text()));
  RUN_TO_END(*w, panel->start_button());
  const std::optional<evolution::RunState> positive = w->evolution().state();
  QVERIFY(positive.has_value());
  QVERIFY(positive->config.trial.budget_counts_work && positive->config.trial.budget_counts_only_positive_work);
  QVERIFY2(QString::fromStdString(positive->config.command).contains(QStringLiteral("--work-budget --positive-work-only --budget 200")),
           positive->config.command.c_str());

  w->set_trial_rules({});
  s.topology = control::Topology::kFIL;
  panel->set_settings(s);
  QCOMPARE(panel->trial_rules_text(), QStringLiteral("torque budget 1000 N m s (the paper's)"));
}

void EvolutionTest::pruning_and_tournament_need_a_suitable_run() {
  auto w = make_window();
  widgets::EvolutionPanel* panel = w->evolution_panel();
  // No run yet: both are off, and the runner says why in one line.
  QVERIFY(!panel->prune_button()->isEnabled());
  QVERIFY(!panel->tournament_button()->isEnabled());
  QString error;
  QVERIFY(!w->evolution().start_pruning(200, 1000, 1, &error));
  QVERIFY2(error.contains(QStringLiteral("run one first")), qPrintable(error));
  QVERIFY(!w->evolution().start_tournament(20, 100, 1, &error));
  QVERIFY2(error.contains(QStringLiteral("run one first")), qPrintable(error));

  // A two-generation LPD run: the tournament can work, pruning cannot (topology, length).
  panel->set_settings(tiny_run(2));
  RUN_TO_END(*w, panel->start_button());
  QVERIFY(panel->tournament_button()->isEnabled());
  QVERIFY(!panel->prune_button()->isEnabled());
  QVERIFY2(panel->prune_button()->toolTip().contains(QStringLiteral("at least 50 generations")),
           qPrintable(panel->prune_button()->toolTip()));
  QVERIFY(!w->evolution().start_pruning(200, 1000, 1, &error));
  QVERIFY(!error.contains(QLatin1Char('\n')));
  QVERIFY(!w->evolution().running());

  // While a run is going neither starts.
  widgets::EvolutionSettings slow = tiny_run(100000);
  slow.trial_seconds = 5.0;
  panel->set_settings(slow);
  QTest::mouseClick(panel->start_button(), Qt::LeftButton);
  QVERIFY(w->evolution().running());
  QVERIFY(!panel->tournament_button()->isEnabled());
  QVERIFY(!w->evolution().start_tournament(2, 2, 1, &error));
  QVERIFY2(error.contains(QStringLiteral("run is going")), qPrintable(error));
  QTest::mouseClick(panel->cancel_button(), Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(!w->evolution().running() && panel->start_button()->isEnabled(), 20000);
}

void EvolutionTest::prune_a_fil_run_from_gui_removes_links() {
  auto w = make_window();
  w->show();
  widgets::EvolutionPanel* panel = w->evolution_panel();
  QVERIFY(w->show_tab(panel));
  // A FIL run of 50 generations (the pruning rule's reference window), bootstrapped from the
  // live LPD controller.
  widgets::EvolutionSettings s = tiny_run(gui::EvolutionRunner::kPruningReference);
  s.topology = control::Topology::kFIL;
  s.trial_seconds = 2.0;  // long enough to walk: 0.5 s trials all score the same
  s.prune_after = 10;
  s.prune_cap = 50;  // then the 10 after it
  // In a run folder, so that the pruning goes into one beside it (it had been held in memory
  // only, lost with the window). A folder of that name left empty is taken.
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  s.out_dir = dir.filePath(QStringLiteral("fil"));
  const QString prune_dir = dir.filePath(QStringLiteral("fil-prune"));
  QVERIFY(QDir().mkpath(prune_dir));
  panel->set_settings(s);
  RUN_TO_END(*w, panel->start_button());
  const std::optional<evolution::RunState> fil = w->evolution().state();
  QVERIFY(fil.has_value());
  QCOMPARE(fil->generation, s.generations);
  const int fil_links = fil->elites.back().controller.connection_count();
  QVERIFY(panel->prune_button()->isEnabled());

  RUN_TO_END(*w, panel->prune_button());
  const std::optional<evolution::RunState> pruned = w->evolution().state();
  QVERIFY(pruned.has_value());
  QVERIFY(pruned->config.pruning.enabled);
  QCOMPARE(pruned->config.topology, control::Topology::kSIL);
  QVERIFY(pruned->generation > fil->generation);
  // The chart shows both phases, the pruning one marked.
  QCOMPARE(panel->chart()->phase_count(), 2);
  QCOMPARE(panel->chart()->point_count(), pruned->generation);
  // The stop rule or the cap ended pruning, the 10 generations after it ran, and the chart marks
  // both the phase and where pruning stopped.
  QVERIFY(pruned->pruning_stopped_at >= fil->generation);
  QCOMPARE(pruned->generation, pruned->pruning_stopped_at + 1 + s.prune_after);
  QCOMPARE(panel->chart()->marker_count(), 2);
  // Links went: the best of some pruning generation, and the newest elite, have fewer than FIL's.
  int fewest = fil_links;
  for (const evolution::Elite& e : pruned->elites)
    if (e.generation >= fil->generation) fewest = std::min(fewest, e.controller.connection_count());
  QVERIFY2(fewest < fil_links,
           qPrintable(QStringLiteral("%1 links of %2").arg(fewest).arg(fil_links)));
  QVERIFY(pruned->elites.back().controller.connection_count() < fil_links);
  QVERIFY2(panel->status().contains(QStringLiteral("links")), qPrintable(panel->status()));
  // What ended pruning, by the generation's name as Adopt's "gen. N" (the count had been read
  // as one), the cap not called the stop rule.
  const bool capped = pruned->pruning_stopped_by == evolution::PruningStop::kCap;
  QVERIFY(capped || pruned->pruning_stopped_by == evolution::PruningStop::kRule);
  const QString ended = capped ? QStringLiteral("the cap of %1 generations ended pruning with generation %2").arg(s.prune_cap).arg(pruned->pruning_stopped_at)
                               : QStringLiteral("the stop rule ended pruning with generation %1").arg(pruned->pruning_stopped_at);
  QVERIFY2(panel->status().contains(ended), qPrintable(panel->status()));
  QVERIFY2(panel->status().contains(QStringLiteral("%1 generations in all").arg(pruned->generation)), qPrintable(panel->status()));
  maybe_save_shot(panel, QStringLiteral("evolution-panel-pruned"));
  // Its folder holds the pruning run as `walklab prune --from fil --out fil-prune` writes it:
  // its checkpoint the state at its end, its log the pruning's generations, and that command; the panel's
  // Run folder is it, for Resume….
  QCOMPARE(panel->settings().out_dir, prune_dir);
  const evolution::RunState saved = evolution::RunFolder::open(prune_dir.toStdString()).read();
  QCOMPARE(saved.generation, pruned->generation);
  QVERIFY(saved.config.pruning.enabled);
  QCOMPARE(saved.pruning_stopped_at, pruned->pruning_stopped_at);
  QCOMPARE(saved.elites.back().controller.connection_count(), pruned->elites.back().controller.connection_count());
  const std::string command = saved.config.command;
  QVERIFY2(command.find("walklab prune --from " + s.out_dir.toStdString() + " --out " + prune_dir.toStdString() +
                        " --after 10 --max-generations 50") != std::string::npos,
           command.c_str());
  QCOMPARE(analysis::read_run_log((prune_dir + QStringLiteral("/log.csv")).toStdString()).rows.size(),
           static_cast<std::size_t>(pruned->generation - fil->generation));  // the pruning's generations
  // Pruned once: Prune is off and says why (it pruned the pruning run again, into
  // fil-prune-prune).
  QVERIFY(!panel->prune_button()->isEnabled());
  QVERIFY2(panel->prune_button()->toolTip().contains(QStringLiteral("a pruning run already")),
           qPrintable(panel->prune_button()->toolTip()));
  // The FIL run's own files are as it left them.
  QCOMPARE(evolution::RunFolder::open(s.out_dir.toStdString()).read().generation, fil->generation);

  // The tournament now takes the pruning run's elites, its winner saved in the pruning folder.
  s.candidate_trials = 2;
  s.final_trials = 2;
  panel->set_settings(s);
  RUN_TO_END(*w, panel->tournament_button());
  QVERIFY(w->evolution().tournament().has_value());
  QVERIFY(QFileInfo::exists(prune_dir + QStringLiteral("/winner.json")));
  // Adopted, it is the walker in that file, not one with edits to save (the title said
  // "(edited)" and Open asked to save it).
  QVERIFY(panel->adopt_button()->isEnabled());
  QTest::mouseClick(panel->adopt_button(), Qt::LeftButton);
  QTRY_VERIFY2(w->windowTitle().contains(QStringLiteral("winner")), qPrintable(w->windowTitle()));
  QVERIFY2(!w->windowTitle().contains(QStringLiteral("edited")), qPrintable(w->windowTitle()));
  // A second pruning of the same run takes the next free name.
  const std::filesystem::path second((s.out_dir + QStringLiteral("-prune-2")).toStdString());
  QCOMPARE(gui::EvolutionRunner::pruning_folder_for(s.out_dir.toStdString()), second);
  // However the run's folder is spelt, beside it: "DIR/" and "DIR/." (it went inside the run,
  // "DIR/.-prune"); an empty file of the name is not free (RunFolder refuses it).
  QCOMPARE(gui::EvolutionRunner::pruning_folder_for((s.out_dir + QStringLiteral("/")).toStdString()), second);
  QCOMPARE(gui::EvolutionRunner::pruning_folder_for((s.out_dir + QStringLiteral("/.")).toStdString()), second);
  std::ofstream{second};
  QCOMPARE(gui::EvolutionRunner::pruning_folder_for(s.out_dir.toStdString()),
           std::filesystem::path((s.out_dir + QStringLiteral("-prune-3")).toStdString()));
}

void EvolutionTest::tournament_from_gui_then_adopt_winner() {
  auto w = make_window();
  w->show();
  widgets::EvolutionPanel* panel = w->evolution_panel();
  QVERIFY(w->show_tab(panel));
  widgets::EvolutionSettings s = tiny_run(4);
  s.candidate_trials = 3;
  s.final_trials = 4;
  panel->set_settings(s);
  RUN_TO_END(*w, panel->start_button());
  const std::optional<evolution::RunState> run = w->evolution().state();
  QVERIFY(run.has_value());
  QCOMPARE(static_cast<int>(run->elites.size()), 4);

  RUN_TO_END(*w, panel->tournament_button());
  const std::optional<evolution::TournamentResult> t = w->evolution().tournament();
  QVERIFY(t.has_value());
  QCOMPARE(static_cast<int>(t->candidate_means.size()), 4);
  QCOMPARE(static_cast<int>(t->final_results.size()), 4);
  QVERIFY(t->winner >= 0 && t->winner < 4);
  // The winner is the best mean and is one of the run's elites.
  for (double m : t->candidate_means) QVERIFY(m <= t->winner_mean);
  const evolution::Elite& elite = run->elites[static_cast<std::size_t>(t->winner)];
  QCOMPARE(t->champion.provenance.generation, elite.generation);
  QVERIFY(io::to_json(t->champion)["networks"] == io::to_json(elite.controller)["networks"]);
  QVERIFY2(panel->status().contains(QStringLiteral("generation %1").arg(elite.generation)),
           qPrintable(panel->status()));
  QVERIFY2(panel->status().contains(QStringLiteral("Cmt")), qPrintable(panel->status()));
  const int winner_falls = t->candidate_falls[static_cast<std::size_t>(t->winner)];
  QVERIFY2(panel->status().contains(QStringLiteral("%1 of 3 fell").arg(winner_falls)), qPrintable(panel->status()));
  QVERIFY(panel->adopt_button()->text().startsWith(QStringLiteral("Adopt winner")));
  maybe_save_shot(panel, QStringLiteral("evolution-panel-tournament"));

  // Adopt puts the champion into the running simulation.
  apply(*w, gui::cmd::Pause{false});
  QVERIFY(panel->adopt_button()->isEnabled());
  QTest::mouseClick(panel->adopt_button(), Qt::LeftButton);
  QTRY_VERIFY(simulation_runs(*w, t->champion));
  QVERIFY(!w->simulation().snapshot()->paused);
  QCOMPARE(w->controller_model().controller().name,
           t->champion.name + " winner, gen. " + std::to_string(t->champion.provenance.generation));
}

// "fewest falls wins" reaches the tournament: the winner fell least on its terrains (ties to the
// better mean), and its file says how it was picked.
void EvolutionTest::tournament_picks_the_fewest_falls_when_asked() {
  auto w = make_window();
  w->show();
  widgets::EvolutionPanel* panel = w->evolution_panel();
  widgets::EvolutionSettings s = tiny_run(3);
  s.trial_seconds = 2.0;
  s.candidate_trials = 3;
  s.final_trials = 2;
  s.pick_fewest_falls = true;
  panel->set_settings(s);
  QVERIFY(panel->settings().pick_fewest_falls);
  RUN_TO_END(*w, panel->start_button());
  RUN_TO_END(*w, panel->tournament_button());
  const std::optional<evolution::TournamentResult> t = w->evolution().tournament();
  QVERIFY(t.has_value());
  QCOMPARE(t->candidate_falls.size(), t->candidate_means.size());
  const auto winner = static_cast<std::size_t>(t->winner);
  for (std::size_t e = 0; e < t->candidate_falls.size(); ++e) {
    QVERIFY(t->candidate_falls[winner] <= t->candidate_falls[e]);
    if (t->candidate_falls[e] == t->candidate_falls[winner]) QVERIFY(t->candidate_means[e] <= t->winner_mean);
  }
  QVERIFY2(QString::fromStdString(t->champion.provenance.note).contains(QStringLiteral("fewest falls")),
           t->champion.provenance.note.c_str());
}

// The 3D walker evolves from the panel as `walklab evolve --model 3d` does: SIL from the live 3D
// controller, no elitism, the live terrain's r; no pruning; its tournament's winner goes into the
// live 3D trial.
void EvolutionTest::three_d_run_from_gui_then_tournament_and_adopt() {
  QTest::failOnWarning(QRegularExpression(QStringLiteral("QString::arg")));  // the run's command is whole
  auto w = make_window();
  w->show();
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/3d-sil.json"))));
  QVERIFY(w->is_3d());
  widgets::EvolutionPanel* panel = w->evolution_panel();
  QVERIFY(w->show_tab(panel));
  QVERIFY(panel->isEnabled());
  // The fields a 3D run does not use say what it uses instead.
  auto* sil = panel->findChild<QLabel*>(QStringLiteral("three_d_topology"));
  QVERIFY(sil);
  QTRY_VERIFY(sil->isVisible());
  widgets::EvolutionSettings s = tiny_run(2);
  s.population = 3;
  s.topology = control::Topology::kLPD;  // the 3D walker's run is SIL whatever the field says
  s.candidate_trials = 1;
  s.final_trials = 2;
  QTemporaryDir dir;
  s.out_dir = dir.filePath(QStringLiteral("run3d"));
  panel->set_settings(s);
  RUN_TO_END(*w, panel->start_button());
  const std::optional<evolution::RunState> run = w->evolution().state();
  QVERIFY(run.has_value());
  QCOMPARE(run->config.model, std::string("3d"));
  QVERIFY2(QString::fromStdString(run->config.command).contains(QStringLiteral("--trials-per-individual 1 --roughness ")),
           run->config.command.c_str());
  QCOMPARE(run->config.topology, control::Topology::kSIL);
  QVERIFY(!run->config.elitism);
  QCOMPARE(run->config.roughness, w->simulation3d()->snapshot()->roughness);
  QCOMPARE(run->generation, 2);
  QCOMPARE(run->elites.back().controller.model, std::string("3d"));
  // The 3D walker's links are fixed (paper §3.5.1): pruning says why it cannot.
  QVERIFY(!panel->prune_button()->isEnabled());
  QVERIFY2(panel->prune_button()->toolTip().contains(QStringLiteral("3D")),
           qPrintable(panel->prune_button()->toolTip()));

  RUN_TO_END(*w, panel->tournament_button());
  const std::optional<evolution::TournamentResult> t = w->evolution().tournament();
  QVERIFY(t.has_value());
  QCOMPARE(static_cast<int>(t->final_results.size()), 2);
  QTest::mouseClick(panel->adopt_button(), Qt::LeftButton);
  QTRY_VERIFY(io::to_json(w->simulation3d()->snapshot()->controller)["networks"] ==
              io::to_json(t->champion)["networks"]);

  // The run browser's elites walk beside the 3D walker as ghosts, as Simulation → Ghost's do.
  QVERIFY(w->open_run_folder(s.out_dir));
  gui::RunBrowser* browser = w->run_browser();
  QVERIFY(browser->controller_count() >= 2);
  browser->choose_as_ghost(browser->controller_count() - 1);  // the oldest elite
  QTRY_VERIFY(w->simulation3d()->snapshot()->ghost_result.has_value());
  w->refresh();
  const auto snapshot = w->simulation3d()->snapshot();
  QVERIFY2(QString::fromStdString(snapshot->ghost->controller_name).startsWith(QStringLiteral("run3d: elite of generation ")),
           snapshot->ghost->controller_name.c_str());
  QVERIFY2(w->ghost_text().startsWith(QStringLiteral("ghost run3d: ")), qPrintable(w->ghost_text()));

  // On the 2D walker the 3D run stays (its chart), but Adopt and its tournament are off and say
  // why (Adopt was on, and refused when pressed; the tournament ran under the 2D walker's fields
  // and rules); back on a 3D walker they are on again.
  QVERIFY(panel->adopt_button()->isEnabled());
  QVERIFY(panel->tournament_button()->isEnabled());
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/lpd.json"))));
  QTRY_VERIFY(!w->is_3d());
  QVERIFY(!panel->adopt_button()->isEnabled());
  QVERIFY2(panel->adopt_button()->toolTip().contains(QStringLiteral("The run's walkers are 3d and the live walker is 2d")),
           qPrintable(panel->adopt_button()->toolTip()));
  QVERIFY(!panel->tournament_button()->isEnabled());
  QVERIFY2(panel->tournament_button()->toolTip().contains(QStringLiteral("walks the 3D walker and the live walker is 2D")),
           qPrintable(panel->tournament_button()->toolTip()));
  QVERIFY(w->open_controller(QString::fromStdString(asset("controllers/3d-sil.json"))));
  QTRY_VERIFY(w->is_3d());
  QVERIFY(panel->adopt_button()->isEnabled());
  QVERIFY(panel->tournament_button()->isEnabled());
  QVERIFY2(panel->adopt_button()->toolTip().contains(QStringLiteral("tournament winner")),
           qPrintable(panel->adopt_button()->toolTip()));
}

void EvolutionTest::fitness_chart_marks_phases() {
  widgets::FitnessChart chart;
  for (int g = 0; g < 3; ++g) chart.add_generation(g, 1.0 + g, 0.5);
  chart.begin_phase(QStringLiteral("pruning"), 3);
  for (int g = 3; g < 5; ++g) chart.add_generation(g, 2.0, 1.0);
  chart.add_marker(4, QStringLiteral("pruning stopped"));
  QCOMPARE(chart.phase_count(), 2);
  QCOMPARE(chart.marker_count(), 2);
  // Two close markers' labels a label's line apart in a short chart (6 % of the range put
  // "pruning" over "pruning stopped" in one 90 px tall).
  {
    widgets::FitnessChart small;
    for (int g = 0; g < 50; ++g) small.add_generation(g, 9.0 + 0.01 * g, 6.0);
    small.begin_phase(QStringLiteral("pruning"), 50);
    for (int g = 50; g < 58; ++g) small.add_generation(g, 9.5, 7.0);
    small.add_marker(55, QStringLiteral("pruning stopped"));
    small.resize(260, 200);
    small.show();
    QVERIFY(QTest::qWaitForWindowExposed(&small));
    QTest::qWait(20);
    const QList<QPointF> tops = small.marker_tops();
    QCOMPARE(tops.size(), 2);
    const double line = QFontMetricsF(QFont()).height();
    QVERIFY2(std::abs(tops[1].y() - tops[0].y()) >= line,
             qPrintable(QStringLiteral("labels %1 px apart, a line is %2").arg(std::abs(tops[1].y() - tops[0].y())).arg(line)));
    // More markers (a resume, one at the plot's right end): every label inside the plot, none
    // over another (every third shared a line, the top one was cut off at the plot's top, and
    // one at the right end at its side).
    small.add_marker(57, QStringLiteral("resumed"));
    small.set_target(58);
    QTest::qWait(20);
    const QRectF plot = small.chart()->plotArea();
    const QList<QRectF> labels = small.marker_label_rects();
    QCOMPARE(labels.size(), 3);
    for (int i = 0; i < labels.size(); ++i) {
      QVERIFY2(plot.adjusted(-1, -1, 1, 1).contains(labels[i]),
               qPrintable(QStringLiteral("label %1 at (%2, %3) %4 × %5, the plot (%6, %7) to (%8, %9)").arg(i)
                              .arg(labels[i].left()).arg(labels[i].top()).arg(labels[i].width()).arg(labels[i].height())
                              .arg(plot.left()).arg(plot.top()).arg(plot.right()).arg(plot.bottom())));
      for (int j = 0; j < i; ++j)
        QVERIFY2(!labels[i].intersects(labels[j]), qPrintable(QStringLiteral("labels %1 and %2 overlap").arg(j).arg(i)));
    }
    // The legend names every line (with two phases' four long names, a narrow chart's legend
    // cut them to nothing).
    for (const QLegendMarker* m : small.chart()->legend()->markers())
      if (m->isVisible()) QVERIFY2(m->label() == QStringLiteral("best") || m->label() == QStringLiteral("mean"), qPrintable(m->label()));
  }
  // The pruning curves join the first phase's last point, which is not counted twice.
  QCOMPARE(chart.point_count(), 5);
  QCOMPARE(chart.best_point(2), QPointF(2, 3.0));
  QCOMPARE(chart.best_point(3), QPointF(3, 2.0));
  chart.resize(500, 300);
  QVERIFY(!chart.grab().toImage().isNull());
  maybe_save_shot(&chart, QStringLiteral("fitness-chart-phases"));
  chart.clear();
  QCOMPARE(chart.phase_count(), 1);
  QCOMPARE(chart.marker_count(), 0);
  QCOMPARE(chart.point_count(), 0);
  // A run on one roughness shows none; a schedule's rising roughness gets its series, which a
  // clear removes again.
  chart.add_roughness(0, 1.0);
  chart.add_roughness(1, 1.0);
  QVERIFY(!chart.roughness_shown());
  chart.add_roughness(2, 1.5);
  QVERIFY(chart.roughness_shown());
  maybe_save_shot(&chart, QStringLiteral("fitness-chart-roughness"));
  chart.clear();
  QVERIFY(!chart.roughness_shown());
  chart.add_roughness(0, 0.5);
  QVERIFY(!chart.roughness_shown());
  // The generation axis spans the run's target from its start, on whole round ticks, and ends at
  // the first tick past it: a 3-generation run drew on 0 to 10, a 51-generation one on 0 to 100.
  for (const int target : {3, 7, 10, 51, 150, 3000}) {
    chart.clear();
    chart.set_target(target);
    chart.add_generation(0, 1.0, 0.5);
    const double step = chart.x_tick_interval();
    QVERIFY2(step >= 1.0 && step == std::floor(step), qPrintable(QStringLiteral("target %1: ticks every %2").arg(target).arg(step)));
    QVERIFY2(chart.x_end() >= target && chart.x_end() < target + step,
             qPrintable(QStringLiteral("target %1: the axis ends at %2").arg(target).arg(chart.x_end())));
    QVERIFY(chart.x_end() / step <= 8);  // a readable number of labels
  }
  // Past the target (a resumed run's new one, a pruning run's later generations), it grows.
  chart.add_generation(3200, 2.0, 1.0);
  QVERIFY(chart.x_end() > 3200);
}

// A winner that fell on every terrain has no Cmt or speed to show: the panel says so instead of 0.
void EvolutionTest::tournament_result_says_when_every_trial_fell() {
  widgets::EvolutionPanel panel;
  panel.on_tournament_started(3, 2, 4);
  panel.on_tournament_won(7, 1.25, 2, 100.0, 0.0, 0.0, 18);
  panel.on_finished(true, QString());
  QVERIFY2(panel.status().contains("every trial fell"), qPrintable(panel.status()));
  QVERIFY2(!panel.status().contains("Cmt"), qPrintable(panel.status()));
  panel.on_tournament_started(3, 2, 4);
  panel.on_tournament_won(7, 1.25, 0, 25.0, 0.123, 1.1, 18);
  panel.on_finished(true, QString());
  QVERIFY2(panel.status().contains("Cmt 0.123, 1.10 m/s"), qPrintable(panel.status()));
}

}  // namespace walklab::test

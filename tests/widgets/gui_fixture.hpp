#pragma once
// Shared set-up of the GUI tests: a main window on the paper's ES LPD winner of seed 1
// (assets/runs/lpd-s1/winner.json: lpd.json until session 10, t_init 0, so an edited walking
// weight acts from the first step), paused, so a test advances the simulation by exact step
// counts and compares runs bit for bit. A fixed file: the shipped lpd.json may be replaced.
#include <QtTest/QtTest>
#include <memory>

#include "app/gui/main_window.hpp"
#include "io/biped2d_json.hpp"
#include "io/controller_json.hpp"

namespace walklab::test {

inline std::string asset(const std::string& relative) {
  return std::string(WALKLAB_ASSET_DIR) + "/" + relative;
}

inline biped2d::Params model_params() {
  return io::load_biped2d_params(asset("models/biped2d.json"));
}
inline std::string test_walker_path() { return asset("runs/lpd-s1/winner.json"); }
inline control::Controller default_controller() { return io::load_controller(test_walker_path()); }

inline std::unique_ptr<gui::MainWindow> make_window(bool paused = true) {
  gui::MainWindow::Options options;
  options.controller_path = test_walker_path();
  options.start_paused = paused;
  options.auto_restart = false;
  options.use_settings = false;
  auto window = std::make_unique<gui::MainWindow>(model_params(), default_controller(), options);
  window->resize(1400, 900);
  return window;
}

/// Posts a command and waits until the simulation thread has applied it (and published).
inline void apply(gui::MainWindow& w, gui::Command c) {
  const auto seq = w.simulation().post(std::move(c));
  QVERIFY(w.simulation().wait_applied(seq));
}

/// Runs the event loop until `widget` keeps its size for 100 ms (at most 3 s): a window that
/// has just swapped panels (the 3D matrix) lays out over several rounds, later on a loaded machine.
inline void settle_layout(QWidget* widget) {
  QElapsedTimer since_change;
  since_change.start();
  QSize last = widget->size();
  for (int i = 0; i < 300 && since_change.elapsed() < 100; ++i) {
    QTest::qWait(10);
    if (widget->size() != last) {
      last = widget->size();
      since_change.restart();
    }
  }
}

/// With WALKLAB_TEST_SHOTS=DIR, saves a picture of `widget` there (to look at the layout). Its
/// window must be shown and it the current tab: grabbing a hidden widget lays it out at zero size
/// (and then clicks miss its buttons).
inline void maybe_save_shot(QWidget* widget, const QString& name) {
  const QString dir = qEnvironmentVariable("WALKLAB_TEST_SHOTS");
  if (!dir.isEmpty()) widget->grab().save(dir + QLatin1Char('/') + name + QStringLiteral(".png"));
}

/// A CSV file's lines, each split at its commas (the telemetry export has no quoted fields).
inline std::vector<QStringList> read_csv(const QString& path) {
  QFile file(path);
  std::vector<QStringList> rows;
  if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) return rows;
  while (!file.atEnd()) rows.push_back(QString::fromUtf8(file.readLine()).trimmed().split(QLatin1Char(',')));
  return rows;
}

/// Pixels that differ between two images of one size.
inline int differing_pixels(const QImage& a, const QImage& b) {
  int n = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      if (a.pixel(x, y) != b.pixel(x, y)) ++n;
  return n;
}
/// Colours in an image, sampled every other pixel: a blank view has very few.
inline int distinct_colours(const QImage& image) {
  QSet<QRgb> colours;
  for (int y = 0; y < image.height(); y += 2)
    for (int x = 0; x < image.width(); x += 2) colours.insert(image.pixel(x, y));
  return static_cast<int>(colours.size());
}

/// Reset, then `steps` integration steps; returns the snapshot after them.
inline std::shared_ptr<const gui::Snapshot> reset_and_step(gui::MainWindow& w, int steps) {
  apply(w, gui::cmd::Reset{});
  apply(w, gui::cmd::Step{steps});
  return w.simulation().snapshot();
}

}  // namespace walklab::test

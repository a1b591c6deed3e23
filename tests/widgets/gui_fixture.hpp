#pragma once
// Shared set-up of the GUI tests: a main window on the bundled default controller, paused, so a
// test advances the simulation by exact step counts and compares runs bit for bit.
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
inline control::Controller default_controller() {
  return io::load_controller(asset("controllers/default.json"));
}

inline std::unique_ptr<gui::MainWindow> make_window(bool paused = true) {
  gui::MainWindow::Options options;
  options.controller_path = asset("controllers/default.json");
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

/// Reset, then `steps` integration steps; returns the snapshot after them.
inline std::shared_ptr<const gui::Snapshot> reset_and_step(gui::MainWindow& w, int steps) {
  apply(w, gui::cmd::Reset{});
  apply(w, gui::cmd::Step{steps});
  return w.simulation().snapshot();
}

}  // namespace walklab::test

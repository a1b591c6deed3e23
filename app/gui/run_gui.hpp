#pragma once
// The desktop application's entry point: `walklab` with no command (app/main.cpp).

#include <string>

namespace walklab::gui {

/// Whether a window can open: a display (X11 or Wayland) or a Qt platform chosen explicitly
/// (QT_QPA_PLATFORM, e.g. offscreen). Any thread.
bool display_available();
/// Opens the main window on the bundled default controller walking over rough terrain, or on
/// `controller_path` (`walklab FILE.json`; a 3D controller opens the 3D walker), and runs until
/// it closes. Returns the exit code. Main thread only.
int run_gui(int argc, char** argv, const std::string& controller_path = "");

}  // namespace walklab::gui

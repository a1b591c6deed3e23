#pragma once
// The desktop application's entry point: `walklab` with no command (app/main.cpp).

namespace walklab::gui {

/// Whether a window can open: a display (X11 or Wayland) or a Qt platform chosen explicitly
/// (QT_QPA_PLATFORM, e.g. offscreen). Any thread.
bool display_available();
/// Opens the main window on the bundled default controller walking over rough terrain and runs
/// until it closes. Returns the exit code. Main thread only.
int run_gui(int argc, char** argv);

}  // namespace walklab::gui

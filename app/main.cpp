// walklab: with a command it runs headless; with none it opens the desktop application on the
// bundled default controller. Where no window can open (no display, or a build without Qt) it
// says so in one line and names the headless commands.
#include <cstdio>

#include "app/cli.hpp"
#ifdef WALKLAB_HAVE_GUI
#include "app/gui/run_gui.hpp"
#endif

namespace {
constexpr const char* kHeadless =
    "headless commands: simulate, evaluate, evolve, prune, tournament, record, plot, calibrate, "
    "controller, bench (walklab --help)";
}

int main(int argc, char** argv) {
  if (argc > 1) return walklab::app::run_cli(argc, argv);
#ifdef WALKLAB_HAVE_GUI
  if (!walklab::gui::display_available()) {
    std::fprintf(stderr, "walklab: no display (DISPLAY is not set), so no window; %s\n", kHeadless);
    return 1;
  }
  return walklab::gui::run_gui(argc, argv);
#else
  std::fprintf(stderr,
               "walklab: this build has no desktop application (WALKLAB_BUILD_GUI=OFF); %s\n",
               kHeadless);
  return 1;
#endif
}

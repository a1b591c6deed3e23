// walklab: with a command it runs headless; with none it opens the desktop application on the
// bundled default controller, and with a controller file (`walklab FILE.json`) on that one.
// Where no window can open (no display, or a build without Qt) it says so in one line and names
// the headless commands.
#include <cstdio>
#include <string>

#include "app/cli.hpp"
#ifdef WALKLAB_HAVE_GUI
#include "app/gui/run_gui.hpp"
#include "io/controller_json.hpp"
#endif

namespace {
constexpr const char* kHeadless =
    "headless commands: simulate, evaluate, perturb, evolve, prune, tournament, record, plot, calibrate, "
    "controller, bench (walklab --help)";

// `walklab FILE.json`: the desktop on that controller rather than a command.
bool names_a_controller_file(int argc, char** argv) {
  if (argc != 2) return false;
  const std::string arg = argv[1];
  return arg.size() > 5 && arg.compare(arg.size() - 5, 5, ".json") == 0 && arg[0] != '-';
}

}  // namespace

int main(int argc, char** argv) {
  const bool open_file = names_a_controller_file(argc, argv);
  if (argc > 1 && !open_file) return walklab::app::run_cli(argc, argv);
#ifdef WALKLAB_HAVE_GUI
  // A file that will not load is refused first, in one line, as a command's bad input is,
  // display or not.
  if (open_file) {
    try {
      (void)walklab::io::load_controller(argv[1]);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "walklab: %s\n", e.what());
      return 2;
    }
  }
  if (!walklab::gui::display_available()) {
    std::fprintf(stderr, "walklab: no display (DISPLAY is not set), so no window; %s\n", kHeadless);
    return 1;
  }
  if (open_file) {
    char* program[] = {argv[0], nullptr};
    int one = 1;
    return walklab::gui::run_gui(one, program, argv[1]);
  }
  return walklab::gui::run_gui(argc, argv);
#else
  std::fprintf(stderr,
               "walklab: this build has no desktop application (WALKLAB_BUILD_GUI=OFF); %s\n",
               kHeadless);
  return 1;
#endif
}

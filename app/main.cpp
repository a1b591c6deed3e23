// walklab: with a command it runs headless; with none it opens the desktop application on the
// bundled default controller. Until the GUI is built in, no command runs one headless trial of
// the default controller and says what happened.
#include <cstdio>
#include <string>

#include "app/cli.hpp"
#include "app/commands.hpp"

int main(int argc, char** argv) {
  if (argc > 1) return walklab::app::run_cli(argc, argv);
  std::fprintf(stderr, "walklab: no desktop application in this build; one headless trial of the default "
                       "controller (see walklab --help for every command):\n");
  char program[] = "walklab", simulate[] = "simulate", flag[] = "--controller";
  std::string controller = walklab::app::asset_path("controllers/default.json");
  char* args[] = {program, simulate, flag, controller.data()};
  return walklab::app::run_cli(4, args);
}

// walklab: with a command it runs headless; with none it opens the desktop application.
#include <cstdio>

#include "app/cli.hpp"

int main(int argc, char** argv) {
  if (argc > 1) return walklab::app::run_cli(argc, argv);
  std::fprintf(stderr,
               "walklab: the desktop application is not built yet; headless commands:\n"
               "  walklab simulate|evaluate|controller|calibrate|bench --help\n");
  return 2;
}

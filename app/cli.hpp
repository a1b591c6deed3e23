#pragma once

namespace walklab::app {
/// Parses the command line and runs the headless command it names. Returns the exit code.
int run_cli(int argc, char** argv);
}  // namespace walklab::app

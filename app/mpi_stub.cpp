// This build has no MPI: `--mpi` is refused with a clear message (see mpi_runner.hpp).
#include "app/mpi_runner.hpp"

#include "core/error.hpp"

namespace walklab::app::mpi {

bool available() { return false; }
int initialise(int&, char**&, int& size) {
  throw InputError("--mpi: this walklab was built without MPI (install libopenmpi-dev and rebuild)");
}
void finalise() {}
int worker_loop() { return 0; }
std::unique_ptr<trial::BatchRunner> make_runner(int) { return nullptr; }
std::unique_ptr<trial::BatchRunner> make_runner_3d(int, const biped3d::Params&) { return nullptr; }

}  // namespace walklab::app::mpi

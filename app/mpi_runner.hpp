#pragma once
// Evolution, evaluation and tournaments across machines with MPI (issue 9). Rank 0 runs the
// command as usual; every rank, rank 0 included, runs a share of each batch of trials on its own
// threads. A trial's terrain seed travels with its task, so the results are those of the
// threaded run, bit for bit. 2D and 3D walkers. Built only with WALKLAB_WITH_MPI.
#include <memory>

#include "biped3d/params.hpp"
#include "trial/batch.hpp"

namespace walklab::app::mpi {

/// True when this build has MPI.
bool available();

/// Starts MPI (once per process). Returns this process's rank; `size` gets the rank count.
int initialise(int& argc, char**& argv, int& size);
/// Rank 0: tells the other ranks to stop, then ends MPI. Other ranks: ends MPI.
void finalise();

/// The loop of ranks other than 0: receives batches, runs its share, sends results back, until
/// rank 0 says stop. Returns the process exit code.
int worker_loop();

/// Rank 0's runner: spreads a batch over all ranks, `threads` threads each (0 = all cores).
std::unique_ptr<trial::BatchRunner> make_runner(int threads);
/// The same for the 3D walker: every rank runs its share as 3D trials of `params`, which travel
/// with each batch (as JSON), so the workers need no model file of their own.
std::unique_ptr<trial::BatchRunner> make_runner_3d(int threads, const biped3d::Params& params);

}  // namespace walklab::app::mpi

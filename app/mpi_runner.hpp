#pragma once
// Evolution, evaluation and tournaments across machines with MPI (issue 9). Rank 0 runs the
// command as usual; every rank, rank 0 included, runs a share of each batch of trials on its own
// threads. A trial's terrain seed travels with its task, so the results are those of the
// threaded run, bit for bit. Built only with WALKLAB_WITH_MPI.
#include <memory>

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

}  // namespace walklab::app::mpi

#pragma once
// A batch of trials as bytes, for MPI (mpi_runner.cpp): what rank 0 broadcasts each generation.
#include <string>

#include "biped2d/params.hpp"
#include "trial/batch.hpp"

namespace walklab::app {

std::string encode_batch(const biped2d::Params& params, const trial::TrialBatch& batch, int threads);
/// The inverse of encode_batch; the controllers come back with identical genomes.
void decode_batch(const std::string& bytes, biped2d::Params& params, trial::TrialBatch& batch, int& threads);

}  // namespace walklab::app

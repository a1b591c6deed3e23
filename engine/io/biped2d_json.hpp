#pragma once
// Files of the 2D walker: model parameters (assets/models/biped2d.json) and initial states.
#include <filesystem>

#include "biped2d/params.hpp"
#include "biped2d/state.hpp"
#include "io/json_fields.hpp"

namespace walklab::io {

biped2d::Params biped2d_params_from_json(const Field& root);
Json to_json(const biped2d::Params& params);
/// Loads model parameters; InputError naming the file and field on any problem.
biped2d::Params load_biped2d_params(const std::filesystem::path& path);

/// An initial state: {"coordinates": {"hip_x": ..., every name of kCoordinateNames},
/// "rates": {name: value, ...}}. Every coordinate is required; a missing rate is 0.
biped2d::State biped2d_state_from_json(const Field& root);
Json to_json(const biped2d::State& state);
biped2d::State load_biped2d_state(const std::filesystem::path& path);

}  // namespace walklab::io

#pragma once
// Files of the 3D walker: model parameters (assets/models/biped3d.json) with its fixed initial
// state. Every problem is an InputError naming the file and the field.
#include <filesystem>

#include "biped3d/params.hpp"
#include "io/json_fields.hpp"

namespace walklab::io {

biped3d::Params biped3d_params_from_json(const Field& root);
Json to_json(const biped3d::Params& params);
/// Loads model parameters; InputError naming the file and field on any problem.
biped3d::Params load_biped3d_params(const std::filesystem::path& path);

/// A state: {"coordinates": {name: value, ...}, "rates": {name: value, ...}} with the names of
/// biped3d::kCoordinateNames. A missing coordinate or rate is 0 (hip_z is set by placing the
/// stance foot on the ground anyway).
biped3d::State biped3d_state_from_json(const Field& root);
Json to_json(const biped3d::State& state);

}  // namespace walklab::io

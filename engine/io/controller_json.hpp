#pragma once
// Controller files (DESIGN.md § Files): JSON a person can read and edit. Weights are keyed by
// input name and only connected inputs appear, so a network's keys are its connection mask.
//
//   {"format": "walklab-controller", "version": 1, "model": "2d", "name": "...",
//    "topology": "LPD", "output": "torque", "t_init": 0.8,
//    "normalisation": {"body_angle": [-1.5708, 1.5708], ...},
//    "networks": [{"name": "upper_body", "walk": {"body_angle": -190.9, "body_rate": 2.6, "bias": 0},
//                  "init": {...}, "kp": 0, "kd": 0, "learning_rate": 1, "mutation_scale": 300}, ...],
//    "provenance": {"command": "walklab evolve ...", "seed": 1, "generation": 500, "fitness": 31.2}}
#include <filesystem>

#include "control/controller.hpp"
#include "io/json_fields.hpp"

namespace walklab::io {

Json to_json(const control::Controller& controller);
/// `pruned_fil_is_sil`: a walker that says FIL but lacks FIL links is read as the SIL it is.
/// Only for a pruning run's checkpoint: WalkLab before session 34 bred pruning runs' children
/// under their first parent's FIL label (evolution/strategy.cpp), and such a run must resume.
control::Controller controller_from_json(const Field& root, bool pruned_fil_is_sil = false);
/// Loads and validates a controller file; InputError naming the file and field on any problem.
control::Controller load_controller(const std::filesystem::path& path);
/// Writes a controller atomically.
void save_controller(const std::filesystem::path& path, const control::Controller& controller);

}  // namespace walklab::io

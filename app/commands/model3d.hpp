#pragma once
// The 3D walker's side of the headless commands (SPEC §3 to §6). The commands and their JSON are
// the 2D ones; what differs is the model file, the terrain (Appendix A: roughness is its scale r)
// and the trial, which come in through a trial::BatchRunner or the functions here.
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "app/commands.hpp"
#include "core/error.hpp"
#include "biped3d/params.hpp"
#include "control/controller.hpp"
#include "trial/batch.hpp"
#include "trial/trial2d.hpp"

namespace walklab::app {

/// The paper's "slightly rough" 3D terrain, r = 0.002 (Appendix A): the default roughness of
/// every 3D command.
inline constexpr double kDefaultRoughness3d = 0.002;

/// The bundled assets/models/biped3d.json, or the given file (InputError naming it on problems).
biped3d::Params load_model3d_params(const std::string& path_or_empty);

/// The largest 3D terrain scale r a command takes: five times the paper's roughest (0.02).
/// --roughness means r for the 3D walker, not the 2D walker's factor of up to 10.
inline constexpr double kMaxRoughness3d = 0.1;

/// Throws InputError unless `r` is a 3D terrain scale WalkLab takes.
inline void check_roughness_3d(double r) {
  if (!(r >= 0.0 && r <= kMaxRoughness3d)) {
    std::ostringstream given;
    given << r;
    throw InputError("--roughness: the 3D terrain's r is at most 0.1 (the paper's roughest is 0.02), not " + given.str());
  }
}

/// The terrain scale r of a 3D command: --roughness when given, else kDefaultRoughness3d.
inline double roughness_3d(const CommonTrialOptions& options) {
  if (!options.roughness_given) return kDefaultRoughness3d;
  check_roughness_3d(options.roughness);
  return options.roughness;
}

/// The bundled 3D controller the commands fall back to: assets/controllers/3d-bootstrap.json.
std::string default_controller_3d();

/// Runs 3D trials of `params` on `threads` threads (0 = all cores), or over the ranks with --mpi.
std::unique_ptr<trial::BatchRunner> make_batch_runner_3d(const biped3d::Params& params, int threads);
/// The same with the model file `model_params` loads (the bundled one when empty).
std::unique_ptr<trial::BatchRunner> make_batch_runner_3d(const std::string& model_params,
                                                         int threads);

/// The 3D trial configuration the options ask for: 1000 N m s unless given (paper §2.7.3).
trial::TrialConfig trial_config_3d(const CommonTrialOptions& options);

/// `walklab simulate` for a 3D controller.
int run_simulate_3d(const SimulateOptions& options, const control::Controller& controller);

/// `walklab controller from-pd --model 3d`: a 3D controller (SIL mask, angle output) whose seven
/// networks are PD controllers on their own joints, plus any --link weights.
int run_controller_from_pd_3d(const FromPdOptions& options, const std::string& command_line);

/// `walklab bench` for the 3D walker: steps per second of full trials (controller, ODE step,
/// contacts, bookkeeping, fall checks) of the bundled 3D controller, on one core.
nlohmann::json bench_3d(double seconds);

}  // namespace walklab::app

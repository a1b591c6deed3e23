#pragma once
// Headless commands (DESIGN.md § Command line). Each takes plain options parsed in cli.cpp and
// returns the process exit code: 0 on success, 2 on bad input (InputError, one line on stderr).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace walklab::app {

/// Where bundled assets live: $WALKLAB_ASSETS, else the source tree's assets/ folder.
std::string asset_path(const std::string& relative);

struct CommonTrialOptions {
  std::string controller;       ///< controller file
  std::string model_params;     ///< model parameter file (default: the bundled model)
  std::uint64_t seed = 1;
  double roughness = 1.0;
  std::optional<double> budget; ///< Ct [N m s]; default the topology's (3000 LPD, 1000 others)
  std::optional<double> duration;  ///< time cap [s]
  bool json = false;
};

struct SimulateOptions : CommonTrialOptions {
  std::string trajectory;       ///< CSV path, or empty
  std::string initial_state;    ///< state JSON, or empty
  double trajectory_rate = 100; ///< [Hz] rows per second in the CSV
};
int run_simulate(const SimulateOptions& options);

struct EvaluateOptions : CommonTrialOptions {
  int trials = 100;
  int threads = 0;
  bool progress = true;
};
int run_evaluate(const EvaluateOptions& options);

struct BenchOptions {
  bool json = false;
  double seconds = 1.0;         ///< minimum time per measurement
};
int run_bench(const BenchOptions& options);

struct FromPdOptions {
  std::vector<double> kp, kd, set_points;
  std::vector<double> init_set_points;  ///< gait initiation set points (default: the walking ones)
  double t_init = 0.0;
  std::string name;
  std::string out;
};
int run_controller_from_pd(const FromPdOptions& options, const std::string& command_line);

struct ShowOptions {
  std::string controller;
  bool json = false;
};
int run_controller_show(const ShowOptions& options);

struct CalibrateOptions : CommonTrialOptions {
  std::string out;
  int attempts = 20;            ///< terrains to try for a trial that does not fall
};
int run_calibrate(const CalibrateOptions& options, const std::string& command_line);

}  // namespace walklab::app

namespace walklab::app {

struct EvolveOptions {
  std::string model = "2d";
  std::string topology = "LPD";
  int population = 150;
  std::optional<int> generations;  ///< default 500; on --resume, a new target only when given
  std::uint64_t seed = 1;
  std::string out;
  std::string from;             ///< controller to bootstrap from (FIL/SIL/RSIL)
  std::string resume;           ///< run folder to continue
  int threads = 0;
  double roughness = 1.0;
  std::optional<double> budget;
  std::optional<double> sigma;
  std::optional<double> bootstrap_sigma;
  bool no_elitism = false;
  std::string model_params;
  bool quiet = false;
};
int run_evolve(const EvolveOptions& options, const std::string& command_line);

struct PruneOptions {
  std::string from;             ///< a finished FIL run folder
  std::string out;
  int after_generations = 200;
  int max_generations = 5000;   ///< cap on the pruning phase
  int threads = 0;
  bool quiet = false;
};
int run_prune(const PruneOptions& options, const std::string& command_line);

struct TournamentOptions {
  std::string run;
  int candidate_trials = 20;
  int trials = 1000;
  int threads = 0;
  bool json = false;
  bool quiet = false;
  std::string out;              ///< winner controller (default RUN/winner.json)
};
int run_tournament(const TournamentOptions& options, const std::string& command_line);

}  // namespace walklab::app

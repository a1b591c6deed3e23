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
  bool roughness_given = false; ///< --roughness was given (3D controllers default to r = 0.002)
  std::optional<double> budget; ///< Ct [N m s]; default the topology's (3000 LPD, 1000 others)
  std::optional<double> duration;  ///< time cap [s]
  std::optional<double> max_lean;  ///< [rad] a fall beyond this trunk lean (default π/2, SPEC §5)
  bool limits_in_ct = false;       ///< joint-limit torques count in Ct (trial::TrialConfig)
  bool work_budget = false;        ///< the budget counts |τ φ̇| [J] (trial::TrialConfig::budget_counts_work)
  bool positive_work_only = false; ///< ... only max(0, τ φ̇) (trial::TrialConfig::budget_counts_only_positive_work)
  bool pooled_power = false;       ///< ... of the motors' summed power (trial::TrialConfig::budget_pools_motor_power)
  double flight_tolerance = 0.0;   ///< [s] a diagnostic: flights up to this long are not falls (trial::TrialConfig)
  std::optional<double> max_collision_angle;  ///< [rad] trial::TrialConfig::max_collision_angle (2D)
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
  bool transitions = false;  ///< also the step-to-step transitions (2D; the trials run twice)
  bool ledger = false;       ///< also where the positive work went, per metre (2D; measures the ground's work)
};
int run_evaluate(const EvaluateOptions& options);

/// `walklab perturb`: the largest push each walker recovers from (analysis/push_recovery.hpp).
struct PerturbOptions : CommonTrialOptions {
  std::vector<std::string> controllers;
  std::vector<std::string> directions = {"forward", "backward"};  ///< forward, backward, up, down or degrees
  int trials = 20;
  int threads = 0;
  std::string at = "body";      ///< body (the upper body's centre of mass) or hip
  int after_touchdowns = 6;
  double phase = 0.1;           ///< [s] after the touchdown
  double push_duration = 0.1;   ///< [s]
  double max_force = 3000.0;    ///< [N] (the 3D walker's default: PushRecoverySpec3D's, unless given)
  double force_step = 50.0;     ///< [N] (likewise)
  double tolerance = 5.0;       ///< [N] (likewise)
  bool max_force_given = false, force_step_given = false, tolerance_given = false;
  int recovery_steps = 8;
  double recovery_time = 15.0;  ///< [s]
  bool progress = true;
};
int run_perturb(const PerturbOptions& options);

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
  std::string model = "2d";            ///< "3d": seven networks, angle output, SIL mask
  std::vector<std::string> links;      ///< 3D: NETWORK.INPUT=WEIGHT, extra SIL weights
};
int run_controller_from_pd(const FromPdOptions& options, const std::string& command_line);

struct EditOptions {
  std::string controller;
  std::string out;
  std::vector<std::string> set, add, scale;  ///< NETWORK.INPUT=VALUE, applied in this order
  bool init = false;                         ///< edit W_init (eq. 3) instead of W_walk
  std::string name;
  /// Relabel the network structure (e.g. an RSIL run on a pruned controller's mask is that
  /// SIL's links): the links must be the topology's, as the file loader checks.
  std::string topology;
  std::optional<double> t_init;  ///< [s] the gait initiation time (eq. 3), 0 to 2
};
int run_controller_edit(const EditOptions& options, const std::string& command_line);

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
  std::string mask;             ///< RSIL: a mask file (plot survival --rsil-mask) instead of Table 3's
  std::string resume;           ///< run folder to continue
  bool stop_pruning = false;    ///< with --resume: end the pruning phase now (evolution::stop_pruning)
  int threads = 0;
  double roughness = 1.0;
  bool roughness_given = false;          ///< --roughness was given (3D defaults to r = 0.002)
  std::optional<double> roughness_end;   ///< schedule: roughness rises linearly to this (§3.5.2)
  int roughness_generations = 0;         ///< ... over this many generations
  /// [%] the schedule steps on only after a generation with at most this share of falls
  /// (evolution::RunConfig::roughness_max_falls); on a resume it changes the run's schedule.
  std::optional<double> roughness_max_falls;
  std::optional<double> budget;
  std::optional<double> max_lean;        ///< [rad] a fall beyond this trunk lean (default π/2)
  std::optional<double> duration;        ///< [s] each trial's time cap (default 120, SPEC §5)
  bool limits_in_ct = false;             ///< joint-limit torques count in Ct (trial::TrialConfig)
  bool work_budget = false;              ///< the budget counts |τ φ̇| [J] (trial::TrialConfig::budget_counts_work)
  bool positive_work_only = false;       ///< ... only max(0, τ φ̇) (trial::TrialConfig::budget_counts_only_positive_work)
  bool pooled_power = false;             ///< ... of the motors' summed power (trial::TrialConfig::budget_pools_motor_power)
  /// [s] flights up to this long are not falls (trial::TrialConfig::flight_tolerance; the paper: 0)
  std::optional<double> flight_tolerance;
  /// [rad] a strike with a steeper collision angle is a fall (trial::TrialConfig::max_collision_angle)
  std::optional<double> max_collision_angle;
  std::optional<double> sigma;
  std::optional<double> bootstrap_sigma;
  bool no_elitism = false;
  std::string optimizer = "es";          ///< es (the paper's) or cmaes
  std::optional<std::string> search;     ///< cmaes: all (default), or initiation (W_init and t_init only)
  std::optional<int> trials_per_individual;  ///< terrains per individual per generation (the paper: 1)
  std::string model_params;
  bool quiet = false;
  /// The options that define a new run (--topology, --seed, --out, ...) given on this command
  /// line: a resume refuses them rather than quietly keep its checkpoint's.
  std::vector<std::string> new_run_options_given;
};
int run_evolve(const EvolveOptions& options, const std::string& command_line);

struct PruneOptions {
  std::string from;             ///< a finished FIL run folder
  std::string out;
  int after_generations = 200;
  int max_generations = 854;  ///< cap on the pruning phase: the paper's longest (evolution::PruningSpec)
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
  std::optional<double> roughness;  ///< terrain (default: TournamentSpec::roughness's, the last schedule step passed)
  std::string pick = "mean";    ///< "mean" (the paper's) or "falls" (evolution::TournamentPick)
};
int run_tournament(const TournamentOptions& options, const std::string& command_line);

/// `walklab record`: a gait video and/or a Figure 5 stick-figure strip (issue 7).
struct RecordOptions : CommonTrialOptions {
  std::string out;              ///< video file (.mp4 H.264, falling back to .avi MJPG)
  std::string model;             ///< empty: the controller's; 3d without a controller: the bundled 3D one
  double fps = 30.0;            ///< video frames per second
  std::string size = "1280x720";  ///< WxH, both even
  double slowmo = 1.0;          ///< K: K times more frames per simulated second
  std::string strip;            ///< PNG stick-figure strip, or empty
  double strip_interval = 0.5;  ///< [s] between strip figures (paper Fig. 5: 0.5 s)
  double metres_across = 4.0;   ///< [m] of world across the video's width
  /// The 3D camera's direction from the hip [degrees]: azimuth about the vertical from the
  /// walker's front towards its left (90: a side view from its left), elevation above the
  /// horizontal. Unset: the front-left view (render::OrbitCamera's defaults).
  std::optional<double> azimuth_deg, elevation_deg;
  /// A second 2D controller walking the same terrain, drawn as a paler ghost behind the first
  /// (a SIL against the FIL it was pruned from), or empty.
  std::string ghost;
  bool overlays = true;         ///< the text overlays (time, distance, speed, budget, stance)
  bool contact_forces = true;   ///< the ground's forces as arrows
  bool progress = true;
};
/// Default length of a recording [s] when --duration is not given.
inline constexpr double kDefaultRecordSeconds = 20.0;
int run_record(const RecordOptions& options);

/// `walklab plot fitness|phases|optimizers|density|survival|transitions`: figures as PNG (issue 7).
struct PlotOptions {
  std::string kind;  ///< "fitness", "phases", "optimizers", "density", "survival", "transitions", "roughness" or "ledger"
  std::string out;                       ///< PNG file
  std::string size;                      ///< WxH; empty: the figure's default
  std::string title;
  bool json = false;
  bool progress = true;
  // fitness: run folders (or log.csv files); survival: run folders (winner.json, else best.json)
  std::vector<std::string> runs;
  double scale = 1.0;                    ///< fitness: multiply every value (Fig. 4a: LPD by 1/3)
  // phases (Fig. 4a): "NAME=DIR[,DIR...]" in order; a phase named pruning splits in two
  std::vector<std::string> phases;
  double lpd_scale = 1.0 / 3.0;          ///< the LPD phase's fitness factor (the paper's 1/3)
  // optimizers: "NAME=DIR[,DIR...]" per optimiser, compared up to `up_to` evaluations (0: all)
  std::vector<std::string> series;
  long long up_to = 0;
  // survival
  std::vector<std::string> controllers;  ///< pruned controllers
  std::string table;                     ///< a survival CSV instead
  std::string csv;                       ///< also write the computed table (survival) or the curves (roughness) here
  std::string rsil_mask;                 ///< also write the mask the table implies (JSON)
  double threshold = 0.8;                ///< RSIL: links kept in at least this share of runs
  // transitions: one trial, as simulate runs it (its controller, seed, budget, ...); roughness:
  // the trial options of every walker swept (seed, budget, work budget, model, duration)
  CommonTrialOptions trial;
  // roughness and ledger: the walkers, their labels (default: each controller's name); roughness: the
  // roughness values (default: 0 to 1 by 0.1 in 2D, 0 to 0.02 in 3D) and trials at each
  std::vector<std::string> walkers;
  std::vector<std::string> labels;
  std::vector<double> roughness_values;
  int trials = 200;
  // density
  std::string controller;
  std::string model_params;
  int strides = 1000;                    ///< at least this many (Figures 6, 8: over 1000)
  int max_trials = 5000;
  std::uint64_t seed = 1;                ///< first terrain seed
  double roughness = 1.0;
  bool roughness_given = false;  ///< --roughness was given (a 3D controller defaults to r = 0.002)
  std::optional<double> budget;
  std::optional<double> duration;        ///< time cap per trial [s]
  bool include_falls = false;
  int threads = 0;                       ///< density, roughness
};
int run_plot(const PlotOptions& options);

}  // namespace walklab::app

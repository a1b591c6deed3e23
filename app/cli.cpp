// The command line (DESIGN.md § Command line). The only file that includes CLI11.
#include "app/cli.hpp"

#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>

#include <CLI/CLI.hpp>

#include "app/commands.hpp"
#include "app/commands/common.hpp"
#include "app/mpi_runner.hpp"
#include "core/error.hpp"

namespace walklab::app {
namespace {

std::string join(int argc, char** argv) {
  std::string s = "walklab";
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a.find_first_of(" \t\"'") != std::string::npos) a = "'" + a + "'";
    s += " " + a;
  }
  return s;
}

// Number checks that name the rule ("--duration: 0 is not > 0"). CLI11 2.1's own PositiveNumber and
// Range print their bounds as 300-digit doubles and call a word that is not a number "not in range".
// The shortest text that reads back as `v` (1.5707963267948966 for pi/2): a bound the message names
// must pass the check.
std::string format_bound(double v) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v).ptr;
  return std::string(text, end);
}

CLI::Validator number_rule(const std::string& rule, const std::function<bool(double)>& ok, const std::string& help) {
  return CLI::Validator(
      [rule, ok](std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (text.empty() || end == text.c_str() || *end != '\0') return "'" + text + "' is not a number";
        if (!std::isfinite(value)) return text + " is not a finite number";
        if (!ok(value)) return text + " is not " + rule;
        return std::string();
      },
      help);
}

const CLI::Validator kPositive = number_rule("> 0", [](double v) { return v > 0.0; }, "POSITIVE");
const CLI::Validator kNonNegative = number_rule(">= 0", [](double v) { return v >= 0.0; }, "NONNEGATIVE");

// A terrain or run seed: a whole number from 0 to 2^64 - 1, said so rather than clamped or
// rounded (CLI11 would take 1e30 as the largest seed, and 1.5 with a bare "Could not convert").
const CLI::Validator kSeed(
    [](std::string& text) -> std::string {
      if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
        return "'" + text + "' is not a seed (a whole number from 0 to 18446744073709551615)";
      errno = 0;
      (void)std::strtoull(text.c_str(), nullptr, 10);
      if (errno == ERANGE) return text + " is larger than the largest seed, 18446744073709551615";
      return std::string();
    },
    "SEED");

CLI::Validator in_range(double lo, double hi) {
  return number_rule("between " + format_bound(lo) + " and " + format_bound(hi),
                     [lo, hi](double v) { return lo <= v && v <= hi; },
                     "in [" + format_bound(lo) + ", " + format_bound(hi) + "]");
}

// Not the paper's rule: trial::TrialConfig::max_collision_angle (evolve, evaluate, simulate, plot transitions).
void add_collision_angle_option(CLI::App& cmd, std::optional<double>& angle) {
  cmd.add_option("--max-collision-angle", angle,
                 "not the paper's rule: a touchdown whose collision angle (the centre of mass's velocity against "
                 "the perpendicular to the leg it lands on) exceeds this [rad] is a fall (not the first strike; 2D)")
      ->check(in_range(0.0, 1.5707963267948966));
}

void add_trial_options(CLI::App& cmd, CommonTrialOptions& o, bool needs_controller = true) {
  auto* c = cmd.add_option("--controller,-c", o.controller, "controller JSON file")->check(CLI::ExistingFile);
  if (needs_controller) c->required();
  cmd.add_option("--model-params", o.model_params, "model parameter JSON (default: assets/models/biped2d.json)")
      ->check(CLI::ExistingFile);
  cmd.add_option("--seed", o.seed, "terrain seed")->check(kSeed)->capture_default_str();
  cmd.add_option("--roughness", o.roughness, "terrain roughness: 1 = the paper's, 0 = flat (3D: Appendix A's scale r, default 0.002)")
      ->each([&o](const std::string&) { o.roughness_given = true; })
      ->check(in_range(0.0, 10.0))->capture_default_str();
  cmd.add_option("--budget", o.budget, "torque budget Ct [N m s] (default: 3000 LPD, 1000 others; joules with --work-budget)")
      ->check(kPositive);
  cmd.add_option("--duration", o.duration, "time cap [s] (default 120)")->check(kPositive);
  cmd.add_option("--max-lean", o.max_lean, "a fall when the trunk leans beyond this [rad] (default pi/2)")
      ->check(in_range(0.05, 1.5707963267948966));
  cmd.add_flag("--limits-in-ct", o.limits_in_ct, "joint-limit torques count in the torque budget Ct (2D)");
  cmd.add_flag("--work-budget", o.work_budget, "the budget counts mechanical work, sum of |torque x joint rate| dt [J], not torque (paper §4's variant; 2D)");
  cmd.add_flag("--positive-work-only", o.positive_work_only, "with --work-budget: the budget counts only the motors' positive work, sum of max(0, torque x joint rate) dt [J], Cmt's W+ (not the paper's fitness; 2D)");
  cmd.add_flag("--pooled-power", o.pooled_power, "with --positive-work-only: the budget counts the positive part of the motors' summed power, max(0, sum of torque x joint rate) dt, not each joint's (an experiment; 2D)");
  cmd.add_flag("--json", o.json, "print one JSON object on stdout");
}

// evaluate and simulate only: calibration and evolution keep the paper's flight rule.
template <class Target>
void add_flight_tolerance_option(CLI::App& cmd, Target& tolerance, const std::string& description =
    "a diagnostic, not the paper's rule: flights (both feet off) up to this long [s] are not falls") {
  cmd.add_option("--flight-tolerance", tolerance, description)->check(in_range(0.0, 10.0));  // NaN too
}

}  // namespace

namespace {
int run_command(int argc, char** argv);
}

int run_cli(int argc, char** argv) {
  // With --mpi every rank starts here: rank 0 runs the command, the others serve its batches.
  bool mpi = false, evolving = false;
  int threads = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    mpi = mpi || a == "--mpi";
    evolving = evolving || a == "evolve" || a == "prune";
    if ((a == "--threads" || a == "-j") && i + 1 < argc) threads = std::atoi(argv[i + 1]);
  }
  if (!mpi) return run_command(argc, argv);
  try {
    int size = 1;
    const int rank = mpi::initialise(argc, argv, size);
    if (rank != 0) {
      const int code = mpi::worker_loop();
      mpi::finalise();
      return code;
    }
    std::cerr << "walklab: MPI with " << size << " ranks"
              << (evolving ? "; if a rank fails, the run's last checkpoint is intact: resume it with --resume, with "
                             "or without --mpi"
                           : "")
              << "\n";
    const auto runner = mpi::make_runner(threads);
    set_cluster_runner(runner.get());
    const int code = run_command(argc, argv);
    set_cluster_runner(nullptr);
    mpi::finalise();
    return code;
  } catch (const InputError& e) {
    std::cerr << "walklab: " << e.what() << "\n";
    return 2;
  }
}

namespace {

int run_command(int argc, char** argv) {
  CLI::App app{"WalkLab: linear reactive control of bipedal walkers (Solomon, Locascio & Hartmann 2013).\n"
               "With no command, opens the desktop application."};
  app.set_version_flag("--version,-V", "walklab " WALKLAB_VERSION);
  app.require_subcommand(1);
  const std::string command_line = join(argc, argv);

  bool mpi_flag = false;  // handled in run_cli, before parsing
  SimulateOptions simulate;
  auto* sim = app.add_subcommand("simulate", "run one trial and report what happened");
  add_trial_options(*sim, simulate);
  add_flight_tolerance_option(*sim, simulate.flight_tolerance);
  add_collision_angle_option(*sim, simulate.max_collision_angle);
  sim->add_option("--trajectory", simulate.trajectory, "write the trajectory as CSV");
  sim->add_option("--trajectory-rate", simulate.trajectory_rate, "CSV rows per simulated second")
      ->check(in_range(1.0, 5000.0))->capture_default_str();
  sim->add_option("--initial-state", simulate.initial_state, "initial state JSON (coordinates and rates by name)")
      ->check(CLI::ExistingFile);

  EvaluateOptions evaluate;
  auto* eval = app.add_subcommand("evaluate", "many trials on new terrains: falls, Cmt, speed, step length");
  add_trial_options(*eval, evaluate);
  add_flight_tolerance_option(*eval, evaluate.flight_tolerance);
  add_collision_angle_option(*eval, evaluate.max_collision_angle);
  eval->add_option("--trials,-n", evaluate.trials, "number of trials")->check(in_range(1, 10000000))->capture_default_str();
  eval->add_option("--threads,-j", evaluate.threads, "threads (0 = all cores)")->check(in_range(0, 1024))->capture_default_str();
  bool quiet = false;
  eval->add_flag("--quiet,-q", quiet, "no progress bar");
  eval->add_flag("--mpi", mpi_flag, "spread the trials over MPI ranks (start with mpirun)");
  eval->add_flag("--transitions", evaluate.transitions,
                 "also the step-to-step transitions over the trials that did not fall, against the simplest "
                 "walker's cost (2D; runs the trials a second time, on this machine)");
  eval->add_flag("--ledger", evaluate.ledger,
                 "also where the positive work went, per metre as Cmt, over the trials that did not fall: the "
                 "ground's heels and toes, the motors' braking, the limit stops, the rest (2D; the trials measure the "
                 "ground's work, a few per cent slower; the motion is the same)");

  PerturbOptions perturb;
  auto* ptb = app.add_subcommand("perturb", "the largest push each walker recovers from, terrain by terrain (2D or 3D; WalkLab's measure)");
  ptb->add_option("--controller,-c", perturb.controllers, "controller JSON file; several compare on the same pushes")
      ->required()->check(CLI::ExistingFile);
  ptb->add_option("--model-params", perturb.model_params, "model parameter JSON (default: assets/models/biped2d.json, or biped3d.json for 3D walkers)")
      ->check(CLI::ExistingFile);
  ptb->add_option("--seed", perturb.seed, "terrain seed (trial i walks terrain i of it, as evaluate)")->check(kSeed)->capture_default_str();
  ptb->add_option("--roughness", perturb.roughness, "terrain roughness: 1 = the paper's, 0 = flat (3D: r, default 0.002)")
      ->check(in_range(0.0, 10.0))->capture_default_str()->each([&perturb](const std::string&) { perturb.roughness_given = true; });
  ptb->add_option("--trials,-n", perturb.trials, "terrains")->check(in_range(1, 100000))->capture_default_str();
  ptb->add_option("--threads,-j", perturb.threads, "threads (0 = all cores)")->check(in_range(0, 1024))->capture_default_str();
  ptb->add_option("--direction", perturb.directions, "forward, backward, up, down, or degrees (0 forward, 90 up); 3D: forward, backward, left, right, or degrees (90 left); comma separated")
      ->delimiter(',')->capture_default_str();
  ptb->add_option("--at", perturb.at, "where the push acts: body (the upper body's centre of mass) or hip (2D)")
      ->check(CLI::IsMember({"body", "hip"}))->capture_default_str();
  ptb->add_option("--after-steps", perturb.after_touchdowns, "the push follows this touchdown, counted from the start")
      ->check(in_range(1, 1000))->capture_default_str();
  ptb->add_option("--phase", perturb.phase, "[s] the push's delay after that touchdown (0 to 1 s; a step lasts about 0.5 s, so this chooses the gait phase pushed)")
      ->check(in_range(0.0, 1.0))->capture_default_str();
  ptb->add_option("--push-duration", perturb.push_duration, "[s] the push acts")->check(in_range(0.001, 5.0))->capture_default_str();
  ptb->add_option("--max-force", perturb.max_force, "[N] the largest force tried (3D default 500)")->check(kPositive)->capture_default_str()
      ->each([&perturb](const std::string&) { perturb.max_force_given = true; });
  ptb->add_option("--force-step", perturb.force_step, "[N] the force rises by this until the walker fails, then bisection (3D default 10)")
      ->check(kPositive)->capture_default_str()->each([&perturb](const std::string&) { perturb.force_step_given = true; });
  ptb->add_option("--tolerance", perturb.tolerance, "[N] the bisection stops within this (3D default 1)")->check(kPositive)->capture_default_str()
      ->each([&perturb](const std::string&) { perturb.tolerance_given = true; });
  ptb->add_option("--recovery-steps", perturb.recovery_steps, "touchdowns after the push, without a fall, that count as recovered")
      ->check(in_range(1, 1000))->capture_default_str();
  ptb->add_option("--recovery-time", perturb.recovery_time, "[s] after the push, to take them in")
      ->check(in_range(0.1, 600.0))->capture_default_str();
  bool perturb_quiet = false;
  ptb->add_flag("--quiet,-q", perturb_quiet, "no progress bar");
  ptb->add_flag("--json", perturb.json, "print one JSON object on stdout");

  BenchOptions bench;
  auto* bch = app.add_subcommand("bench", "speed of the hot paths");
  bch->add_flag("--json", bench.json, "print one JSON object");
  bch->add_option("--seconds", bench.seconds, "minimum time per measurement")->check(kPositive);

  auto* ctl = app.add_subcommand("controller", "make (from PD gains), edit and inspect controllers");
  ctl->require_subcommand(1);
  FromPdOptions from_pd;
  auto* fpd = ctl->add_subcommand("from-pd", "LPD controller from physical PD gains and set points");
  fpd->add_option("--kp", from_pd.kp, "6 stiffnesses [N m/rad], network order (3D: 7)")->required()->expected(1, 64);  // counted by the command, per model
  fpd->add_option("--kd", from_pd.kd, "6 dampings [N m s/rad] (3D: 7)")->required()->expected(1, 64);  // counted by the command, per model
  fpd->add_option("--set-points", from_pd.set_points, "6 set points [rad] (3D: 7)")->required()->expected(1, 64);  // counted by the command, per model
  fpd->add_option("--model", from_pd.model, "2d or 3d (3D: SIL mask, desired-angle output)")->capture_default_str();
  fpd->add_option("--link", from_pd.links, "3D: an extra SIL weight NETWORK.INPUT=WEIGHT (repeatable)");
  fpd->add_option("--init-set-points", from_pd.init_set_points, "6 gait-initiation set points [rad]")->expected(1, 64);
  fpd->add_option("--t-init", from_pd.t_init, "gait initiation time [s], 0 to 2");
  fpd->add_option("--name", from_pd.name, "controller name");
  fpd->add_option("--out,-o", from_pd.out, "output controller JSON")->required();
  EditOptions edit;
  auto* edt = ctl->add_subcommand("edit", "change weights by name (every --set, then every --add, then every --scale)");
  edt->add_option("controller", edit.controller, "controller JSON")->required()->check(CLI::ExistingFile);
  edt->add_option("--set", edit.set, "NETWORK.INPUT=WEIGHT: set a weight (repeatable)");
  edt->add_option("--add", edit.add, "NETWORK.INPUT=DELTA: add to a weight (repeatable)");
  edt->add_option("--scale", edit.scale, "NETWORK.INPUT=FACTOR: multiply a weight (repeatable)");
  edt->add_flag("--init", edit.init, "edit the gait initiation weights W_init instead of the walking ones");
  edt->add_option("--t-init", edit.t_init, "gait initiation time [s], 0 to 2 (eq. 3: W_init blends into W_walk over it)");
  edt->add_option("--name", edit.name, "controller name (default: the input's)");
  edt->add_option("--topology", edit.topology,
                  "relabel the links as this topology (LPD, FIL, SIL or RSIL; LPD and FIL only with their own links), "
                  "e.g. SIL for an RSIL run on a pruned SIL's mask");
  edt->add_option("--out,-o", edit.out, "output controller JSON")->required();
  ShowOptions show;
  auto* shw = ctl->add_subcommand("show", "a controller's networks in physical units");
  shw->add_option("controller", show.controller, "controller JSON")->required()->check(CLI::ExistingFile);
  shw->add_flag("--json", show.json, "print one JSON object");

  CalibrateOptions calibrate;
  auto* cal = app.add_subcommand("calibrate", "set the normalisation from a trial that does not fall, same behaviour");
  add_trial_options(*cal, calibrate);
  cal->add_option("--out,-o", calibrate.out, "output controller JSON")->required();

  EvolveOptions evolve;
  auto* evo = app.add_subcommand("evolve", "an evolution run (paper §2.7); --resume DIR continues one");
  evo->add_option("--model", evolve.model, "2d or 3d")->capture_default_str();
  evo->add_option("--topology", evolve.topology, "LPD, FIL, SIL or RSIL")->capture_default_str();
  // At most 20000 (the paper's 150 a hundred times over and more): a checkpoint holds every
  // individual, some 12.5 kB for a FIL one, and from about 86000 it passed the 1 GiB a
  // checkpoint may be read at, so the run could neither resume nor be held to its tournament.
  evo->add_option("--population,-p", evolve.population, "individuals")->check(in_range(2, 20000))->capture_default_str();
  evo->add_option("--generations,-g", evolve.generations, "generations in total (default 500; with --resume: a new target)")
      ->check(in_range(1, 10000000));
  evo->add_option("--seed", evolve.seed, "run seed")->check(kSeed)->capture_default_str();
  evo->add_option("--out,-o", evolve.out, "run folder to create");
  evo->add_option("--from", evolve.from, "controller to bootstrap from (FIL, RSIL: an LPD winner)")->check(CLI::ExistingFile);
  evo->add_option("--mask", evolve.mask,
                  "RSIL: the links to evolve, from a survival analysis (plot survival --rsil-mask; of one pruned SIL "
                  "controller, its links: then `controller edit --topology SIL` names the winner); default Table 3's")
      ->check(CLI::ExistingFile);
  evo->add_option("--resume", evolve.resume, "run folder to continue");
  evo->add_flag("--stop-pruning", evolve.stop_pruning,
                "with --resume: end a pruning run's pruning phase now; its generations without pruning follow");
  evo->add_option("--threads,-j", evolve.threads, "threads (0 = all cores)")->check(in_range(0, 1024))->capture_default_str();
  evo->add_option("--roughness", evolve.roughness, "terrain roughness (3D: Appendix A's scale r, default 0.002)")
      ->check(in_range(0.0, 10.0))->capture_default_str()->each([&evolve](const std::string&) { evolve.roughness_given = true; });
  evo->add_option("--roughness-end", evolve.roughness_end, "raise the roughness linearly to this (paper §3.5.2)")
      ->check(in_range(0.0, 10.0));
  evo->add_option("--roughness-generations", evolve.roughness_generations, "... over this many generations")
      ->check(in_range(1, 100000000));
  evo->add_option("--roughness-max-falls", evolve.roughness_max_falls,
                  "hold the schedule after a generation in which more than this % of trials fell "
                  "(WalkLab's; with --resume: from now on)")
      ->check(in_range(0.0, 100.0));
  evo->add_option("--budget", evolve.budget, "torque budget [N m s] (default 3000 LPD, 1000 others; joules with --work-budget)")->check(kPositive);
  evo->add_option("--duration", evolve.duration, "time cap per trial [s] (default 120; the desktop's runs: 20)")
      ->check(kPositive);
  evo->add_option("--max-lean", evolve.max_lean, "a fall when the trunk leans beyond this [rad] (default pi/2)")
      ->check(in_range(0.05, 1.5707963267948966));
  evo->add_flag("--limits-in-ct", evolve.limits_in_ct, "joint-limit torques count in the torque budget Ct (2D)");
  add_flight_tolerance_option(*evo, evolve.flight_tolerance,
                              "not the paper's rule (any flight is a fall, §2.4): flights up to this long [s] are not "
                              "falls while evolving, in the run's tournament too (2D)");
  add_collision_angle_option(*evo, evolve.max_collision_angle);
  evo->add_flag("--work-budget", evolve.work_budget, "the budget counts mechanical work, sum of |torque x joint rate| dt [J], not torque (paper §4's variant; 2D)");
  evo->add_flag("--positive-work-only", evolve.positive_work_only, "with --work-budget: the budget counts only the motors' positive work, sum of max(0, torque x joint rate) dt [J], Cmt's W+ (not the paper's fitness; 2D)");
  evo->add_flag("--pooled-power", evolve.pooled_power, "with --positive-work-only: the budget counts the positive part of the motors' summed power, max(0, sum of torque x joint rate) dt, not each joint's: the pooled reading of Cmt's W+ (an experiment, not SPEC §7's; 2D)");
  evo->add_option("--sigma", evolve.sigma, "mutation size σ0 (default 0.05 in 2D, the paper's 0.005 for 3D; the paper: 0.005 for FIL/SIL/RSIL)")->check(kPositive);
  evo->add_option("--bootstrap-sigma", evolve.bootstrap_sigma, "noise on the bootstrap population (default σ0)")->check(kNonNegative);
  evo->add_flag("--no-elitism", evolve.no_elitism, "do not copy the best unchanged");
  evo->add_option("--optimizer", evolve.optimizer,
                  "es: the paper's evolution strategy; cmaes: CMA-ES from --from (or a random LPD individual), step size --sigma")
      ->check(CLI::IsMember({"es", "cmaes"}))->capture_default_str();
  evo->add_option("--search", evolve.search,
                  "cmaes: all (the default), or initiation: only the gait initiation, W_init and t_init, the walking weights kept (2D)")
      ->check(CLI::IsMember({"all", "initiation"}));
  evo->add_option("--trials-per-individual", evolve.trials_per_individual,
                  "terrains each individual walks per generation, its fitness their mean (default 1, the paper's)")
      ->check(in_range(1, 1000));
  evo->add_option("--model-params", evolve.model_params, "model parameter JSON")->check(CLI::ExistingFile);
  evo->add_flag("--quiet,-q", evolve.quiet, "no progress lines");
  evo->add_flag("--mpi", mpi_flag, "evaluate on every MPI rank; rank 0 runs the strategy (start with mpirun)");

  PruneOptions prune;
  auto* prn = app.add_subcommand("prune", "continue a FIL run, pruning links until fitness drops (§2.7.5)");
  prn->add_option("--from", prune.from, "FIL run folder")->required();
  prn->add_option("--out,-o", prune.out, "run folder to create")->required();
  prn->add_option("--after", prune.after_generations, "generations after pruning stops")
      ->check(in_range(0, 100000000))->capture_default_str();
  prn->add_option("--max-generations", prune.max_generations, "cap on the pruning phase; its generations without pruning follow")
      ->check(in_range(1, 100000000))->capture_default_str();
  prn->add_option("--threads,-j", prune.threads, "threads (0 = all cores)")->check(in_range(0, 1024))->capture_default_str();
  prn->add_flag("--quiet,-q", prune.quiet, "no progress lines");
  prn->footer("A pruning run stopped part-way (Ctrl-C, a crash) is resumed as any run: walklab evolve --resume DIR "
              "(with --stop-pruning to end its pruning there).");

  TournamentOptions tournament;
  auto* trn = app.add_subcommand("tournament", "the paper's tournament of a run's last 50 elites (§2.7.3)");
  trn->add_option("--run", tournament.run, "run folder")->required();
  trn->add_option("--candidate-trials", tournament.candidate_trials, "terrains per elite")->check(in_range(1, 100000))->capture_default_str();
  trn->add_option("--trials,-n", tournament.trials, "terrains for the winner")->check(in_range(1, 10000000))->capture_default_str();
  trn->add_option("--roughness", tournament.roughness, "terrain roughness (default: the last step of the run's roughness schedule a generation passed: the last generation's, unless --roughness-max-falls held it)")
      ->check(in_range(0.0, 10.0));
  trn->add_option("--threads,-j", tournament.threads, "threads (0 = all cores)")->check(in_range(0, 1024))->capture_default_str();
  trn->add_option("--out,-o", tournament.out, "winner controller (default RUN/winner.json)");
  trn->add_option("--pick", tournament.pick,
                  "mean: the best mean fitness wins (the paper's); falls: the fewest falls over its terrains, ties to the better mean")
      ->check(CLI::IsMember({"mean", "falls"}))->capture_default_str();
  trn->add_flag("--json", tournament.json, "print one JSON object");
  trn->add_flag("--quiet,-q", tournament.quiet, "no progress bar");
  trn->add_flag("--mpi", mpi_flag, "spread the trials over MPI ranks (start with mpirun)");

  RecordOptions record;
  auto* rec = app.add_subcommand("record", "a gait video (H.264 MP4) and/or a Figure 5 stick-figure strip");
  add_trial_options(*rec, record, false);  // --model 3d defaults to 3d-bootstrap.json
  rec->get_option("--duration")->description("simulated seconds to record (default 20)");
  rec->add_option("--out,-o", record.out, "video file: .mp4 (H.264), .webm (VP8) or .avi (MJPG)");
  rec->add_option("--model", record.model,
                  "2d or 3d (default: the controller's; 3d without --controller records the bundled 3D walker)")
      ->check(CLI::IsMember({"2d", "3d"}));
  rec->add_option("--fps", record.fps, "video frames per second (up to 1000)")->capture_default_str();
  rec->add_option("--size", record.size, "frame size WxH (even numbers)")->capture_default_str();
  rec->add_option("--slowmo", record.slowmo, "slow motion: K times more frames per simulated second (0.01 to 1000)")->capture_default_str();
  rec->add_option("--strip", record.strip, "write a stick-figure strip PNG (paper Fig. 5)");
  rec->add_option("--strip-interval", record.strip_interval, "simulated seconds between strip figures")->capture_default_str();
  rec->add_option("--metres-across", record.metres_across, "metres of world across the frame")
      ->check(in_range(0.5, 200.0))->capture_default_str();
  rec->add_option("--azimuth", record.azimuth_deg,
                  "3D: the camera's direction from the hip [deg], from the walker's front towards its left (-90: "
                  "its right side, walking left to right as the 2D walker does; default 46)")
      ->check(in_range(-180.0, 180.0));
  rec->add_option("--elevation", record.elevation_deg, "3D: the camera's height above the horizontal [deg] (default 14)")
      ->check(in_range(-85.0, 85.0));
  rec->add_option("--ghost", record.ghost,
                  "a second controller of the same model on the same terrain, drawn paler behind the first (e.g. a SIL against its FIL)")
      ->check(CLI::ExistingFile);
  // Flags that switch a default off (CLI11's "!--no-x" would show as "--no-x{false}" in the help).
  rec->add_flag_callback("--no-overlays", [&record] { record.overlays = false; },
                         "no text overlays (time, distance, speed, budget): a clean frame for a paper");
  rec->add_flag_callback("--no-forces", [&record] { record.contact_forces = false; }, "no contact-force arrows");
  bool record_quiet = false;
  rec->add_flag("--quiet,-q", record_quiet, "no progress bar");

  PlotOptions plot;
  bool plot_quiet = false;
  auto* plt = app.add_subcommand("plot", "the paper's figures as PNG: fitness curves, density maps, survival table; step-to-step transitions, roughness, the ledger");
  plt->require_subcommand(1);
  auto plot_common = [&](CLI::App& cmd) {
    cmd.add_option("--out,-o", plot.out, "PNG file")->required();
    cmd.add_option("--size", plot.size, "image size WxH (default: the figure's own)");
    cmd.add_option("--title", plot.title, "figure title (default: says what is shown)");
    cmd.add_flag("--json", plot.json, "print one JSON object");
  };
  auto* plt_fit = plt->add_subcommand("fitness", "best and mean fitness per generation, +/- sd across runs (Figs. 4, 7)");
  plot_common(*plt_fit);
  plt_fit->add_option("--run,-r", plot.runs, "run folder or log.csv (repeat for several runs)")->required();
  plt_fit->add_option("--scale", plot.scale, "multiply fitness (Fig. 4a shows LPD runs by 1/3)")->check(kPositive)->capture_default_str();
  auto* plt_pha = plt->add_subcommand("phases", "Fig. 4a: LPD, FIL, pruning and post-pruning runs one after another");
  plot_common(*plt_pha);
  plt_pha->add_option("--phase", plot.phases,
                      "NAME=DIR[,DIR...] in order (e.g. LPD=runs/lpd-s1 FIL=runs/fil-s1 pruning=runs/prune-s1); "
                      "a phase named pruning is split into pruning and post-pruning")->required();
  plt_pha->add_option("--lpd-scale", plot.lpd_scale, "multiply the LPD phase's fitness (the paper: 1/3)")
      ->check(kPositive)->capture_default_str();
  auto* plt_opt = plt->add_subcommand("optimizers", "fitness against evaluations, one colour per optimiser (ES vs CMA-ES)");
  plot_common(*plt_opt);
  plt_opt->add_option("--series", plot.series, "NAME=DIR[,DIR...] per optimiser (e.g. ES=runs/fil-s11 CMA-ES=runs/cma-s11)")->required();
  plt_opt->add_option("--up-to", plot.up_to, "only generations within this many evaluations (default: all)")
      ->check(kNonNegative);
  auto* plt_den = plt->add_subcommand("density", "joint angle against stride phase over many strides (Figs. 6, 8)");
  plot_common(*plt_den);
  plt_den->add_option("--controller,-c", plot.controller, "controller JSON file")->required()->check(CLI::ExistingFile);
  plt_den->add_option("--model-params", plot.model_params, "model parameter JSON")->check(CLI::ExistingFile);
  plt_den->add_option("--seed", plot.seed, "first terrain seed")->check(kSeed)->capture_default_str();
  plt_den->add_option("--roughness", plot.roughness, "terrain roughness (3D: Appendix A's scale r, default 0.002)")
      ->each([&plot](const std::string&) { plot.roughness_given = true; })
      ->check(in_range(0.0, 10.0))->capture_default_str();
  plt_den->add_option("--budget", plot.budget, "torque budget [N m s] (default 3000 LPD, 1000 others)")->check(kPositive);
  plt_den->add_option("--duration", plot.duration, "time cap per trial [s] (default 120)")->check(kPositive);
  plt_den->add_option("--strides", plot.strides, "at least this many strides")->check(in_range(1, 10000000))->capture_default_str();
  plt_den->add_option("--max-trials", plot.max_trials, "never more trials than this")->check(in_range(1, 10000000))->capture_default_str();
  plt_den->add_flag("--include-falls", plot.include_falls, "use trials that fell too (the paper does not)");
  plt_den->add_option("--threads,-j", plot.threads, "threads (0 = all cores)")->check(in_range(0, 1024))->capture_default_str();
  plt_den->add_flag("--quiet,-q", plot_quiet, "no progress bar");
  auto* plt_tra = plt->add_subcommand(
      "transitions", "one trial's steps: the push-off before and after each heel strike, its loss, the simplest walker (2D)");
  // One trial, with every option simulate has (--json among them).
  plt_tra->add_option("--out,-o", plot.out, "PNG file")->required();
  plt_tra->add_option("--size", plot.size, "image size WxH (default: the figure's own)");
  plt_tra->add_option("--title", plot.title, "figure title (default: says what is shown)");
  add_trial_options(*plt_tra, plot.trial);
  add_flight_tolerance_option(*plt_tra, plot.trial.flight_tolerance);
  add_collision_angle_option(*plt_tra, plot.trial.max_collision_angle);
  auto* plt_sur = plt->add_subcommand("survival", "connection survival after pruning as a heat map (Table 3)");
  plot_common(*plt_sur);
  plt_sur->add_option("--table", plot.table, "survival CSV: input,<networks>; one row per input")->check(CLI::ExistingFile);
  plt_sur->add_option("--controllers", plot.controllers, "pruned controllers (one per run)")->check(CLI::ExistingFile);
  plt_sur->add_option("--run,-r", plot.runs, "pruning run folders (winner.json, else best.json)");
  plt_sur->add_option("--csv", plot.csv, "also write the table as CSV");
  plt_sur->add_option("--rsil-mask", plot.rsil_mask,
                      "also write the RSIL mask the table implies (JSON, for evolve --topology RSIL --mask)");
  plt_sur->add_option("--threshold", plot.threshold, "RSIL: keep links that survived in this share of runs")
      ->check(in_range(0.0, 1.0))->capture_default_str();

  auto* plt_rgh = plt->add_subcommand(
      "roughness", "falls and Cmt against terrain roughness, one line per walker (the same terrains scaled)");
  plot_common(*plt_rgh);
  plt_rgh->add_option("--controller,-c", plot.walkers, "controller JSON file (repeat for several walkers)")
      ->required()->check(CLI::ExistingFile);
  plt_rgh->add_option("--label", plot.labels, "a legend label per controller, in order (default: the file names)");
  plt_rgh->add_option("--roughness-values", plot.roughness_values,
                      "roughness values, comma separated (default 0,0.1,...,1; 3D: 0,0.002,0.005,0.01,0.015,0.02)")
      ->delimiter(',');
  plt_rgh->add_option("--trials,-n", plot.trials, "trials at each roughness")->check(in_range(1, 10000000))->capture_default_str();
  plt_rgh->add_option("--seed", plot.trial.seed, "terrain seed (trial i walks the same terrain at every roughness)")
      ->check(kSeed)->capture_default_str();
  plt_rgh->add_option("--model-params", plot.trial.model_params, "model parameter JSON")->check(CLI::ExistingFile);
  plt_rgh->add_option("--budget", plot.trial.budget,
                      "budget of every walker swept: Ct [N m s], joules with --work-budget (default: each one's "
                      "topology's, 3000 LPD, 1000 others)")
      ->check(kPositive);
  plt_rgh->add_flag("--work-budget", plot.trial.work_budget, "the budget counts mechanical work [J] (paper §4's variant; 2D)");
  plt_rgh->add_flag("--positive-work-only", plot.trial.positive_work_only, "with --work-budget: only the motors' positive work counts [J]");
  plt_rgh->add_option("--duration", plot.trial.duration, "time cap per trial [s] (default 120)")->check(kPositive);
  plt_rgh->add_option("--csv", plot.csv, "also write the curves as CSV");
  plt_rgh->add_option("--threads,-j", plot.threads, "threads (0 = all cores)")->check(in_range(0, 1024))->capture_default_str();
  plt_rgh->add_flag("--quiet,-q", plot_quiet, "no progress bar");
  plt_rgh->add_flag("--mpi", mpi_flag, "spread the trials over MPI ranks (start with mpirun; 2D)");

  auto* plt_led = plt->add_subcommand(
      "ledger", "where each walker's positive work goes a metre, as bars: ground at heels and toes, braking, limits (2D)");
  plot_common(*plt_led);
  plt_led->add_option("--controller,-c", plot.walkers, "controller JSON file (repeat for several walkers)")
      ->required()->check(CLI::ExistingFile);
  plt_led->add_option("--label", plot.labels, "a label per controller, in order (default: the file names)");
  plt_led->add_option("--trials,-n", plot.trials, "trials per walker (their walked trials are averaged)")
      ->check(in_range(1, 10000000))->capture_default_str();
  plt_led->add_option("--seed", plot.trial.seed, "terrain seed")->check(kSeed)->capture_default_str();
  plt_led->add_option("--roughness", plot.trial.roughness, "terrain roughness: 1 = the paper's, 0 = flat")
      ->check(in_range(0.0, 10.0))->capture_default_str();
  plt_led->add_option("--model-params", plot.trial.model_params, "model parameter JSON")->check(CLI::ExistingFile);
  plt_led->add_option("--budget", plot.trial.budget,
                      "budget of every walker: Ct [N m s], joules with --work-budget (default: each one's topology's)")
      ->check(kPositive);
  plt_led->add_flag("--work-budget", plot.trial.work_budget, "the budget counts mechanical work [J] (paper §4's variant)");
  plt_led->add_flag("--positive-work-only", plot.trial.positive_work_only, "with --work-budget: only the motors' positive work counts [J]");
  plt_led->add_flag("--limits-in-ct", plot.trial.limits_in_ct, "joint-limit torques count in the torque budget Ct");
  add_flight_tolerance_option(*plt_led, plot.trial.flight_tolerance);
  add_collision_angle_option(*plt_led, plot.trial.max_collision_angle);
  plt_led->add_option("--duration", plot.trial.duration, "time cap per trial [s] (default 120)")->check(kPositive);
  plt_led->add_option("--threads,-j", plot.threads, "threads (0 = all cores)")->check(in_range(0, 1024))->capture_default_str();
  plt_led->add_flag("--quiet,-q", plot_quiet, "no progress bar");
  plt_led->add_flag("--mpi", mpi_flag, "spread the trials over MPI ranks (start with mpirun)");

  // An unknown first word is a mistyped command: name it and the commands there are.
  if (argc > 1 && argv[1][0] != '-') {
    const std::string word = argv[1];
    std::string names;
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands({})) {
      known = known || sub->get_name() == word;
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::cerr << "walklab: unknown command \"" << word << "\" (commands: " << names << ")\n";
      return 2;
    }
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "walklab: " << e.what() << "\n";
    return 2;
  }

  try {
    if (*sim) return run_simulate(simulate);
    if (*eval) {
      evaluate.progress = !quiet;
      return run_evaluate(evaluate);
    }
    if (*ptb) {
      perturb.progress = !perturb_quiet;
      return run_perturb(perturb);
    }
    if (*bch) return run_bench(bench);
    if (*fpd) return run_controller_from_pd(from_pd, command_line);
    if (*shw) return run_controller_show(show);
    if (*edt) return run_controller_edit(edit, command_line);
    if (*cal) return run_calibrate(calibrate, command_line);
    if (*evo) {
      // A resume keeps what its checkpoint holds; the options below would only make a new run.
      for (const char* name : {"--model", "--topology", "--population", "--seed", "--out", "--from", "--mask",
                               "--roughness", "--budget", "--duration", "--max-lean", "--limits-in-ct", "--work-budget", "--positive-work-only", "--pooled-power",
                               "--sigma",
                               "--bootstrap-sigma", "--no-elitism", "--optimizer"})
        if (evo->count(name) > 0) evolve.new_run_options_given.push_back(name);
      return run_evolve(evolve, command_line);
    }
    if (*prn) return run_prune(prune, command_line);
    if (*trn) return run_tournament(tournament, command_line);
    if (*rec) {
      record.progress = !record_quiet;
      return run_record(record);
    }
    if (*plt) {
      plot.kind = *plt_fit   ? "fitness"
                  : *plt_pha ? "phases"
                  : *plt_opt ? "optimizers"
                  : *plt_den ? "density"
                  : *plt_tra ? "transitions"
                  : *plt_rgh ? "roughness"
                  : *plt_led ? "ledger"
                             : "survival";
      plot.progress = !plot_quiet;
      if (*plt_tra) plot.json = plot.trial.json;
      return run_plot(plot);
    }
  } catch (const InputError& e) {
    std::cerr << "walklab: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    // Not a known kind of bad input: a bug, reported as one line rather than an abort.
    std::cerr << "walklab: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

}  // namespace walklab::app

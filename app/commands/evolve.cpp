// `walklab evolve`, `walklab prune`, `walklab tournament` (paper §2.7, SPEC §6).
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "app/commands/common.hpp"
#include "app/commands/model3d.hpp"
#include "analysis/survival.hpp"
#include "core/command_text.hpp"
#include "core/error.hpp"
#include "evolution/run_folder.hpp"
#include "evolution/tournament.hpp"
#include "io/controller_json.hpp"
#include "trial/evaluate.hpp"

namespace walklab::app {
namespace {

// One line per generation on stderr: what a person watching a long run wants to see.
class ProgressObserver : public evolution::RunObserver {
 public:
  ProgressObserver(int total_generations, bool quiet) : total_(total_generations), quiet_(quiet) {}
  void on_generation(const evolution::GenerationStats& g, const evolution::RunState& s) override {
    if (quiet_) return;
    const double rate = g.wall_seconds > 0 ? g.evaluations / g.wall_seconds : 0.0;
    const int remaining = std::max(0, s.config.generations - s.generation);
    const double per_generation = s.generation > 0 ? g.wall_seconds / s.generation : 0.0;
    // CMA-ES's step size says whether its search is still wide or has narrowed.
    char step[32] = "";
    if (s.cmaes) std::snprintf(step, sizeof step, "  sigma %.4f", s.cmaes->state.sigma);
    // With a schedule, the terrain this generation walked (held: the schedule did not step on).
    char terrain[48] = "";
    if (s.config.roughness_generations > 0)
      std::snprintf(terrain, sizeof terrain, "  roughness %.4g%s", g.roughness,
                    s.roughness_step < s.config.roughness_generations && g.fall_percent > s.config.roughness_max_falls
                        ? " held" : "");
    std::fprintf(stderr, "gen %5d/%d  best %7.2f  mean %7.2f  median %7.2f  falls %5.1f%%  links %3d%s%s%s  %6.0f eval/s  ETA %.0f min\n",
                 g.generation, s.config.generations, g.best, g.mean, g.median, g.fall_percent, g.connections,
                 g.pruning ? " pruned" : "", step, terrain, rate, remaining * per_generation / 60.0);
    // Why the target just moved (it jumped from 914 to 580 without a word).
    if (g.pruning_stopped) {
      const evolution::PruningSpec& p = s.config.pruning;
      if (s.pruning_stopped_by == evolution::PruningStop::kRule)
        std::fprintf(stderr, "pruning stopped after generation %d: the median of the last %d elites fell under %.0f %% of "
                     "the reference (%.2f m)", g.generation, p.recent_elites, 100.0 * p.stop_fraction, p.reference_median);
      else
        std::fprintf(stderr, "pruning stopped after generation %d: WalkLab's cap of %d pruning generations", g.generation,
                     p.max_generations);
      std::fprintf(stderr, "; %d generations without pruning follow\n", s.config.generations - s.generation);
    }
    std::fflush(stderr);
  }

 private:
  int total_;
  bool quiet_;
};

// Runs generations until the target, checkpointing each; Ctrl-C stops between evaluations.
// `runner` (the 3D walker's, model3d.hpp) replaces the 2D trials when given.
int drive(evolution::RunState& state, const evolution::RunFolder& folder, const biped2d::Params& params,
          int threads, bool quiet, trial::BatchRunner* runner = nullptr) {
  catch_interrupts();
  ProgressObserver observer(state.config.generations, quiet);
  while (state.generation < state.config.generations) {
    bool completed = false;
    const evolution::GenerationStats stats =
        runner ? evolution::run_generation(state, params, *runner, &observer, &interrupted(), &completed)
        : cluster_runner() ? evolution::run_generation(state, params, *cluster_runner(), &observer, &interrupted(), &completed)
                         : evolution::run_generation(state, params, threads, &observer, &interrupted(), &completed);
    if (!completed) {
      // The command that resumes it, to paste: a pruning run's too is evolve's (prune only
      // starts one), its folder one shell word. Generation numbers count from 0, as the run's
      // files do: state.generation is the next.
      const std::string resume = "walklab evolve --resume " + shell_word(folder.dir().string());
      if (state.generation > 0)
        std::fprintf(stderr, "stopped; generations 0 to %d are in the checkpoint: resume with %s\n",
                     state.generation - 1, resume.c_str());
      else
        std::fprintf(stderr, "stopped in the first generation; resume with %s to start it again\n", resume.c_str());
      return 130;
    }
    folder.record(stats, state);
  }
  if (!quiet) std::fprintf(stderr, "done: %d generations in %s\n", state.generation, folder.dir().c_str());
  return 0;
}

}  // namespace

// The walker a 2D run evolves on: its own model (evolve --model-params, kept in the checkpoint),
// else the bundled one. A resume may not swap the model under a run.
static biped2d::Params run_model(const evolution::RunConfig& config) {
  return config.model_params ? *config.model_params : load_model_params("");
}

// A 3D run started on its own model before checkpoints kept a 3D model (session 29): its command
// names --model-params, its checkpoint holds none.
static bool lost_its_3d_model(const evolution::RunConfig& config) {
  return config.model == "3d" && !config.model3d_params && config.command.find("--model-params") != std::string::npos;
}

// What a resume does with --model-params: nothing given, the checkpoint's model; given, only for
// a run that lost its 3D model, which takes it for good (the next checkpoint keeps it).
static bool take_resume_model(evolution::RunConfig& config, const std::string& model_params) {
  if (model_params.empty()) {
    if (lost_its_3d_model(config))
      throw InputError("this 3D run was started with --model-params (" + config.command +
                       ") before checkpoints kept a 3D model: resume it once with the same --model-params");
    return false;
  }
  if (!lost_its_3d_model(config))
    throw InputError("--model-params: a resume continues the run as its checkpoint holds it; resume without it");
  config.model3d_params = load_model3d_params(model_params);
  return true;
}

// The same for a 3D run: the trials of its resume and its tournament walk the model it evolved on.
static std::unique_ptr<trial::BatchRunner> run_runner_3d(const evolution::RunConfig& config, int threads) {
  if (config.model != "3d") return nullptr;
  if (lost_its_3d_model(config))
    throw InputError("this 3D run was started with --model-params (" + config.command +
                     ") before checkpoints kept a 3D model: resume it once with the same --model-params, then hold "
                     "its tournament");
  return config.model3d_params ? make_batch_runner_3d(*config.model3d_params, threads)
                               : make_batch_runner_3d(std::string(), threads);
}

int run_evolve(const EvolveOptions& o, const std::string& command_line) {
  if (o.stop_pruning && o.resume.empty()) throw InputError("--stop-pruning: only with --resume DIR");
  if (!o.resume.empty()) {
    if (!o.new_run_options_given.empty())
      throw InputError(o.new_run_options_given.front() +
                       ": a resume continues the run as its checkpoint holds it; resume without it (a resume "
                       "takes --generations, --roughness-max-falls, --stop-pruning, --threads, --quiet, --mpi)");
    const auto folder = evolution::RunFolder::open(o.resume);
    // Taken first, so that the checkpoint read is the last one (no other run writes after it).
    const evolution::RunFolderLock writing = folder.lock_for_writing();
    // Checked on the checkpoint alone: a refused resume leaves the log as it was; the log is
    // trimmed just before the generations run.
    evolution::RunState state = folder.read();
    // The run's model says what --model-params is; a 3D run has its own trial runner.
    const bool resume3d = state.config.model == "3d";
    // Kept at once, so that a run already at its target keeps the model it was given too.
    if (take_resume_model(state.config, o.model_params)) folder.checkpoint(state);
    const biped2d::Params params = resume3d ? load_model_params("") : run_model(state.config);
    const auto runner3d = run_runner_3d(state.config, o.threads);
    // What a run searches and how it ranks are its checkpoint's: a resume may not change them.
    if (o.search && evolution::cmaes_search_from_string(*o.search) != state.config.cmaes_search)
      throw InputError("--search: this run searches \"" + evolution::to_string(state.config.cmaes_search) +
                       "\" (its checkpoint); resume without it");
    if (o.trials_per_individual && *o.trials_per_individual != state.config.trials_per_individual)
      throw InputError("--trials-per-individual: this run gives each individual " +
                       std::to_string(state.config.trials_per_individual) + " terrains (its checkpoint); resume without it");
    if (o.flight_tolerance && resume3d) throw InputError("--flight-tolerance: the 2D walker only, while evolving");
    if (o.flight_tolerance && *o.flight_tolerance != state.config.trial.flight_tolerance) {
      char held[32];
      std::snprintf(held, sizeof held, "%g", state.config.trial.flight_tolerance);
      throw InputError(std::string("--flight-tolerance: this run tolerates flights of ") + held +
                       " s (its checkpoint); resume without it");
    }
    if (o.max_collision_angle && resume3d) throw InputError("--max-collision-angle: the 2D walker only");
    if (o.max_collision_angle && *o.max_collision_angle != state.config.trial.max_collision_angle) {
      char held[64] = "no limit";
      if (state.config.trial.max_collision_angle < trial::TrialConfig::kCollisionAngleOff)
        std::snprintf(held, sizeof held, "%g rad", state.config.trial.max_collision_angle);
      throw InputError(std::string("--max-collision-angle: this run's strikes have ") + held +
                       " (its checkpoint); resume without it");
    }
    // A resumed run may be given a new target; everything else comes from the checkpoint. The
    // adaptive schedule may be switched on, changed or (100) off too: it changes how fast the
    // terrain gets rougher, not how individuals are ranked.
    if (o.roughness_end || o.roughness_generations > 0)
      throw InputError("--roughness-end/--roughness-generations: a resume keeps the run's schedule "
                       "(--roughness-max-falls may change how it steps)");
    if (o.roughness_max_falls && state.config.roughness_generations <= 0)
      throw InputError("--roughness-max-falls: this run has no roughness schedule (--roughness-end)");
    // A changed run (a new target, schedule or the end of pruning) records the command once in
    // its provenance, so that elites say how far and how the run was taken.
    bool changed = false;
    if (o.generations && state.config.pruning.enabled)
      throw InputError(state.pruning_active
                           ? "--generations: a pruning run's length comes from its stop rule and `prune --max-generations` "
                             "and `--after`; end its pruning with --stop-pruning"
                           : "--generations: a pruning run's length comes from where its pruning stopped (generation " +
                                 std::to_string(state.pruning_stopped_at) + ") and `prune --after`; to go on, start a SIL "
                                 "run from its walker (walklab evolve --topology SIL --from RUN/winner.json, after walklab "
                                 "tournament --run RUN, or RUN/best.json)");
    if (o.generations && *o.generations < state.generation)
      throw InputError("--generations " + std::to_string(*o.generations) + ": the run is already at generation " +
                       std::to_string(state.generation) + "; a new target cannot be earlier");
    if (o.generations && !state.config.pruning.enabled && *o.generations != state.config.generations) {
      state.config.generations = *o.generations;
      changed = true;
    }
    if (o.roughness_max_falls && *o.roughness_max_falls != state.config.roughness_max_falls) {
      state.config.roughness_max_falls = *o.roughness_max_falls;
      changed = true;
    }
    if (o.stop_pruning) evolution::stop_pruning(state);  // as if the stop rule had fired: its after-generations follow
    if (changed || o.stop_pruning) state.config.command += " && " + command_line;
    if (state.generation > 0 && !std::filesystem::exists(folder.log_path())) {
      const std::string lost = state.generation == 1 ? "generation 0's row is" : "the rows of generations 0 to " +
                                                                                   std::to_string(state.generation - 1) + " are";
      std::fprintf(stderr,
                   "walklab: %s is missing: the run goes on from its checkpoint, and a new log starts at "
                   "generation %d (%s not in it)\n",
                   folder.log_path().c_str(), state.generation, lost.c_str());
    }
    folder.trim_log(state);
    if (o.stop_pruning) {
      folder.checkpoint(state);
      if (!o.quiet) std::fprintf(stderr, "pruning stopped after generation %d\n", state.pruning_stopped_at);
    }
    if (!o.quiet) std::fprintf(stderr, "resuming %s at generation %d of %d\n", o.resume.c_str(), state.generation, state.config.generations);
    if (!o.quiet && !state.config.pruning.enabled && state.generation >= state.config.generations)
      std::fprintf(stderr, "the run has reached its target: nothing to do (--generations N, N > %d, goes on)\n",
                   state.generation);
    return drive(state, folder, params, o.threads, o.quiet, runner3d.get());
  }
  const bool model3d = o.model == "3d";
  const biped2d::Params params = load_model_params(model3d ? "" : o.model_params);
  if (o.out.empty()) throw InputError("--out: required (the run folder), or --resume DIR");
  if (o.model != "2d" && !model3d) throw InputError("--model: expected 2d or 3d, got \"" + o.model + "\"");
  // 3D (paper §2.7.3, §3.5.1): SIL networks only, bootstrapped from a hand-made 3D controller.
  if (model3d && o.topology != "SIL")
    throw InputError("--topology: the 3D walker evolves SIL networks (paper §2.7.3, §3.5.1); give --topology SIL");
  if (model3d && o.from.empty())
    throw InputError("--from: a 3D run starts from a 3D controller (paper §3.5.1: an LPD set chosen by hand)");
  const std::optional<biped3d::Params> params3d =
      model3d ? std::optional(load_model3d_params(o.model_params)) : std::nullopt;
  const auto runner3d = model3d ? make_batch_runner_3d(*params3d, o.threads) : nullptr;

  evolution::RunConfig config;
  config.model = o.model;
  try {
    config.topology = control::topology_from_string(o.topology);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--topology: ") + e.what());
  }
  config.optimizer = evolution::optimizer_from_string(o.optimizer);
  if (o.bootstrap_sigma && o.from.empty())
    throw InputError("--bootstrap-sigma: the noise around a walker given with --from; without one the run starts "
                     "from the paper's PD gains (SPEC §6)");
  if (config.optimizer == evolution::Optimizer::kCmaes && o.bootstrap_sigma)
    throw InputError("--bootstrap-sigma: CMA-ES samples its first generation around --from with step size --sigma");
  config.cmaes_search = evolution::cmaes_search_from_string(o.search.value_or("all"));
  if (config.cmaes_search == evolution::CmaesSearch::kInitiation) {
    if (config.optimizer != evolution::Optimizer::kCmaes) throw InputError("--search initiation: only with --optimizer cmaes");
    if (model3d) throw InputError("--search initiation: the 3D walker has no gait initiation (paper §2.6)");
    if (o.from.empty()) throw InputError("--search initiation: give the walker whose start to tune with --from");
  }
  config.population = o.population;
  config.trials_per_individual = o.trials_per_individual.value_or(1);
  config.generations = o.generations.value_or(500);
  config.seed = o.seed;
  config.elitism = !o.no_elitism && !model3d;  // paper §2.7.3: no elitism in 3D
  config.roughness = model3d && !o.roughness_given ? kDefaultRoughness3d : o.roughness;
  if (model3d) check_roughness_3d(config.roughness);
  if (o.roughness_end) {
    if (o.roughness_generations <= 0) throw InputError("--roughness-generations: required with --roughness-end");
    config.roughness_end = *o.roughness_end;
    if (model3d) check_roughness_3d(config.roughness_end);
    config.roughness_generations = o.roughness_generations;
    config.roughness_max_falls = o.roughness_max_falls.value_or(100.0);
  } else if (o.roughness_max_falls || o.roughness_generations > 0) {
    throw InputError(std::string(o.roughness_max_falls ? "--roughness-max-falls" : "--roughness-generations") +
                     ": only with a schedule (--roughness-end)");
  }
  config.mutation.sigma = o.sigma.value_or(evolution::default_sigma(config.topology, config.model));
  config.trial.torque_budget = o.budget.value_or(trial::paper_torque_budget(config.topology));
  if (o.max_lean) config.trial.max_body_lean = *o.max_lean;
  if (o.duration) config.trial.max_time = *o.duration;
  if (o.limits_in_ct && model3d) throw InputError("--limits-in-ct: the 2D walker only");
  config.trial.limits_in_budget = o.limits_in_ct;
  if (o.work_budget && model3d) throw InputError("--work-budget: the 2D walker only");
  if (o.work_budget && !o.budget) throw InputError("--work-budget: give the budget in joules with --budget");
  config.trial.budget_counts_work = o.work_budget;
  if (o.positive_work_only && !o.work_budget) throw InputError("--positive-work-only: only with --work-budget");
  config.trial.budget_counts_only_positive_work = o.positive_work_only;
  if (o.pooled_power && !o.positive_work_only) throw InputError("--pooled-power: only with --positive-work-only");
  config.trial.budget_pools_motor_power = o.pooled_power;
  if (o.flight_tolerance && model3d) throw InputError("--flight-tolerance: the 2D walker only, while evolving");
  config.trial.flight_tolerance = o.flight_tolerance.value_or(0.0);
  if (o.max_collision_angle && model3d) throw InputError("--max-collision-angle: the 2D walker only");
  if (o.max_collision_angle) config.trial.max_collision_angle = *o.max_collision_angle;
  config.command = command_line;
  if (!model3d && !o.model_params.empty()) config.model_params = params;
  if (model3d && !o.model_params.empty()) config.model3d_params = params3d;

  std::optional<control::Controller> bootstrap;
  if (config.topology != control::Topology::kLPD) {
    if (o.from.empty()) {
      if (model3d) throw InputError("--from: a 3D run starts from a 3D controller (e.g. assets/controllers/3d-bootstrap.json)");
      if (config.topology == control::Topology::kSIL)
        throw InputError("--from: a SIL run keeps the links of the walker it starts from: give a pruned walker "
                         "(walklab prune, then walklab tournament), not an LPD one (paper §2.7.4)");
      throw InputError("--from: " + o.topology + " runs start from an LPD winner (paper §2.7.4)");
    }
    bootstrap = io::load_controller(o.from);
    if (bootstrap->model != config.model)  // the first thing wrong with a 2D file in a 3D run
      throw InputError(o.from + ": a " + bootstrap->model + " controller cannot start a " + config.model + " run");
    if (config.topology == control::Topology::kSIL && bootstrap->topology == control::Topology::kLPD)
      throw InputError("--topology SIL: " + o.from + " is an LPD walker; SIL networks come from pruning a FIL run "
                       "(walklab prune), and a SIL run starts from such a pruned walker");
  } else if (!o.from.empty()) {
    bootstrap = io::load_controller(o.from);
  }
  if (bootstrap && bootstrap->model != config.model)
    throw InputError(o.from + ": a " + bootstrap->model + " controller cannot start a " + config.model + " run");
  if (!o.mask.empty()) {
    // §2.7.5: RSIL evolves the links that survived most pruning runs, from the LPD winner. The
    // seed gets the mask's links (new ones at weight 0) and the RSIL topology, which
    // bootstrap_individual then keeps.
    if (config.topology != control::Topology::kRSIL || config.model != "2d")
      throw InputError("--mask: only for --topology RSIL runs of the 2D walker");
    analysis::apply_mask(analysis::read_mask_json(o.mask), o.mask, *bootstrap);
    bootstrap->topology = control::Topology::kRSIL;
  }
  // Said, as the desktop's panel says it: a start with links its run's topology does not have.
  if (bootstrap)
    if (const int dropped = control::links_dropped_by_bootstrap(*bootstrap, config.topology); dropped > 0)
      std::cerr << "walklab evolve: " << o.from << " has " << dropped << " link" << (dropped == 1 ? "" : "s")
                << " outside the " << control::to_string(config.topology) << " mask; the run starts with "
                << (dropped == 1 ? "it" : "them") << " switched off\n";
  // And the other way: links the start lacks come back at weight 0. The paper's FIL phase from
  // an LPD winner (§2.7.4) does that by design; from a pruned walker it undoes its pruning.
  if (bootstrap && bootstrap->topology != control::Topology::kLPD)
    if (const int added = control::links_added_by_bootstrap(*bootstrap, config.topology); added > 0)
      std::cerr << "walklab evolve: " << o.from << " lacks " << added << " link" << (added == 1 ? "" : "s")
                << " of the " << control::to_string(config.topology) << " mask; the run starts with "
                << (added == 1 ? "it" : "them") << " switched on at weight 0\n";
  evolution::RunState state = evolution::start_run(config, bootstrap ? &*bootstrap : nullptr,
                                                   o.bootstrap_sigma.value_or(config.mutation.sigma));
  // Ctrl-C from here on waits for the folder to be whole (its first checkpoint can take
  // seconds for a large population), then stops the run as in a generation.
  catch_interrupts();
  evolution::RunFolderLock writing;
  const auto folder = evolution::RunFolder::begin(o.out, state, &writing);
  return drive(state, folder, params, o.threads, o.quiet, runner3d.get());
}

int run_prune(const PruneOptions& o, const std::string& command_line) {
  std::error_code same_error;
  if (std::filesystem::equivalent(o.from, o.out, same_error))
    throw InputError("--out: " + o.out + " is the run pruned (--from); the pruning run goes into a new folder");
  evolution::RunState state = evolution::RunFolder::open(o.from).read();  // the FIL run's files stay as they are
  const biped2d::Params params = run_model(state.config);
  // The reference median, SIL topology and the new target: evolution::begin_pruning (§2.7.5).
  evolution::PruningStart start;
  start.after_generations = o.after_generations;
  start.max_generations = o.max_generations;
  start.command = command_line;
  if (const std::string why = evolution::pruning_refusal(state, start.reference_generations); !why.empty())
    throw InputError(o.from + ": " + why);
  evolution::begin_pruning(state, start);
  catch_interrupts();  // as evolve's: the new folder is made whole first
  evolution::RunFolderLock writing;
  const auto folder = evolution::RunFolder::begin(o.out, state, &writing);
  if (!o.quiet)
    std::fprintf(stderr, "pruning from generation %d; reference median elite fitness %.2f m\n", state.generation,
                 state.config.pruning.reference_median);
  return drive(state, folder, params, o.threads, o.quiet);
}

int run_tournament(const TournamentOptions& o, const std::string& command_line) {
  say_when_interrupted("walklab tournament: interrupted; no winner was written\n");
  const auto folder = evolution::RunFolder::open(o.run);
  // The winner may go beside the run's files (winner.json by default), never over one of them;
  // checked, as the default's folder, before the trials, not after them.
  const std::string winner_path = o.out.empty() ? (folder.dir() / "winner.json").string() : o.out;
  check_output_file(winner_path);
  if (!o.out.empty()) {
    std::error_code ec;
    const std::filesystem::path out(o.out);
    const std::string name = out.filename().string();
    if (std::filesystem::equivalent(out.parent_path().empty() ? "." : out.parent_path(), folder.dir(), ec) &&
        (name == "checkpoint.json" || name == "checkpoint.json.gz" || name == "log.csv" || name == "best.json" ||
         name == "start.json" || name == "mask.json"))
      throw InputError("--out: " + o.out + " is one of the run's own files; give another name (default " +
                       (folder.dir() / "winner.json").string() + ")");
  }
  const evolution::RunState state = folder.read();  // the run may still be going: its log is its own
  const biped2d::Params params = run_model(state.config);
  if (state.elites.empty()) throw InputError(o.run + ": the run has no elites yet");
  // A 3D run's elites walk the 3D walker. The tournament terrain is --roughness, else the last
  // schedule step a generation passed (TournamentSpec::roughness; paper §3.5.2 used r = 0.01
  // after a schedule to 0.02).
  const auto runner3d = run_runner_3d(state.config, o.threads);
  trial::BatchRunner* const runner = runner3d ? runner3d.get() : cluster_runner();

  // Each elite of the last 50 generations walks `candidate_trials` new terrains, the winner
  // `trials` more (§2.7.3): evolution::run_tournament.
  evolution::TournamentSpec spec;
  spec.candidate_trials = o.candidate_trials;
  spec.final_trials = o.trials;
  spec.roughness = o.roughness;
  if (o.roughness && state.config.model == "3d") check_roughness_3d(*o.roughness);
  spec.threads = o.threads;
  spec.pick = o.pick == "falls" ? evolution::TournamentPick::kFewestFalls : evolution::TournamentPick::kBestMean;
  ProgressBar bar("tournament", static_cast<int>(state.elites.size()) * o.candidate_trials, !o.quiet);
  std::optional<ProgressBar> final_bar;  // started with the winner's trials, for its ETA
  const auto result = evolution::run_tournament(state, params, spec, runner,
                                                [&](evolution::TournamentPhase phase, int done, int) {
    if (phase == evolution::TournamentPhase::kCandidates) {
      bar.update(done);
      return;
    }
    if (!final_bar) {
      bar.finish();
      final_bar.emplace("winner", o.trials, !o.quiet);
    }
    final_bar->update(done);
  });
  if (final_bar) final_bar->finish();
  const trial::EvaluationSummary& s = result->summary;
  const double winner_mean = result->winner_mean;
  control::Controller champion = result->champion;
  const int winner_falls = result->candidate_falls[static_cast<std::size_t>(result->winner)];
  champion.provenance.note = "tournament winner of " + o.run + " (" + command_line + "): " +
                             evolution::describe_win(*result, spec, champion.provenance.generation);
  // Every elite's showing, so that a user can see how close the field was.
  nlohmann::json standings = nlohmann::json::array();
  for (std::size_t e = 0; e < state.elites.size(); ++e)
    standings.push_back({{"generation", state.elites[e].generation},
                         {"mean_fitness", result->candidate_means[e]},
                         {"falls", result->candidate_falls[e]}});
  const std::string& out = winner_path;
  io::save_controller(out, champion);
  nlohmann::json j = {{"run", o.run},
                            {"winner", champion.provenance.generation},
                            {"winner_mean_fitness", winner_mean},
                            {"winner_candidate_falls", winner_falls},
                            {"pick", o.pick},
                            {"candidates", state.elites.size()},
                            {"trials", s.trials},
                            // The terrain and the rules the trials walked: the run's own.
                            {"roughness", result->roughness},
                            {"torque_budget", state.config.trial.torque_budget},
                            {"max_time_s", state.config.trial.max_time},
                            {"fall_percent", s.fall_percent},
                            {"cmt_all_mean", mean_or_null(s.cmt_all_trials > 0, s.cmt_all_mean)},
                            {"distance_mean", s.distance_mean},
                            {"connections", champion.connection_count()},
                            {"controller", out}};
  j.update(walked_metrics_json(s));
  j["standings"] = std::move(standings);
  if (o.json) {
    print_json(j);
  } else {
    std::cout << std::fixed << std::setprecision(3) << "winner: " << evolution::describe_win(*result, spec, champion.provenance.generation)
              << "; " << champion.connection_count() << " connections, saved to " << out << "\n"
              << "on " << count_of(s.trials, "new terrain") << " of roughness " << std::defaultfloat << result->roughness
              << std::fixed << " (the run's rules: "
              << trial::describe_rules(state.config.trial, state.config.topology) << ", trials of up to "
              << std::defaultfloat << state.config.trial.max_time << std::fixed << " s): " << s.fall_percent
              << " % fell, distance " << s.distance_mean << " m\n"
              << describe_walked_metrics(s) << "\n"
              << "(--json adds every elite's standing)\n";
  }
  return 0;
}

}  // namespace walklab::app

#pragma once
// The paper's evolution strategy (§2.7.3, SPEC §6): (μ, λ) selection of the top 20 %, elitism,
// discrete crossover and scaled Gaussian mutation, a new terrain for every evaluation.
//
// Every random draw derives from (run seed, generation, individual, purpose), so a run gives the
// same log and the same controllers on any number of threads, and a run resumed from its
// checkpoint continues exactly as if it had never stopped.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include <optional>

#include "biped2d/params.hpp"
#include "biped3d/params.hpp"
#include "control/controller.hpp"
#include "evolution/cmaes.hpp"
#include "evolution/operators.hpp"
#include "trial/batch.hpp"
#include "trial/trial2d.hpp"

namespace walklab::evolution {

/// Pruning (§2.7.5): every `interval` generations one random non-local link goes from every
/// individual but the elite, until the median of the last 10 elites falls below `stop_fraction`
/// of the reference median; then `after_generations` more without pruning.
///
/// WalkLab's decision: the phase also stops after `max_generations` of pruning, and the
/// `after_generations` follow as after the stop rule. The paper's phases lasted 353 to 854
/// generations (§3.1); WalkLab's elite is never pruned and crossover hands its links back, so on
/// WalkLab's walker the rule may never fire (sil-s11-g1701 held 68 links from generation 2500 to
/// 2900 with its elites at the reference). The cap is the paper's longest phase by default.
struct PruningSpec {
  bool enabled = false;
  int interval = 10;
  double stop_fraction = 0.9;
  int recent_elites = 10;
  int after_generations = 200;
  double reference_median = 0.0;  ///< median elite fitness of the last 50 generations before pruning
  int started_at = -1;            ///< the first pruning generation (-1: not recorded, older runs)
  int max_generations = 0;        ///< cap on the pruning phase (0: none, older runs)
};

/// The paper's longest pruning phase (§3.1: "between 353 and 854"): the default cap.
inline constexpr int kPaperLongestPruningPhase = 854;

/// Which optimiser breeds the next generation: the paper's evolution strategy (§2.7.3), or CMA-ES
/// (evolution/cmaes.hpp) as a second opinion on the same trials, terrains and statistics.
enum class Optimizer { kPaperEs, kCmaes };
std::string to_string(Optimizer o);
/// "es" or "cmaes"; throws std::invalid_argument otherwise.
Optimizer optimizer_from_string(const std::string& s);

struct RunConfig {
  std::string model = "2d";
  Optimizer optimizer = Optimizer::kPaperEs;
  control::Topology topology = control::Topology::kLPD;
  int population = 150;
  int generations = 500;         ///< stop after this generation count (total, across resumes)
  std::uint64_t seed = 1;
  double parent_fraction = 0.2;  ///< top 20 % are parents (§2.7.3)
  bool elitism = true;           ///< copy the best unchanged (2D: on; 3D: off; never with CMA-ES)
  double p_crossover = 0.25;     ///< crossover only
  double p_mutation = 0.25;      ///< mutation only; the rest (50 %) crossover then mutation
  MutationSpec mutation;         ///< with CMA-ES, mutation.sigma is its initial step size σ0
  CmaesSearch cmaes_search = CmaesSearch::kAll;  ///< what CMA-ES searches (evolve --search)
  double roughness = 1.0;
  /// A roughness schedule (paper §3.5.2, 3D: r from 0.002 to 0.02 over 800 generations): when
  /// roughness_generations > 0 the roughness rises linearly from `roughness` at step 0 to
  /// `roughness_end` at step roughness_generations, and stays there. The schedule takes one step
  /// a generation, so step = generation, unless roughness_max_falls holds it.
  double roughness_end = 1.0;
  int roughness_generations = 0;
  /// [%] An adaptive schedule [A, WalkLab's, not the paper's]: the schedule takes its step only
  /// after a generation in which at most this share of the trials fell, and holds the roughness
  /// otherwise, so that the terrain gets rougher only as fast as the population learns to walk
  /// it. 100 (the default) never holds: the paper's linear schedule.
  double roughness_max_falls = 100.0;
  trial::TrialConfig trial;
  /// Terrains each individual walks per generation; its fitness is their mean [A; the paper: 1,
  /// a new terrain every evaluation]. More terrains rank individuals by how they walk rather than
  /// by the terrain they drew (a walker's distance over 1000 terrains has an sd of 2.0 m for
  /// rsil.json and 9.5 m for the seed-4 LPD winner), at that many times the cost.
  int trials_per_individual = 1;
  PruningSpec pruning;
  int elites_kept = 50;          ///< elites remembered for the tournament (§2.7.3)
  std::string command;           ///< the command line, for provenance
  /// A 2D run's own walker model (`evolve --model-params`, e.g. SPEC §1.4's stiff knee stop),
  /// kept in the checkpoint so that a resume or tournament walks the model the run evolved on;
  /// absent: the bundled model.
  std::optional<biped2d::Params> model_params;
  /// The same for a 3D run (`evolve --model 3d --model-params`): the model its resume and its
  /// tournament walk; absent: the bundled biped3d.json.
  std::optional<biped3d::Params> model3d_params;
};

/// The terrain roughness at a step of the schedule: config.roughness, or the schedule's value.
/// Without roughness_max_falls the step is the generation.
inline double roughness_at(const RunConfig& config, int schedule_step) {
  if (config.roughness_generations <= 0) return config.roughness;
  const double f = std::min(1.0, static_cast<double>(schedule_step) / config.roughness_generations);
  return config.roughness + f * (config.roughness_end - config.roughness);
}

/// The paper's mutation size (§2.7.3): σ0 = 0.05 for LPD, 0.005 for the others.
inline double paper_sigma(control::Topology t) { return t == control::Topology::kLPD ? 0.05 : 0.005; }

/// WalkLab's default mutation size [A, measured]: 0.05 for every 2D topology, the paper's 0.005
/// in 3D. With mutations scaled by g_n (SPEC §6), the paper's 0.005 moves a FIL network's
/// weights by about 1 N m per generation against torques of about 100 N m: a FIL run from the
/// seed-1 LPD winner went from 7.4 m to 8.4 m best in 1000 generations with 0.005, and to 9.7 m
/// in 100 generations with 0.05 (0.02: 8.2 m after 58). In 3D (g_n = 1 rad of desired angle)
/// 0.05 breaks the bootstrap: a population from 3d-bootstrap.json fell in 93 % of its trials in
/// generation 1 and still 66 to 76 % in generations 40 to 42; with 0.005, 43 % in generation 1
/// and 22 % in generation 7.
inline double default_sigma(control::Topology t, const std::string& model) {
  return model == "3d" ? paper_sigma(t) : 0.05;
}

struct GenerationStats {
  int generation = 0;
  double best = 0.0, mean = 0.0, median = 0.0, sd = 0.0;
  double elite_fitness = 0.0;    ///< the best individual's fitness (it becomes the next elite)
  double fall_percent = 0.0;
  long long evaluations = 0;     ///< cumulative
  double wall_seconds = 0.0;     ///< cumulative, across resumes
  int connections = 0;           ///< the best individual's connection count
  double roughness = 0.0;        ///< the terrain roughness this generation walked
  bool pruning = false;          ///< links were pruned this generation
  bool pruning_stopped = false;  ///< the stop rule or the cap ended the pruning phase with this generation
};

struct Elite {
  int generation = 0;
  double fitness = 0.0;
  control::Controller controller;
};

/// A CMA-ES run's search: the controller that fixes the coordinates (its links and scales) and
/// the strategy's state.
struct CmaesRun {
  control::Controller reference;
  CmaesState state;
};

/// What ended a pruning phase (RunState::pruning_stopped_by).
enum class PruningStop { kNone, kRule, kCap, kByHand };

/// The state of a run between generations: what a checkpoint holds.
struct RunState {
  RunConfig config;
  int generation = 0;                       ///< the next generation to evaluate
  std::vector<control::Controller> population;
  std::deque<Elite> elites;                 ///< the last `elites_kept` elites
  std::vector<double> elite_history;        ///< every generation's elite fitness (pruning rule)
  long long evaluations = 0;
  double wall_seconds = 0.0;
  /// The roughness schedule's step the next generation walks (roughness_at): the generation,
  /// unless RunConfig::roughness_max_falls held the schedule.
  int roughness_step = 0;
  // Pruning phase bookkeeping.
  bool pruning_active = false;
  int pruning_stopped_at = -1;              ///< generation at which pruning stopped, or -1
  /// What stopped it: the stop rule (§2.7.5), WalkLab's cap (PruningSpec), or `evolve --resume
  /// --stop-pruning`; kNone while pruning, and for a checkpoint from before it was recorded.
  PruningStop pruning_stopped_by = PruningStop::kNone;
  std::optional<CmaesRun> cmaes;            ///< with Optimizer::kCmaes
};

/// The roughness the next generation walks.
inline double current_roughness(const RunState& state) { return roughness_at(state.config, state.roughness_step); }

/// Observer of a run (SCONE-style): called on the thread that runs the generations.
struct RunObserver {
  virtual ~RunObserver() = default;
  virtual void on_evaluated(int done, int total) {}
  virtual void on_generation(const GenerationStats& stats, const RunState& state) {}
};

/// The paper's generation-0 population: random LPD individuals (§2.7.3), or, with `bootstrap`,
/// individuals bootstrapped from it (§2.7.4) with the first kept unchanged. With CMA-ES the
/// search starts at `bootstrap` (its topology's links switched on at weight 0), or without one at
/// the first of the paper's random LPD individuals, with step size config.mutation.sigma; the
/// population is λ samples around it.
RunState start_run(const RunConfig& config, const control::Controller* bootstrap = nullptr,
                   double bootstrap_sigma = 0.005);

/// The fitness trials of the current population, individual by individual: individual i walks
/// config.trials_per_individual terrains, the k-th derive_seed(run seed, generation, i + k·2³²,
/// kTerrainStream), so k = 0 is the paper's one new terrain every time (§2.7.3).
trial::TrialBatch generation_batch(const RunState& state);

/// Evaluates the current population on `runner`, records statistics and elites, and breeds the
/// next one. Returns the generation's statistics. On cancel it returns false in `completed` and
/// leaves the state unchanged.
GenerationStats run_generation(RunState& state, const biped2d::Params& params, trial::BatchRunner& runner,
                               RunObserver* observer = nullptr, const std::atomic<bool>* cancel = nullptr,
                               bool* completed = nullptr);
/// The same on this process's threads (0 = all cores).
GenerationStats run_generation(RunState& state, const biped2d::Params& params, int threads,
                               RunObserver* observer = nullptr, const std::atomic<bool>* cancel = nullptr,
                               bool* completed = nullptr);

/// Turning a FIL run into a pruning run (§2.7.5): `walklab prune` and the desktop application.
struct PruningStart {
  int after_generations = 200;     ///< generations without pruning after the stop rule fires
  int max_generations = kPaperLongestPruningPhase;  ///< cap on the pruning phase (PruningSpec)
  int reference_generations = 50;  ///< the reference median's window (§2.7.5: the last 50)
  std::string command;             ///< the command line, for provenance ("" keeps the run's)
};

/// Why `state` cannot continue as a pruning run, as one line ("" if it can): a CMA-ES run, a 3D run, fewer
/// than `reference_generations` generations, a topology other than FIL or SIL (a SIL run, `evolve
/// --topology SIL`), or a pruning run already (pruned once, §2.7.5).
std::string pruning_refusal(const RunState& state, int reference_generations = 50);

/// Continues `state` as a pruning run (§2.7.5): the reference is the median elite fitness of the
/// last `reference_generations` generations; the topology becomes SIL (and the population's
/// names with it); pruning starts at the
/// next generation and the target becomes generation + max_generations + after_generations (the
/// stop rule or the cap then sets stop + 1 + after_generations). Throws
/// InputError(pruning_refusal(...)) if it cannot.
void begin_pruning(RunState& state, const PruningStart& start);

/// Ends a pruning run's pruning phase after the last generation run, as the stop rule would:
/// `after_generations` without pruning follow (`walklab evolve --resume DIR --stop-pruning`).
/// Throws InputError if `state` is not pruning.
void stop_pruning(RunState& state);

/// Purposes of the random streams.
enum RandomPurpose : std::uint64_t {
  kTerrainStream = 1, kBreedStream = 2, kPruneStream = 3, kInitStream = 4, kCmaesStream = 5
};

}  // namespace walklab::evolution

#include "evolution/strategy.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "core/random.hpp"

namespace walklab::evolution {

using control::Controller;

std::string to_string(Optimizer o) { return o == Optimizer::kCmaes ? "cmaes" : "es"; }

Optimizer optimizer_from_string(const std::string& s) {
  if (s == "es") return Optimizer::kPaperEs;
  if (s == "cmaes") return Optimizer::kCmaes;
  throw std::invalid_argument("expected es or cmaes, got \"" + s + "\"");
}

namespace {

// A CMA-ES generation: λ samples around the mean, sample k from its own random stream.
std::vector<Controller> cmaes_population(const CmaesRun& run, const RunConfig& config, int generation) {
  const GenomeCoding coding(run.reference, config.cmaes_search);
  const Eigen::MatrixXd square_root = cmaes_square_root(run.state);
  std::vector<Controller> population;
  population.reserve(static_cast<std::size_t>(config.population));
  for (int k = 0; k < config.population; ++k) {
    const auto seed = derive_seed(config.seed, static_cast<std::uint64_t>(generation), static_cast<std::uint64_t>(k), kCmaesStream);
    population.push_back(coding.decode(cmaes_sample(run.state, square_root, seed)));
  }
  return population;
}

RunState start_cmaes_run(const RunConfig& config, const Controller* bootstrap) {
  if (config.cmaes_search == CmaesSearch::kInitiation && config.model == "3d")
    throw InputError("--search initiation: the 3D walker has no gait initiation (paper §2.6)");
  RunState s;
  s.config = config;
  s.config.elitism = false;
  Rng rng(derive_seed(config.seed, 0, 0, kInitStream));
  Controller reference = bootstrap ? bootstrap_individual(*bootstrap, config.topology, 0.0, rng) : random_lpd_individual(rng);
  reference.name = control::to_string(config.topology);
  const GenomeCoding coding(reference, config.cmaes_search);
  s.cmaes = CmaesRun{reference, cmaes_start(coding.encode(reference), config.mutation.sigma)};
  s.population = cmaes_population(*s.cmaes, s.config, 0);
  return s;
}

}  // namespace

RunState start_run(const RunConfig& config, const Controller* bootstrap, double bootstrap_sigma) {
  if (config.optimizer == Optimizer::kCmaes) return start_cmaes_run(config, bootstrap);
  RunState s;
  s.config = config;
  s.population.reserve(static_cast<std::size_t>(config.population));
  for (int i = 0; i < config.population; ++i) {
    Rng rng(derive_seed(config.seed, 0, static_cast<std::uint64_t>(i), kInitStream));
    if (!bootstrap) {
      s.population.push_back(random_lpd_individual(rng));
    } else if (i == 0) {
      // The seed itself joins unchanged, with its topology's links switched on at weight 0.
      s.population.push_back(bootstrap_individual(*bootstrap, config.topology, 0.0, rng));
    } else {
      s.population.push_back(bootstrap_individual(*bootstrap, config.topology, bootstrap_sigma, rng));
    }
    s.population.back().name = control::to_string(config.topology);
  }
  s.pruning_active = config.pruning.enabled;
  return s;
}

namespace {

double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  double m = v[mid];
  if (v.size() % 2 == 0) m = 0.5 * (m + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid)));
  return m;
}

// 2. The paper's breeding (§2.7.3): the next population from the ranked current one, each child
// but the elite losing a link when `prune_now` (§2.7.5).
std::vector<Controller> breed(const RunState& s, const std::vector<int>& rank, int parents, const Controller& best,
                              bool prune_now);

}  // namespace

std::string pruning_refusal(const RunState& s, int reference_generations) {
  // CMA-ES keeps one mean and covariance, not a population whose masks can differ, so a
  // CMA-ES walker is pruned through a short run of the paper's strategy started from it.
  if (s.config.optimizer == Optimizer::kCmaes)
    return "pruning continues a run of the paper's evolution strategy, not a CMA-ES run: start one from its walker "
           "(walklab evolve --topology FIL --from RUN/best.json --generations 60 ...) and prune that";
  if (s.config.model == "3d") return "pruning continues a 2D FIL run; the 3D walker's SIL mask is fixed (paper §2.7.3)";
  if (static_cast<int>(s.elite_history.size()) < reference_generations)
    return "pruning needs at least " + std::to_string(reference_generations) + " generations of the run it continues";
  if (s.config.topology != control::Topology::kFIL && s.config.topology != control::Topology::kSIL)
    return "pruning continues a FIL run; this one is " + control::to_string(s.config.topology);
  // Pruned once (§2.7.5): the SIL keeps 90 % of its FIL run's fitness, and a second pruning's
  // reference would be the pruned walker's, not the FIL's. (A SIL run, `evolve --topology SIL`,
  // is not a pruning run.)
  if (s.config.pruning.enabled)
    return "this is a pruning run already (its pruning began at generation " + std::to_string(s.config.pruning.started_at) +
           "): a FIL run is pruned once (paper §2.7.5); prune the FIL run it continues again for another SIL";
  return {};
}

void stop_pruning(RunState& s) {
  if (!s.pruning_active) throw InputError("--stop-pruning: this run is not pruning");
  s.pruning_active = false;
  s.pruning_stopped_at = s.generation - 1;
  s.pruning_stopped_by = PruningStop::kByHand;
  s.config.generations = s.generation + s.config.pruning.after_generations;
}

void begin_pruning(RunState& s, const PruningStart& start) {
  if (const std::string why = pruning_refusal(s, start.reference_generations); !why.empty()) throw InputError(why);
  // The reference: median elite fitness over the run's last 50 generations (§2.7.5).
  const std::vector<double> last(s.elite_history.end() - start.reference_generations, s.elite_history.end());
  s.config.pruning.enabled = true;
  s.config.pruning.reference_median = median_of(last);
  s.config.pruning.after_generations = start.after_generations;
  s.config.pruning.started_at = s.generation;
  s.config.pruning.max_generations = start.max_generations;
  s.config.topology = control::Topology::kSIL;
  // Its walkers are of the run's topology and named for it, as start_run names them (a pruning
  // run's winner read "FIL winner" beside its SIL links).
  for (Controller& c : s.population) {
    c.topology = s.config.topology;
    c.name = control::to_string(s.config.topology);
  }
  s.config.generations = s.generation + start.max_generations + start.after_generations;
  if (!start.command.empty()) s.config.command = start.command;
  s.pruning_active = true;
  s.pruning_stopped_at = -1;
  s.pruning_stopped_by = PruningStop::kNone;
}

trial::TrialBatch generation_batch(const RunState& s) {
  trial::TrialBatch batch;
  batch.controllers = s.population;
  batch.config = s.config.trial;
  batch.roughness = current_roughness(s);
  const auto generation = static_cast<std::uint64_t>(s.generation);
  // Individual i's k-th terrain; k = 0 is the one every run before trials_per_individual drew.
  for (std::size_t i = 0; i < s.population.size(); ++i)
    for (int k = 0; k < s.config.trials_per_individual; ++k)
      batch.tasks.push_back({static_cast<int>(i), derive_seed(s.config.seed, generation, i + (static_cast<std::uint64_t>(k) << 32), kTerrainStream)});
  return batch;
}

GenerationStats run_generation(RunState& s, const biped2d::Params& params, int threads, RunObserver* observer,
                               const std::atomic<bool>* cancel, bool* completed) {
  trial::ThreadBatchRunner runner(threads);
  return run_generation(s, params, runner, observer, cancel, completed);
}

GenerationStats run_generation(RunState& s, const biped2d::Params& params, trial::BatchRunner& runner,
                               RunObserver* observer, const std::atomic<bool>* cancel, bool* completed) {
  const auto wall_start = std::chrono::steady_clock::now();
  const RunConfig& cfg = s.config;
  const int size = static_cast<int>(s.population.size());
  const int per_individual = cfg.trials_per_individual;
  if (completed) *completed = false;

  // 3. Fitness evaluation: a new terrain for every individual of every generation.
  const std::vector<trial::TrialResult> results = runner.run(params, generation_batch(s), [observer](int done, int total) {
    if (observer) observer->on_evaluated(done, total);
  }, cancel);
  if (cancel && cancel->load()) return {};

  // An individual's fitness: the mean over its terrains (one, as in the paper, by default).
  std::vector<double> fitness(static_cast<std::size_t>(size), 0.0);
  int falls = 0;
  for (int i = 0; i < size; ++i) {
    for (int k = 0; k < per_individual; ++k) {
      const trial::TrialResult& r = results[static_cast<std::size_t>(i * per_individual + k)];
      fitness[static_cast<std::size_t>(i)] += r.fitness / per_individual;
      falls += r.fell();
    }
  }

  // 1. Selection: rank by fitness (ties by index, for determinism); the top 20 % are parents.
  std::vector<int> rank(static_cast<std::size_t>(size));
  std::iota(rank.begin(), rank.end(), 0);
  std::stable_sort(rank.begin(), rank.end(), [&](int a, int b) {
    return fitness[static_cast<std::size_t>(a)] > fitness[static_cast<std::size_t>(b)];
  });
  const int parents = std::max(1, static_cast<int>(std::lround(cfg.parent_fraction * size)));

  GenerationStats stats;
  stats.generation = s.generation;
  const double sum = std::accumulate(fitness.begin(), fitness.end(), 0.0);
  stats.mean = sum / size;
  double var = 0.0;
  for (double f : fitness) var += (f - stats.mean) * (f - stats.mean);
  stats.sd = size > 1 ? std::sqrt(var / (size - 1)) : 0.0;
  stats.median = median_of(fitness);
  const Controller& best = s.population[static_cast<std::size_t>(rank[0])];
  stats.best = stats.elite_fitness = fitness[static_cast<std::size_t>(rank[0])];
  stats.fall_percent = 100.0 * falls / (size * per_individual);
  stats.connections = best.connection_count();
  stats.roughness = current_roughness(s);

  // Remember the elite, with where it came from.
  Elite elite{s.generation, stats.best, best};
  elite.controller.provenance.command = cfg.command;
  elite.controller.provenance.seed = cfg.seed;
  elite.controller.provenance.generation = s.generation;
  elite.controller.provenance.fitness = stats.best;
  // An individual is a copy of the run's start, provenance note and all: that note told the
  // start's story (a tournament it won, a conversion), so it is kept as the start's.
  const std::string& start_note = best.provenance.note;
  elite.controller.provenance.note =
      "the best individual of generation " + std::to_string(s.generation) +
      (start_note.empty() ? std::string() : "; the run's start: " + start_note);
  s.elites.push_back(elite);
  while (static_cast<int>(s.elites.size()) > cfg.elites_kept) s.elites.pop_front();
  s.elite_history.push_back(stats.best);

  // Pruning stop rule (§2.7.5): the median of the 10 most recent elites below 90 % of the
  // reference median stops pruning; 200 generations without pruning follow. So does the cap
  // (PruningSpec: WalkLab's decision).
  if (s.pruning_active && static_cast<int>(s.elite_history.size()) >= cfg.pruning.recent_elites) {
    std::vector<double> recent(s.elite_history.end() - cfg.pruning.recent_elites, s.elite_history.end());
    const bool rule_fired = median_of(recent) < cfg.pruning.stop_fraction * cfg.pruning.reference_median;
    const bool capped = cfg.pruning.max_generations > 0 && cfg.pruning.started_at >= 0 &&
                        s.generation + 1 - cfg.pruning.started_at >= cfg.pruning.max_generations;
    if (rule_fired || capped) {
      stats.pruning_stopped = true;
      s.pruning_active = false;
      s.pruning_stopped_at = s.generation;
      s.pruning_stopped_by = rule_fired ? PruningStop::kRule : PruningStop::kCap;  // the paper's rule first
      s.config.generations = s.generation + 1 + cfg.pruning.after_generations;
    }
  }

  if (cfg.optimizer == Optimizer::kCmaes) {
    // CMA-ES: the ranked samples update the search distribution, which samples the next generation.
    const GenomeCoding coding(s.cmaes->reference, cfg.cmaes_search);
    std::vector<Eigen::VectorXd> ranked;
    ranked.reserve(static_cast<std::size_t>(size));
    for (int i : rank) ranked.push_back(coding.encode(s.population[static_cast<std::size_t>(i)]));
    cmaes_update(s.cmaes->state, ranked, size);
    s.population = cmaes_population(*s.cmaes, cfg, s.generation + 1);
  } else {
    stats.pruning = s.pruning_active && s.generation % cfg.pruning.interval == 0;
    s.population = breed(s, rank, parents, best, stats.pruning);
  }
  s.evaluations += static_cast<long long>(size) * per_individual;
  s.wall_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  stats.evaluations = s.evaluations;
  stats.wall_seconds = s.wall_seconds;
  // The roughness schedule steps on, unless too many trials fell (RunConfig::roughness_max_falls).
  if (stats.fall_percent <= cfg.roughness_max_falls) ++s.roughness_step;
  ++s.generation;
  if (completed) *completed = true;
  if (observer) observer->on_generation(stats, s);
  return stats;
}

namespace {

std::vector<Controller> breed(const RunState& s, const std::vector<int>& rank, int parents, const Controller& best,
                              bool prune_now) {
  const RunConfig& cfg = s.config;
  const int size = static_cast<int>(s.population.size());
  const auto generation = static_cast<std::uint64_t>(s.generation);
  // 2. Crossover and mutation. The elite is copied unchanged (2D); every other child is crossover
  // (25 %), mutation (25 %), or crossover then mutation (50 %) of random parents.
  std::vector<Controller> next;
  next.reserve(static_cast<std::size_t>(size));
  if (cfg.elitism) {
    next.push_back(best);
    next.back().topology = cfg.topology;  // an unpruned walker of an old pruning run's checkpoint
  }
  for (int k = static_cast<int>(next.size()); k < size; ++k) {
    Rng rng(derive_seed(cfg.seed, generation, static_cast<std::uint64_t>(k), kBreedStream));
    auto parent = [&]() -> const Controller& {
      return s.population[static_cast<std::size_t>(rank[static_cast<std::size_t>(rng.below(static_cast<std::uint64_t>(parents)))])];
    };
    const double r = rng.uniform();
    Controller child;
    if (r < cfg.p_crossover) {
      const Controller& a = parent();
      child = crossover(a, parent(), rng);
    } else if (r < cfg.p_crossover + cfg.p_mutation) {
      child = parent();
      mutate(child, cfg.mutation, rng);
    } else {
      const Controller& a = parent();
      child = crossover(a, parent(), rng);
      mutate(child, cfg.mutation, rng);
    }
    if (prune_now) {
      Rng prune_rng(derive_seed(cfg.seed, generation, static_cast<std::uint64_t>(k), kPruneStream));
      prune_random_link(child, prune_rng);
    }
    // A child is of its run's topology whichever parent it copies: crossover takes the first
    // parent's label and masks from both, and a FIL-labelled child with a pruned parent's
    // mask bit would not load again (a pruning run's best.json and checkpoint were refused).
    child.topology = cfg.topology;
    next.push_back(std::move(child));
  }
  return next;
}

}  // namespace

}  // namespace walklab::evolution

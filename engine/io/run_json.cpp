#include "io/run_json.hpp"

#include "io/biped2d_json.hpp"
#include "io/biped3d_json.hpp"
#include "io/controller_json.hpp"

namespace walklab::io {

using evolution::RunConfig;
using evolution::RunState;

Json to_json(const trial::TrialConfig& t) {
  Json j = {{"torque_budget", t.torque_budget}, {"max_time", t.max_time}, {"min_hip_height", t.min_hip_height},
            {"max_body_lean", t.max_body_lean}, {"stance_lean", t.stance_lean}};
  if (t.limits_in_budget) j["limits_in_budget"] = true;  // older files have none: the paper's Ct
  if (t.budget_counts_work) j["budget_counts_work"] = true;
  if (t.budget_counts_only_positive_work) j["budget_counts_only_positive_work"] = true;
  if (t.budget_pools_motor_power) j["budget_pools_motor_power"] = true;  // older files: each joint's own
  // Not the paper's rule: a diagnostic (evaluate; travels to MPI workers with a batch) or a
  // run's choice (evolve --flight-tolerance). Older files have none: any flight is a fall.
  if (t.flight_tolerance > 0.0) j["flight_tolerance"] = t.flight_tolerance;
  // Not the paper's rule either (evolve --max-collision-angle); older files have none: off.
  if (t.max_collision_angle < trial::TrialConfig::kCollisionAngleOff) j["max_collision_angle"] = t.max_collision_angle;
  // A measurement, not a rule (evaluate --ledger): the MPI workers must measure too.
  if (t.measure_contact_work) j["measure_contact_work"] = true;
  return j;
}

trial::TrialConfig trial_config_from_json(const Field& t) {
  trial::TrialConfig c;
  c.torque_budget = t["torque_budget"].positive();
  c.max_time = t["max_time"].positive();
  c.min_hip_height = t["min_hip_height"].number(0.0, 1.0);
  c.max_body_lean = t["max_body_lean"].positive();
  c.stance_lean = t["stance_lean"].number(-1.0, 1.0);
  if (t.has("limits_in_budget")) c.limits_in_budget = t["limits_in_budget"].boolean();
  if (t.has("budget_counts_work")) c.budget_counts_work = t["budget_counts_work"].boolean();
  if (t.has("budget_counts_only_positive_work"))
    c.budget_counts_only_positive_work = t["budget_counts_only_positive_work"].boolean();
  if (t.has("budget_pools_motor_power")) c.budget_pools_motor_power = t["budget_pools_motor_power"].boolean();
  if (c.budget_pools_motor_power && !(c.budget_counts_work && c.budget_counts_only_positive_work))
    t["budget_pools_motor_power"].fail("only with budget_counts_work and budget_counts_only_positive_work");
  if (t.has("flight_tolerance")) c.flight_tolerance = t["flight_tolerance"].number(0.0, 10.0);
  if (t.has("max_collision_angle"))
    c.max_collision_angle = t["max_collision_angle"].number(0.0, trial::TrialConfig::kCollisionAngleOff);
  if (t.has("measure_contact_work")) c.measure_contact_work = t["measure_contact_work"].boolean();
  return c;
}

Json to_json(const RunConfig& c) {
  Json j = {{"model", c.model},
          {"topology", control::to_string(c.topology)},
          {"population", c.population},
          {"generations", c.generations},
          {"seed", c.seed},
          {"parent_fraction", c.parent_fraction},
          {"elitism", c.elitism},
          {"p_crossover", c.p_crossover},
          {"p_mutation", c.p_mutation},
          {"mutation", {{"sigma", c.mutation.sigma}, {"learning_rate_tau", c.mutation.learning_rate_tau},
                        {"t_init_sigma", c.mutation.t_init_sigma}}},
          {"roughness", c.roughness},
          {"trial", to_json(c.trial)},
          {"pruning", {{"enabled", c.pruning.enabled}, {"interval", c.pruning.interval},
                       {"stop_fraction", c.pruning.stop_fraction}, {"recent_elites", c.pruning.recent_elites},
                       {"after_generations", c.pruning.after_generations},
                       {"reference_median", c.pruning.reference_median}}},
          {"elites_kept", c.elites_kept},
          {"command", c.command}};
  // The optimiser and the roughness schedule (§3.5.2) only when they differ from the paper's, so
  // older checkpoints stay as they were.
  if (c.optimizer != evolution::Optimizer::kPaperEs) j["optimizer"] = evolution::to_string(c.optimizer);
  if (c.cmaes_search != evolution::CmaesSearch::kAll) j["cmaes_search"] = evolution::to_string(c.cmaes_search);
  if (c.trials_per_individual != 1) j["trials_per_individual"] = c.trials_per_individual;
  if (c.model_params) j["model_params"] = to_json(*c.model_params);
  if (c.model3d_params) j["model3d_params"] = to_json(*c.model3d_params);
  if (c.pruning.max_generations > 0) {
    j["pruning"]["max_generations"] = c.pruning.max_generations;
    j["pruning"]["started_at"] = c.pruning.started_at;
  }
  if (c.roughness_generations > 0) {
    j["roughness_end"] = c.roughness_end;
    j["roughness_generations"] = c.roughness_generations;
    if (c.roughness_max_falls < 100.0) j["roughness_max_falls"] = c.roughness_max_falls;
  }
  return j;
}

RunConfig run_config_from_json(const Field& f) {
  RunConfig c;
  c.model = f["model"].string();
  if (f.has("optimizer")) {
    try {
      c.optimizer = evolution::optimizer_from_string(f["optimizer"].string());
    } catch (const std::invalid_argument& e) {
      f["optimizer"].fail(e.what());
    }
  }
  // Optional: runs that search everything (and those from before the option) have none.
  if (f.has("cmaes_search")) {
    try {
      c.cmaes_search = evolution::cmaes_search_from_string(f["cmaes_search"].string());
    } catch (const std::invalid_argument& e) {
      f["cmaes_search"].fail(e.what());
    }
  }
  try {
    c.topology = control::topology_from_string(f["topology"].string());
  } catch (const std::invalid_argument& e) {
    f["topology"].fail(e.what());
  }
  c.population = static_cast<int>(f["population"].integer(2, 1000000));
  c.generations = static_cast<int>(f["generations"].integer(0, 100000000));
  if (!f["seed"].json().is_number_unsigned()) f["seed"].fail("expected a non-negative integer");
  c.seed = f["seed"].json().get<std::uint64_t>();
  c.parent_fraction = f["parent_fraction"].number(0.0, 1.0);
  c.elitism = f["elitism"].boolean();
  c.p_crossover = f["p_crossover"].number(0.0, 1.0);
  c.p_mutation = f["p_mutation"].number(0.0, 1.0);
  const Field m = f["mutation"];
  c.mutation = {m["sigma"].number(0.0, 100.0), m["learning_rate_tau"].number(0.0, 10.0), m["t_init_sigma"].number(0.0, 10.0)};
  c.roughness = f["roughness"].number(0.0, 10.0);
  // The schedule (§3.5.2) is optional: checkpoints from before it have none.
  if (f.has("roughness_generations")) {
    c.roughness_generations = static_cast<int>(f["roughness_generations"].integer(0, 100000000));
    c.roughness_end = f["roughness_end"].number(0.0, 10.0);
    if (f.has("roughness_max_falls")) c.roughness_max_falls = f["roughness_max_falls"].number(0.0, 100.0);
  }
  c.trial = trial_config_from_json(f["trial"]);
  if (f.has("trials_per_individual")) c.trials_per_individual = static_cast<int>(f["trials_per_individual"].integer(1, 1000));
  const Field p = f["pruning"];
  c.pruning.enabled = p["enabled"].boolean();
  c.pruning.interval = static_cast<int>(p["interval"].integer(1, 1000000));
  c.pruning.stop_fraction = p["stop_fraction"].number(0.0, 1.0);
  c.pruning.recent_elites = static_cast<int>(p["recent_elites"].integer(1, 100000));
  c.pruning.after_generations = static_cast<int>(p["after_generations"].integer(0, 100000000));
  c.pruning.reference_median = p["reference_median"].number();
  // The cap is optional: pruning runs from before it have none.
  if (p.has("max_generations")) {
    c.pruning.max_generations = static_cast<int>(p["max_generations"].integer(0, 100000000));
    c.pruning.started_at = static_cast<int>(p["started_at"].integer(-1, 100000000));
  }
  c.elites_kept = static_cast<int>(f["elites_kept"].integer(1, 100000));
  if (f.has("model_params")) c.model_params = biped2d_params_from_json(f["model_params"]);
  if (f.has("model3d_params")) {
    if (c.model != "3d") f["model3d_params"].fail("a 3D model in a 2D run");
    c.model3d_params = biped3d_params_from_json(f["model3d_params"]);
  }
  c.command = f["command"].string();
  return c;
}

namespace {

Json vector_json(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

Eigen::VectorXd vector_from_json(const Field& f, std::size_t size) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(f.array_size(size)));
  for (std::size_t i = 0; i < size; ++i) v[static_cast<Eigen::Index>(i)] = f[i].number();
  return v;
}

// CMA-ES's state: the covariance row by row, exactly (doubles round-trip).
Json cmaes_json(const evolution::CmaesRun& run) {
  const evolution::CmaesState& c = run.state;
  Json covariance = Json::array();
  for (Eigen::Index r = 0; r < c.covariance.rows(); ++r) covariance.push_back(vector_json(Eigen::VectorXd(c.covariance.row(r))));
  return {{"reference", to_json(run.reference)}, {"mean", vector_json(c.mean)},       {"sigma", c.sigma},
          {"covariance", covariance},            {"path_sigma", vector_json(c.path_sigma)},
          {"path_c", vector_json(c.path_c)},         {"updates", c.updates}};
}

evolution::CmaesRun cmaes_run_from_json(const Field& f, evolution::CmaesSearch search) {
  evolution::CmaesRun run{controller_from_json(f["reference"]), {}};
  const auto n = static_cast<std::size_t>(evolution::GenomeCoding(run.reference, search).dimension());
  evolution::CmaesState& c = run.state;
  c.mean = vector_from_json(f["mean"], n);
  c.sigma = f["sigma"].positive();
  const Field rows = f["covariance"];
  c.covariance.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  for (std::size_t r = 0; r < rows.array_size(n); ++r) c.covariance.row(static_cast<Eigen::Index>(r)) = vector_from_json(rows[r], n);
  c.path_sigma = vector_from_json(f["path_sigma"], n);
  c.path_c = vector_from_json(f["path_c"], n);
  c.updates = static_cast<int>(f["updates"].integer(0));
  return run;
}

}  // namespace

Json to_json(const RunState& s) {
  Json population = Json::array();
  for (const auto& c : s.population) population.push_back(to_json(c));
  Json elites = Json::array();
  for (const auto& e : s.elites)
    elites.push_back({{"generation", e.generation}, {"fitness", e.fitness}, {"controller", to_json(e.controller)}});
  Json j = {{"format", "walklab-checkpoint"},
          {"version", 1},
          {"config", to_json(s.config)},
          {"generation", s.generation},
          {"evaluations", s.evaluations},
          {"wall_seconds", s.wall_seconds},
          {"pruning_active", s.pruning_active},
          {"pruning_stopped_at", s.pruning_stopped_at},
          {"elite_history", s.elite_history},
          {"elites", elites},
          {"population", population}};
  if (s.cmaes) j["cmaes"] = cmaes_json(*s.cmaes);
  // Only once pruning has stopped (a checkpoint of any other run is as before it was recorded).
  if (s.pruning_stopped_by != evolution::PruningStop::kNone)
    j["pruning_stopped_by"] = s.pruning_stopped_by == evolution::PruningStop::kRule  ? "rule"
                              : s.pruning_stopped_by == evolution::PruningStop::kCap ? "cap"
                                                                                      : "hand";
  // Only where an adaptive schedule can hold it: otherwise the step is the generation.
  if (s.roughness_step != s.generation) j["roughness_step"] = s.roughness_step;
  return j;
}

RunState run_state_from_json(const Field& f) {
  if (f["format"].string() != "walklab-checkpoint") f["format"].fail("expected \"walklab-checkpoint\"");
  f["version"].integer(1, 1);
  RunState s;
  s.config = run_config_from_json(f["config"]);
  s.generation = static_cast<int>(f["generation"].integer(0));
  s.evaluations = f["evaluations"].integer(0);
  s.wall_seconds = f["wall_seconds"].number(0.0);
  s.roughness_step = f.has("roughness_step") ? static_cast<int>(f["roughness_step"].integer(0, s.generation)) : s.generation;
  s.pruning_active = f["pruning_active"].boolean();
  s.pruning_stopped_at = static_cast<int>(f["pruning_stopped_at"].integer(-1));
  if (f.has("pruning_stopped_by")) {
    const std::string by = f["pruning_stopped_by"].string();
    if (by == "rule") s.pruning_stopped_by = evolution::PruningStop::kRule;
    else if (by == "cap") s.pruning_stopped_by = evolution::PruningStop::kCap;
    else if (by == "hand") s.pruning_stopped_by = evolution::PruningStop::kByHand;
    else f["pruning_stopped_by"].fail("expected \"rule\", \"cap\" or \"hand\"");
  }
  const Field history = f["elite_history"];
  for (std::size_t i = 0; i < history.array_size(); ++i) s.elite_history.push_back(history[i].number());
  // A pruning run's checkpoint from before session 34 may hold pruned walkers labelled FIL.
  const bool pruning_run = s.config.pruning.enabled;
  const Field elites = f["elites"];
  for (std::size_t i = 0; i < elites.array_size(); ++i)
    s.elites.push_back({static_cast<int>(elites[i]["generation"].integer(0)), elites[i]["fitness"].number(),
                        controller_from_json(elites[i]["controller"], pruning_run)});
  const Field population = f["population"];
  const std::size_t n = population.array_size();
  if (n != static_cast<std::size_t>(s.config.population))
    population.fail("has " + std::to_string(n) + " individuals, config.population says " +
                    std::to_string(s.config.population));
  for (std::size_t i = 0; i < n; ++i) s.population.push_back(controller_from_json(population[i], pruning_run));
  if (s.config.optimizer == evolution::Optimizer::kCmaes) {
    if (!f.has("cmaes")) f.fail("a CMA-ES run's checkpoint needs its \"cmaes\" state");
    s.cmaes = cmaes_run_from_json(f["cmaes"], s.config.cmaes_search);
  }
  return s;
}

}  // namespace walklab::io

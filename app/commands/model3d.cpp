// The 3D walker in the headless commands: simulate, controller from-pd, bench, and the batch runner
// that evaluate, evolve and tournament use for 3D controllers and runs.
#include "app/commands/model3d.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>

#include "app/commands/common.hpp"
#include "app/mpi_runner.hpp"
#include "control/biped3d_inputs.hpp"
#include "core/error.hpp"
#include "io/biped3d_json.hpp"
#include "io/controller_json.hpp"
#include "trial/trial3d.hpp"

namespace walklab::app {

namespace inputs = control::biped3d_inputs;

biped3d::Params load_model3d_params(const std::string& path) {
  return io::load_biped3d_params(path.empty() ? asset_path("models/biped3d.json") : path);
}

std::string default_controller_3d() {
  return asset_path("controllers/3d-bootstrap.json");
}

namespace {

// Trajectory columns: time, the 15 coordinates and their rates by name, the heel and toe switches
// of each foot, and the stance leg (0 right, 1 left).
void write_header(std::ostream& out) {
  out << "time";
  for (auto name : biped3d::kCoordinateNames) out << ',' << name;
  for (auto name : biped3d::kCoordinateNames) out << ',' << name << "_rate";
  out << ",right_heel_contact,right_toe_contact,left_heel_contact,left_toe_contact,stance_leg\n";
}

void write_row(std::ostream& out, const trial::Trial3D& t) {
  const biped3d::Sensors& s = t.sensors();
  out << s.time;
  for (double v : s.q) out << ',' << v;
  for (double v : s.qd) out << ',' << v;
  for (int leg = 0; leg < 2; ++leg) out << ',' << s.heel_contact[leg] << ',' << s.toe_contact[leg];
  out << ',' << t.stance() << '\n';
}

}  // namespace

std::unique_ptr<trial::BatchRunner> make_batch_runner_3d(const biped3d::Params& params, int threads) {
  // With --mpi the 3D trials spread over the ranks like the 2D ones, the model travelling along.
  if (cluster_runner()) return mpi::make_runner_3d(threads, params);
  return std::make_unique<trial::OwningTrial3DBatchRunner>(params, threads);
}

std::unique_ptr<trial::BatchRunner> make_batch_runner_3d(const std::string& model_params,
                                                         int threads) {
  return make_batch_runner_3d(load_model3d_params(model_params), threads);
}

trial::TrialConfig trial_config_3d(const CommonTrialOptions& o) {
  trial::TrialConfig config = trial::default_trial_config_3d();
  if (o.budget) config.torque_budget = *o.budget;
  if (o.duration) config.max_time = *o.duration;
  if (o.max_lean) config.max_body_lean = *o.max_lean;  // torso pitch in 3D
  if (o.limits_in_ct) throw InputError("--limits-in-ct: the 2D walker only");
  if (o.work_budget) throw InputError("--work-budget: the 2D walker only");
  if (o.positive_work_only) throw InputError("--positive-work-only: the 2D walker only");
  if (o.pooled_power) throw InputError("--pooled-power: the 2D walker only");
  if (o.max_collision_angle) throw InputError("--max-collision-angle: the 2D walker only");
  config.flight_tolerance = o.flight_tolerance;
  return config;
}

namespace {
// The energy ledger of a 3D trial, the ground's work by foot corner (right_foot_heel_left ...).
nlohmann::json energy_json_3d(const trial::EnergyLedger& e,
                              const std::array<double, biped3d::kContactSpheres>& ground) {
  static constexpr std::array<const char*, biped3d::kFootCorners> corners = {"heel_right", "heel_left",
                                                                             "toe_right", "toe_left"};
  nlohmann::json points = nlohmann::json::object();
  for (int leg = 0; leg < 2; ++leg)
    for (int corner = 0; corner < biped3d::kFootCorners; ++corner)
      points[std::string(biped3d::kLegNames[leg]) + "_foot_" + corners[corner]] =
          ground[biped3d::World::contact_index(leg, corner)];
  nlohmann::json j = energy_json(e, std::move(points));
  j["passive_net_j"] = e.passive;
  j["integrator_loss_j"] = e.integrator;
  return j;
}
}  // namespace

int run_simulate_3d(const SimulateOptions& o, const control::Controller& controller) {
  const biped3d::Params params = load_model3d_params(o.model_params);
  const double roughness = roughness_3d(o);
  const terrain::Terrain3D terrain = trial::make_trial_terrain_3d(o.seed, roughness);
  trial::TrialConfig config = trial_config_3d(o);
  config.measure_contact_work = o.json;
  std::optional<trial::Trial3D> trial;
  if (o.initial_state.empty()) {
    trial.emplace(params, terrain, controller, config);
  } else {
    const io::Json json = io::read_json_file(o.initial_state);
    trial.emplace(params, terrain, controller, config,
                  io::biped3d_state_from_json(io::Field(json, o.initial_state)));
  }

  check_output_file(o.trajectory);
  if (!run_writing_trajectory(*trial, o.trajectory, o.trajectory_rate, params.time_step, write_header,
                              [](std::ostream& out, const trial::Trial3D& t) { write_row(out, t); }))
    return 130;

  const trial::TrialResult r = trial->result();
  if (o.json) {
    nlohmann::json j = to_json(r);
    j["model"] = "3d";
    j["energy"] = energy_json_3d(trial->energy_ledger(), trial->contact_work());
    j["controller"] = o.controller;
    j["seed"] = o.seed;
    j["roughness"] = roughness;
    j["torque_budget"] = config.torque_budget;
    if (config.flight_tolerance > 0.0) j["flight_tolerance_s"] = config.flight_tolerance;
    print_json(j);
  } else {
    std::cout << std::fixed << std::setprecision(3) << "3D walker walked " << r.distance << " m in "
              << r.time << " s, "
              << (r.fell() ? "fell (" + trial::to_string(r.fall_reason) + ")"
                           : trial::to_string(r.end))
              << "\n"
              << "torque cost " << r.torque_cost << " of " << config.torque_budget << " N m s, Cmt "
              << cmt_text(r) << ", " << count_of(r.heel_strikes, "step") << " of " << r.step_length << " m, speed "
              << r.speed << " m/s\n";
  }
  return 0;
}

int run_controller_from_pd_3d(const FromPdOptions& o, const std::string& command_line) {
  auto check = [](const std::vector<double>& v, const char* flag) {
    if (v.size() != inputs::kNetworkCount)
      throw InputError(
          std::string(flag) +
          ": expected 7 values for the 3D walker (networks upper_body, inter_leg, "
          "stance_knee, swing_knee, stance_ankle, swing_ankle, hip_adduction), found " +
          std::to_string(v.size()));
  };
  check(o.kp, "--kp");
  check(o.kd, "--kd");
  check(o.set_points, "--set-points");
  if (!o.init_set_points.empty() || o.t_init != 0.0)
    throw InputError(
        "--init-set-points, --t-init: the 3D walker starts mid-swing, without gait initiation "
        "(paper §2.6)");
  for (std::size_t n = 0; n < o.kp.size(); ++n)
    if (o.kp[n] < 0.0 || o.kd[n] < 0.0) throw InputError("--kp, --kd: gains must not be negative");
  // The paper's 3D controllers are SIL networks with desired-angle output (§2.4, §2.7.3).
  control::Controller c =
      inputs::make_controller(control::Topology::kSIL, control::OutputMode::kAngle);
  c.name = o.name.empty() ? "3d-from-pd" : o.name;
  for (int n = 0; n < inputs::kNetworkCount; ++n)
    inputs::set_pd(c, n, o.kp[n], o.kd[n], o.set_points[n]);
  // --link NETWORK.INPUT=WEIGHT: a weight on a normalised input, in radians of desired angle.
  for (const std::string& link : o.links) {
    const NamedWeight w = parse_named_weight(c, link, "--link");
    c.networks[w.network].walk[w.input] = c.networks[w.network].init[w.input] = w.value;
  }
  c.provenance.command = command_line;
  c.provenance.note =
      "PD gains, set points and links as given on the command line (walklab controller from-pd --model 3d)";
  io::save_controller(o.out, c);
  std::cerr << "wrote " << o.out << "\n";
  return 0;
}

nlohmann::json bench_3d(double seconds) {
  const biped3d::Params params = load_model3d_params("");
  const std::string path = default_controller_3d();
  control::Controller controller = std::filesystem::exists(path)
                                       ? io::load_controller(path)
                                       : inputs::make_controller(control::Topology::kSIL);
  const terrain::Terrain3D terrain = trial::make_trial_terrain_3d(1, kDefaultRoughness3d);
  // Only the stepping is timed: a new trial's set-up (ODE world, heightfield) is not in a step.
  long long steps = 0, contacts = 0;
  int trials = 0;
  double stepping = 0.0;
  while (stepping < std::max(seconds, 2.0)) {
    trial::Trial3D trial(params, terrain, controller, trial::default_trial_config_3d());
    const auto t0 = std::chrono::steady_clock::now();
    while (!trial.finished()) {
      trial.step();
      ++steps;
      contacts += trial.last_step().contacts;
    }
    stepping += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++trials;
  }
  return {{"steps_per_second_3d", steps / stepping},
          {"trial_controller_3d", controller.name},
          {"mean_contacts_3d", static_cast<double>(contacts) / static_cast<double>(steps)},
          {"mean_trial_simulated_seconds_3d", steps * params.time_step / trials}};
}

}  // namespace walklab::app

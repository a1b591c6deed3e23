// `walklab simulate`: one trial, optionally writing its trajectory as CSV.
#include <fstream>
#include <iomanip>
#include <iostream>

#include "app/commands/common.hpp"
#include "app/commands/model3d.hpp"
#include "core/error.hpp"
#include "io/biped2d_json.hpp"
#include "io/controller_json.hpp"

namespace walklab::app {
namespace {

// Trajectory columns: time, the nine coordinates and their rates by name, the four contact
// flags, and the stance leg (0 right, 1 left).
void write_header(std::ostream& out) {
  out << "time";
  for (auto name : biped2d::kCoordinateNames) out << ',' << name;
  for (auto name : biped2d::kCoordinateNames) out << ',' << name << "_rate";
  for (auto name : biped2d::kContactPointNames) out << ',' << name << "_contact";
  out << ",stance_leg\n";
}

void write_row(std::ostream& out, const trial::Trial2D& t) {
  const biped2d::State& s = t.state();
  out << s.time;
  for (int i = 0; i < biped2d::kCoordinates; ++i) out << ',' << s.q[i];
  for (int i = 0; i < biped2d::kCoordinates; ++i) out << ',' << s.qd[i];
  for (const auto& c : s.contacts) out << ',' << (c.touching ? 1 : 0);
  out << ',' << t.stance() << '\n';
}

nlohmann::json by_point(const trial::ContactWork& work) {
  nlohmann::json points = nlohmann::json::object();
  for (int point = 0; point < biped2d::kContactPoints; ++point)
    points[std::string(biped2d::kContactPointNames[point])] = work[point];
  return points;
}

// The 2D ledger's ground work by heel and toe point, and its tangential part (the
// stick spring-damper and friction of SPEC §1.6: how much of a strike's loss is the foot's
// forward speed arrested rather than its fall).
nlohmann::json energy_json_2d(const trial::EnergyLedger& e, const trial::TrialResult& r) {
  nlohmann::json j = energy_json(e, by_point(r.contact_work));
  j["ground_tangential_by_point_j"] = by_point(r.contact_work_tangential);
  return j;
}


}  // namespace

int run_simulate(const SimulateOptions& o) {
  const control::Controller controller = io::load_controller(o.controller);
  if (controller.model == "3d") return run_simulate_3d(o, controller);  // model3d.cpp
  const biped2d::Params params = load_model_params(o.model_params);
  terrain::RoughTerrainSpec spec;
  spec.roughness = o.roughness;
  const terrain::Terrain2D terrain = terrain::make_rough_terrain(o.seed, spec);
  trial::TrialConfig config = trial_config(o, controller);
  config.measure_contact_work = true;  // the ledger and the transitions' strike loss; the motion is the same
  std::optional<trial::Trial2D> trial;
  if (o.initial_state.empty()) trial.emplace(params, terrain, controller, config);
  else trial.emplace(params, terrain, controller, config, io::load_biped2d_state(o.initial_state));

  const biped2d::State start = trial->state();
  analysis::TransitionRecorder transitions;
  check_output_file(o.trajectory);
  if (!run_writing_trajectory(
          *trial, o.trajectory, o.trajectory_rate, params.time_step, write_header,
          [](std::ostream& out, const trial::Trial2D& t) { write_row(out, t); },
          [&transitions](const trial::Trial2D& t) { transitions.observe(t); }))
    return 130;
  const analysis::TransitionSummary steps =
      analysis::summarise(transitions.transitions(), params, transitions.flights());

  const trial::TrialResult r = trial->result();
  if (o.json) {
    nlohmann::json j = to_json(r);
    j["model"] = "2d";
    j["controller"] = o.controller;
    j["seed"] = o.seed;
    j["roughness"] = o.roughness;
    j["torque_budget"] = config.torque_budget;
    if (config.limits_in_budget) j["limits_in_ct"] = true;
    if (config.budget_counts_work) {
      // torque_cost is the budget spent, as everywhere (evaluate's torque_cost_mean): joules
      // here. Said as such, with the motors' torque cost beside it.
      j["work_budget"] = true;
      j["budget_spent_j"] = r.torque_cost;
      j["motors_torque_cost"] = motors_torque_cost(r);
    }
    if (config.budget_counts_only_positive_work) j["positive_work_only"] = true;
    if (config.budget_pools_motor_power) j["pooled_power"] = true;
    if (config.flight_tolerance > 0.0) j["flight_tolerance_s"] = config.flight_tolerance;
    if (config.max_collision_angle < trial::TrialConfig::kCollisionAngleOff)
      j["max_collision_angle_rad"] = config.max_collision_angle;
    j["energy"] = energy_json_2d(trial::energy_ledger(params, start, trial->state(), r.motors, r.contact_work), r);
    j["transitions"] = transitions_json(steps);
    j["work_destination_j"] = work_destination_json(trial::where_work_went(r));
    print_json(j);
  } else {
    std::cout << std::fixed << std::setprecision(3) << "walked " << r.distance << " m in " << r.time << " s, "
              << (r.fell() ? "fell (" + trial::to_string(r.fall_reason) + ")" : trial::to_string(r.end)) << "\n";
    if (config.budget_counts_work)
      std::cout << trial::budget_kind(true, config.budget_counts_only_positive_work, config.budget_pools_motor_power)
                << " spent " << r.torque_cost << " of " << config.torque_budget << " J (torque cost "
                << motors_torque_cost(r) << " N m s)";
    else
      std::cout << "torque cost " << r.torque_cost << " of " << config.torque_budget << " N m s";
    std::cout << ", Cmt " << cmt_text(r) << ", " << count_of(r.heel_strikes, "step") << " of " << r.step_length
              << " m, speed " << r.speed << " m/s\n";
    print_transitions(steps);
    std::cout << "W+ " << r.positive_work << " J went: " << describe_work_destination(trial::where_work_went(r), " J")
              << "\n";
  }
  return 0;
}

}  // namespace walklab::app

#include "trial/trial3d.hpp"

#include <cmath>
#include <limits>

#include "core/parallel.hpp"

namespace walklab::trial {

using namespace walklab::biped3d;
namespace inputs = walklab::control::biped3d_inputs;

Trial3D::Trial3D(const Params& params, const terrain::Terrain3D& terrain,
                 const control::Controller& controller, const TrialConfig& config)
    : Trial3D(params, terrain, controller, config,
              place_on_ground(params, terrain, params.initial_state)) {}

Trial3D::Trial3D(const Params& params, const terrain::Terrain3D& terrain,
                 const control::Controller& controller, const TrialConfig& config,
                 const State& initial)
    : params_(params),
      terrain_(terrain),
      controller_(controller),
      config_(config),
      world_(std::make_unique<World>(params, terrain, initial)) {
  stance_.update(world_->sensors());
  start_x_ = world_->sensors().q[kHipX];
  world_->set_measure_energy(config.measure_contact_work);
  start_energy_ = world_->mechanical_energy();
  result_.motors.roles = kMotorRoles;
}

void Trial3D::step() {
  if (finished()) return;
  // Sensors → stance/swing → networks → motors (paper §2.4). No gait initiation in 3D (paper
  // §2.6): the walking weights act from the start, whatever t_init the genome carries.
  const Sensors& sensors = world_->sensors();
  const int stance = stance_.update(sensors);
  std::array<control::NetworkOutput, control::kMaxNetworks> out;
  controller_.evaluate(inputs::read_inputs(sensors, stance),
                       std::numeric_limits<double>::infinity(), out);
  const MotorCommand command = inputs::actuate(out, stance);

  const Sensors before = sensors;
  if (world_->step(command, &info_) == StepStatus::kDiverged) {
    result_.end = TrialEnd::kFell;
    result_.fall_reason = FallReason::kDiverged;
    return;
  }
  ++result_.integration_steps;
  account(before);

  end_after_step(check_fall(), world_->time(), params_.time_step, config_, result_);
}

void Trial3D::run() {
  while (!finished()) step();
}

void Trial3D::account(const Sensors& before) {
  const double h = params_.time_step;
  const Sensors& s = world_->sensors();
  const MotorCommand& m = info_.motor;
  const MotorCommand& limit = info_.limits;
  // Each motor's torque and its limit's against the joint's rate after the step (the power the
  // semi-implicit step integrates), in Ct and W⁺ and by role (stance and swing as the controller
  // saw them this step).
  MotorCosts& costs = result_.motors;
  double motors_power = 0.0;
  auto account_motor = [&](int role, double torque, double limit_torque, double rate) {
    motors_power += torque * rate;
    add_motor_work(torque, rate, h, result_.torque_cost, result_.positive_work);
    add_motor_work(torque, rate, h, costs.torque_cost[role], costs.positive_work[role]);
    costs.net_work[role] += torque * rate * h;
    costs.limit_torque_cost[role] += std::abs(limit_torque) * h;
    costs.limit_work[role] += limit_torque * rate * h;
  };
  const int stance = stance_.stance();
  for (int leg = 0; leg < 2; ++leg) {
    const int swing = leg == stance ? 0 : 1;
    account_motor(kStanceHip + swing, m.hip[leg], limit.hip[leg], s.hip_rate(leg));
    account_motor(kStanceKnee + swing, m.knee[leg], limit.knee[leg], s.knee_rate(leg));
    account_motor(kStanceAnkle + swing, m.ankle[leg], limit.ankle[leg], s.ankle_rate(leg));
    passive_work_ += info_.ankle_roll_torque[leg] * s.ankle_roll_rate(leg) * h;
  }
  account_motor(kHipAdductionMotor, m.hip_adduction, limit.hip_adduction, s.qd[kHipAdduction]);
  if (motors_power > 0.0) result_.pooled_positive_work += motors_power * h;
  passive_work_ += info_.adduction_coupling * world_->adduction_difference_rate() * h;
  if (config_.measure_contact_work) {
    for (int i = 0; i < kContactSpheres; ++i) contact_work_[i] += world_->contacts()[i].power * h;
    integrator_loss_ += info_.integrator_loss;
  }

  // Touchdown of a foot that was in the air: a step. Its length: the ankles' distance along the
  // heading.
  const bool both_down = s.foot_touching(kRight) && s.foot_touching(kLeft);
  const double yaw = s.q[kTorsoYaw];
  for (int leg = 0; leg < 2; ++leg) {
    if (!before.foot_touching(leg) && s.foot_touching(leg)) {
      const Vec3 d = s.ankle[leg] - s.ankle[1 - leg];
      gait_.touchdown(s.time, std::abs(std::cos(yaw) * d.x() + std::sin(yaw) * d.y()), result_);
    }
  }
  const bool both_off = !s.foot_touching(kRight) && !s.foot_touching(kLeft);
  gait_.advance(h, both_down, both_off, s.knee_angle(stance_.stance()));
  for (int leg = 0; leg < 2; ++leg)
    result_.max_knee_hyperextension = std::max(result_.max_knee_hyperextension, s.knee_angle(leg));
}

FallReason Trial3D::check_fall() const {
  const Sensors& s = world_->sensors();
  // A flight phase is a fall (paper §2.4), unless a diagnostic tolerance allows it.
  if (gait_.in_fatal_flight(config_.flight_tolerance, params_.time_step)) return FallReason::kFlight;
  const Vec3 hip(s.q[kHipX], s.q[kHipY], s.q[kHipZ]);
  // Beyond the grid there is no ground [A].
  if (!terrain_.contains(hip.x(), hip.y())) return FallReason::kOffTerrain;
  if (hip.z() - terrain_.height(hip.x(), hip.y()) < config_.min_hip_height * params_.leg_length())
    return FallReason::kHipTooLow;
  // Any point but the heel and toe spheres below the terrain (SPEC §5): knees, ankles, hips and
  // the top of the torso.
  auto below = [this](const Vec3& p) { return p.z() < terrain_.height(p.x(), p.y()); };
  for (int leg = 0; leg < 2; ++leg)
    if (below(s.knee[leg]) || below(s.ankle[leg]) || below(s.hip[leg]))
      return FallReason::kBodyTouchesGround;
  if (below(s.torso_top)) return FallReason::kBodyTouchesGround;
  if (std::abs(s.q[kTorsoPitch]) > config_.max_body_lean) return FallReason::kBodyLean;
  if (std::abs(s.q[kTorsoRoll]) > kMaxTorsoTilt3d || std::abs(s.q[kTorsoPitch]) > kMaxTorsoTilt3d)
    return FallReason::kBodyTilt;
  return FallReason::kNone;
}

TrialResult Trial3D::result() const {
  const Sensors& s = world_->sensors();
  TrialResult r = result_;
  gait_.finish(r, s.time, s.q[kHipX] - start_x_, params_.total_mass(), params_.gravity);
  return r;
}

EnergyLedger Trial3D::energy_ledger() const {
  EnergyLedger e;
  e.start = start_energy_;
  e.end = world_->mechanical_energy();
  for (int role = 0; role < result_.motors.roles; ++role) {
    e.motors += result_.motors.net_work[role];
    e.limits += result_.motors.limit_work[role];
  }
  e.passive = passive_work_;
  e.integrator = integrator_loss_;
  for (double w : contact_work_) e.ground += w;
  return e;
}

biped3d::Scene3D snapshot(const Trial3D& trial, double terrain_half_width) {
  biped3d::Scene3D scene = biped3d::snapshot(trial.world(), trial.stance(), terrain_half_width);
  const TrialResult r = trial.result();
  scene.distance = r.distance;
  scene.torque_cost = r.torque_cost;
  scene.torque_budget = trial.config().torque_budget;
  scene.fell = r.fell();
  scene.status = status_words(r);
  scene.controller_name = trial.controller().name;
  return scene;
}

terrain::Terrain3D make_trial_terrain_3d(std::uint64_t terrain_seed, double roughness) {
  terrain::RoughTerrain3DSpec spec;
  spec.scale = roughness;
  return terrain::make_rough_terrain_3d(terrain_seed, spec);
}

TrialResult run_trial_3d(const Params& params, const control::Controller& controller,
                         const TrialConfig& config, std::uint64_t terrain_seed, double roughness) {
  const terrain::Terrain3D terrain = make_trial_terrain_3d(terrain_seed, roughness);
  Trial3D trial(params, terrain, controller, config);
  trial.run();
  return trial.result();
}

std::vector<TrialResult> Trial3DBatchRunner::run(const biped2d::Params&, const TrialBatch& batch,
                                                 const BatchProgress& progress,
                                                 const std::atomic<bool>* cancel) {
  const int count = static_cast<int>(batch.tasks.size());
  std::vector<TrialResult> results(batch.tasks.size());
  std::atomic<int> done{0};
  parallel_for(
      count, threads_,
      [&](int k) {
        const TrialTask& task = batch.tasks[static_cast<std::size_t>(k)];
        results[static_cast<std::size_t>(k)] =
            run_trial_3d(params_, batch.controllers[static_cast<std::size_t>(task.controller)],
                         batch.config, task.terrain_seed, batch.roughness);
        const int n = done.fetch_add(1) + 1;
        if (progress) progress(n, count);
      },
      cancel);
  return results;
}

}  // namespace walklab::trial

#include "trial/trial2d.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "biped2d/dynamics.hpp"
#include "biped2d/joints.hpp"
#include "biped2d/kinematics.hpp"
#include "core/command_text.hpp"

namespace walklab::trial {

using namespace walklab::biped2d;
namespace inputs = walklab::control::biped2d_inputs;

namespace {
bool collision_angle_on(const TrialConfig& c) { return c.max_collision_angle < TrialConfig::kCollisionAngleOff; }
// A work budget's charge for a torque at a joint rate, per second: |τ φ̇|, or only its positive part.
double budget_power(const TrialConfig& c, double torque, double rate) {
  return c.budget_counts_only_positive_work ? std::max(0.0, torque * rate) : std::abs(torque * rate);
}
}  // namespace

const char* budget_kind(bool counts_work, bool only_positive_work, bool pooled) {
  return !counts_work           ? "torque budget"
         : !only_positive_work  ? "work budget"
         : pooled               ? "pooled positive-work budget"
                                : "positive-work budget";
}

std::string describe_rules(const TrialConfig& c, control::Topology topology) {
  char text[200];
  const char* kind = budget_kind(c.budget_counts_work, c.budget_counts_only_positive_work, c.budget_pools_motor_power);
  // A search for the largest push walks without a budget: "no torque budget", not "inf N m s".
  if (std::isfinite(c.torque_budget))
    std::snprintf(text, sizeof text, "%s %.0f %s", kind, c.torque_budget, c.budget_counts_work ? "J" : "N m s");
  else
    std::snprintf(text, sizeof text, "no %s", kind);
  std::string s = text;
  if (c.limits_in_budget) s += ", joint limits in it";
  if (c.flight_tolerance > 0.0) {
    std::snprintf(text, sizeof text, ", flights up to %.2f s tolerated", c.flight_tolerance);
    s += text;
  }
  if (collision_angle_on(c)) {
    std::snprintf(text, sizeof text, ", a strike steeper than %.0f° is a fall", c.max_collision_angle * 180.0 / std::numbers::pi);
    s += text;
  }
  return rules_options(c, topology).empty() ? s + " (the paper's)" : s;
}

std::string rules_options(const TrialConfig& c, control::Topology topology) {
  // Numbers as they read back exactly: the command makes the same run again.
  std::string s;
  if (c.budget_counts_work || c.torque_budget != paper_torque_budget(topology)) {
    if (c.budget_counts_work) s += " --work-budget";
    if (c.budget_counts_work && c.budget_counts_only_positive_work) s += " --positive-work-only";
    if (c.budget_counts_work && c.budget_counts_only_positive_work && c.budget_pools_motor_power)
      s += " --pooled-power";
    s += " --budget " + round_trip_text(c.torque_budget);
  }
  if (c.limits_in_budget) s += " --limits-in-ct";
  if (c.flight_tolerance > 0.0) s += " --flight-tolerance " + round_trip_text(c.flight_tolerance);
  if (collision_angle_on(c)) s += " --max-collision-angle " + round_trip_text(c.max_collision_angle);
  return s;
}

std::string to_string(FallReason r) {
  switch (r) {
    case FallReason::kNone: return "none";
    case FallReason::kDiverged: return "diverged";
    case FallReason::kFlight: return "flight";
    case FallReason::kHipTooLow: return "hip_too_low";
    case FallReason::kBodyTouchesGround: return "body_touches_ground";
    case FallReason::kBodyLean: return "body_lean";
    case FallReason::kBodyTilt: return "body_tilt";
    case FallReason::kOffTerrain: return "off_terrain";
    case FallReason::kCollisionAngle: return "collision_angle";
  }
  return "?";
}

std::string to_string(TrialEnd e) {
  switch (e) {
    case TrialEnd::kRunning: return "running";
    case TrialEnd::kFell: return "fell";
    case TrialEnd::kBudgetSpent: return "budget_spent";
    case TrialEnd::kTimeLimit: return "time_limit";
  }
  return "?";
}

std::string describe(FallReason r) {
  switch (r) {
    case FallReason::kNone: return "no fall";
    case FallReason::kDiverged: return "the simulation diverged";
    case FallReason::kFlight: return "both feet left the ground";
    case FallReason::kHipTooLow: return "the hip sank too low";
    case FallReason::kBodyTouchesGround: return "the body touched the ground";
    case FallReason::kBodyLean: return "the upper body leaned too far";
    case FallReason::kBodyTilt: return "the torso tilted too far";
    case FallReason::kOffTerrain: return "the walker left the terrain";
    case FallReason::kCollisionAngle: return "a strike steeper than the rule allows";
  }
  return "?";
}

std::string status_words(const TrialResult& r) {
  switch (r.end) {
    case TrialEnd::kRunning: return "walking";
    case TrialEnd::kFell: return "fell: " + describe(r.fall_reason);
    case TrialEnd::kBudgetSpent: return "budget spent";
    case TrialEnd::kTimeLimit: return "time cap";
  }
  return "";
}

std::string describe(TrialEnd e, bool budget_counts_work, bool only_positive_work, bool pooled) {
  switch (e) {
    case TrialEnd::kRunning: return "running";
    case TrialEnd::kFell: return "fell";
    case TrialEnd::kBudgetSpent: return std::string("spent its ") + budget_kind(budget_counts_work, only_positive_work, pooled);
    case TrialEnd::kTimeLimit: return "reached the time cap";
  }
  return "?";
}

Trial2D::Trial2D(const Params& params, const terrain::Terrain2D& terrain,
                 const control::Controller& controller, const TrialConfig& config)
    : Trial2D(params, terrain, controller, config, standing_state(params, terrain, config.stance_lean)) {
  exempt_strikes_ = 1;  // from the standing stance, the first strike is gait initiation's
}

Trial2D::Trial2D(const Params& params, const terrain::Terrain2D& terrain,
                 const control::Controller& controller, const TrialConfig& config, State initial,
                 StartContacts contacts)
    : params_(params), terrain_(terrain), controller_(controller), config_(config), state_(initial) {
  if (contacts == StartContacts::kSettled) settle_contacts(params_, terrain_, state_);
  stance_.update(params_, state_);
  start_x_ = state_.q[kHipX];
  info_.kinematics = compute_kinematics(params_, state_.q);
  info_.with_contact_forces = config_.measure_contact_work;
}

void Trial2D::step(const Vec9* external) {
  if (finished()) return;
  // Sensors → stance/swing → networks → motors (paper §2.4).
  const int stance = stance_.update(params_, state_);
  std::array<control::NetworkOutput, control::kMaxNetworks> out;
  controller_.evaluate(inputs::read_inputs(state_, stance), state_.time, out);
  const MotorCommand command = inputs::actuate(out, stance);

  const State before = state_;
  if (biped2d::step(params_, terrain_, command, state_, external, &info_) == StepStatus::kDiverged) {
    result_.end = TrialEnd::kFell;
    result_.fall_reason = FallReason::kDiverged;
    return;
  }
  ++result_.integration_steps;
  account(before);

  end_after_step(check_fall(), state_.time, params_.time_step, config_, result_);
}

EnergyLedger energy_ledger(const biped2d::Params& params, const biped2d::State& start,
                           const biped2d::State& end, const MotorCosts& motors, const ContactWork& ground) {
  const auto energy = [&params](const biped2d::State& s) {
    return biped2d::kinetic_energy(params, s.q, s.qd) + biped2d::potential_energy(params, s.q);
  };
  EnergyLedger e;
  e.start = energy(start);
  e.end = energy(end);
  for (int role = 0; role < kMotorRoles; ++role) {
    e.motors += motors.net_work[role];
    e.limits += motors.limit_work[role];
  }
  for (double w : ground) e.ground += w;
  return e;
}

WorkDestination where_work_went(const TrialResult& r) {
  WorkDestination w;
  for (int role = 0; role < kMotorRoles; ++role) {
    w.positive += r.motors.positive_work[role];
    w.motors_braking += r.motors.positive_work[role] - r.motors.net_work[role];
    w.limits -= r.motors.limit_work[role];
  }
  for (int point = 0; point < biped2d::kContactPoints; ++point) {
    const bool heel = point == biped2d::kRightHeel || point == biped2d::kLeftHeel;
    (heel ? w.ground_heels : w.ground_toes) -= r.contact_work[point];
    w.ground_tangential -= r.contact_work_tangential[point];
  }
  return w;
}

void Trial2D::run() {
  while (!finished()) step();
}

void Trial2D::account(const State& before) {
  const double h = params_.time_step;
  const int stance = stance_.stance();
  double motors_power = 0.0;  // Σ τ φ̇: the pooled W⁺'s integrand, and a pooled budget's
  const bool pooled = config_.budget_counts_work && config_.budget_counts_only_positive_work &&
                      config_.budget_pools_motor_power;
  for (int leg = 0; leg < 2; ++leg)
    for (int joint = 0; joint < 3; ++joint) {
      const double torque = info_.applied.at(joint, leg), rate = joint_rate(info_.displacement_rates, joint, leg);
      motors_power += torque * rate;
      if (config_.budget_counts_work) {
        double torque_time = 0.0;  // reported per role below; the budget spends work instead
        add_motor_work(torque, rate, h, torque_time, result_.positive_work);
        if (!pooled) result_.torque_cost += budget_power(config_, torque, rate) * h;  // else after the loop
      } else {
        add_motor_work(torque, rate, h, result_.torque_cost, result_.positive_work);
      }
      // Joints are hip, knee, ankle (0, 1, 2); roles alternate stance, swing.
      const int role = 2 * joint + (leg == stance ? 0 : 1);
      add_motor_work(torque, rate, h, result_.motors.torque_cost[role], result_.motors.positive_work[role]);
      result_.motors.net_work[role] += torque * rate * h;
      result_.motors.limit_work[role] += info_.limits.at(joint, leg) * rate * h;
      const double limit_cost = std::abs(info_.limits.at(joint, leg)) * h;
      result_.motors.limit_torque_cost[role] += limit_cost;
      // The limits stay out of the pool: their stops almost only absorb energy, and a pool would
      // let that pay for the motors' drive, a walker buying budget by slamming into them.
      if (config_.limits_in_budget)
        result_.torque_cost +=
            config_.budget_counts_work ? budget_power(config_, info_.limits.at(joint, leg), rate) * h : limit_cost;
    }
  if (motors_power > 0.0) {
    result_.pooled_positive_work += motors_power * h;
    if (pooled) result_.torque_cost += motors_power * h;
  }

  // The ground's work over the step: force times the point's displacement, h v with v the rates
  // that moved it (the new ones under semi-implicit Euler) through the step's Jacobian.
  for (int point = 0; point < biped2d::kContactPoints && config_.measure_contact_work; ++point) {
    const Vec2 force = info_.contact_forces[point];
    const Vec2 velocity = info_.kinematics.contact_point_velocity(point, info_.displacement_rates);
    result_.contact_work[point] += force.dot(velocity) * h;
    const Vec2 tangent = info_.contact_tangents[point];
    result_.contact_work_tangential[point] += force.dot(tangent) * velocity.dot(tangent) * h;
  }

  // Touchdown of a foot that was in the air: a step. Its length is the ankle-to-ankle distance.
  const bool both_down = state_.foot_touching(kRight) && state_.foot_touching(kLeft);
  for (int leg = 0; leg < 2; ++leg) {
    if (!before.foot_touching(leg) && state_.foot_touching(leg)) {
      const Kinematics& kin = info_.kinematics;
      gait_.touchdown(state_.time, std::abs(kin.ankle(leg).x() - kin.ankle(1 - leg).x()), result_);
    }
  }
  if (config_.max_collision_angle < TrialConfig::kCollisionAngleOff) judge_strikes(before);
  const bool both_off = !state_.foot_touching(kRight) && !state_.foot_touching(kLeft);
  gait_.advance(h, both_down, both_off, joint_angle(state_.q, kKnee, stance_.stance()));
  for (int leg = 0; leg < 2; ++leg)
    result_.max_knee_hyperextension = std::max(result_.max_knee_hyperextension, joint_angle(state_.q, kKnee, leg));
}

void Trial2D::judge_strikes(const State& before) {
  // A strike is a foot's touchdown after a swing; a bounce or a shuffle (a touchdown within
  // kMinSwing of its lift-off) is none. Judged at the new state, as the transitions recorder does.
  constexpr double kMinSwing = 0.05;  // [s]; a step's swing lasts about 0.35 s
  for (int leg = 0; leg < 2; ++leg) {
    if (before.foot_touching(leg) && !state_.foot_touching(leg)) lift_off_time_[leg] = state_.time;
    if (before.foot_touching(leg) || !state_.foot_touching(leg) || state_.time - lift_off_time_[leg] < kMinSwing)
      continue;
    if (++strikes_ <= exempt_strikes_) continue;  // gait initiation
    if (strike_geometry(params_, compute_kinematics(params_, state_.q), state_, leg).collision_angle >
        config_.max_collision_angle)
      steep_collision_ = true;
  }
}

FallReason Trial2D::check_fall() const {
  // A flight phase is a fall (paper §2.4), unless a diagnostic tolerance allows it.
  if (gait_.in_fatal_flight(config_.flight_tolerance, params_.time_step)) return FallReason::kFlight;
  if (steep_collision_) return FallReason::kCollisionAngle;
  const Kinematics& kin = info_.kinematics;
  if (kin.hip.y() - terrain_.height(kin.hip.x()) < config_.min_hip_height * params_.leg_length())
    return FallReason::kHipTooLow;
  for (int leg = 0; leg < 2; ++leg)
    for (const Vec2& p : {kin.knee(leg), kin.ankle(leg)})
      if (p.y() < terrain_.height(p.x())) return FallReason::kBodyTouchesGround;
  if (std::abs(body_lean(state_.q)) > config_.max_body_lean) return FallReason::kBodyLean;
  return FallReason::kNone;
}

TrialResult Trial2D::result() const {
  TrialResult r = result_;
  gait_.finish(r, state_.time, state_.q[kHipX] - start_x_, params_.total_mass(), params_.gravity);
  return r;
}

TrialResult run_trial(const Params& params, const control::Controller& controller,
                      const TrialConfig& config, std::uint64_t terrain_seed, double roughness) {
  terrain::RoughTerrainSpec spec;
  spec.roughness = roughness;
  const terrain::Terrain2D terrain = terrain::make_rough_terrain(terrain_seed, spec);
  Trial2D trial(params, terrain, controller, config);
  trial.run();
  return trial.result();
}

}  // namespace walklab::trial

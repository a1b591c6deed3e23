#include "biped2d/walker.hpp"

#include <cmath>

#include "biped2d/contact.hpp"
#include "biped2d/joints.hpp"
#include "biped2d/kinematics.hpp"

namespace walklab::biped2d {

JointValues limit_torques(const Params& params, const State& state) {
  JointValues limits;
  for (int leg = 0; leg < 2; ++leg)
    for (int joint = 0; joint < 3; ++joint)
      limits.at(joint, leg) = limit_torque(joint_limit(params, joint), joint_angle(state.q, joint, leg),
                                           joint_rate(state.qd, joint, leg));
  return limits;
}

StepStatus step(const Params& params, const terrain::Terrain2D& terrain, const MotorCommand& motor,
                State& state, const Vec9* external, StepInfo* info) {
  const Kinematics kin = compute_kinematics(params, state.q);
  Vec9 forces = gravity_and_convective_forces(params, kin, state.qd);
  if (external) forces += *external;

  // Motor and soft-limit torques at the six joints, damping at the current rates.
  const JointValues limits = limit_torques(params, state);
  for (int leg = 0; leg < 2; ++leg)
    for (int joint = 0; joint < 3; ++joint) {
      const double motor_torque = motor.torque.at(joint, leg) -
                                  motor.damping.at(joint, leg) * joint_rate(state.qd, joint, leg);
      add_joint_torque(joint_parent(joint, leg), joint_child(joint, leg),
                       motor_torque + limits.at(joint, leg), forces);
    }

  // Heel and toe contacts: J_cᵀ F_c. The contact dampers (2500 N s/m on a 1 kg foot) sit at
  // explicit Euler's stability limit and make a standing walker chatter, so they are implicit:
  // with F = F_n - c v_{n+1} the step solves (M + h C) q̈ = f(q_n, q̇_n), C = Σ c jᵀ j over the
  // dampers that act (normal while the normal force is positive, tangential while sticking).
  // Integrator::kExplicitEuler leaves every damper at the step's start velocity instead.
  const bool implicit = params.integrator == Integrator::kSemiImplicitEuler;
  MassMatrix mass = compute_mass_matrix(params, kin);
  const double implicit_damping = params.time_step * params.contact.damping;
  const std::array<ContactMemory, kContactPoints> previous_contacts = state.contacts;
  std::array<Vec2, kContactPoints> explicit_forces;
  std::array<GroundFrame, kContactPoints> frames;
  for (int point = 0; point < kContactPoints; ++point) {
    const Vec2 position = kin.contact_point(point);
    const Vec2 velocity = kin.contact_point_velocity(point, state.qd);
    ContactMemory& memory = state.contacts[point];
    GroundFrame& frame = frames[point];
    const Vec2 force = contact_force(params.contact, terrain, position, velocity, memory, frame);
    explicit_forces[point] = force;
    if (!memory.touching) continue;
    kin.add_contact_point_force(point, force, forces);
    if (!implicit) continue;
    if (memory.normal_force > 0.0) mass.add_point_damping(kin, point, frame.normal, implicit_damping);
    if (!memory.sliding) mass.add_point_damping(kin, point, frame.tangent, implicit_damping);
  }

  // Knee and ankle motor dampers, implicit as the contact dampers: + h d eᵀe with e = ∂φ̇/∂q̇.
  for (int leg = 0; leg < 2 && implicit; ++leg)
    for (int joint : {kKnee, kAnkle}) {
      const int child = joint_child(joint, leg) - thigh_coordinate(leg);
      const double weight = params.time_step * motor.damping.at(joint, leg);
      mass.leg_block[leg](child, child) += weight;
      mass.leg_block[leg](child - 1, child - 1) += weight;
      mass.leg_block[leg](child, child - 1) -= weight;
      mass.leg_block[leg](child - 1, child) -= weight;
    }

  const Vec9 qdd = solve_accelerations(mass, forces);
  const Vec9 previous_qd = state.qd;
  const Vec9 qd = state.qd + params.time_step * qdd;
  const Vec9 q = state.q + params.time_step * (implicit ? qd : previous_qd);
  if (!q.allFinite() || !qd.allFinite() || qd.cwiseAbs().maxCoeff() > kDivergenceSpeed) {
    state.contacts = previous_contacts;
    return StepStatus::kDiverged;
  }
  state.qd = qd;
  state.q = q;
  state.time += params.time_step;
  if (info) {
    info->kinematics = kin;
    info->displacement_rates = implicit ? qd : previous_qd;
    info->limits = limits;
    for (int leg = 0; leg < 2; ++leg)
      for (int joint = 0; joint < 3; ++joint) {
        const double rate = joint_rate(joint == kHip || !implicit ? previous_qd : qd, joint, leg);
        info->applied.at(joint, leg) = motor.torque.at(joint, leg) - motor.damping.at(joint, leg) * rate;
      }
    // The implicit dampers act at the new velocity: F = F(v_n) - c (v_{n+1} - v_n) along each.
    for (int point = 0; point < kContactPoints && info->with_contact_forces; ++point) {
      const ContactMemory& memory = state.contacts[point];
      Vec2 force = explicit_forces[point];
      info->contact_tangents[point] = memory.touching ? frames[point].tangent : Vec2::Zero();
      if (memory.touching && implicit) {
        const Vec2 change = kin.contact_point_velocity(point, qd) - kin.contact_point_velocity(point, previous_qd);
        const GroundFrame& frame = frames[point];
        if (memory.normal_force > 0.0) force -= params.contact.damping * change.dot(frame.normal) * frame.normal;
        if (!memory.sliding) force -= params.contact.damping * change.dot(frame.tangent) * frame.tangent;
      }
      info->contact_forces[point] = force;
    }
  }
  return StepStatus::kOk;
}

Vec9 point_force_generalised(const Params& params, const Vec9& q, int segment, const Vec2& point,
                             const Vec2& force) {
  const Kinematics kin = compute_kinematics(params, q);
  Vec9 generalised = Vec9::Zero();
  generalised[kHipX] = force.x();
  generalised[kHipY] = force.y();
  // Each angle between the hip and the segment turns the point about that segment's joint.
  if (segment == kBodyAngle) {
    generalised[kBodyAngle] += cross(point - kin.hip, force);
    return generalised;
  }
  const int leg = segment >= kLeftThighAngle ? kLeft : kRight;
  const int depth = segment - thigh_coordinate(leg);  // 0 thigh, 1 shank, 2 foot
  const Vec2 joints[] = {kin.hip, kin.knee(leg), kin.ankle(leg)};
  for (int k = 0; k <= depth; ++k) {
    // A proximal segment moves the point as it moves its distal joint: its lever is the segment.
    const Vec2 lever_end = k < depth ? joints[k + 1] : point;
    generalised[thigh_coordinate(leg) + k] += cross(lever_end - joints[k], force);
  }
  return generalised;
}

State standing_state(const Params& params, const terrain::Terrain2D& terrain, double lean,
                     double hip_x) {
  State s;
  s.q[kHipX] = hip_x;
  s.q[kBodyAngle] = 0.0;
  for (int leg = 0; leg < 2; ++leg) {
    s.q[thigh_coordinate(leg)] = -lean;  // hip angle -lean with the body upright
    s.q[shank_coordinate(leg)] = -lean;  // straight knee
    s.q[foot_coordinate(leg)] = 0.0;     // sole level: ankle angle +lean
  }
  // Put the lowest sole point at the depth where four springs carry the weight.
  s.q[kHipY] = 0.0;
  const Kinematics kin = compute_kinematics(params, s.q);
  double lift = -1e9;
  for (int point = 0; point < kContactPoints; ++point) {
    const Vec2 p = kin.contact_point(point);
    lift = std::max(lift, terrain.height(p.x()) - p.y());
  }
  const double settle = params.total_mass() * params.gravity / (kContactPoints * params.contact.stiffness);
  s.q[kHipY] = lift - settle;
  settle_contacts(params, terrain, s);
  return s;
}

void settle_contacts(const Params& params, const terrain::Terrain2D& terrain, State& state) {
  const Kinematics kin = compute_kinematics(params, state.q);
  for (int point = 0; point < kContactPoints; ++point) {
    const Vec2 p = kin.contact_point(point);
    ContactMemory& memory = state.contacts[point];
    memory = ContactMemory{};
    if (p.y() < terrain.height(p.x())) {
      memory.touching = true;
      memory.anchor_x = p.x();
    }
  }
}

}  // namespace walklab::biped2d

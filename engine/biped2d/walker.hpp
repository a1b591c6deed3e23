#pragma once
// One integration step of the seven-link walker: the whole physics hot path.
#include <array>

#include "biped2d/dynamics.hpp"
#include "biped2d/kinematics.hpp"
#include "biped2d/params.hpp"
#include "biped2d/state.hpp"
#include "terrain/terrain2d.hpp"

namespace walklab::biped2d {

/// A value per joint and leg (index Leg): torques [N m], damping [N m s/rad].
struct JointValues {
  std::array<double, 2> hip{};
  std::array<double, 2> knee{};
  std::array<double, 2> ankle{};

  double& at(int joint, int leg) { return joint == 0 ? hip[leg] : joint == 1 ? knee[leg] : ankle[leg]; }
  double at(int joint, int leg) const {
    return joint == 0 ? hip[leg] : joint == 1 ? knee[leg] : ankle[leg];
  }
};

/// What the motors do in one step: at each joint τ = torque - damping · φ̇, acting +τ on the
/// joint's child segment and -τ on its parent. The damping term is separate so that the step can
/// treat it implicitly at the knees and ankles (φ̇ at the end of the step): a foot weighs 1 kg,
/// and an explicit ankle damper above about 30 N m s/rad makes it diverge at h = 0.2 ms, as it
/// does under Integrator::kExplicitEuler, which keeps every damper explicit. Hip damping is
/// applied explicitly (its segments are heavy, and an implicit hip damper would couple the upper
/// body with both legs). Joint limits and contacts are added by the model.
struct MotorCommand {
  JointValues torque;
  JointValues damping;
};

enum class StepStatus { kOk, kDiverged };

/// Generalised speeds above this [m/s or rad/s] count as divergence (SPEC §5): no walker moves a
/// joint at 100 rad/s, but evolved negative damping blows up through it within milliseconds.
inline constexpr double kDivergenceSpeed = 100.0;

/// Advances `state` by params.time_step with params.integrator: semi-implicit Euler (velocity
/// first, then position with the new velocity; SPEC §1.5) or explicit Euler. `external` adds
/// generalised forces (perturbations) when not null. Returns kDiverged, and leaves the state as
/// it was, if the new state is not finite or a speed exceeds kDivergenceSpeed. Allocates nothing.
/// What a step computed on the way, for bookkeeping without recomputing it.
struct StepInfo {
  Kinematics kinematics;  ///< at the state the step started from
  /// Motor torques as applied: knee and ankle damping at the new rates (explicit Euler: the old).
  JointValues applied;
  /// (q_{n+1} - q_n) / h: the new rates, or under Integrator::kExplicitEuler the old ones. A
  /// force's work over the step is its generalised force times these, h.
  Vec9 displacement_rates = Vec9::Zero();
  JointValues limits;     ///< soft joint-limit torques
  /// In: fill contact_forces (for an energy ledger; it costs about 7 % of a trial's step).
  bool with_contact_forces = false;
  /// [N] the force each heel and toe point felt over the step (ContactPointId), its implicit
  /// dampers' share at the new velocity included (explicit Euler: all at the old); zero off the
  /// ground.
  std::array<Vec2, kContactPoints> contact_forces{};
  /// The ground's unit tangent under each point that touched (contact.hpp's frame), zero off the
  /// ground: splits the ground's work into its normal and tangential parts.
  std::array<Vec2, kContactPoints> contact_tangents{};
};

StepStatus step(const Params& params, const terrain::Terrain2D& terrain, const MotorCommand& motor,
                State& state, const Vec9* external = nullptr, StepInfo* info = nullptr);

/// Marks the heel and toe points that are below the terrain as touching, anchored where they
/// are: a state put on the ground by hand then starts with its contacts as the step would see them.
void settle_contacts(const Params& params, const terrain::Terrain2D& terrain, State& state);

/// The joint-limit torque each joint feels in `state` (Table 2).
JointValues limit_torques(const Params& params, const State& state);

/// Generalised force of a world force [N] applied at a world point attached to a segment
/// (Coordinate of its angle). For perturbations: a drag in the GUI, a push.
Vec9 point_force_generalised(const Params& params, const Vec9& q, int segment, const Vec2& point,
                             const Vec2& force);

/// A standing posture on the terrain at hip_x: straight legs side by side leaning forward by
/// `lean` [rad] at the ankles (hip -lean, ankle +lean, upper body upright), both feet flat and
/// settled at the static contact penetration. SPEC §4: 0.06 rad puts the centre of mass over
/// mid-foot and stands; straight vertical legs fall backwards.
State standing_state(const Params& params, const terrain::Terrain2D& terrain, double lean = 0.06,
                     double hip_x = 0.0);

}  // namespace walklab::biped2d

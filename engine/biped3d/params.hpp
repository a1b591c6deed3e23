#pragma once
// Parameters of the nine-link Flame-like 3D walker (paper §2.1, §2.3; SPEC §3). Immutable once
// built: one Params is shared by every trial (and thread) that runs the model. No ODE here.
//
// Frames: world x forward, y left, z up. In the reference pose (every joint angle 0) the torso is
// upright, both legs hang straight down from hip pivots 0.10 m either side of the hip centre, and
// both feet are flat. Leg 0 is the right leg (pivot at -y), leg 1 the left.
#include <array>

#include "biped3d/state.hpp"

namespace walklab::biped3d {

/// A soft joint limit (paper §2.1, SPEC §1.4 and §3): τ = -stiffness (φ - bound) - damping φ̇
/// while the angle is outside [min, max]; nothing inside [A, as the 2D walker].
struct JointLimit {
  double min;        ///< [rad]
  double max;        ///< [rad]
  double stiffness;  ///< [N m/rad]
  double damping;    ///< [N m s/rad]
};

/// The upper body: a box whose bottom face holds the hip axis.
struct TorsoParams {
  double mass = 8.0;                             ///< [kg] (SPEC §3)
  std::array<double, 3> size{0.10, 0.25, 0.40};  ///< [m] depth (x), width (y), height (z) (SPEC §3)
  double com_above_hip = 0.20;                   ///< [m] hip axis to centre of mass (SPEC §3)
};

/// A hip link: the link between the adduction joint (axis x, on the torso) and the flexion joint
/// (axis y). Both axes pass through the hip pivot and the link's centre of mass sits there [A],
/// so it carries the mass SPEC §3 gives it without changing the leg's geometry. Its centre of mass
/// is then a point of the torso, and the World lumps it into the torso's ODE body (see world.hpp).
struct HipLinkParams {
  double mass = 0.25;            ///< [kg] (SPEC §3)
  double lateral_offset = 0.10;  ///< [m] hip centre to each pivot (SPEC §3: hip spacing 0.20)
  double size = 0.04;            ///< [m] side of the cube that gives its inertia [A]
};

/// A thigh or shank: a cylinder hanging from its proximal joint.
struct LimbParams {
  double mass;            ///< [kg]
  double length;          ///< [m] proximal to distal joint
  double com_from_joint;  ///< [m] proximal joint to centre of mass [A: the 2D walker's ratio
                          ///< 0.186/0.430]
  double radius;          ///< [m] of the cylinder whose inertia it has [A]
};

/// The foot: a box under the ankle, its top face at ankle height, with four contact spheres in
/// its sole corners (heel pair and toe pair).
struct FootParams {
  double mass = 0.30;  ///< [kg] (SPEC §3)
  std::array<double, 3> size{0.20, 0.10,
                             0.02};   ///< [m] length (x), width (y), thickness (z) (SPEC §3)
  double ankle_behind_centre = 0.05;  ///< [m] (SPEC §3)
  double contact_radius = 0.01;       ///< [m] of the corner spheres [A: half the thickness]

  /// Ankle to the sole, and the corner sphere centres in the foot frame (origin at the ankle).
  double heel_x() const { return -(0.5 * size[0] - ankle_behind_centre) + contact_radius; }
  double toe_x() const { return 0.5 * size[0] + ankle_behind_centre - contact_radius; }
  double contact_y() const { return 0.5 * size[1] - contact_radius; }
  double contact_z() const { return -size[2] + contact_radius; }
};

/// The passive ankle roll joint (paper §2.1: a torsional spring with damping).
struct AnkleRollParams {
  double stiffness = 10.0;  ///< [N m/rad] [A] (SPEC §3)
  double damping = 0.1;     ///< [N m s/rad] [A] (SPEC §3)
};

/// Foot-ground contact (paper §2.3, SPEC §3): ODE soft contact joints whose ERP and CFM make the
/// spring and damper of the 2D model at the time step h: ERP = h kp / (h kp + kd),
/// CFM = 1 / (h kp + kd).
struct ContactParams {
  double stiffness = 50000.0;  ///< [N/m] per contact sphere (paper §2.3)
  double damping = 2500.0;     ///< [N s/m] per contact sphere (paper §2.3)
  double friction = 1.2;       ///< μ, ODE's dContactApprox1 friction pyramid (paper §2.3)

  double erp(double h) const { return h * stiffness / (h * stiffness + damping); }
  double cfm(double h) const { return 1.0 / (h * stiffness + damping); }
};

struct JointLimits {
  JointLimit hip{-1.0471975511965976, 1.0471975511965976, 100.0, 5.0};   ///< Table 2
  JointLimit knee{-1.5707963267948966, 0.0, 300.0, 15.0};                ///< Table 2
  JointLimit ankle{-0.7853981633974483, 0.7853981633974483, 5.0, 0.25};  ///< Table 2
  JointLimit hip_adduction{-0.35, 0.35, 100.0, 5.0};  ///< SPEC §3 range, hip gains [A]
  JointLimit ankle_roll{-0.7853981633974483, 0.7853981633974483, 5.0, 0.25};  ///< as the ankle [A]
};

/// The fixed mid-swing state every 3D trial starts from (paper §2.6: "the swing foot was already
/// in the air and the inter-leg angle was increasing"; SPEC §4: recorded from a hand-tuned gait)
/// [A]: right single support, the left leg swinging forward through the inter-leg angle 0. The
/// hip height is found by placing the stance foot on the ground (place_on_ground in
/// kinematics.hpp). A model file may replace it (assets/models/biped3d.json).
State default_initial_state();

struct Params {
  TorsoParams torso;
  HipLinkParams hip_link;
  LimbParams thigh{1.90, 0.32, 0.32 * 0.186 / 0.430, 0.03};
  LimbParams shank{0.90, 0.30, 0.30 * 0.186 / 0.430, 0.025};
  FootParams foot;
  AnkleRollParams ankle_roll;
  JointLimits limits;
  ContactParams contact;
  double gravity = 9.81;     ///< [m/s²]
  double time_step = 0.001;  ///< [s] dWorldStep (paper §2.1: Flame's 1 ms control period)
  /// The coupling of the two hips' adduction (SPEC §3: "a stiff PD coupling") [A]: a torque
  /// -stiffness · e - damping · ė on each hip's adduction axis, e the difference of the two legs'
  /// adduction angles. Its stiffest mode turns both legs one way and the torso the other, about
  /// 0.03 kg m² on e: explicit at 1 ms that needs damping · h / 0.03 well under 2 (measured: 60
  /// diverges) and stiffness · h² / 0.03 under 4. 10000 N m/rad holds e within 1 mrad at 10 N m.
  double coupling_stiffness = 10000.0;  ///< [N m/rad]
  double coupling_damping = 10.0;       ///< [N m s/rad]
  State initial_state = default_initial_state();

  double total_mass() const {
    return torso.mass + 2.0 * (hip_link.mass + thigh.mass + shank.mass + foot.mass);
  }
  /// Height above the hip centre of the centre of mass of the torso with both hip links [m].
  double torso_with_hip_links_com_above_hip() const {
    return torso.mass * torso.com_above_hip / (torso.mass + 2.0 * hip_link.mass);
  }
  /// Hip pivot to sole with straight legs [m]: 0.64 for the defaults (SPEC §3).
  double leg_length() const { return thigh.length + shank.length + foot.size[2]; }
};

inline State default_initial_state() {
  // Recorded at t = 5.2 s from the bootstrap gait (assets/controllers/3d-bootstrap.json) on flat
  // ground, the first moment after 5 s of right single support with the inter-leg angle crossing
  // zero upwards; moved to the origin and turned to head along x. hip_z is re-placed on the
  // terrain by place_on_ground.
  State s;
  auto& q = s.q;
  auto& qd = s.qd;
  q[kHipZ] = 0.6296794304143941;
  q[kTorsoRoll] = -0.006710509950246658;
  q[kTorsoPitch] = 0.7059544520924116;
  q[kHipAdduction] = -0.014443445704052057;
  q[kRightHip] = 0.8936133633162813;
  q[kRightKnee] = 0.06017572462977849;
  q[kRightAnkle] = -0.08795484771858941;
  q[kRightAnkleRoll] = 0.014085735930385646;
  q[kLeftHip] = 0.9002641232422235;
  q[kLeftKnee] = -1.461698493164208;
  q[kLeftAnkle] = -0.45892638099733674;
  q[kLeftAnkleRoll] = 0.006354098172807632;
  qd[kHipX] = 1.0400016722378338;
  qd[kHipY] = -0.5373821938518616;
  qd[kHipZ] = 0.1342700650976298;
  qd[kTorsoRoll] = -0.10064153948897872;
  qd[kTorsoPitch] = 1.054781102765219;
  qd[kTorsoYaw] = 3.777951386218181;
  qd[kHipAdduction] = 0.5625773462567213;
  qd[kRightHip] = -1.2807124504860816;
  qd[kRightKnee] = -0.16669615661605475;
  qd[kRightAnkle] = -2.492488369526762;
  qd[kRightAnkleRoll] = -0.3857094851802323;
  qd[kLeftHip] = 14.118517703399123;
  qd[kLeftKnee] = -13.82930821900361;
  qd[kLeftAnkle] = -2.30805511448806;
  qd[kLeftAnkleRoll] = -0.22047967468314766;
  return s;
}

}  // namespace walklab::biped3d

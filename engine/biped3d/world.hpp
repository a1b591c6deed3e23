#pragma once
// One simulated 3D walker on one terrain: the ODE world, its nine bodies and joints, the
// heightfield and the contact joints (paper §2.1, §2.3; SPEC §3). The mutable per-trial state;
// Params and Terrain3D are the immutable, shared model.
//
// Model (SPEC §3 and the [A] decisions named here):
//   - torso -(hip: adduction about the torso's x axis, then flexion about the hip link's -y axis)-
//     thigh -(knee hinge, -y)- shank -(ankle: pitch about the shank's -y axis, then passive roll
//     about the foot's x axis)- foot, per leg;
//   - the hip links: each has its centre of mass at its pivot, a point fixed on the torso, so its
//     mass moves exactly as a point mass of the torso; the World lumps both into the torso's ODE
//     body and joins torso and thigh by one universal joint (adduction, flexion) per hip. This is
//     the nine-link model less the hip links' own rotational inertia (a 0.04 m cube: 7e-5 kg m²,
//     under 0.2 % of the thigh's about the hip) and saves ODE two bodies and 12 constraint rows of
//     about 50, which the Dantzig LCP of dWorldStep pays for cubically [A];
//   - the coupling (paper §2.1: Flame's two hip links keep one adduction angle relative to the
//     torso; §4.2: adduction sets the step width): mirror-symmetric, the torso on the bisector of
//     the legs. It involves three bodies (torso, both thighs), which no two-body ODE joint can
//     express, so it is SPEC §3's stiff PD coupling on the difference of the legs' adduction
//     angles (params.coupling_*), applied with equal and opposite torques at the two hips. The
//     adduction actuator's torque is split equally over the two hips [A];
//   - joint limits are soft spring-dampers applied as explicit torques, as in 2D (Table 2);
//   - the ankle roll spring-damper is an explicit torque [A]: at h = 1 ms it is far from Euler's
//     stability limit for the 0.3 kg foot;
//   - contact: four spheres in each sole's corners touch a dHeightfield built from the Terrain3D
//     nodes, one contact each at most (found by Heightfield::sphere_contact), soft ERP/CFM from
//     the 2D spring and damper, friction μ = 1.2 with dContactApprox1. Nothing else collides:
//     another body part below the terrain is a fall (SPEC §5), and the legs do not collide with
//     each other [A];
//   - dWorldStep (not QuickStep: DESIGN.md, determinism), h = params.time_step.
//
// Threads: a World may be used from one thread at a time; different Worlds may step on
// different threads at once (each owns its ODE step-threading object, DESIGN.md).
#include <array>
#include <memory>

#include "biped3d/heightfield.hpp"
#include "biped3d/kinematics.hpp"
#include "biped3d/params.hpp"
#include "biped3d/state.hpp"
#include "terrain/terrain3d.hpp"

struct dxWorld;
struct dxBody;
struct dxJoint;
struct dxJointGroup;
struct dxGeom;
struct dxThreadingImplementation;

namespace walklab::biped3d {

/// One contact sphere after a step, for drawing and tests.
struct ContactPoint {
  Vec3 sphere_centre = Vec3::Zero();  ///< [m] world
  Vec3 position = Vec3::Zero();       ///< [m] contact point on the terrain (when touching)
  Vec3 force = Vec3::Zero();          ///< [N] on the foot, from the last step's contact joint
  /// [W] the contact's power on the foot in the last step (its force and torque against the
  /// foot's velocities): negative while the ground's damping takes energy out.
  double power = 0.0;
  double depth = 0.0;                 ///< [m] penetration
  bool touching = false;
};

class World {
 public:
  /// Builds the walker in `initial` on `terrain`. `params` and `terrain` must outlive the World.
  /// Throws std::runtime_error if ODE cannot be set up.
  World(const Params& params, const terrain::Terrain3D& terrain, const State& initial);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Puts every body into `state` (positions and velocities) and re-reads the sensors.
  void set_state(const State& state);

  /// One dWorldStep with the motors' torques plus joint limits and the ankle roll springs.
  /// Returns kDiverged if a body's state is not finite or moves faster than kDivergenceSpeed;
  /// the World should then be discarded. Our side allocates nothing (ODE allocates internally).
  StepStatus step(const MotorCommand& motor, StepInfo* info = nullptr);

  /// Adds a force [N] at a body's centre of mass for the next step only (a perturbation: a push,
  /// a drag in the GUI). Not for the hip links (they ride on the torso).
  void push(int body, const Vec3& force);
  /// Adds a force [N] at a world point [m] of a body for the next step only (the GUI's mouse
  /// spring pulls the point grabbed, not the centre of mass, so it also turns the body).
  void push_at(int body, const Vec3& force, const Vec3& world_point);

  /// A point fixed on a body, in the body's own frame [m]: where a world point is on it now.
  /// A hip link's points are the torso's (it rides on the torso).
  Vec3 body_point(int body, const Vec3& world_point) const;
  /// World position [m] and velocity [m/s] now of a point given in the body's frame.
  struct PointMotion {
    Vec3 position = Vec3::Zero();
    Vec3 velocity = Vec3::Zero();
  };
  PointMotion point_motion(int body, const Vec3& point_in_body) const;

  /// The sensors after the last step (or set_state).
  const Sensors& sensors() const { return sensors_; }
  /// The nine links' poses and velocities as ODE has them (the hip links from the torso and the
  /// adduction angle).
  Kinematics kinematics() const;
  const std::array<ContactPoint, kContactSpheres>& contacts() const { return contacts_; }
  /// Contact sphere of a leg's foot corner: index 4 · leg + corner.
  static constexpr int contact_index(int leg, int corner) { return kFootCorners * leg + corner; }

  double time() const { return sensors_.time; }
  /// [J] kinetic plus potential energy of the nine links (the hip links ride in the torso's
  /// body), from ODE's bodies.
  double mechanical_energy() const;
  /// Measure what the energy ledger needs in each step: the contacts' power
  /// (ContactPoint::power) and the step's own loss (StepInfo::integrator_loss). Off by default:
  /// evolution does not need them.
  void set_measure_energy(bool on) { measure_energy_ = on; }
  /// [rad/s] right minus left leg adduction rate: what the hip coupling's torque works against.
  double adduction_difference_rate() const { return adduction_difference_rate_; }
  const Params& params() const { return params_; }
  const terrain::Terrain3D& terrain() const { return terrain_; }

 private:
  void build_bodies();
  void build_joints();
  void collide();
  void read_sensors();
  /// The ODE body that carries `body` (a hip link's is the torso's).
  dxBody* ode_body(int body) const;

  const Params& params_;
  const terrain::Terrain3D& terrain_;
  dxWorld* world_ = nullptr;
  dxThreadingImplementation* threading_ = nullptr;
  dxJointGroup* contact_group_ = nullptr;
  std::unique_ptr<Heightfield> heightfield_;
  std::array<dxBody*, kBodies> bodies_{};  ///< none for the hip links (lumped into the torso)
  std::array<dxJoint*, 2> hip_{};          ///< torso - thigh universals (adduction, flexion)
  std::array<dxJoint*, 2> knee_{};         ///< thigh - shank hinges
  std::array<dxJoint*, 2> ankle_{};        ///< shank - foot universals (pitch, roll)
  bool measure_energy_ = false;
  double adduction_difference_ = 0.0;  ///< [rad] right minus left leg adduction (coupling error)
  double adduction_difference_rate_ = 0.0;  ///< [rad/s]
  std::array<dxGeom*, kContactSpheres> spheres_{};
  std::array<ContactPoint, kContactSpheres> contacts_{};
  /// ODE contact data of the spheres touching now (opaque storage for dContactGeom).
  struct ContactStore;
  std::unique_ptr<ContactStore> store_;
  Sensors sensors_;
};

}  // namespace walklab::biped3d

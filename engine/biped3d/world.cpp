#include "biped3d/world.hpp"

#include <ode/ode.h>

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "biped3d/ode_runtime.hpp"

static_assert(sizeof(dReal) == sizeof(double), "WalkLab needs ODE built in double precision");

namespace walklab::biped3d {

struct World::ContactStore {
  std::array<dContactGeom, kContactSpheres> geoms{};
  std::array<dJointFeedback, kContactSpheres> feedback{};
  std::array<dJointID, kContactSpheres> joints{};
};

namespace {

Vec3 to_vec(const dReal* v) {
  return {v[0], v[1], v[2]};
}

Mat3 to_mat(const dReal* r) {
  Mat3 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = r[4 * i + j];
  return m;
}

// A body's inertia tensor about its centre of mass, body frame (ODE stores 3 x 4 rows).
Mat3 body_inertia(const dMass& m) {
  Mat3 inertia;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) inertia(r, c) = m.I[4 * r + c];
  return inertia;
}

void set_rotation(dBodyID body, const Mat3& m) {
  dMatrix3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[4 * i + j] = m(i, j);
    r[4 * i + 3] = 0.0;
  }
  dBodySetRotation(body, r);
}

/// Soft limit torque (Table 2): a spring-damper only while the angle is outside [min, max].
double limit_torque(const JointLimit& l, double angle, double rate) {
  if (angle > l.max) return -l.stiffness * (angle - l.max) - l.damping * rate;
  if (angle < l.min) return -l.stiffness * (angle - l.min) - l.damping * rate;
  return 0.0;
}

bool finite(const Vec3& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

}  // namespace

World::World(const Params& params, const terrain::Terrain3D& terrain, const State& initial)
    : params_(params), terrain_(terrain) {
  ensure_ode_thread();
  world_ = dWorldCreate();
  // Each world its own step-threading object: the default is one global object shared by every
  // world, which crashes when worlds step in several threads at once (DESIGN.md).
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_),
                                       threading_);
  dWorldSetGravity(world_, 0.0, 0.0, -params_.gravity);
  dWorldSetAutoDisableFlag(world_, 0);
  contact_group_ = dJointGroupCreate(0);
  store_ = std::make_unique<ContactStore>();
  build_bodies();
  build_joints();
  heightfield_ = std::make_unique<Heightfield>(terrain_);
  set_state(initial);
}

World::~World() {
  for (dGeomID g : spheres_)
    if (g) dGeomDestroy(g);
  heightfield_.reset();
  if (contact_group_) dJointGroupDestroy(contact_group_);
  if (world_) dWorldDestroy(world_);
  // The threading object goes after the world that uses it.
  if (threading_) dThreadingFreeImplementation(threading_);
}

void World::build_bodies() {
  // Bodies are made in the reference pose (every angle 0, rotations identity): the joints built
  // next take it as their zero.
  const Kinematics reference = forward_kinematics(params_, State{});
  const Params& p = params_;
  auto create = [&](int b, const Vec3& at) {
    bodies_[b] = dBodyCreate(world_);
    dBodySetPosition(bodies_[b], at.x(), at.y(), at.z());
  };
  // The torso carries both hip links as point masses at their pivots (see world.hpp); its ODE
  // body's origin is their common centre of mass.
  create(kTorso, reference.hip_centre + Vec3(0.0, 0.0, p.torso_with_hip_links_com_above_hip()));
  dMass m, link;
  dMassSetBoxTotal(&m, p.torso.mass, p.torso.size[0], p.torso.size[1], p.torso.size[2]);
  dMassTranslate(&m, 0.0, 0.0, p.torso.com_above_hip);
  for (int leg = 0; leg < 2; ++leg) {
    dMassSetBoxTotal(&link, p.hip_link.mass, p.hip_link.size, p.hip_link.size, p.hip_link.size);
    dMassTranslate(&link, 0.0, leg_side(leg) * p.hip_link.lateral_offset, 0.0);
    dMassAdd(&m, &link);
  }
  dMassTranslate(&m, -m.c[0], -m.c[1], -m.c[2]);
  dBodySetMass(bodies_[kTorso], &m);

  for (int leg = 0; leg < 2; ++leg) {
    for (int part : {kThigh, kShank, kFoot})
      create(leg_body(leg, part), reference.bodies[leg_body(leg, part)].position);
    // Limbs: uniform cylinders' inertia about the centre of mass [A], the centre of mass itself
    // at com_from_joint.
    dMassSetCylinderTotal(&m, p.thigh.mass, 3, p.thigh.radius, p.thigh.length);
    dBodySetMass(bodies_[leg_body(leg, kThigh)], &m);
    dMassSetCylinderTotal(&m, p.shank.mass, 3, p.shank.radius, p.shank.length);
    dBodySetMass(bodies_[leg_body(leg, kShank)], &m);
    dMassSetBoxTotal(&m, p.foot.mass, p.foot.size[0], p.foot.size[1], p.foot.size[2]);
    dBodySetMass(bodies_[leg_body(leg, kFoot)], &m);

    // Contact spheres in the sole's corners, fixed to the foot (offsets from its centre of mass).
    for (int corner = 0; corner < kFootCorners; ++corner) {
      dGeomID g = dCreateSphere(nullptr, p.foot.contact_radius);
      dGeomSetBody(g, bodies_[leg_body(leg, kFoot)]);
      const Vec3 offset = contact_sphere_offset(p, corner) - foot_com_offset(p);
      dGeomSetOffsetPosition(g, offset.x(), offset.y(), offset.z());
      spheres_[contact_index(leg, corner)] = g;
    }
  }
}

void World::build_joints() {
  const Kinematics reference = forward_kinematics(params_, State{});
  for (int leg = 0; leg < 2; ++leg) {
    const LegPoints& pts = reference.legs[leg];
    dBodyID thigh = bodies_[leg_body(leg, kThigh)], shank = bodies_[leg_body(leg, kShank)];
    dBodyID foot = bodies_[leg_body(leg, kFoot)];
    // Each joint has its child as body 1, so that a positive ODE angle and torque turn the child
    // positively about the axis relative to the parent. A universal joint's axis 1 is fixed in
    // body 1 (the child) and its axis 2 in body 2: the child turns about axis 2 first.
    hip_[leg] = dJointCreateUniversal(world_, nullptr);
    dJointAttach(hip_[leg], thigh, bodies_[kTorso]);
    dJointSetUniversalAnchor(hip_[leg], pts.hip.x(), pts.hip.y(), pts.hip.z());
    // (ODE starts a universal with axes x and y and re-derives its zero whenever one is set, so
    // axis 2 = x goes in while axis 1 is still neither x nor y.)
    dJointSetUniversalAxis1(hip_[leg], 0.0, 0.0, 1.0);
    dJointSetUniversalAxis2(hip_[leg], 1.0, 0.0, 0.0);   // adduction, in the torso
    dJointSetUniversalAxis1(hip_[leg], 0.0, -1.0, 0.0);  // flexion, in the (lumped) hip link

    knee_[leg] = dJointCreateHinge(world_, nullptr);
    dJointAttach(knee_[leg], shank, thigh);
    dJointSetHingeAnchor(knee_[leg], pts.knee.x(), pts.knee.y(), pts.knee.z());
    dJointSetHingeAxis(knee_[leg], 0.0, -1.0, 0.0);

    ankle_[leg] = dJointCreateUniversal(world_, nullptr);
    dJointAttach(ankle_[leg], foot, shank);
    dJointSetUniversalAnchor(ankle_[leg], pts.ankle.x(), pts.ankle.y(), pts.ankle.z());
    dJointSetUniversalAxis1(ankle_[leg], 1.0, 0.0, 0.0);   // roll, in the foot
    dJointSetUniversalAxis2(ankle_[leg], 0.0, -1.0, 0.0);  // pitch, in the shank
  }
}

void World::set_state(const State& state) {
  const Kinematics k = forward_kinematics(params_, state);
  for (int b = 0; b < kBodies; ++b) {
    if (!bodies_[b]) continue;
    BodyMotion m = k.bodies[b];
    if (b == kTorso) {
      // The lumped torso body's origin: the centre of mass with the hip links.
      const Vec3 com =
          k.hip_centre + m.rotation * Vec3(0.0, 0.0, params_.torso_with_hip_links_com_above_hip());
      m.velocity += m.angular_velocity.cross(com - m.position);
      m.position = com;
    }
    dBodySetPosition(bodies_[b], m.position.x(), m.position.y(), m.position.z());
    set_rotation(bodies_[b], m.rotation);
    dBodySetLinearVel(bodies_[b], m.velocity.x(), m.velocity.y(), m.velocity.z());
    dBodySetAngularVel(bodies_[b], m.angular_velocity.x(), m.angular_velocity.y(),
                       m.angular_velocity.z());
  }
  collide();
  read_sensors();
}

void World::collide() {
  for (int i = 0; i < kContactSpheres; ++i) {
    ContactPoint& c = contacts_[i];
    c.sphere_centre = to_vec(dGeomGetPosition(spheres_[i]));
    SurfaceContact hit;
    c.touching = heightfield_->sphere_contact(c.sphere_centre, params_.foot.contact_radius, hit);
    c.depth = c.touching ? hit.depth : 0.0;
    c.position = c.touching ? hit.position : c.sphere_centre;
    if (!c.touching) continue;
    dContactGeom& g = store_->geoms[i];
    for (int k = 0; k < 3; ++k) {
      g.pos[k] = hit.position[k];
      g.normal[k] = hit.normal[k];  // out of the terrain, into the foot (body 1)
    }
    g.depth = hit.depth;
    g.g1 = spheres_[i];
    g.g2 = heightfield_->geom();
  }
}

dxBody* World::ode_body(int body) const {
  const bool hip_link = body == leg_body(kRight, kHipLink) || body == leg_body(kLeft, kHipLink);
  return bodies_[hip_link ? kTorso : body];
}

void World::push(int body, const Vec3& force) {
  dBodyAddForce(ode_body(body), force.x(), force.y(), force.z());
}

void World::push_at(int body, const Vec3& force, const Vec3& world_point) {
  dBodyAddForceAtPos(ode_body(body), force.x(), force.y(), force.z(), world_point.x(),
                     world_point.y(), world_point.z());
}

double World::mechanical_energy() const {
  double energy = 0.0;
  for (dBodyID b : bodies_) {
    if (!b) continue;
    dMass m;
    dBodyGetMass(b, &m);
    const Vec3 v = to_vec(dBodyGetLinearVel(b));
    const Vec3 w_body = to_mat(dBodyGetRotation(b)).transpose() * to_vec(dBodyGetAngularVel(b));
    energy += 0.5 * m.mass * v.squaredNorm() + 0.5 * w_body.dot(body_inertia(m) * w_body) +
              m.mass * params_.gravity * to_vec(dBodyGetPosition(b)).z();
  }
  return energy;
}

Vec3 World::body_point(int body, const Vec3& world_point) const {
  dVector3 local;
  dBodyGetPosRelPoint(ode_body(body), world_point.x(), world_point.y(), world_point.z(), local);
  return to_vec(local);
}

World::PointMotion World::point_motion(int body, const Vec3& point_in_body) const {
  dVector3 position, velocity;
  dBodyID b = ode_body(body);
  dBodyGetRelPointPos(b, point_in_body.x(), point_in_body.y(), point_in_body.z(), position);
  dBodyGetRelPointVel(b, point_in_body.x(), point_in_body.y(), point_in_body.z(), velocity);
  return {to_vec(position), to_vec(velocity)};
}

StepStatus World::step(const MotorCommand& motor, StepInfo* info) {
  const Params& p = params_;
  const double h = p.time_step;
  const Sensors& s = sensors_;
  StepInfo local;
  StepInfo& out = info ? *info : local;
  out = StepInfo{};
  out.motor = motor;

  // Motors plus soft joint limits (Table 2), and the passive ankle roll spring-damper. The
  // adduction actuator and its limit act half on each hip; the coupling pulls the two legs'
  // adduction angles together (see world.hpp).
  out.limits.hip_adduction =
      limit_torque(p.limits.hip_adduction, s.q[kHipAdduction], s.qd[kHipAdduction]);
  const double shared = 0.5 * (motor.hip_adduction + out.limits.hip_adduction);
  const double coupling = -p.coupling_stiffness * adduction_difference_ -
                          p.coupling_damping * adduction_difference_rate_;
  out.adduction_coupling = coupling;
  for (int leg = 0; leg < 2; ++leg) {
    // Leg adduction (right minus left difference e): the right leg gets +coupling, the left
    // -coupling.
    const double adduction = shared + (leg == kRight ? coupling : -coupling);
    out.limits.hip[leg] = limit_torque(p.limits.hip, s.hip_angle(leg), s.hip_rate(leg));
    out.limits.knee[leg] = limit_torque(p.limits.knee, s.knee_angle(leg), s.knee_rate(leg));
    out.limits.ankle[leg] = limit_torque(p.limits.ankle, s.ankle_angle(leg), s.ankle_rate(leg));
    out.ankle_roll_torque[leg] =
        -p.ankle_roll.stiffness * s.ankle_roll(leg) -
        p.ankle_roll.damping * s.ankle_roll_rate(leg) +
        limit_torque(p.limits.ankle_roll, s.ankle_roll(leg), s.ankle_roll_rate(leg));
    dJointAddUniversalTorques(hip_[leg], motor.hip[leg] + out.limits.hip[leg],
                              adduction_sign(leg) * adduction);
    dJointAddHingeTorque(knee_[leg], motor.knee[leg] + out.limits.knee[leg]);
    dJointAddUniversalTorques(ankle_[leg], out.ankle_roll_torque[leg],
                              motor.ankle[leg] + out.limits.ankle[leg]);
  }

  // Contact joints: soft ERP/CFM equivalent to the 2D spring and damper (SPEC §3).
  dContact contact{};
  contact.surface.mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
  contact.surface.mu = p.contact.friction;
  contact.surface.soft_erp = p.contact.erp(h);
  contact.surface.soft_cfm = p.contact.cfm(h);
  for (int i = 0; i < kContactSpheres; ++i) {
    store_->joints[i] = nullptr;
    if (!contacts_[i].touching) continue;
    contact.geom = store_->geoms[i];
    dJointID j = dJointCreateContact(world_, contact_group_, &contact);
    dJointAttach(j, dGeomGetBody(spheres_[i]), nullptr);
    dJointSetFeedback(j, &store_->feedback[i]);
    store_->joints[i] = j;
    ++out.contacts;
  }

  std::array<Vec3, kBodies> velocity_before, angular_velocity_before;
  for (int b = 0; b < kBodies && measure_energy_; ++b)
    if (bodies_[b]) {
      velocity_before[b] = to_vec(dBodyGetLinearVel(bodies_[b]));
      angular_velocity_before[b] = to_vec(dBodyGetAngularVel(bodies_[b]));
    }
  dWorldStep(world_, h);
  // The semi-implicit step moves each body with its new velocity v' = v + Δv, so that every
  // force's work is f·v' h and the kinetic energy changes by that less ½ Δvᵀ M Δv: the step's
  // own loss, O(h) (README, the 3D energy ledger).
  for (int b = 0; b < kBodies && measure_energy_; ++b)
    if (bodies_[b]) {
      dMass m;
      dBodyGetMass(bodies_[b], &m);
      const Vec3 dv = to_vec(dBodyGetLinearVel(bodies_[b])) - velocity_before[b];
      const Vec3 dw = to_mat(dBodyGetRotation(bodies_[b])).transpose() *
                      (to_vec(dBodyGetAngularVel(bodies_[b])) - angular_velocity_before[b]);
      out.integrator_loss += 0.5 * m.mass * dv.squaredNorm() + 0.5 * dw.dot(body_inertia(m) * dw);
    }
  sensors_.time += h;

  for (int i = 0; i < kContactSpheres; ++i) {
    ContactPoint& c = contacts_[i];
    c.force = Vec3::Zero();
    c.power = 0.0;
    if (!store_->joints[i]) continue;
    // The constraint's force and torque on the foot (about its centre of mass) against the
    // foot's new velocities: the power the semi-implicit step integrates.
    const dJointFeedback& f = store_->feedback[i];
    dBodyID foot = dGeomGetBody(spheres_[i]);
    c.force = to_vec(f.f1);
    if (measure_energy_)
      c.power = c.force.dot(to_vec(dBodyGetLinearVel(foot))) + to_vec(f.t1).dot(to_vec(dBodyGetAngularVel(foot)));
  }
  dJointGroupEmpty(contact_group_);

  // Divergence first (SPEC §5): a non-finite or runaway body ends the trial.
  for (dBodyID b : bodies_) {
    if (!b) continue;
    const Vec3 x = to_vec(dBodyGetPosition(b)), v = to_vec(dBodyGetLinearVel(b)),
               w = to_vec(dBodyGetAngularVel(b));
    if (!finite(x) || !finite(v) || !finite(w) || v.norm() > kDivergenceSpeed ||
        w.norm() > kDivergenceSpeed)
      return StepStatus::kDiverged;
  }
  collide();
  read_sensors();
  return StepStatus::kOk;
}

void World::read_sensors() {
  Sensors& s = sensors_;
  const Params& p = params_;
  // Inertial sensor on the torso: ZYX Euler angles and their rates.
  dBodyID torso = bodies_[kTorso];
  const Mat3 r = to_mat(dBodyGetRotation(torso));
  const Vec3 rpy = euler_from_rotation(r);
  const Vec3 omega = to_vec(dBodyGetAngularVel(torso));
  const Vec3 rpy_rates = euler_rates_from_angular_velocity(rpy, omega);
  const Vec3 com = to_vec(dBodyGetPosition(torso));
  const Vec3 hip = com - r * Vec3(0.0, 0.0, p.torso_with_hip_links_com_above_hip());
  const Vec3 hip_velocity = to_vec(dBodyGetLinearVel(torso)) + omega.cross(hip - com);
  for (int i = 0; i < 3; ++i) {
    s.q[kHipX + i] = hip[i];
    s.qd[kHipX + i] = hip_velocity[i];
    s.q[kTorsoRoll + i] = rpy[i];
    s.qd[kTorsoRoll + i] = rpy_rates[i];
  }
  s.torso_top = hip + r * Vec3(0.0, 0.0, p.torso.size[2]);

  // Joint encoders. The adduction angle is the mean of the two coupled legs'.
  const double right = dJointGetUniversalAngle2(hip_[kRight]),
               left = -dJointGetUniversalAngle2(hip_[kLeft]);
  const double right_rate = dJointGetUniversalAngle2Rate(hip_[kRight]);
  const double left_rate = -dJointGetUniversalAngle2Rate(hip_[kLeft]);
  s.q[kHipAdduction] = 0.5 * (right + left);
  s.qd[kHipAdduction] = 0.5 * (right_rate + left_rate);
  adduction_difference_ = right - left;
  adduction_difference_rate_ = right_rate - left_rate;
  for (int leg = 0; leg < 2; ++leg) {
    s.q[hip_coordinate(leg)] = dJointGetUniversalAngle1(hip_[leg]);
    s.qd[hip_coordinate(leg)] = dJointGetUniversalAngle1Rate(hip_[leg]);
    s.q[knee_coordinate(leg)] = dJointGetHingeAngle(knee_[leg]);
    s.qd[knee_coordinate(leg)] = dJointGetHingeAngleRate(knee_[leg]);
    s.q[ankle_roll_coordinate(leg)] = dJointGetUniversalAngle1(ankle_[leg]);
    s.qd[ankle_roll_coordinate(leg)] = dJointGetUniversalAngle1Rate(ankle_[leg]);
    s.q[ankle_coordinate(leg)] = dJointGetUniversalAngle2(ankle_[leg]);
    s.qd[ankle_coordinate(leg)] = dJointGetUniversalAngle2Rate(ankle_[leg]);

    dVector3 a;
    dJointGetUniversalAnchor(hip_[leg], a);
    s.hip[leg] = to_vec(a);
    dJointGetHingeAnchor(knee_[leg], a);
    s.knee[leg] = to_vec(a);
    dJointGetUniversalAnchor(ankle_[leg], a);
    s.ankle[leg] = to_vec(a);

    // Contact switches: a heel or toe sphere touching the terrain.
    s.heel_contact[leg] = contacts_[contact_index(leg, kHeelRight)].touching ||
                          contacts_[contact_index(leg, kHeelLeft)].touching;
    s.toe_contact[leg] = contacts_[contact_index(leg, kToeRight)].touching ||
                         contacts_[contact_index(leg, kToeLeft)].touching;
  }
}

Kinematics World::kinematics() const {
  Kinematics k;
  for (int b = 0; b < kBodies; ++b) {
    if (!bodies_[b]) continue;
    BodyMotion& m = k.bodies[b];
    m.position = to_vec(dBodyGetPosition(bodies_[b]));
    m.rotation = to_mat(dBodyGetRotation(bodies_[b]));
    m.velocity = to_vec(dBodyGetLinearVel(bodies_[b]));
    m.angular_velocity = to_vec(dBodyGetAngularVel(bodies_[b]));
  }
  const Sensors& s = sensors_;
  k.hip_centre = Vec3(s.q[kHipX], s.q[kHipY], s.q[kHipZ]);
  // The torso link's own centre of mass, and the hip links riding on it.
  BodyMotion& torso = k.bodies[kTorso];
  const Vec3 lumped = torso.position;
  torso.position = k.hip_centre + torso.rotation * Vec3(0.0, 0.0, params_.torso.com_above_hip);
  torso.velocity += torso.angular_velocity.cross(torso.position - lumped);
  for (int leg = 0; leg < 2; ++leg) {
    const double a = adduction_sign(leg) * s.q[kHipAdduction];
    k.legs[leg] = {s.hip[leg], s.knee[leg], s.ankle[leg]};
    BodyMotion& link = k.bodies[leg_body(leg, kHipLink)];
    link.position = s.hip[leg];
    link.rotation = torso.rotation * Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix();
    link.velocity = torso.velocity + torso.angular_velocity.cross(s.hip[leg] - torso.position);
    link.angular_velocity = torso.angular_velocity + adduction_sign(leg) * s.qd[kHipAdduction] *
                                                         (torso.rotation * Vec3::UnitX());
  }
  return k;
}

}  // namespace walklab::biped3d

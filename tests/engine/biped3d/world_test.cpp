// The nine-link walker in ODE (SPEC §3) and its heightfield.
#include "biped3d/world.hpp"

#include <gtest/gtest.h>
#include <ode/ode.h>

#include <Eigen/Geometry>
#include <cmath>

#include "biped3d/heightfield.hpp"
#include "biped3d/ode_runtime.hpp"
#include "core/random.hpp"

namespace walklab::biped3d {
namespace {

const terrain::Terrain3D& flat_terrain() {
  static const terrain::Terrain3D t = terrain::Terrain3D::flat(-2.0, 10.0, 2.0);
  return t;
}

// A state in the air with every coordinate and rate set, for read-back tests.
State airborne_state(std::uint64_t seed) {
  Rng rng(seed);
  State s;
  for (int i = 0; i < kCoordinates; ++i) {
    s.q[i] = rng.uniform(-0.4, 0.4);
    s.qd[i] = rng.uniform(-1.0, 1.0);
  }
  for (int leg = 0; leg < 2; ++leg)
    s.q[knee_coordinate(leg)] = -std::abs(s.q[knee_coordinate(leg)]);
  s.q[kHipZ] = 1.5;
  return s;
}

TEST(World3D, SensorsReadBackTheStateItWasPutIn) {
  const Params params;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const State s = airborne_state(seed);
    World world(params, flat_terrain(), s);
    const Sensors& sensors = world.sensors();
    for (int i = 0; i < kCoordinates; ++i) {
      EXPECT_NEAR(sensors.q[i], s.q[i], 1e-9) << kCoordinateNames[i];
      EXPECT_NEAR(sensors.qd[i], s.qd[i], 1e-9) << kCoordinateNames[i] << "_rate";
    }
    const Kinematics k = forward_kinematics(params, s);
    for (int leg = 0; leg < 2; ++leg) {
      EXPECT_LT((sensors.ankle[leg] - k.legs[leg].ankle).norm(), 1e-9);
      EXPECT_LT((sensors.knee[leg] - k.legs[leg].knee).norm(), 1e-9);
      EXPECT_FALSE(sensors.foot_touching(leg));
    }
  }
}

// Reference pose: legs straight down from pivots 0.1 m either side, soles 0.64 m below the hips.
TEST(World3D, ReferencePoseGeometry) {
  const Params p;
  State s;
  s.q[kHipZ] = 1.0;
  const Kinematics k = forward_kinematics(p, s);
  EXPECT_NEAR(k.legs[kRight].hip.y(), -0.10, 1e-12);
  EXPECT_NEAR(k.legs[kLeft].hip.y(), 0.10, 1e-12);
  for (int corner = 0; corner < kFootCorners; ++corner) {
    const Vec3 sole =
        k.legs[kRight].ankle + contact_sphere_offset(p, corner) - Vec3(0, 0, p.foot.contact_radius);
    EXPECT_NEAR(sole.z(), 1.0 - p.leg_length(), 1e-12);
  }
  EXPECT_NEAR(p.leg_length(), 0.64, 1e-12);
  EXPECT_NEAR(p.total_mass(), 14.7, 1e-9);
}

// A positive motor torque turns each joint's child positively (hip forward, knee towards
// extension, toes up, both feet towards the midline), in the air without gravity.
TEST(World3D, PositiveTorqueIncreasesTheJointAngle) {
  Params p;
  p.gravity = 0.0;
  State s;
  s.q[kHipZ] = 1.5;
  s.q[kRightKnee] = s.q[kLeftKnee] = -0.5;  // away from the knee stop
  for (int which = 0; which < 4; ++which) {
    World world(p, flat_terrain(), s);
    MotorCommand m;
    if (which == 0) m.hip[kRight] = 1.0;
    if (which == 1) m.knee[kRight] = 1.0;
    if (which == 2) m.ankle[kRight] = 0.1;
    if (which == 3) m.hip_adduction = 1.0;
    for (int i = 0; i < 100; ++i) ASSERT_EQ(world.step(m), StepStatus::kOk);
    const Sensors& r = world.sensors();
    if (which == 0) {
      EXPECT_GT(r.q[kRightHip], 0.001);
    } else if (which == 1) {
      EXPECT_GT(r.q[kRightKnee], -0.5 + 0.001);
    } else if (which == 2) {
      EXPECT_GT(r.q[kRightAnkle], 0.001);
    } else {
      EXPECT_GT(r.q[kHipAdduction], 0.001);
      // The feet move towards each other.
      EXPECT_GT(r.ankle[kRight].y() - r.hip[kRight].y(), 0.001);
      EXPECT_LT(r.ankle[kLeft].y() - r.hip[kLeft].y(), -0.001);
    }
  }
}

// Paper §2.1: the hip links are coupled so that both legs always have the same adduction angle
// relative to the torso (mirror-symmetrically), here under an adduction torque, a flexion torque on
// one leg only and a sideways push on one foot.
TEST(World3D, BothLegsKeepTheSameAdductionAngleToTheTorso) {
  const Params p;
  State s;
  s.q[kHipZ] = 3.0;  // in the air for the whole test
  World world(p, flat_terrain(), s);
  double max_difference = 0.0, max_angle = 0.0;
  for (int i = 0; i < 500; ++i) {
    MotorCommand m;
    m.hip_adduction = 3.0 * std::sin(0.02 * i);
    m.hip[kLeft] = 2.0 * std::cos(0.03 * i);
    world.push(kLeftFoot, Vec3(0.0, 5.0 * std::sin(0.05 * i), 0.0));
    ASSERT_EQ(world.step(m), StepStatus::kOk);
    const Kinematics k = world.kinematics();
    // Each thigh relative to the torso is Rx(±adduction) Ry(-flexion): read its adduction.
    auto adduction = [&](int leg) {
      const Mat3 relative =
          k.bodies[kTorso].rotation.transpose() * k.bodies[leg_body(leg, kThigh)].rotation;
      return adduction_sign(leg) * std::atan2(relative(2, 1), relative(1, 1));
    };
    max_difference = std::max(max_difference, std::abs(adduction(kLeft) - adduction(kRight)));
    max_angle = std::max(max_angle, std::abs(adduction(kLeft)));
  }
  EXPECT_GT(max_angle, 0.05);
  EXPECT_LT(max_difference, 1e-3);  // the stiff coupling's give (params.coupling_stiffness)
}

// Energy in flight: with no ground and no motors, the links swinging against each other change
// the walker's mechanical energy only by what the joint limits, the ankle roll springs and the
// hip coupling do, less the step's own loss (StepInfo::integrator_loss). A wrong inertia in
// mechanical_energy(), or a torque whose work is missed, breaks the balance.
TEST(World3D, EnergyInFlightBalancesTheJointsWork) {
  const Params p;
  const State start = airborne_state(7);
  World world(p, flat_terrain(), start);
  world.set_measure_energy(true);
  const double energy_at_start = world.mechanical_energy();
  double joints = 0.0, integrator = 0.0, kinetic_moved = 0.0;
  for (int i = 0; i < 400; ++i) {
    StepInfo info;
    ASSERT_EQ(world.step(MotorCommand{}, &info), StepStatus::kOk);
    const Sensors& s = world.sensors();
    const double h = p.time_step;
    for (int leg = 0; leg < 2; ++leg) {
      joints += (info.limits.hip[leg] * s.hip_rate(leg) + info.limits.knee[leg] * s.knee_rate(leg) +
                 info.limits.ankle[leg] * s.ankle_rate(leg) + info.ankle_roll_torque[leg] * s.ankle_roll_rate(leg)) * h;
      kinetic_moved += std::abs(s.knee_rate(leg)) * h;
    }
    joints += (info.limits.hip_adduction * s.qd[kHipAdduction] +
               info.adduction_coupling * world.adduction_difference_rate()) * h;
    integrator += info.integrator_loss;
  }
  ASSERT_GT(world.sensors().q[kHipZ], 0.5);  // still in the air
  EXPECT_GT(kinetic_moved, 0.05);            // the knees did swing
  EXPECT_GT(integrator, 0.0);
  const double change = world.mechanical_energy() - energy_at_start;
  // The change is under a joule (the joints' work and the step's loss, a third of a joule
  // each); the books close to a milli-joule.
  EXPECT_NEAR(change, joints - integrator, 0.01) << "joints " << joints << ", step loss " << integrator;
}

// The mouse spring's tools: a point fixed on a body reads back where it was grabbed and moves
// with the body's velocity and spin; a force at the (ODE body's) centre of mass is push(); a
// force off it gives the whole walker the same momentum but also turns the body.
TEST(World3D, ForceAtAPointPushesAndTurnsTheBody) {
  const Params p;
  const State s = airborne_state(7);
  World centred(p, flat_terrain(), s), pushed(p, flat_terrain(), s), off_centre(p, flat_terrain(), s);
  const BodyMotion torso = centred.kinematics().bodies[kTorso];
  const Vec3 grab = torso.position + torso.rotation * Vec3(0.05, -0.03, 0.15);
  const Vec3 in_body = centred.body_point(kTorso, grab);
  const World::PointMotion m = centred.point_motion(kTorso, in_body);
  EXPECT_LT((m.position - grab).norm(), 1e-12);
  EXPECT_LT((m.velocity - (torso.velocity + torso.angular_velocity.cross(grab - torso.position))).norm(),
            1e-12);
  // A hip link's points are the torso's.
  EXPECT_LT((centred.body_point(kLeftHipLink, grab) - in_body).norm(), 1e-12);

  const Vec3 force(40.0, -25.0, 60.0);
  const MotorCommand idle;
  auto momentum = [&p](const World& w) {
    const Kinematics k = w.kinematics();
    Vec3 sum = Vec3::Zero();
    // The nine links, each with its own mass (the kinematics splits the torso's ODE body).
    const double masses[kBodies] = {p.torso.mass, p.hip_link.mass, p.thigh.mass,
                                    p.shank.mass, p.foot.mass,     p.hip_link.mass,
                                    p.thigh.mass, p.shank.mass,    p.foot.mass};
    for (int b = 0; b < kBodies; ++b) sum += masses[b] * k.bodies[b].velocity;
    return sum;
  };
  // The torso's ODE body carries the hip links: its centre of mass is below the torso link's.
  const Vec3 lumped_com = Vec3(s.q[kHipX], s.q[kHipY], s.q[kHipZ]) +
                          torso.rotation * Vec3(0.0, 0.0, p.torso_with_hip_links_com_above_hip());
  centred.push_at(kTorso, force, lumped_com);
  pushed.push(kTorso, force);
  off_centre.push_at(kTorso, force, grab);
  ASSERT_EQ(centred.step(idle), StepStatus::kOk);
  ASSERT_EQ(pushed.step(idle), StepStatus::kOk);
  ASSERT_EQ(off_centre.step(idle), StepStatus::kOk);
  for (int i = 0; i < kCoordinates; ++i) {
    EXPECT_NEAR(centred.sensors().q[i], pushed.sensors().q[i], 1e-12) << kCoordinateNames[i];
    EXPECT_NEAR(centred.sensors().qd[i], pushed.sensors().qd[i], 1e-9) << kCoordinateNames[i];
  }
  EXPECT_LT((momentum(off_centre) - momentum(pushed)).norm(), 1e-6 * force.norm());
  const Vec3 spin = off_centre.kinematics().bodies[kTorso].angular_velocity -
                    pushed.kinematics().bodies[kTorso].angular_velocity;
  EXPECT_GT(spin.norm(), 1e-3);
  // It turns the way the lever says: about (grab - com) × force.
  EXPECT_GT(spin.dot((grab - torso.position).cross(force)), 0.0);
}

terrain::Terrain3D rough_terrain(double scale) {
  terrain::RoughTerrain3DSpec spec;
  spec.scale = scale;
  spec.end_x = 12.0;
  spec.half_width = 2.0;
  return terrain::make_rough_terrain_3d(4, spec);
}

// The heightfield agrees with Terrain3D: a sphere dropped anywhere comes to rest on the height
// the generator gives (on nodes, edges and mid-cell), within the contact's static compression and
// the triangle-versus-bilinear difference.
TEST(Heightfield3D, DroppedSphereRestsAtTheGeneratorsHeight) {
  ensure_ode_thread();
  const terrain::Terrain3D terrain = rough_terrain(0.02);
  const Heightfield heightfield(terrain);
  const ContactParams contact;
  const double h = 0.001, radius = 0.01, mass = 1.0;
  const double points[][2] = {{5.0, 0.0},   {6.05, -1.23}, {8.3, 1.47},
                              {3.11, 0.52}, {10.0, -1.9},  {1.0, 0.3}};
  for (const auto& xy : points) {
    dWorldID world = dWorldCreate();
    dWorldSetGravity(world, 0, 0, -9.81);
    dJointGroupID group = dJointGroupCreate(0);
    dBodyID body = dBodyCreate(world);
    dMass m;
    dMassSetSphereTotal(&m, mass, radius);
    dBodySetMass(body, &m);
    dBodySetMaxAngularSpeed(body, 0.0);  // no rolling down the slopes
    const double ground = terrain.height(xy[0], xy[1]);
    dBodySetPosition(body, xy[0], xy[1], ground + radius + 0.02);
    for (int i = 0; i < 1500; ++i) {
      const dReal* p = dBodyGetPosition(body);
      SurfaceContact hit;
      if (heightfield.sphere_contact(Vec3(p[0], p[1], p[2]), radius, hit)) {
        dContact c{};
        c.surface.mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
        c.surface.mu = 1.2;
        c.surface.soft_erp = contact.erp(h);
        c.surface.soft_cfm = contact.cfm(h);
        for (int k = 0; k < 3; ++k) {
          c.geom.pos[k] = hit.position[k];
          c.geom.normal[k] = hit.normal[k];
        }
        c.geom.depth = hit.depth;
        dJointID j = dJointCreateContact(world, group, &c);
        dJointAttach(j, body, nullptr);
      }
      dWorldStep(world, h);
      dJointGroupEmpty(group);
    }
    const dReal* pos = dBodyGetPosition(body);
    // On a slope the centre of a resting sphere is r / cos(slope) above the surface below it
    // (0.2 mm for slopes under 11°); ODE's triangles differ from bilinear by up to 0.9 mm.
    const double compression = mass * 9.81 / contact.stiffness;
    EXPECT_NEAR(pos[2] - radius, ground - compression, 1.2e-3) << xy[0] << ", " << xy[1];
    EXPECT_NEAR(pos[0], xy[0], 0.01);
    EXPECT_NEAR(pos[1], xy[1], 0.01);
    dJointGroupDestroy(group);
    dWorldDestroy(world);
  }
}

// ODE 0.16's own sphere-heightfield collider misses contacts over cell edges; ours must not.
TEST(Heightfield3D, SphereContactNeverMissesOnEdgesAndNodes) {
  ensure_ode_thread();
  const terrain::Terrain3D terrain = rough_terrain(0.02);
  const Heightfield heightfield(terrain);
  Rng rng(3);
  int misses = 0;
  double worst = 0.0;
  for (int i = 0; i < 4000; ++i) {
    double x = rng.uniform(3.0, 10.0), y = rng.uniform(-1.5, 1.5);
    if (i % 3 == 0) x = std::round(x * 10.0) / 10.0;  // on a grid line
    if (i % 3 == 1) y = std::round(y * 10.0) / 10.0;
    const double r = 0.01, sink = 0.002;
    SurfaceContact hit;
    if (!heightfield.sphere_contact(Vec3(x, y, terrain.height(x, y) + r - sink), r, hit)) {
      ++misses;
      continue;
    }
    worst = std::max(worst, std::abs(hit.depth - sink));
    EXPECT_GT(hit.normal.z(), 0.95);
  }
  EXPECT_EQ(misses, 0);
  EXPECT_LT(worst, 1e-3);
}

}  // namespace
}  // namespace walklab::biped3d

#include "biped3d/scene3d.hpp"

#include <algorithm>
#include <cmath>

#include "biped3d/world.hpp"

namespace walklab::biped3d {

Scene3D snapshot(const World& world, int stance, double half_width) {
  const Params& p = world.params();
  const Sensors& s = world.sensors();
  const Kinematics k = world.kinematics();
  Scene3D scene;
  scene.time = s.time;
  scene.stance = stance;
  scene.hip = k.hip_centre;
  scene.torso_rpy = Vec3(s.q[kTorsoRoll], s.q[kTorsoPitch], s.q[kTorsoYaw]);

  const BodyMotion& torso = k.bodies[kTorso];
  scene.shapes.push_back({"torso", ShapeKind::kBox,
                          Vec3(p.torso.size[0], p.torso.size[1], p.torso.size[2]), torso.position,
                          torso.rotation, -1});
  for (int leg = 0; leg < 2; ++leg) {
    const std::string side(kLegNames[leg]);
    const LegPoints& pts = k.legs[leg];
    const BodyMotion& link = k.bodies[leg_body(leg, kHipLink)];
    scene.shapes.push_back({side + "_hip_link", ShapeKind::kBox, Vec3::Constant(p.hip_link.size),
                            link.position, link.rotation, leg});
    // Thigh and shank: capsules from joint to joint.
    const BodyMotion& thigh = k.bodies[leg_body(leg, kThigh)];
    scene.shapes.push_back({side + "_thigh", ShapeKind::kCapsule,
                            Vec3(p.thigh.radius, p.thigh.radius, p.thigh.length),
                            0.5 * (pts.hip + pts.knee), thigh.rotation, leg});
    const BodyMotion& shank = k.bodies[leg_body(leg, kShank)];
    scene.shapes.push_back({side + "_shank", ShapeKind::kCapsule,
                            Vec3(p.shank.radius, p.shank.radius, p.shank.length),
                            0.5 * (pts.knee + pts.ankle), shank.rotation, leg});
    const BodyMotion& foot = k.bodies[leg_body(leg, kFoot)];
    scene.shapes.push_back({side + "_foot", ShapeKind::kBox,
                            Vec3(p.foot.size[0], p.foot.size[1], p.foot.size[2]), foot.position,
                            foot.rotation, leg});
  }

  for (int i = 0; i < kContactSpheres; ++i) {
    const ContactPoint& c = world.contacts()[i];
    scene.contacts[i] = {c.sphere_centre, p.foot.contact_radius, c.position, c.force,
                         c.touching,      i / kFootCorners};
  }

  // The terrain nodes around the hip.
  const terrain::Terrain3D& t = world.terrain();
  auto index = [&t](double v, double start, int n) {
    return std::clamp(static_cast<int>(std::floor((v - start) / t.spacing())), 0, n - 1);
  };
  const int x0 = index(scene.hip.x() - half_width, t.start_x(), t.nx());
  const int x1 = index(scene.hip.x() + half_width, t.start_x(), t.nx()) + 1;
  const int y0 = index(scene.hip.y() - half_width, t.start_y(), t.ny());
  const int y1 = index(scene.hip.y() + half_width, t.start_y(), t.ny()) + 1;
  SceneTerrain& patch = scene.terrain;
  patch.spacing = t.spacing();
  patch.start_x = t.start_x() + x0 * t.spacing();
  patch.start_y = t.start_y() + y0 * t.spacing();
  patch.nx = std::min(x1, t.nx() - 1) - x0 + 1;
  patch.ny = std::min(y1, t.ny() - 1) - y0 + 1;
  patch.heights.reserve(static_cast<std::size_t>(patch.nx) * patch.ny);
  for (int iy = 0; iy < patch.ny; ++iy)
    for (int ix = 0; ix < patch.nx; ++ix) patch.heights.push_back(t.node(x0 + ix, y0 + iy));
  return scene;
}

}  // namespace walklab::biped3d

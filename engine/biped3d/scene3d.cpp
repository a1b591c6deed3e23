#include "biped3d/scene3d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "biped3d/world.hpp"

namespace walklab::biped3d {

namespace {

// Ray parameter t >= 0 where the ray o + t d (d a unit vector, both in the box's frame) enters
// the box of half sizes `half`, or < 0 if it misses (slab method). A ray starting inside
// enters at t = 0.
double ray_box(const Vec3& o, const Vec3& d, const Vec3& half) {
  double enter = 0.0, leave = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (std::abs(o[k]) > half[k]) return -1.0;
      continue;
    }
    double t0 = (-half[k] - o[k]) / d[k], t1 = (half[k] - o[k]) / d[k];
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
    if (enter > leave) return -1.0;
  }
  return enter;
}

// Where the ray o + t d (d a unit vector) enters the sphere of `radius` at `centre`, or < 0.
double ray_sphere(const Vec3& o, const Vec3& d, const Vec3& centre, double radius) {
  const Vec3 m = o - centre;
  const double b = m.dot(d), c = m.squaredNorm() - radius * radius;
  if (c <= 0.0) return 0.0;  // inside
  const double disc = b * b - c;
  if (b > 0.0 || disc < 0.0) return -1.0;
  return -b - std::sqrt(disc);
}

// The capsule along the frame's z axis, end-cap centres at ±half_length: its cylinder (the
// ray in the frame, d a unit vector), then the two caps; the nearest entry or < 0.
double ray_capsule(const Vec3& o, const Vec3& d, double radius, double half_length) {
  double best = -1.0;
  const auto take = [&best](double t) {
    if (t >= 0.0 && (best < 0.0 || t < best)) best = t;
  };
  const double a = d.x() * d.x() + d.y() * d.y();
  const double b = o.x() * d.x() + o.y() * d.y();
  const double c = o.x() * o.x() + o.y() * o.y() - radius * radius;
  if (a > 1e-12) {
    const double disc = b * b - a * c;
    if (disc >= 0.0) {
      const double t = c <= 0.0 ? 0.0 : (-b - std::sqrt(disc)) / a;
      if (t >= 0.0 && std::abs(o.z() + t * d.z()) <= half_length) take(t);
    }
  }
  take(ray_sphere(o, d, Vec3(0.0, 0.0, half_length), radius));
  take(ray_sphere(o, d, Vec3(0.0, 0.0, -half_length), radius));
  return best;
}

}  // namespace

std::optional<SceneHit> first_hit(const Scene3D& scene, const Vec3& origin, const Vec3& direction,
                                  double margin) {
  const double length = direction.norm();
  if (!(length > 0.0)) return std::nullopt;
  const Vec3 d = direction / length;
  std::optional<SceneHit> hit;
  for (std::size_t i = 0; i < scene.shapes.size(); ++i) {
    const SceneShape& shape = scene.shapes[i];
    // The ray in the shape's frame (rotation is shape axes in world, orthonormal).
    const Vec3 o_local = shape.rotation.transpose() * (origin - shape.centre);
    const Vec3 d_local = shape.rotation.transpose() * d;
    const double t =
        shape.kind == ShapeKind::kBox
            ? ray_box(o_local, d_local, 0.5 * shape.size + Vec3::Constant(margin))
            : ray_capsule(o_local, d_local, shape.size.x() + margin, 0.5 * shape.size.z());
    if (t >= 0.0 && (!hit || t < hit->distance))
      hit = SceneHit{static_cast<int>(i), origin + t * d, t};
  }
  return hit;
}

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

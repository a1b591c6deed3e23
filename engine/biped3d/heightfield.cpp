#include "biped3d/heightfield.hpp"

#include <ode/ode.h>

namespace walklab::biped3d {
namespace {

/// Sample (x, z) of the geom is node (x, ny - 1 - z): the geom's local z axis points along
/// world -y (see the rotation below), its local x along world x.
dReal terrain_sample(void* user, int x, int z) {
  const auto* t = static_cast<const terrain::Terrain3D*>(user);
  return t->node(x, t->ny() - 1 - z);
}

}  // namespace

Heightfield::Heightfield(const terrain::Terrain3D& t) {
  data_ = dGeomHeightfieldDataCreate();
  const double width = t.end_x() - t.start_x(), depth = t.end_y() - t.start_y();
  // Scale 1, offset 0, 1 m thick below its lowest point, not wrapped: beyond the grid there is no
  // ground (the trial ends a walker that leaves it).
  dGeomHeightfieldDataBuildCallback(data_, const_cast<terrain::Terrain3D*>(&t), &terrain_sample,
                                    width, depth, t.nx(), t.ny(), 1.0, 0.0, 1.0, 0);
  dGeomHeightfieldDataSetBounds(data_, t.min_height() - 0.01, t.max_height() + 0.01);
  geom_ = dCreateHeightfield(nullptr, data_, 1);
  // ODE's heightfield is centred on its position with heights along its local y: turn local y to
  // world z and local z to world -y.
  const dMatrix3 r = {1, 0, 0,  0,  //
                      0, 0, -1, 0,  //
                      0, 1, 0,  0};
  dGeomSetRotation(geom_, r);
  dGeomSetPosition(geom_, 0.5 * (t.start_x() + t.end_x()), 0.5 * (t.start_y() + t.end_y()), 0.0);
  ray_ = dCreateRay(nullptr, 1.0);
}

bool Heightfield::sphere_contact(const Eigen::Vector3d& centre, double radius,
                                 SurfaceContact& contact) const {
  // Down from well above the sphere, so a sphere sunk deeper than its radius is still found.
  constexpr double kAbove = 0.1;
  dGeomRaySetLength(ray_, kAbove + radius);
  dGeomRaySet(ray_, centre.x(), centre.y(), centre.z() + kAbove, 0.0, 0.0, -1.0);
  dContactGeom hit;
  if (dCollide(ray_, geom_, 1, &hit, sizeof(dContactGeom)) == 0) return false;
  Eigen::Vector3d normal(hit.normal[0], hit.normal[1], hit.normal[2]);
  if (normal.z() < 0.0) normal = -normal;
  const Eigen::Vector3d surface(hit.pos[0], hit.pos[1], hit.pos[2]);
  // Height of the centre above the triangle's plane, measured along its normal.
  const double clearance = (centre - surface).dot(normal);
  if (clearance >= radius) return false;
  contact.depth = radius - clearance;
  contact.normal = normal;
  contact.position = centre - clearance * normal;
  return true;
}

Heightfield::~Heightfield() {
  if (ray_) dGeomDestroy(ray_);
  if (geom_) dGeomDestroy(geom_);
  if (data_) dGeomHeightfieldDataDestroy(data_);
}

}  // namespace walklab::biped3d

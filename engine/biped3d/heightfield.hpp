#pragma once
// A Terrain3D as an ODE heightfield geom (SPEC §3: "the terrain is a dHeightfield built from
// §2.2"), world z up. The nodes are read through a callback, so the geom holds no copy.
#include <Eigen/Core>

#include "terrain/terrain3d.hpp"

struct dxGeom;
struct dxHeightfieldData;

namespace walklab::biped3d {

/// A contact of a sphere with the terrain.
struct SurfaceContact {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< [m] on the terrain surface
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   ///< out of the terrain
  double depth = 0.0;                                  ///< [m] penetration along the normal
};

class Heightfield {
 public:
  /// `terrain` must outlive the heightfield. Call ensure_ode_thread() first.
  explicit Heightfield(const terrain::Terrain3D& terrain);
  ~Heightfield();
  Heightfield(const Heightfield&) = delete;
  Heightfield& operator=(const Heightfield&) = delete;

  /// The geom, in no space.
  dxGeom* geom() const { return geom_; }

  /// Whether a sphere touches the terrain, and where: a vertical ray through the sphere's centre
  /// against the heightfield finds the surface triangle below it; the depth is the radius less the
  /// centre's distance from that triangle's plane. Why not dCollide(sphere, heightfield): measured
  /// here, ODE 0.16's sphere-heightfield collider misses about one contact in 20 on rough terrain
  /// (spheres over a cell edge or node, any radius), while the ray never missed in 20,000 tries.
  /// Allocates nothing on our side. Not thread-safe for one Heightfield (its ray is shared).
  bool sphere_contact(const Eigen::Vector3d& centre, double radius, SurfaceContact& contact) const;

 private:
  dxHeightfieldData* data_ = nullptr;
  dxGeom* geom_ = nullptr;
  dxGeom* ray_ = nullptr;
};

}  // namespace walklab::biped3d

#pragma once
// Heel and toe contact (paper §2.3 after Haavisto & Hyötyniemi 2004; SPEC §1.6).
//
// A spring-damper pushes along the terrain's normal on the penetration below the terrain; a
// tangential spring-damper pulls towards an anchor set at touchdown, limited by Coulomb friction.
// While the trial force is inside the static cone the point sticks to its anchor; outside it
// slides with the kinetic force and the anchor follows the point, so it re-sticks once the
// spring-damper force falls inside the cone.
//
// Modelling choice [A, differs from SPEC §1.6's world axes]: normal and tangent are those of the
// terrain segment under the point. With world-vertical normal forces a slope would need no
// friction at all, and a walker would stand on a 45° slope with μ = 0; with the local normal it
// slides once μs < tan(slope), as physics says. On the paper's terrain (slopes within ±10°) the
// two differ by at most 1.5 % in the normal force.
#include <algorithm>
#include <cmath>

#include "biped2d/params.hpp"
#include "biped2d/state.hpp"
#include "terrain/terrain2d.hpp"

namespace walklab::biped2d {

/// The local frame of the ground under a point: unit normal (up) and unit tangent (forward).
struct GroundFrame {
  Vec2 normal;
  Vec2 tangent;
};

inline GroundFrame ground_frame(double slope) {
  const double inverse_length = 1.0 / std::sqrt(1.0 + slope * slope);
  return {Vec2(-slope, 1.0) * inverse_length, Vec2(1.0, slope) * inverse_length};
}

/// The force [N] on a heel or toe point at `position` moving at `velocity`; updates the point's
/// memory and leaves the ground frame it used in `frame`. Hot path.
inline Vec2 contact_force(const ContactParams& c, const terrain::Terrain2D& terrain,
                          const Vec2& position, const Vec2& velocity, ContactMemory& memory,
                          GroundFrame& frame) {
  const double ground = terrain.height(position.x());
  if (position.y() >= ground) {
    memory = ContactMemory{};
    return Vec2::Zero();
  }
  frame = ground_frame(terrain.slope(position.x()));
  if (!memory.touching) {
    memory.touching = true;
    memory.anchor_x = position.x();
  }
  // Depth along the normal below the terrain line through the point's x.
  const double penetration = (ground - position.y()) * frame.normal.y();
  const double normal = std::max(0.0, c.stiffness * penetration - c.damping * velocity.dot(frame.normal));
  const Vec2 anchor(memory.anchor_x, terrain.height(memory.anchor_x));
  double tangential = -c.stiffness * (position - anchor).dot(frame.tangent) - c.damping * velocity.dot(frame.tangent);
  memory.sliding = std::abs(tangential) > c.static_friction * normal;
  if (memory.sliding) {
    // Kinetic friction against the direction the spring-damper pulls: the same as against the
    // sliding velocity from the second sliding step on, when the anchor sits at the point.
    tangential = tangential > 0.0 ? c.kinetic_friction * normal : -c.kinetic_friction * normal;
    memory.anchor_x = position.x();
  }
  memory.normal_force = normal;
  memory.tangential_force = tangential;
  return normal * frame.normal + tangential * frame.tangent;
}

}  // namespace walklab::biped2d

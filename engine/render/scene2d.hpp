#pragma once
// A scene description of the 2D walker (DESIGN.md: the engine emits a scene, the renderer draws
// it). Everything here is in world coordinates [m]; nothing knows the model's equations.
// Built at display or video rate, never in the simulation step, so it may allocate.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace walklab::trial {
class Trial2D;
}
namespace walklab::biped2d {
struct Params;
struct State;
}  // namespace walklab::biped2d
namespace walklab::terrain {
class Terrain2D;
}

namespace walklab::render {

using Vec2 = Eigen::Vector2d;

struct LegScene {
  Vec2 hip, knee, ankle, heel, toe;
  bool stance = false;
};

struct ContactScene {
  Vec2 point;            ///< heel or toe position
  Vec2 force;            ///< [N] world force on the walker (zero when not touching)
  bool touching = false;
  bool sliding = false;
};

/// An external push acting on the walker (the desktop's Perturb panel): where and how hard.
struct PushScene {
  Vec2 point;  ///< the body point it acts at
  Vec2 force;  ///< [N] world force on the walker
};

/// The desktop's mouse spring pulling a body point towards the cursor.
struct SpringScene {
  Vec2 point;   ///< the body point pulled
  Vec2 target;  ///< where the spring pulls it
};

struct Scene2D {
  Vec2 hip;
  Vec2 body_top;                     ///< end of the upper-body line (drawn 0.6 m along the trunk)
  Vec2 body_com;                     ///< upper body's centre of mass
  std::array<LegScene, 2> legs;      ///< index 0 right, 1 left
  std::array<ContactScene, 4> contacts;  ///< right heel, right toe, left heel, left toe
  std::vector<Vec2> terrain;         ///< terrain profile points around the walker, left to right
  std::vector<PushScene> pushes;     ///< pushes acting now (none in a trial's own snapshot)
  int pushes_waiting = 0;            ///< pushes given that do not act yet (a delay, a touchdown)
  /// The mouse spring while it pulls, in a video of the desktop (the scene view draws its own,
  /// at the mouse's rate).
  std::optional<SpringScene> spring;
  // Overlays.
  double time = 0.0;                 ///< [s]
  double distance = 0.0;             ///< [m] hip x travelled
  double speed = 0.0;                ///< [m/s] recent forward speed of the hip (its x rate now)
  double mean_speed = 0.0;           ///< [m/s] distance / time since the start
  double torque_cost = 0.0;          ///< [N m s] spent
  double torque_budget = 0.0;        ///< [N m s] Ct, or [J] with budget_counts_work
  bool budget_counts_work = false;   ///< trial::TrialConfig::budget_counts_work
  bool budget_counts_only_positive_work = false;  ///< trial::TrialConfig::budget_counts_only_positive_work
  bool budget_pools_motor_power = false;          ///< trial::TrialConfig::budget_pools_motor_power
  int stance = 0;                    ///< stance leg
  bool fell = false;
  std::string status;                ///< e.g. "walking", "fell: flight"
  std::string controller_name;
};

/// The scene of a running trial; the terrain window spans `terrain_half_width` either side of
/// the hip.
Scene2D snapshot(const trial::Trial2D& trial, double terrain_half_width = 6.0);

/// The scene's contact points and the forces `state`'s contacts carried, as its last step applied
/// them (snapshot uses it; a replay of a recorded state too, whose trial has not stepped).
void describe_contacts(const biped2d::Params& params, const terrain::Terrain2D& ground,
                       const biped2d::State& state, Scene2D& scene);

/// Height of the scene's terrain profile at x [m], linear between its points; the end heights
/// beyond them, 0 for an empty profile.
double terrain_height_at(const Scene2D& scene, double x);

}  // namespace walklab::render

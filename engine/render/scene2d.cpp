#include "render/scene2d.hpp"

#include <algorithm>
#include <cmath>

#include "biped2d/contact.hpp"
#include "biped2d/kinematics.hpp"
#include "trial/trial2d.hpp"

namespace walklab::render {

namespace {

// Length of the drawn trunk line [m]: the paper's stick figures (Fig. 5) draw the upper body
// about as long as a thigh and a half; its centre of mass (0.316 m) sits on it.
constexpr double kTrunkLength = 0.6;

}  // namespace

Scene2D snapshot(const trial::Trial2D& trial, double terrain_half_width) {
  using namespace walklab::biped2d;
  const State& state = trial.state();
  const Params& params = trial.params();
  const terrain::Terrain2D& ground = trial.terrain();
  // Kinematics of the current state (last_step() holds the step's start, one step behind).
  const Kinematics kin = compute_kinematics(params, state.q);

  Scene2D scene;
  scene.hip = kin.hip;
  scene.body_com = kin.hip + kin.body_com;
  const double com_distance = kin.body_com.norm();
  const Vec2 trunk = com_distance > 0.0 ? Vec2(kin.body_com / com_distance) : Vec2(0.0, 1.0);
  scene.body_top = kin.hip + kTrunkLength * trunk;

  const int stance = trial.stance();
  for (int leg = 0; leg < 2; ++leg) {
    LegScene& l = scene.legs[leg];
    l.hip = kin.hip;
    l.knee = kin.knee(leg);
    l.ankle = kin.ankle(leg);
    l.heel = l.ankle + kin.legs[leg].heel;
    l.toe = l.ankle + kin.legs[leg].toe;
    l.stance = leg == stance;
  }

  describe_contacts(params, ground, state, scene);

  // The terrain's own grid points inside the window, plus its two ends.
  const double x0 = kin.hip.x() - terrain_half_width;
  const double x1 = kin.hip.x() + terrain_half_width;
  const double spacing = ground.spacing();
  scene.terrain.reserve(static_cast<std::size_t>(2.0 * terrain_half_width / spacing) + 3);
  scene.terrain.emplace_back(x0, ground.height(x0));
  for (double k = std::floor((x0 - ground.start_x()) / spacing) + 1.0;; k += 1.0) {
    const double x = ground.start_x() + k * spacing;
    if (x >= x1) break;
    scene.terrain.emplace_back(x, ground.height(x));
  }
  scene.terrain.emplace_back(x1, ground.height(x1));

  const trial::TrialResult r = trial.result();
  scene.time = state.time;
  scene.distance = r.distance;
  scene.speed = state.qd[kHipX];
  scene.mean_speed = r.speed;
  scene.torque_cost = r.torque_cost;
  scene.torque_budget = trial.config().torque_budget;
  scene.budget_counts_work = trial.config().budget_counts_work;
  scene.budget_counts_only_positive_work = trial.config().budget_counts_only_positive_work;
  scene.budget_pools_motor_power = trial.config().budget_pools_motor_power;
  scene.stance = stance;
  scene.fell = r.fell();
  scene.status = trial::status_words(r);
  scene.controller_name = trial.controller().name;
  return scene;
}

void describe_contacts(const biped2d::Params& params, const terrain::Terrain2D& ground,
                       const biped2d::State& state, Scene2D& scene) {
  using namespace walklab::biped2d;
  const Kinematics kin = compute_kinematics(params, state.q);
  // Contact forces as the last step applied them, along the local ground frame (contact.hpp).
  for (int i = 0; i < kContactPoints; ++i) {
    const ContactMemory& memory = state.contacts[i];
    ContactScene& c = scene.contacts[i];
    c.point = kin.contact_point(i);
    c.touching = memory.touching;
    c.sliding = memory.touching && memory.sliding;
    if (memory.touching) {
      const GroundFrame frame = ground_frame(ground.slope(c.point.x()));
      c.force = memory.normal_force * frame.normal + memory.tangential_force * frame.tangent;
    } else {
      c.force = Vec2::Zero();
    }
  }
}

double terrain_height_at(const Scene2D& scene, double x) {
  const std::vector<Vec2>& t = scene.terrain;
  if (t.empty()) return 0.0;
  if (x <= t.front().x()) return t.front().y();
  if (x >= t.back().x()) return t.back().y();
  const auto upper =
      std::upper_bound(t.begin(), t.end(), x, [](double v, const Vec2& p) { return v < p.x(); });
  const Vec2& b = *upper;
  const Vec2& a = *(upper - 1);
  const double span = b.x() - a.x();
  return span > 0.0 ? a.y() + (x - a.x()) / span * (b.y() - a.y()) : a.y();
}

}  // namespace walklab::render

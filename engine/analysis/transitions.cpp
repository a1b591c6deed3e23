#include "analysis/transitions.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/parallel.hpp"

namespace walklab::analysis {
namespace {

using biped2d::Vec2;

// [rad] the unsigned angle between two vectors, 0 if either is zero.
double angle_between(const Vec2& a, const Vec2& b) {
  return std::atan2(std::abs(biped2d::cross(a, b)), a.dot(b));
}

double ground_work(const trial::TrialResult& r) {
  double sum = 0.0;
  for (const double w : r.contact_work) sum += w;
  return sum;
}

}  // namespace

double Transition::redirection() const { return angle_between(com_velocity_at_strike, com_velocity_at_toe_off); }

double Transition::point_mass_strike_loss(double mass) const {
  const double towards_foot = std::min(0.0, strike_approach_along_leading_leg);
  return 0.5 * mass * towards_foot * towards_foot;
}

double Transition::strike_velocity_pitch() const {
  return std::atan2(com_velocity_at_strike.y(), com_velocity_at_strike.x());
}

void TransitionRecorder::observe(const trial::Trial2D& trial) {
  const biped2d::State& s = trial.state();
  const std::array<bool, 2> touching{s.foot_touching(biped2d::kRight), s.foot_touching(biped2d::kLeft)};
  if (!primed_ || trial.finished()) {  // the step a trial ends in is not a whole transition
    if (!primed_) stance_ = trial.stance();
    primed_ = true;
    touching_ = touching;
    return;
  }
  const biped2d::Params& params = trial.params();
  const int swing = 1 - stance_;

  // The support foot leaves before the swing foot has struck: a flight (a hop) or a shuffle at
  // the start. The open step is no whole transition; the walker is handed to the other leg and
  // the next step begins at its next toe-off.
  if (!struck_ && touching_[stance_] && !touching[stance_]) {
    if (!touching[swing]) ++flights_;
    have_start_ = false;
    stance_ = swing;
    touching_ = touching;
    return;
  }

  // The swing foot touches down: the strike (its first touch this step; a bounce is not one).
  if (!struck_ && !touching_[swing] && touching[swing]) {
    struck_ = true;
    const biped2d::Kinematics kin = biped2d::compute_kinematics(params, s.q);
    open_.strike_time = s.time;
    open_.leading_leg = swing;
    open_.step_length = std::abs(kin.ankle(swing).x() - kin.ankle(stance_).x());
    open_.half_inter_leg_angle = 0.5 * angle_between(kin.ankle(swing) - kin.hip, kin.ankle(stance_) - kin.hip);
    const biped2d::StrikeGeometry strike = biped2d::strike_geometry(params, kin, s, swing);
    open_.com_velocity_at_strike = strike.com_velocity;
    open_.strike_approach_along_leading_leg = strike.approach;
    open_.collision_angle = strike.collision_angle;
    const trial::TrialResult r = trial.result();
    ankle_work_at_strike_ = r.motors.positive_work[trial::kStanceAnkle];
    ground_work_at_strike_ = ground_work(r);
  }

  // The trailing foot leaves after the strike: toe-off. It ends the open step (if a toe-off began
  // it) and begins the next on the leading leg. The contacts say it when it happens; the
  // controller's stance follows one integration step later, so the trailing ankle's work of
  // this step is still booked as the stance ankle's.
  if (struck_ && touching_[stance_] && !touching[stance_]) {
    const biped2d::Kinematics kin = biped2d::compute_kinematics(params, s.q);
    const trial::TrialResult r = trial.result();
    const double ankle_work = r.motors.positive_work[trial::kStanceAnkle];
    const double com_x = biped2d::centre_of_mass(params, kin).x();
    if (have_start_) {
      open_.toe_off_time = s.time;
      open_.com_advance = com_x - com_x_at_start_;
      open_.com_velocity_at_toe_off = biped2d::centre_of_mass_velocity(params, kin, s.qd);
      open_.stance_ankle_work_before_strike = ankle_work_at_strike_ - ankle_work_at_start_;
      open_.stance_ankle_work_after_strike = ankle_work - ankle_work_at_strike_;
      open_.ground_work_double_support = ground_work(r) - ground_work_at_strike_;
      open_.positive_work = r.positive_work - positive_work_at_start_;
      transitions_.push_back(open_);
    }
    have_start_ = true;
    struck_ = false;
    open_ = Transition{};
    open_.start_time = s.time;
    ankle_work_at_start_ = ankle_work;
    positive_work_at_start_ = r.positive_work;
    com_x_at_start_ = com_x;
    stance_ = swing;
  }
  touching_ = touching;
}

SimplestWalkerCost simplest_walker_cost(double speed, double step_length, double half_inter_leg_angle,
                                        double gravity) {
  if (step_length <= 0.0) return {};
  const double v2 = speed * speed, per_metre = 1.0 / (gravity * step_length);
  const double tan_a = std::tan(half_inter_leg_angle), sin_2a = std::sin(2.0 * half_inter_leg_angle);
  return {0.5 * v2 * tan_a * tan_a * per_metre, 0.5 * v2 * sin_2a * sin_2a * per_metre};
}

namespace {
// The model's work for `step` at `speed`: a cost is work over m g s, back to joules for this
// step's advance.
SimplestWalkerWork simplest_work_at(const Transition& step, const biped2d::Params& params, double speed) {
  const SimplestWalkerCost c = simplest_walker_cost(speed, step.com_advance, step.half_inter_leg_angle, params.gravity);
  const double weight_distance = params.total_mass() * params.gravity * step.com_advance;
  return {c.pre_emptive_push_off * weight_distance, c.heel_strike_first * weight_distance};
}
}  // namespace

SimplestWalkerWork simplest_walker_work(const Transition& step, const biped2d::Params& params) {
  return simplest_work_at(step, params, step.duration() > 0.0 ? step.com_advance / step.duration() : 0.0);
}

SimplestWalkerWork simplest_walker_work_at_strike(const Transition& step, const biped2d::Params& params) {
  return simplest_work_at(step, params, step.com_velocity_at_strike.norm());
}

TransitionSummary summarise(const std::vector<Transition>& transitions, const biped2d::Params& params,
                            int flights) {
  TransitionSummary m;
  m.steps = static_cast<int>(transitions.size());
  m.flights = flights;
  if (m.steps == 0) return m;
  double time = 0.0, distance = 0.0, pre_emptive = 0.0, heel_first = 0.0;
  double pre_emptive_at_strike = 0.0, heel_first_at_strike = 0.0;
  for (const Transition& t : transitions) {
    m.step_length += t.step_length;
    m.half_inter_leg_angle += t.half_inter_leg_angle;
    m.double_support_time += t.toe_off_time - t.strike_time;
    m.stance_ankle_work_before_strike += t.stance_ankle_work_before_strike;
    m.stance_ankle_work_after_strike += t.stance_ankle_work_after_strike;
    m.ground_work_double_support += t.ground_work_double_support;
    m.positive_work += t.positive_work;
    m.redirection += t.redirection();
    m.point_mass_strike_loss += t.point_mass_strike_loss(params.total_mass());
    m.strike_velocity_pitch += t.strike_velocity_pitch();
    m.collision_angle += t.collision_angle;
    m.com_speed_at_strike += t.com_velocity_at_strike.norm();
    time += t.duration();
    distance += t.com_advance;
    const SimplestWalkerWork w = simplest_walker_work(t, params);  // each step at its own speed
    pre_emptive += w.pre_emptive_push_off;
    heel_first += w.heel_strike_first;
    const SimplestWalkerWork at_strike = simplest_walker_work_at_strike(t, params);
    pre_emptive_at_strike += at_strike.pre_emptive_push_off;
    heel_first_at_strike += at_strike.heel_strike_first;
  }
  const double n = m.steps;
  for (double* x : {&m.step_length, &m.half_inter_leg_angle, &m.double_support_time,
                    &m.stance_ankle_work_before_strike, &m.stance_ankle_work_after_strike,
                    &m.ground_work_double_support, &m.positive_work, &m.redirection,
                    &m.point_mass_strike_loss, &m.strike_velocity_pitch, &m.collision_angle,
                    &m.com_speed_at_strike})
    *x /= n;
  m.speed = time > 0.0 ? distance / time : 0.0;
  if (distance > 0.0) {
    m.cmt = trial::cost_of_transport(m.positive_work * n, params.total_mass(), params.gravity, distance);
    const double weight_distance = params.total_mass() * params.gravity * distance;
    m.simplest = {pre_emptive / weight_distance, heel_first / weight_distance};
    m.simplest_at_strike = {pre_emptive_at_strike / weight_distance, heel_first_at_strike / weight_distance};
  }
  return m;
}

RecordedSteps record_transitions(const biped2d::Params& params, const terrain::Terrain2D& terrain,
                                 const control::Controller& controller, trial::TrialConfig config) {
  config.measure_contact_work = true;
  trial::Trial2D trial(params, terrain, controller, config);
  TransitionRecorder recorder;
  recorder.observe(trial);
  while (!trial.finished()) {
    trial.step();
    recorder.observe(trial);
  }
  return {trial.result(), recorder.transitions(), recorder.flights()};
}

TransitionSummary evaluate_transitions(const biped2d::Params& params, const control::Controller& controller,
                                       const trial::EvaluationSpec& spec) {
  const trial::TrialBatch batch = trial::evaluation_batch(controller, spec);
  const trial::TrialConfig& config = batch.config;
  std::vector<std::vector<Transition>> by_trial(batch.tasks.size());
  std::vector<int> flights(batch.tasks.size(), 0);
  parallel_for(static_cast<int>(batch.tasks.size()), spec.threads, [&](int i) {
    terrain::RoughTerrainSpec terrain_spec;
    terrain_spec.roughness = batch.roughness;
    const terrain::Terrain2D terrain = terrain::make_rough_terrain(batch.tasks[i].terrain_seed, terrain_spec);
    RecordedSteps r = record_transitions(params, terrain, batch.controllers[batch.tasks[i].controller], config);
    if (!r.result.fell()) {
      by_trial[i] = std::move(r.steps);
      flights[i] = r.flights;
    }
  });
  std::vector<Transition> pooled;
  for (const auto& steps : by_trial) pooled.insert(pooled.end(), steps.begin(), steps.end());
  int all_flights = 0;
  for (const int f : flights) all_flights += f;
  return summarise(pooled, params, all_flights);
}

}  // namespace walklab::analysis

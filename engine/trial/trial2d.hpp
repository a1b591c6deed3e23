#pragma once
#include <array>
// One fitness trial of the 2D walker (paper §2.7.2, SPEC §5): walker + terrain + controller +
// torque budget, stepped until the walker falls, spends its budget, or reaches the time cap.
// Fitness is the distance walked at the hip along x.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>

#include "biped2d/walker.hpp"
#include "control/biped2d_inputs.hpp"
#include "control/controller.hpp"
#include "terrain/terrain2d.hpp"

namespace walklab::trial {

/// Why a trial fell (SPEC §5). Divergence is tested first, every step.
/// kBodyTilt and kOffTerrain are the 3D walker's (trial3d.hpp): torso roll or pitch beyond 1 rad,
/// and the hip leaving the terrain grid.
enum class FallReason { kNone, kDiverged, kFlight, kHipTooLow, kBodyTouchesGround, kBodyLean, kBodyTilt, kOffTerrain, kCollisionAngle };
inline constexpr int kFallReasons = static_cast<int>(FallReason::kCollisionAngle) + 1;
std::string to_string(FallReason r);

enum class TrialEnd { kRunning, kFell, kBudgetSpent, kTimeLimit };
std::string to_string(TrialEnd e);
/// The same in words, for people rather than files: "the upper body leaned too far", "spent its
/// work budget" (to_string's names stay the JSON's and CSV's).
std::string describe(FallReason r);
std::string describe(TrialEnd e, bool budget_counts_work = false, bool only_positive_work = false, bool pooled = false);
/// What the budget counts, as the rules, the end of a trial and the overlay name it ("torque
/// budget", "work budget", "positive-work budget", "pooled positive-work budget").
const char* budget_kind(bool counts_work, bool only_positive_work = false, bool pooled = false);

struct TrialConfig {
  double torque_budget = 3000.0;   ///< [N m s] Ct; 3000 for LPD, 1000 for FIL/SIL/RSIL (§2.7.3)
  double max_time = 120.0;         ///< [s] time cap, not a fall [A]
  double min_hip_height = 0.5;     ///< fall below this fraction of leg length above the terrain [A]
  double max_body_lean = 1.5707963267948966;  ///< [rad] fall beyond |φb| [A]
  double stance_lean = 0.06;       ///< [rad] the static starting stance's forward lean (SPEC §4)
  /// Joint-limit torques count in Ct as motor torques do (SPEC §1.4's "other honest option"; the
  /// paper's Ct has motors only). WalkLab's walkers park the stance knee on its stop and stop the
  /// swing leg on its hip limit for free; with this on, evolution pays for both. 2D only; Cmt
  /// stays the motors' positive work (§3.4).
  bool limits_in_budget = false;
  /// The budget counts mechanical work Σ ∫|τ φ̇| dt [J] rather than torque Σ ∫|τ| dt (paper §4:
  /// the variant the authors tried and set aside for gaits with overly stiff joints). WalkLab's
  /// FIL walkers spend five times the paper's Cmt (README, energy ledger); this budget selects
  /// for work directly, to see whether the model admits the paper's efficiency. 2D only; the
  /// result's torque_cost then holds joules.
  bool budget_counts_work = false;
  /// With budget_counts_work: the budget counts only the motors' positive work Σ ∫ max(0, τ φ̇) dt
  /// [J], Cmt's W⁺ (§3.3). Not the paper's fitness, WalkLab's: a budget on |τ φ̇| charges a joule
  /// the motors brake twice (as braking, and again as the W⁺ that makes it up) and a joule the
  /// ground takes at a strike once, so it prefers losing energy in strikes; this one charges every
  /// loss alike, as Cmt does (README, *A budget on positive work*). 2D only.
  bool budget_counts_only_positive_work = false;
  /// With budget_counts_only_positive_work: the budget counts the positive part of the six
  /// motors' summed power, max(0, Σ τ φ̇) dt, as if they drew on one supply that takes back what a
  /// braking joint gives (regenerative drives), instead of each joint's own. The paper's words for
  /// Cmt's W⁺ (§3.3) allow this reading; SPEC §7 clips joint by joint, and Cmt stays so. An
  /// experiment, WalkLab's: does a walker evolved for the pooled reading reach the paper's cost
  /// by it (TrialResult::cmt_pooled; README, *What W⁺'s definition does*)? With
  /// limits_in_budget the limits' positive powers are charged joint by joint, outside the pool:
  /// their stops almost only absorb energy, which must not pay for the motors' drive. 2D only.
  bool budget_pools_motor_power = false;
  /// Measure the ground's work on each heel and toe point (TrialResult::contact_work), for
  /// `simulate --json`'s energy ledger; off in evolution, where it would cost 7 % of each step.
  /// In 3D: the ground's work per contact sphere and the step's own loss (Trial3D::energy_ledger).
  bool measure_contact_work = false;
  /// [s] A flight phase is a fall once it has lasted longer than this (to the nearest step).
  /// 0, the default, is the paper's rule (§2.4: any flight is a fall, checked every step). A
  /// diagnostic (`evaluate` and `simulate --flight-tolerance`): most of the shipped walkers'
  /// falls are flights (README), and a tolerance tells short hops a walker lands from apart from
  /// real falls. And an experiment (`evolve --flight-tolerance`): a push-off before the heel
  /// strike, which the simplest walking model says is up to four times cheaper, makes WalkLab's
  /// walkers hop (README, *Step to step*); under the paper's rule such a gait cannot be selected.
  double flight_tolerance = 0.0;
  /// [rad] A strike (a foot's touchdown after a swing of 50 ms or more; bounces are none) whose
  /// collision angle (biped2d::strike_geometry: the centre of mass's velocity against the
  /// perpendicular to the leg it lands on) exceeds this is a fall. A trial from the standing
  /// stance has its first strike (gait initiation) exempt; one from a given state (a branch)
  /// none. Off by default (π/2). Not the paper's rule, an experiment (`evolve
  /// --max-collision-angle`): a strike loses about what a point mass arriving with the centre of
  /// mass's velocity loses on a rigid leg, sin² of this angle of its kinetic energy; WalkLab's
  /// walkers strike at about α plus the 10° to 18° their centre of mass falls at, the simplest
  /// walker's ideal push-off at α (README, *Step to step*). This rule asks evolution for the
  /// gentler strike directly. 2D only.
  double max_collision_angle = kCollisionAngleOff;
  static constexpr double kCollisionAngleOff = 1.5707963267948966;
};

/// What a desktop user may change of a trial's rules (Simulation → Trial rules…): the budget's
/// kind and size and the experiments that are not the paper's rule, each as in TrialConfig.
struct TrialRules {
  bool work_budget = false;      ///< the budget counts work [J]; only with a budget
  std::optional<double> budget;  ///< [N m s], or [J] with work_budget; none: leave it (the paper's)
  bool limits_in_budget = false;
  double flight_tolerance = 0.0;  ///< [s]
  double max_collision_angle = TrialConfig::kCollisionAngleOff;  ///< [rad]
  bool positive_work_only = false;  ///< with work_budget: only the motors' W⁺ counts
  bool pooled_power = false;        ///< with positive_work_only: the motors' powers summed first
};
/// `config` with `rules` in place of its own; without a budget size, its budget stays as it is.
inline void apply_rules(const TrialRules& rules, TrialConfig& config) {
  if (rules.budget) {
    config.torque_budget = *rules.budget;
    config.budget_counts_work = rules.work_budget;
    config.budget_counts_only_positive_work = rules.work_budget && rules.positive_work_only;
    config.budget_pools_motor_power = config.budget_counts_only_positive_work && rules.pooled_power;
  }
  config.limits_in_budget = rules.limits_in_budget;
  config.flight_tolerance = rules.flight_tolerance;
  config.max_collision_angle = rules.max_collision_angle;
}

/// The budget the paper gives a topology (§2.7.3).
inline double paper_torque_budget(control::Topology t) {
  return t == control::Topology::kLPD ? 3000.0 : 1000.0;
}

/// A trial of `topology` under `rules`: the paper's budget for it unless the rules give one.
inline TrialConfig config_with_rules(const TrialRules& rules, control::Topology topology) {
  TrialConfig config;
  config.torque_budget = paper_torque_budget(topology);
  apply_rules(rules, config);
  return config;
}

/// The trial's budget and the rules that are not the paper's, in words ("work budget 6000 J,
/// flights up to 0.03 s tolerated"; "torque budget 1000 N m s (the paper's)" for `topology`'s).
std::string describe_rules(const TrialConfig& config, control::Topology topology);
/// The same as `walklab evolve` options (" --work-budget --budget 6000 --flight-tolerance 0.03"),
/// "" for the paper's rules: for a desktop run's provenance.
std::string rules_options(const TrialConfig& config, control::Topology topology);

/// Adds one step of a motor to its torque cost (eq. 4: ∫|τ| dt) and positive work (∫ max(0, τ φ̇) dt:
/// negative work counts as zero, per joint and instant, SPEC §7).
inline void add_motor_work(double torque, double rate, double h, double& torque_cost, double& positive_work) {
  torque_cost += (torque < 0.0 ? -torque : torque) * h;
  const double power = torque * rate;
  if (power > 0.0) positive_work += power * h;
}

/// The least forward distance [m] a cost of transport is given for: over less (a trial of a few
/// milliseconds, a start that only sways) W⁺ over a fraction of a millimetre gives a Cmt of 10
/// or 70, noise rather than a cost of transport. WalkLab's choice [A]; every walking trial goes
/// metres.
inline constexpr double kMinCostOfTransportDistance = 0.01;

/// Mechanical cost of transport C_mt = W⁺ / (m g d) (paper §3.3); 0 when nothing was walked
/// (under kMinCostOfTransportDistance), which reports say as null or "none".
inline double cost_of_transport(double positive_work, double mass, double gravity, double distance) {
  return distance >= kMinCostOfTransportDistance ? positive_work / (mass * gravity * distance) : 0.0;
}

/// The motors by the role of their leg, in the networks' order of joints. Stance and swing as
/// the controller sees them at each step. The 2D walker has the first six; the 3D walker adds
/// its one hip adduction actuator (paper §2.1).
enum MotorRole { kStanceHip, kSwingHip, kStanceKnee, kSwingKnee, kStanceAnkle, kSwingAnkle, kHipAdductionMotor, kMotorRoles };
inline constexpr int kMotorRoles2d = kHipAdductionMotor;
inline constexpr std::array<const char*, kMotorRoles> kMotorRoleNames = {
    "stance_hip", "swing_hip", "stance_knee", "swing_knee", "stance_ankle", "swing_ankle", "hip_adduction"};

/// Where a trial's cost goes: per motor role, its share of Ct and W⁺, and the torque its joint
/// limit exerted (∫|τ_limit| dt: not in Ct or Cmt, SPEC §1.4), so that a user can see which
/// joint spends the budget and how much a limit carries for free.
struct MotorCosts {
  int roles = kMotorRoles2d;  ///< the walker's motors: the first `roles` entries below
  std::array<double, kMotorRoles> torque_cost{};        ///< [N m s]
  std::array<double, kMotorRoles> positive_work{};      ///< [J]
  /// [J] ∫ τ φ̇ dt, negative work included: next to positive_work it shows how much of a
  /// motor's positive work it takes back (a joint that brakes as much as it drives).
  std::array<double, kMotorRoles> net_work{};
  std::array<double, kMotorRoles> limit_torque_cost{};  ///< [N m s]
  /// [J] ∫ τ_limit φ̇ dt: what the joint's limit stop took out (negative: its damper) or gave back.
  std::array<double, kMotorRoles> limit_work{};
};

/// [J] the work the ground did on each heel and toe point (ContactPointId), ∫ F·v dt: its
/// dampers and sliding friction take energy out, its springs give back what they stored. Which
/// point loses most says how a gait lands (heel strike, foot slap, toe-off).
using ContactWork = std::array<double, biped2d::kContactPoints>;

/// Where a trial's energy went (2D) [J]: the walker's mechanical energy (kinetic plus
/// potential) at its start and end against the motors' and the limit stops' net work. Nothing
/// else does work on the walker but the ground, so the rest is the contacts': their dampers and
/// sliding friction take energy out, their springs hold a few joules at most (F² / 2k).
/// `ground` is the same measured point by point (ContactWork); the two differ by the
/// integrator's energy error.
struct EnergyLedger {
  double start = 0.0, end = 0.0;
  double motors = 0.0;  ///< Σ MotorCosts::net_work
  double limits = 0.0;  ///< Σ MotorCosts::limit_work
  /// 3D: the passive ankle roll springs' and the hip coupling's net work (zero in 2D).
  double passive = 0.0;
  /// 3D: the semi-implicit step's own loss (biped3d::StepInfo::integrator_loss; zero in 2D,
  /// whose integrator's error stays in the remainder).
  double integrator = 0.0;
  double ground = 0.0;  ///< Σ ContactWork (3D: over the eight contact spheres)
  double contacts() const { return end - start - motors - limits - passive + integrator; }
};
EnergyLedger energy_ledger(const biped2d::Params& params, const biped2d::State& start,
                           const biped2d::State& end, const MotorCosts& motors, const ContactWork& ground);

struct TrialResult {
  double distance = 0.0;        ///< [m] hip x travelled (to the last good step if diverged)
  double fitness = 0.0;         ///< the distance; a diverged trial scores at most 0
  TrialEnd end = TrialEnd::kRunning;
  FallReason fall_reason = FallReason::kNone;
  double time = 0.0;            ///< [s] simulated
  long long integration_steps = 0;
  double torque_cost = 0.0;     ///< [N m s] Σ ∫|τ| dt over the six motors (eq. 4), and the limits with TrialConfig::limits_in_budget; [J] Σ ∫|τ φ̇| dt with TrialConfig::budget_counts_work, Σ ∫max(0, τ φ̇) dt with budget_counts_only_positive_work too, ∫max(0, Σ τ φ̇) dt with budget_pools_motor_power
  double positive_work = 0.0;   ///< [J] Σ ∫ max(0, τ φ̇) dt over the six motors
  double cmt = 0.0;             ///< mechanical cost of transport W⁺ / (m g d) (§3.3)
  /// [J] ∫ max(0, Σ τ φ̇) dt: the positive part of the motors' summed power, as if they drew on
  /// one supply that takes back what a braking joint gives (regenerative drives). The paper
  /// defines W⁺ only in words (§3.3); SPEC §7 and `positive_work` charge each joint's positive
  /// power alone, which is never less. A diagnostic of how much the definition could matter;
  /// in a budget only with TrialConfig::budget_pools_motor_power, an experiment [A].
  double pooled_positive_work = 0.0;
  double cmt_pooled = 0.0;      ///< pooled_positive_work / (m g d)
  int heel_strikes = 0;         ///< foot touchdowns after the start (steps)
  double step_length = 0.0;     ///< [m] mean ankle-to-ankle distance at touchdown
  double speed = 0.0;           ///< [m/s] distance / time
  double double_stance_percent = 0.0;  ///< time with both feet down, first to last touchdown
  double max_knee_hyperextension = 0.0;   ///< [rad] largest knee angle above 0 (SPEC §1.4)
  double mean_stance_knee_hyperextension = 0.0;  ///< [rad] time average over stance
  double longest_flight = 0.0;  ///< [s] the longest phase with both feet off (survived, or the fatal one)
  MotorCosts motors;  ///< the cost by motor
  ContactWork contact_work{};  ///< the ground's work on each heel and toe point (2D)
  /// Its tangential part, along the ground under the point (biped2d/contact.hpp's frame): the
  /// stick spring-damper and the sliding friction; the rest is the normal spring-damper's.
  ContactWork contact_work_tangential{};

  bool fell() const { return end == TrialEnd::kFell; }
};

/// A trial's state in a few words, for the corner of a scene or a video: "walking", "fell: the
/// hip sank too low", "budget spent", "time cap".
std::string status_words(const TrialResult& r);

/// Where a 2D trial's positive motor work W⁺ (the numerator of Cmt, §3.3) went [J]. In steady
/// walking all of it is lost again: in the ground's heel and toe spring-dampers (mostly as a
/// foot lands: the strike), in the motors' own negative work (a motor that brakes), or in the
/// joint-limit stops; the rest stays as the walker's energy (the start from rest, the
/// terrain's net climb) or is the integrator's error. The ground's part needs
/// TrialConfig::measure_contact_work (without it the rest holds it too).
struct WorkDestination {
  double positive = 0.0;           ///< Σ MotorCosts::positive_work
  double ground_heels = 0.0;       ///< −Σ contact_work at the heels
  double ground_toes = 0.0;        ///< −Σ contact_work at the toes
  double ground_tangential = 0.0;  ///< −Σ contact_work_tangential: the part of the two above that is tangential
  double motors_braking = 0.0;     ///< Σ (positive_work − net_work)
  double limits = 0.0;             ///< −Σ MotorCosts::limit_work
  double rest() const { return positive - ground_heels - ground_toes - motors_braking - limits; }
  /// Sums and scalings, for means over trials and shares per metre.
  WorkDestination& operator+=(const WorkDestination& o) {
    positive += o.positive;
    ground_heels += o.ground_heels;
    ground_toes += o.ground_toes;
    ground_tangential += o.ground_tangential;
    motors_braking += o.motors_braking;
    limits += o.limits;
    return *this;
  }
  WorkDestination operator*(double factor) const {
    return {positive * factor,       ground_heels * factor,   ground_toes * factor,
            ground_tangential * factor, motors_braking * factor, limits * factor};
  }
};
WorkDestination where_work_went(const TrialResult& result);

/// The gait bookkeeping both trials keep (SPEC §7): touchdowns and their step lengths, double
/// stance from the first touchdown to the last, and stance-knee hyperextension over time.
class GaitTally {
 public:
  /// A foot that was in the air touched down at `time`, `step_length` [m] from the other foot.
  void touchdown(double time, double step_length, TrialResult& result) {
    ++result.heel_strikes;
    step_length_sum_ += step_length;
    if (first_strike_time_ < 0.0) first_strike_time_ = time;
    last_strike_time_ = time;
    double_stance_at_last_strike_ = double_stance_time_;
  }
  /// One step of `h` [s], after its touchdowns.
  void advance(double h, bool both_feet_down, bool both_feet_off, double stance_knee_angle) {
    if (first_strike_time_ >= 0.0 && both_feet_down) double_stance_time_ += h;
    stance_knee_hyperextension_integral_ += std::max(0.0, stance_knee_angle) * h;
    flight_time_ = both_feet_off ? flight_time_ + h : 0.0;
    longest_flight_ = std::max(longest_flight_, flight_time_);
  }
  /// [s] how long both feet have been off the ground, as of the last step (0 if one is down).
  double flight_time() const { return flight_time_; }
  /// The flight rule (paper §2.4) with TrialConfig::flight_tolerance, for steps of `h`: half a
  /// step's slack so that summed steps do not round a tolerated flight into a fall; at 0, the
  /// first step in flight falls.
  bool in_fatal_flight(double tolerance, double h) const { return flight_time_ > tolerance + 0.5 * h; }
  /// Fills the result's derived fields from the trial's time [s], distance [m] and mass [kg].
  void finish(TrialResult& r, double time, double distance, double mass, double gravity) const {
    r.time = time;
    r.distance = distance;
    r.fitness = r.fall_reason == FallReason::kDiverged ? std::min(0.0, r.distance) : r.distance;
    r.speed = r.time > 0.0 ? r.distance / r.time : 0.0;
    r.cmt = cost_of_transport(r.positive_work, mass, gravity, r.distance);
    r.cmt_pooled = cost_of_transport(r.pooled_positive_work, mass, gravity, r.distance);
    r.step_length = r.heel_strikes > 0 ? step_length_sum_ / r.heel_strikes : 0.0;
    const double strides = last_strike_time_ - first_strike_time_;
    r.double_stance_percent = strides > 0.0 ? 100.0 * double_stance_at_last_strike_ / strides : 0.0;
    r.mean_stance_knee_hyperextension = r.time > 0.0 ? stance_knee_hyperextension_integral_ / r.time : 0.0;
    r.longest_flight = longest_flight_;
  }

 private:
  double step_length_sum_ = 0.0;
  double first_strike_time_ = -1.0;
  double double_stance_time_ = 0.0;  ///< since the first touchdown
  double double_stance_at_last_strike_ = 0.0;
  double last_strike_time_ = -1.0;
  double stance_knee_hyperextension_integral_ = 0.0;
  double flight_time_ = 0.0;
  double longest_flight_ = 0.0;
};

/// The end rules after a step that did not diverge (SPEC §5), shared by the 2D and 3D trials:
/// a fall first, then the spent budget, then the time cap (summed steps round down, so the cap
/// counts from half a step before it).
inline void end_after_step(FallReason fall, double time, double time_step, const TrialConfig& config,
                           TrialResult& result) {
  if (fall != FallReason::kNone) {
    result.end = TrialEnd::kFell;
    result.fall_reason = fall;
  } else if (result.torque_cost >= config.torque_budget) {
    result.end = TrialEnd::kBudgetSpent;
  } else if (time >= config.max_time - 0.5 * time_step) {
    result.end = TrialEnd::kTimeLimit;
  }
}

/// How a trial started from a given state takes that state's heel and toe contacts.
enum class StartContacts {
  /// Settled where they are, anchored afresh (biped2d::settle_contacts): a state put on the
  /// ground by hand or read from a file.
  kSettled,
  /// As the state recorded them, the sticking points' anchors and the last forces included: a
  /// state taken from a running trial (the desktop's Branch here) goes on as that trial would.
  kRecorded,
};

class Trial2D {
 public:
  /// `params` and `terrain` must outlive the trial; the controller is copied. Starts from the
  /// static stance of `config`.
  Trial2D(const biped2d::Params& params, const terrain::Terrain2D& terrain,
          const control::Controller& controller, const TrialConfig& config);
  /// Starts from a given state instead, its contacts as `contacts` says.
  Trial2D(const biped2d::Params& params, const terrain::Terrain2D& terrain,
          const control::Controller& controller, const TrialConfig& config, biped2d::State initial,
          StartContacts contacts = StartContacts::kSettled);
  // A temporary model or terrain would dangle: refused at compile time.
  Trial2D(biped2d::Params&&, const terrain::Terrain2D&, const control::Controller&,
          const TrialConfig&, biped2d::State = {}, StartContacts = StartContacts::kSettled) = delete;
  Trial2D(const biped2d::Params&, terrain::Terrain2D&&, const control::Controller&,
          const TrialConfig&, biped2d::State = {}, StartContacts = StartContacts::kSettled) = delete;

  /// One integration step; does nothing once finished. `external` adds generalised forces.
  void step(const biped2d::Vec9* external = nullptr);
  /// Steps until the trial ends.
  void run();
  bool finished() const { return result_.end != TrialEnd::kRunning; }

  /// The result so far (final once finished()).
  TrialResult result() const;
  const biped2d::State& state() const { return state_; }
  int stance() const { return stance_.stance(); }
  const biped2d::StepInfo& last_step() const { return info_; }
  const control::Controller& controller() const { return controller_; }
  /// Replaces the controller mid-trial (GUI edits); the trial goes on.
  void set_controller(const control::Controller& controller) { controller_ = controller; }
  const biped2d::Params& params() const { return params_; }
  const terrain::Terrain2D& terrain() const { return terrain_; }
  const TrialConfig& config() const { return config_; }

 private:
  FallReason check_fall() const;
  void judge_strikes(const biped2d::State& before);
  void account(const biped2d::State& before);

  const biped2d::Params& params_;
  const terrain::Terrain2D& terrain_;
  control::Controller controller_;
  TrialConfig config_;
  biped2d::State state_;
  control::biped2d_inputs::StanceTracker stance_;
  biped2d::StepInfo info_{};
  double start_x_ = 0.0;
  TrialResult result_;
  GaitTally gait_;
  // TrialConfig::max_collision_angle: strikes so far, those exempt (a trial from the standing
  // stance: its first), each foot's last lift-off [s], and whether a strike broke the rule.
  int strikes_ = 0;
  int exempt_strikes_ = 0;
  std::array<double, 2> lift_off_time_{0.0, 0.0};
  bool steep_collision_ = false;
};

/// Convenience: one trial on a fresh terrain of the paper's generator.
TrialResult run_trial(const biped2d::Params& params, const control::Controller& controller,
                      const TrialConfig& config, std::uint64_t terrain_seed, double roughness);

}  // namespace walklab::trial

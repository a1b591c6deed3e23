#pragma once
// Step-to-step transitions of the 2D walker: how each step hands the body over from the trailing
// leg to the leading one. In dynamic walking this is where the cost of transport is decided
// (Kuo 2002; Donelan, Kram & Kuo 2002; Ruina, Bertram & Srinivasan 2005): the heel strike
// redirects the centre of mass's velocity from one pendular arc to the next and takes energy out,
// and the trailing ankle's push-off has to put it back. A push-off just before the strike does
// it at up to a quarter of the cost of one after it (4 cos⁴α times less).
//
// The recorder cuts a trial into steps at toe-offs (the trailing foot leaving the ground, where
// the controller's stance switches, SPEC §4) and measures, for each, what the strike and the
// push-off did. Next to it, simplest_walker_cost gives the simplest walking model's cost at the
// same speed, step and inter-leg angle: a reference, not a bound (a walker with feet meets the
// ground through heel and toe, closer together than its ankles, and its strike turns the body
// through less than the legs' angle; the paper's FIL walkers cost less than the model's
// pre-emptive figure for their speed and step).
#include <array>
#include <vector>

#include "biped2d/kinematics.hpp"
#include "biped2d/params.hpp"
#include "trial/evaluate.hpp"
#include "trial/trial2d.hpp"

namespace walklab::analysis {

/// One step, from the toe-off that began it (the previous trailing foot's) over the leading
/// foot's strike to the next toe-off (this step's trailing foot's).
struct Transition {
  double start_time = 0.0;        ///< [s] the toe-off that began the step
  double strike_time = 0.0;       ///< [s] the leading foot touches down (its first touch this step)
  double toe_off_time = 0.0;      ///< [s] the trailing foot leaves the ground
  int leading_leg = 0;            ///< the leg that struck
  double step_length = 0.0;       ///< [m] ankle to ankle along x at the strike
  /// [rad] half the angle between the hip-to-ankle lines of the two legs at the strike: the
  /// simplest walking model's α.
  double half_inter_leg_angle = 0.0;
  double com_advance = 0.0;       ///< [m] the centre of mass's travel along x over the step
  biped2d::Vec2 com_velocity_at_strike{0.0, 0.0};   ///< [m/s]
  biped2d::Vec2 com_velocity_at_toe_off{0.0, 0.0};  ///< [m/s]
  /// [m/s] the centre of mass's velocity at the strike along the line from the leading foot's
  /// touching point (its heel, unless the toe lands first) to the centre of mass; negative:
  /// towards the foot. A point mass meeting a rigid leg in a plastic collision loses this part
  /// of its velocity (Ruina, Bertram & Srinivasan 2005): see point_mass_strike_loss.
  double strike_approach_along_leading_leg = 0.0;
  /// [rad] biped2d::StrikeGeometry::collision_angle at the strike.
  double collision_angle = 0.0;
  /// [J] the stance (trailing) ankle's positive work in the single support before the strike,
  /// its push-off among it.
  double stance_ankle_work_before_strike = 0.0;
  /// [J] the same ankle's positive work in the double support after the strike.
  double stance_ankle_work_after_strike = 0.0;
  /// [J] the ground's work on all four points from the strike to the toe-off: the collision's
  /// loss (negative). Needs TrialConfig::measure_contact_work; 0 without it.
  double ground_work_double_support = 0.0;
  double positive_work = 0.0;     ///< [J] all six motors' W⁺ over the step

  double duration() const { return toe_off_time - start_time; }
  /// [J] what the strike would take from a point mass of `mass` arriving as this walker's centre
  /// of mass did: ½ m u² for an approach u towards the leading foot, nothing moving away. A
  /// push-off before the strike that turns the velocity up shrinks it. A reference to compare
  /// ground_work_double_support with, not a bound: the walker's legs are no rigid strut (a knee
  /// stop can take part of the strike) and its feet meet the ground at two points.
  double point_mass_strike_loss(double mass) const;
  /// [rad] the centre of mass's velocity at the strike above the horizontal (negative: falling).
  double strike_velocity_pitch() const;
  /// [rad] the angle the centre of mass's velocity turned through from strike to toe-off.
  double redirection() const;
};

/// Watches a trial step by step. Call observe() once before the first step and after every
/// step. Steps are cut at toe-offs, read from the feet's contacts: a step runs from one toe-off
/// over the other foot's strike to the next toe-off. A step the trial ends in is not recorded,
/// nor is one in which the walker left the ground with both feet before the strike (a hop: its
/// strike is a landing, not a step-to-step transition); flights() counts those. Not
/// thread-safe; one per trial.
class TransitionRecorder {
 public:
  void observe(const trial::Trial2D& trial);
  const std::vector<Transition>& transitions() const { return transitions_; }
  /// Steps left out because both feet were off the ground before the strike.
  int flights() const { return flights_; }

 private:
  bool primed_ = false;
  bool have_start_ = false;  ///< a toe-off began the open step
  bool struck_ = false;      ///< the open step's leading foot has touched down
  int flights_ = 0;
  int stance_ = 0;
  std::array<bool, 2> touching_{true, true};
  Transition open_;
  // Cumulative values at the open step's start and strike.
  double ankle_work_at_start_ = 0.0, ankle_work_at_strike_ = 0.0;
  double ground_work_at_strike_ = 0.0, positive_work_at_start_ = 0.0;
  double com_x_at_start_ = 0.0;
  std::vector<Transition> transitions_;
};

/// The simplest walking model's cost of transport at a speed v, step length s and half
/// inter-leg angle α (Kuo 2002: a point mass on massless legs, impulsive push-off and heel
/// strike). Its heel strike alone takes ½ v² sin²(2α) a unit mass each step; a push-off along the
/// trailing leg just before the strike redirects the velocity halfway and needs only ½ v² tan² α,
/// 4 cos⁴α times less (four for short steps, about two at α = 0.55). Both over g s:
/// dimensionless, as Cmt.
struct SimplestWalkerCost {
  double pre_emptive_push_off = 0.0;  ///< push-off just before the strike (the optimum)
  double heel_strike_first = 0.0;     ///< the strike's loss, made up after it
};
SimplestWalkerCost simplest_walker_cost(double speed, double step_length, double half_inter_leg_angle,
                                        double gravity);

/// The same model's work [J] for one recorded step of a walker of the model's mass, at the step's
/// own speed (com_advance / duration) and angle: ½ m v² tan²α for the push-off just before the
/// strike, ½ m v² sin²2α for the strike's loss. What a per-step plot sets the measured push-off
/// and the ground's loss against.
struct SimplestWalkerWork {
  double pre_emptive_push_off = 0.0;  ///< [J]
  double heel_strike_first = 0.0;     ///< [J]
};
SimplestWalkerWork simplest_walker_work(const Transition& step, const biped2d::Params& params);
/// The same at the speed the centre of mass meets the ground with (|com_velocity_at_strike|),
/// the model's own v: its point mass arrives at the strike with the speed its pendular arc
/// ends with. A stiff-legged walker's centre of mass is fastest at the transition (measured,
/// session 17: 1.68 m/s at the strike for fil-work-flight.json's 1.27 m/s a step on flat
/// ground) but meets the leading leg at a shallower angle than the model's 2α, so that for such
/// walkers this figure overstates the strike's loss and the mean speed's comes close to it
/// (README, Inside one strike); Transition::point_mass_strike_loss is the arrival itself.
SimplestWalkerWork simplest_walker_work_at_strike(const Transition& step, const biped2d::Params& params);

/// A trial's transitions, averaged per step. The bounds sum each step's simplest-walker work
/// at its own speed (com_advance / duration), step and angle, over the distance the steps made.
struct TransitionSummary {
  int steps = 0;
  int flights = 0;                      ///< steps left out: a flight before the strike
  double step_length = 0.0;             ///< [m]
  double speed = 0.0;                   ///< [m/s] Σ com_advance / Σ duration
  double half_inter_leg_angle = 0.0;    ///< [rad]
  double double_support_time = 0.0;     ///< [s] strike to toe-off
  double stance_ankle_work_before_strike = 0.0;  ///< [J a step]
  double stance_ankle_work_after_strike = 0.0;   ///< [J a step]
  double ground_work_double_support = 0.0;       ///< [J a step]
  double positive_work = 0.0;                    ///< [J a step]
  double redirection = 0.0;                      ///< [rad]
  double point_mass_strike_loss = 0.0;           ///< [J a step] Transition::point_mass_strike_loss
  double strike_velocity_pitch = 0.0;            ///< [rad] Transition::strike_velocity_pitch
  double collision_angle = 0.0;                  ///< [rad] Transition::collision_angle
  double com_speed_at_strike = 0.0;              ///< [m/s] |com_velocity_at_strike|, a step's mean
  double cmt = 0.0;                     ///< Σ W⁺ / (m g Σ com_advance) over the steps
  SimplestWalkerCost simplest;          ///< the bounds for the same steps, at each step's mean speed
  SimplestWalkerCost simplest_at_strike;  ///< the same at each step's speed at the strike
};
TransitionSummary summarise(const std::vector<Transition>& transitions, const biped2d::Params& params,
                            int flights = 0);

/// One trial run to its end with a recorder watching it (the ground's work measured).
struct RecordedSteps {
  trial::TrialResult result;
  std::vector<Transition> steps;
  int flights = 0;  ///< steps left out: a flight before the strike
};
RecordedSteps record_transitions(const biped2d::Params& params, const terrain::Terrain2D& terrain,
                                 const control::Controller& controller, trial::TrialConfig config);

/// The transitions of the trials trial::evaluate runs for `spec` (the same terrains), pooled
/// over the trials that did not fall, in trial order: the same for any thread count. Each trial
/// is run again here with the recorder (and the ground's work measured), on spec.threads threads.
TransitionSummary evaluate_transitions(const biped2d::Params& params, const control::Controller& controller,
                                       const trial::EvaluationSpec& spec);

}  // namespace walklab::analysis

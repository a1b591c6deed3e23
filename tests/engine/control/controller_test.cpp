// The linear reactive controller (paper §2.4, Appendix B; SPEC §4).
#include "control/controller.hpp"

#include <gtest/gtest.h>

#include "biped2d/dynamics.hpp"
#include "biped2d/joints.hpp"
#include "control/biped2d_inputs.hpp"
#include "control/renormalise.hpp"
#include "core/random.hpp"

namespace walklab::control {
namespace {

namespace in = biped2d_inputs;

TEST(Controller, NormalisationMapsEveryRangeToPlusMinusOne) {
  const Normalisation n = in::default_normalisation();
  for (int i = 0; i < in::kInputCount; ++i) {
    if (!n.scaled[i]) continue;
    EXPECT_NEAR(n.scale[i] * n.min[i] + n.shift[i], -1.0, 1e-12) << in::kInputNames[i];
    EXPECT_NEAR(n.scale[i] * n.max[i] + n.shift[i], 1.0, 1e-12) << in::kInputNames[i];
  }
  // The knee range [-π/2, 0] (Table 2): its middle maps to 0.
  EXPECT_NEAR(n.scale[in::kStanceKneeAngle] * (-M_PI / 4) + n.shift[in::kStanceKneeAngle], 0.0, 1e-12);
  EXPECT_FALSE(n.scaled[in::kBias]);
}

TEST(Controller, NetworkOutputIsTheHandSumOfConnectedWeightedInputs) {
  Controller c = in::make_controller(Topology::kFIL);
  Rng rng(3);
  std::array<double, kMaxInputs> raw{};
  for (int i = 0; i < in::kInputCount; ++i) raw[i] = rng.uniform(-1, 1);
  raw[in::kBias] = 1.0;
  for (int n = 0; n < c.network_count; ++n)
    for (int i = 0; i < c.input_count; ++i) c.networks[n].walk[i] = rng.uniform(-50, 50);
  c.networks[2].mask[in::kSwingAnkleRate] = false;  // a pruned link does not count
  std::array<NetworkOutput, kMaxNetworks> out;
  c.evaluate(raw, 10.0, out);
  for (int n = 0; n < c.network_count; ++n) {
    double hand = 0.0;
    for (int i = 0; i < c.input_count; ++i)
      if (c.networks[n].mask[i]) hand += c.networks[n].walk[i] * (c.normalisation.scale[i] * raw[i] + c.normalisation.shift[i]);
    const double total = out[n].torque - out[n].damping * out[n].rate;  // eq. (5)
    EXPECT_NEAR(total, hand, 1e-9) << "network " << n;
  }
}

TEST(Controller, GaitInitiationBlendsLinearlyFromInitToWalk) {
  Controller c = in::make_controller(Topology::kLPD);
  c.t_init = 1.0;
  c.networks[0].init[in::kBias] = 10.0;
  c.networks[0].walk[in::kBias] = 30.0;
  EXPECT_DOUBLE_EQ(c.weight(0, in::kBias, 0.0), 10.0);
  EXPECT_DOUBLE_EQ(c.weight(0, in::kBias, 0.25), 15.0);
  EXPECT_DOUBLE_EQ(c.weight(0, in::kBias, 1.0), 30.0);
  EXPECT_DOUBLE_EQ(c.weight(0, in::kBias, 7.0), 30.0);
}

TEST(Controller, PdGainsRoundTripThroughLpdWeights) {
  Controller c = in::make_controller(Topology::kLPD);
  for (int n = 0; n < in::kNetworkCount; ++n) {
    const in::PdGains g{in::kPaperKp[n], in::kPaperKd[n], 0.1 * n - 0.2};
    in::set_pd_weights(c, n, g);
    const in::PdGains back = in::pd_gains(c, n);
    EXPECT_NEAR(back.kp, g.kp, 1e-9);
    EXPECT_NEAR(back.kd, g.kd, 1e-9);
    EXPECT_NEAR(back.set_point, g.set_point, 1e-12);
  }
  // The network then is that PD controller: τ = kp (set - φ) - kd φ̇ at any angle and rate.
  std::array<double, kMaxInputs> raw{};
  raw[in::kStanceKneeAngle] = -0.3;
  raw[in::kStanceKneeRate] = 1.5;
  raw[in::kBias] = 1.0;
  std::array<NetworkOutput, kMaxNetworks> out;
  c.evaluate(raw, 5.0, out);
  const auto& knee = out[in::kStanceKneeNetwork];
  EXPECT_NEAR(knee.torque - knee.damping * knee.rate, 300.0 * (0.0 - (-0.3)) - 15.0 * 1.5, 1e-9);
  EXPECT_NEAR(knee.damping, 15.0, 1e-12);
}

TEST(Controller, AngleModeTracksTheNetworkSumAsDesiredAngle) {
  Controller c = in::make_controller(Topology::kLPD, OutputMode::kAngle);
  Network& net = c.networks[in::kSwingKneeNetwork];
  net.kp = 50.0;
  net.kd = 2.0;
  net.walk[in::kBias] = -0.4;  // desired swing knee angle
  std::array<double, kMaxInputs> raw{};
  raw[in::kSwingKneeAngle] = -0.1;
  raw[in::kSwingKneeRate] = 0.5;
  raw[in::kBias] = 1.0;
  std::array<NetworkOutput, kMaxNetworks> out;
  c.evaluate(raw, 1.0, out);
  const auto& o = out[in::kSwingKneeNetwork];
  EXPECT_NEAR(o.torque - o.damping * o.rate, 50.0 * (-0.4 - (-0.1)) - 2.0 * 0.5, 1e-12);
}

TEST(Controller, AngleModePdEquivalentMatchesTheNetworkTorque) {
  Controller c = in::make_controller(Topology::kLPD, OutputMode::kAngle);
  Network& net = c.networks[in::kStanceAnkleNetwork];
  net.kp = 80.0;
  net.kd = 3.0;
  net.walk[in::kStanceAnkleAngle] = 0.2;
  net.walk[in::kStanceAnkleRate] = -0.5;
  net.walk[in::kBias] = 0.1;
  const in::PdGains g = in::pd_gains(c, in::kStanceAnkleNetwork);
  std::array<double, kMaxInputs> raw{};
  raw[in::kBias] = 1.0;
  for (double angle : {-0.3, 0.25})
    for (double rate : {-2.0, 1.0}) {
      raw[in::kStanceAnkleAngle] = angle;
      raw[in::kStanceAnkleRate] = rate;
      std::array<NetworkOutput, kMaxNetworks> out;
      c.evaluate(raw, 1.0, out);
      const auto& o = out[in::kStanceAnkleNetwork];
      EXPECT_NEAR(o.torque - o.damping * o.rate, g.kp * (g.set_point - angle) - g.kd * rate, 1e-9);
    }
}

TEST(Controller, HipTorquesOfEquation6ActOnTheUpperBodyAsNetwork1Alone) {
  std::array<NetworkOutput, kMaxNetworks> out{};
  out[in::kUpperBodyNetwork].torque = 37.0;
  out[in::kInterLegNetwork].torque = -112.0;
  for (int stance : {biped2d::kRight, biped2d::kLeft}) {
    const biped2d::MotorCommand m = in::actuate(out, stance);
    biped2d::Vec9 generalised = biped2d::Vec9::Zero();
    for (int leg = 0; leg < 2; ++leg)
      biped2d::add_joint_torque(biped2d::kBodyAngle, biped2d::thigh_coordinate(leg), m.torque.hip[leg], generalised);
    // The body angle is counter-clockwise and the lean forward-positive: the body feels -τ1.
    EXPECT_NEAR(generalised[biped2d::kBodyAngle], -37.0, 1e-12);
    EXPECT_NEAR(m.torque.hip[1 - stance], -112.0, 1e-12);  // swing hip: τ2
  }
}

TEST(Controller, RsilHasExactlyTheFifteenNonLocalLinksOfTable3) {
  const Controller c = in::make_controller(Topology::kRSIL);
  int non_local = 0;
  std::array<int, in::kNetworkCount> per_network{};
  for (int n = 0; n < c.network_count; ++n)
    for (int i = 0; i < c.input_count; ++i)
      if (c.networks[n].mask[i] && c.prunable(n, i)) {
        ++non_local;
        ++per_network[n];
      }
  EXPECT_EQ(non_local, 15);
  EXPECT_EQ(per_network, (std::array<int, 6>{4, 4, 0, 0, 7, 0}));  // paper §3.2
  EXPECT_TRUE(c.networks[in::kStanceAnkleNetwork].mask[in::kInterLegRate]);
  EXPECT_FALSE(c.networks[in::kStanceKneeNetwork].mask[in::kSwingAnkleRate]);
}

// A FIL or LPD walker with a link pruned or added by hand is a SIL (its file must say so to load);
// a SIL or RSIL takes any mask.
TEST(Controller, LinksOffTheFixedMasksMakeASil) {
  Controller fil = in::make_controller(Topology::kFIL);
  EXPECT_TRUE(links_match_topology(fil));
  fil.networks[in::kStanceAnkleNetwork].mask[in::kInterLegAngle] = false;
  EXPECT_FALSE(links_match_topology(fil));
  EXPECT_EQ(topology_of_links(fil), Topology::kSIL);
  Controller lpd = in::make_controller(Topology::kLPD);
  EXPECT_EQ(topology_of_links(lpd), Topology::kLPD);
  lpd.networks[in::kUpperBodyNetwork].mask[in::kSwingKneeRate] = true;
  EXPECT_EQ(topology_of_links(lpd), Topology::kSIL);
  Controller rsil = in::make_controller(Topology::kRSIL);
  rsil.networks[in::kInterLegNetwork].mask[in::kStanceKneeAngle] = false;
  EXPECT_EQ(topology_of_links(rsil), Topology::kRSIL);
}

// The words for a hand edit count what changed, and a walker changed in name only has none.
TEST(Controller, DescribeEditsCountsWeightsLinksAndTheStart) {
  const Controller before = in::make_controller(Topology::kFIL);
  Controller after = before;
  EXPECT_EQ(describe_edits(before, after), "");
  after.name = "renamed";
  after.provenance.command = "another";
  EXPECT_EQ(describe_edits(before, after), "");
  after.networks[0].walk[in::kBias] += 1.0;
  after.networks[1].init[in::kBodyAngle] -= 2.0;
  after.networks[2].mask[in::kSwingAnkleRate] = false;
  after.networks[2].walk[in::kSwingAnkleRate] = 5.0;  // a pruned link's weight is no change
  after.t_init = 0.5;
  EXPECT_EQ(describe_edits(before, after), "2 weights changed, 1 link pruned, t_init changed");
  EXPECT_EQ(describe_edits(after, before), "2 weights changed, 1 link added, t_init changed");
  // Named, as `walklab controller edit` names links, while there are few enough of a kind.
  const std::string hip = after.network_names[0], knee = after.network_names[1], ankle = after.network_names[2];
  EXPECT_EQ(describe_edits(before, after, 2),
            "2 weights changed (" + hip + ".bias, " + knee + "." + after.input_names[in::kBodyAngle] +
                "), 1 link pruned (" + ankle + "." + after.input_names[in::kSwingAnkleRate] + "), t_init changed");
  EXPECT_EQ(describe_edits(before, after, 1),
            "2 weights changed, 1 link pruned (" + ankle + "." + after.input_names[in::kSwingAnkleRate] +
                "), t_init changed");
  // An angle-mode network's gains are no link: counted, never named.
  Controller angle = before;
  angle.output = OutputMode::kAngle;
  Controller tuned = angle;
  tuned.networks[1].kp += 1.0;
  EXPECT_EQ(describe_edits(angle, tuned, 12), "1 network's PD gains changed");
}

// Two walkers' links compare link by link: the RSIL keeps 15 of FIL's 78 prunable links, LPD
// none; walkers with other networks or inputs do not compare, and say why.
TEST(Controller, CompareLinksCountsWhatEachKeeps) {
  const Controller fil = in::make_controller(Topology::kFIL), rsil = in::make_controller(Topology::kRSIL),
                   lpd = in::make_controller(Topology::kLPD);
  EXPECT_EQ(why_not_comparable(rsil, fil), "");
  const LinkComparison r = compare_links(rsil, fil);
  EXPECT_EQ(r.in_both, 15);
  EXPECT_EQ(r.only_here, 0);
  EXPECT_EQ(r.only_there, 63);
  const LinkComparison f = compare_links(fil, rsil);
  EXPECT_EQ(f.only_here, 63);
  EXPECT_EQ(f.only_there, 0);
  const LinkComparison l = compare_links(lpd, fil);
  EXPECT_EQ(l.in_both + l.only_here, 0);
  EXPECT_EQ(l.only_there, 78);
  Controller other = fil;
  other.model = "3d";
  EXPECT_EQ(why_not_comparable(fil, other), "one is a 2d walker, the other a 3d walker");
  other = fil;
  other.input_names[3] = "something_else";
  EXPECT_NE(why_not_comparable(fil, other).find("input 4"), std::string::npos);
  other = fil;
  other.network_count = 5;
  EXPECT_NE(why_not_comparable(fil, other).find("networks differ"), std::string::npos);
}

// The links a run's bootstrap switches off: an LPD run from a FIL walker drops all 78 non-local
// links, an RSIL run from it the 63 outside Table 3's; a FIL run from an LPD walker drops
// none, and a SIL run keeps its seed's links whatever they are.
TEST(Controller, LinksDroppedByBootstrapAreThoseOutsideTheRunsMask) {
  const Controller fil = in::make_controller(Topology::kFIL), lpd = in::make_controller(Topology::kLPD);
  EXPECT_EQ(links_dropped_by_bootstrap(fil, Topology::kLPD), 78);
  EXPECT_EQ(links_dropped_by_bootstrap(fil, Topology::kRSIL), 63);
  EXPECT_EQ(links_dropped_by_bootstrap(lpd, Topology::kFIL), 0);
  Controller hand_pruned = fil;
  hand_pruned.networks[0].mask[in::kSwingKneeRate] = false;  // a SIL now, by its links
  EXPECT_EQ(links_dropped_by_bootstrap(hand_pruned, Topology::kSIL), 0);
  EXPECT_EQ(links_dropped_by_bootstrap(hand_pruned, Topology::kLPD), 77);
  // And the links it switches on: FIL from LPD (§2.7.4) the 78, from the hand-pruned FIL its
  // one pruned link; none where the seed's links are kept or already the mask's.
  EXPECT_EQ(links_added_by_bootstrap(lpd, Topology::kFIL), 78);
  EXPECT_EQ(links_added_by_bootstrap(hand_pruned, Topology::kFIL), 1);
  EXPECT_EQ(links_added_by_bootstrap(hand_pruned, Topology::kSIL), 0);
  EXPECT_EQ(links_added_by_bootstrap(fil, Topology::kFIL), 0);
  EXPECT_EQ(links_added_by_bootstrap(fil, Topology::kLPD), 0);
}

// A hand-edited walker keeps its source's run (seed, generation) and history in the note; the
// source's fitness no longer describes it once its weights changed.
TEST(Controller, EditedProvenanceKeepsTheLineageAndDropsTheFitness) {
  Provenance source{"walklab evolve --seed 7", 7, 364, 17.08, "three terrains"};
  const Provenance renamed = edited_provenance(source, "walklab controller edit --name x", "renamed from a.json", false);
  EXPECT_EQ(renamed.fitness, 17.08);
  EXPECT_EQ(renamed.note, "renamed from a.json (made by: walklab evolve --seed 7); three terrains");
  const Provenance edited = edited_provenance(source, "desktop", "2 weights changed from a.json", true);
  EXPECT_EQ(edited.command, "desktop");
  EXPECT_EQ(edited.seed, 7u);
  EXPECT_EQ(edited.generation, 364);
  EXPECT_EQ(edited.fitness, 0.0);
  EXPECT_EQ(edited.note,
            "2 weights changed from a.json (made by: walklab evolve --seed 7); its fitness there 17.08 m, "
            "before the edits; three terrains");
}

TEST(Controller, ParameterCountsAreThePapers) {
  EXPECT_EQ(in::make_controller(Topology::kLPD).parameter_count(), 43);   // §2.7.1
  EXPECT_EQ(in::make_controller(Topology::kFIL).parameter_count(), 199);  // §2.7.1
}

TEST(Controller, RenormalisingKeepsEveryOutput) {
  Controller c = in::make_controller(Topology::kFIL);
  Rng rng(9);
  for (int n = 0; n < c.network_count; ++n)
    for (int i = 0; i < c.input_count; ++i) {
      c.networks[n].walk[i] = rng.uniform(-100, 100);
      c.networks[n].init[i] = rng.uniform(-100, 100);
    }
  c.t_init = 0.5;
  Normalisation other = c.normalisation;
  for (int i = 0; i < in::kBodyRate + 7; ++i) other.set_range(i, rng.uniform(-3, -0.5), rng.uniform(0.2, 4));
  const Controller d = renormalise(c, other);
  for (double t : {0.1, 2.0}) {
    std::array<double, kMaxInputs> raw{};
    for (int i = 0; i < in::kInputCount; ++i) raw[i] = rng.uniform(-2, 2);
    raw[in::kBias] = 1.0;
    std::array<NetworkOutput, kMaxNetworks> a, b;
    c.evaluate(raw, t, a);
    d.evaluate(raw, t, b);
    for (int n = 0; n < c.network_count; ++n)
      EXPECT_NEAR(a[n].torque - a[n].damping * a[n].rate, b[n].torque - b[n].damping * b[n].rate, 1e-9);
  }
}

TEST(StanceTracker, FollowsSingleSupportAndPicksTheTrailingLegInDoubleSupport) {
  const biped2d::Params p;
  biped2d::State s;
  in::StanceTracker tracker;
  EXPECT_EQ(tracker.stance(), biped2d::kRight);  // the start: right leg stance [A]
  s.contacts[biped2d::kLeftHeel].touching = true;
  EXPECT_EQ(tracker.update(p, s), biped2d::kLeft);
  // Double support with the right leg stepped ahead: the left (trailing) leg stays stance.
  s.q[biped2d::kRightThighAngle] = s.q[biped2d::kRightShankAngle] = 0.3;
  s.q[biped2d::kLeftThighAngle] = s.q[biped2d::kLeftShankAngle] = -0.3;
  s.contacts[biped2d::kRightHeel].touching = true;
  EXPECT_EQ(tracker.update(p, s), biped2d::kLeft);
  // The left leg's push-off: as it lifts, the right becomes stance.
  s.contacts[biped2d::kLeftHeel].touching = false;
  EXPECT_EQ(tracker.update(p, s), biped2d::kRight);
  // Flight keeps the last stance.
  s.contacts[biped2d::kRightHeel].touching = false;
  EXPECT_EQ(tracker.update(p, s), biped2d::kRight);
  // Double support with the right leg behind: right is stance.
  s.q[biped2d::kRightThighAngle] = s.q[biped2d::kRightShankAngle] = -0.3;
  s.q[biped2d::kLeftThighAngle] = s.q[biped2d::kLeftShankAngle] = 0.3;
  s.contacts[biped2d::kRightToe].touching = s.contacts[biped2d::kLeftHeel].touching = true;
  EXPECT_EQ(tracker.update(p, s), biped2d::kRight);
}

TEST(Inputs, ReadInputsSwapsStanceAndSwing) {
  biped2d::State s;
  s.q[biped2d::kBodyAngle] = -0.1;  // leaning forward
  s.q[biped2d::kRightThighAngle] = 0.3;
  s.q[biped2d::kRightShankAngle] = 0.1;
  s.q[biped2d::kLeftThighAngle] = -0.2;
  const auto right = in::read_inputs(s, biped2d::kRight), left = in::read_inputs(s, biped2d::kLeft);
  EXPECT_NEAR(right[in::kBodyAngle], 0.1, 1e-12);
  EXPECT_NEAR(right[in::kStanceThighAngle], 0.3, 1e-12);
  EXPECT_NEAR(right[in::kInterLegAngle], -0.5, 1e-12);
  EXPECT_NEAR(left[in::kInterLegAngle], 0.5, 1e-12);
  EXPECT_NEAR(right[in::kStanceKneeAngle], -0.2, 1e-12);
  EXPECT_NEAR(left[in::kSwingKneeAngle], -0.2, 1e-12);
  EXPECT_EQ(right[in::kBias], 1.0);
}

}  // namespace
}  // namespace walklab::control

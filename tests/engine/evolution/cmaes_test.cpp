// CMA-ES (evolution/cmaes.hpp): known answers on test functions, and the genome coding.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include "control/biped2d_inputs.hpp"
#include "core/random.hpp"
#include "evolution/cmaes.hpp"
#include "evolution/operators.hpp"
#include "io/controller_json.hpp"

namespace walklab::evolution {
namespace {

namespace in = control::biped2d_inputs;

// Runs CMA-ES minimising f from m0 for at most `generations`; returns the generations it took to
// reach f(mean) < target (or -1) and leaves the final state in `out`.
template <class F>
int minimise(F f, Eigen::VectorXd m0, double sigma0, int lambda, int generations, double target, CmaesState& out) {
  CmaesState s = cmaes_start(m0, sigma0);
  for (int g = 0; g < generations; ++g) {
    const Eigen::MatrixXd root = cmaes_square_root(s);
    std::vector<Eigen::VectorXd> samples;
    std::vector<double> values;
    for (int k = 0; k < lambda; ++k) {
      samples.push_back(cmaes_sample(s, root, derive_seed(3, static_cast<std::uint64_t>(g), static_cast<std::uint64_t>(k), 5)));
      values.push_back(f(samples.back()));
    }
    std::vector<int> rank(static_cast<std::size_t>(lambda));
    std::iota(rank.begin(), rank.end(), 0);
    std::stable_sort(rank.begin(), rank.end(), [&](int a, int b) { return values[static_cast<std::size_t>(a)] < values[static_cast<std::size_t>(b)]; });
    std::vector<Eigen::VectorXd> ranked;
    for (int i : rank) ranked.push_back(samples[static_cast<std::size_t>(i)]);
    cmaes_update(s, ranked, lambda);
    if (f(s.mean) < target) {
      out = s;
      return g + 1;
    }
  }
  out = s;
  return -1;
}

TEST(Cmaes, ConstantsAreTheTutorialsDefaults) {
  const CmaesConstants k(10, 10);
  EXPECT_EQ(k.mu, 5);
  EXPECT_NEAR(std::accumulate(k.weights.begin(), k.weights.end(), 0.0), 1.0, 1e-15);
  EXPECT_TRUE(std::is_sorted(k.weights.rbegin(), k.weights.rend()));
  EXPECT_NEAR(k.mu_eff, 3.1672, 1e-3);  // (Σw)² / Σw² for λ = 10
  EXPECT_NEAR(k.chi_n, std::sqrt(10.0) * (1 - 1 / 40.0 + 1 / 2100.0), 1e-12);
  // The tutorial's Table 1 worked by hand for n = λ = 10.
  EXPECT_NEAR(k.c_sigma, 0.28443, 1e-4);
  EXPECT_NEAR(k.d_sigma, 1.28443, 1e-4);
  EXPECT_NEAR(k.c_c, 0.29499, 1e-4);
  EXPECT_NEAR(k.c_1, 0.015284, 1e-5);
  EXPECT_NEAR(k.c_mu, 0.020153, 1e-5);
  // λ = 2, the smallest population: one parent, no rank-μ update.
  const CmaesConstants two(5, 2);
  EXPECT_EQ(two.mu, 1);
  EXPECT_DOUBLE_EQ(two.weights[0], 1.0);
  EXPECT_DOUBLE_EQ(two.c_mu, 0.0);
  EXPECT_THROW(CmaesConstants(5, 1), std::invalid_argument);
}

TEST(Cmaes, FindsTheMinimumOfAShiftedSphere) {
  const Eigen::VectorXd optimum = Eigen::VectorXd::LinSpaced(6, -2.0, 3.0);
  const auto sphere = [&](const Eigen::VectorXd& x) { return (x - optimum).squaredNorm(); };
  CmaesState s;
  const int took = minimise(sphere, Eigen::VectorXd::Zero(6), 1.0, 10, 400, 1e-12, s);
  ASSERT_GT(took, 0);
  EXPECT_LT((s.mean - optimum).norm(), 1e-5);
  EXPECT_LT(s.sigma, 1e-4);  // the step size shrank with the distance: step-size control works
}

TEST(Cmaes, LearnsTheShapeOfAnIllConditionedEllipsoid) {
  // f = Σ 10^(6 i/(n−1)) x_i²: condition number 10⁶. Without covariance adaptation the step
  // size follows the narrowest axis and progress along the widest stalls for thousands of
  // generations; with it, C approaches the inverse Hessian up to scale.
  const int n = 6;
  Eigen::VectorXd scale(n);
  for (int i = 0; i < n; ++i) scale[i] = std::pow(10.0, 6.0 * i / (n - 1));
  const auto ellipsoid = [&](const Eigen::VectorXd& x) { return x.cwiseAbs2().dot(scale); };
  CmaesState s;
  const int took = minimise(ellipsoid, Eigen::VectorXd::Ones(n), 1.0, 10, 1500, 1e-10, s);
  ASSERT_GT(took, 0);
  // C = (B D)(B D)ᵀ with B orthonormal: the columns of B D have the lengths D, C's axes.
  const Eigen::VectorXd axes = cmaes_square_root(s).colwise().norm();
  const double condition = (axes.maxCoeff() / axes.minCoeff()) * (axes.maxCoeff() / axes.minCoeff());
  EXPECT_GT(condition, 1e4);
  EXPECT_LT(condition, 1e8);
  // The widest axis of C is the flattest direction of f (x_0).
  Eigen::Index widest = 0;
  s.covariance.diagonal().maxCoeff(&widest);
  EXPECT_EQ(widest, 0);
}

TEST(Cmaes, SamplesFollowTheCovariance) {
  CmaesState s = cmaes_start(Eigen::Vector2d(1.0, -1.0), 0.5);
  s.covariance << 4.0, 1.5, 1.5, 1.0;
  const Eigen::MatrixXd root = cmaes_square_root(s);
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  Eigen::Matrix2d outer = Eigen::Matrix2d::Zero();
  const int count = 20000;
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector2d y = (cmaes_sample(s, root, static_cast<std::uint64_t>(k)) - s.mean) / s.sigma;
    sum += y;
    outer += y * y.transpose();
  }
  EXPECT_LT((sum / count).norm(), 0.05);
  EXPECT_LT((outer / count - s.covariance).cwiseAbs().maxCoeff(), 0.15);
}

TEST(GenomeCoding, RoundTripsAControllerAndScalesByTheNetworkGain) {
  Rng rng(4);
  const control::Controller lpd = random_lpd_individual(rng);
  const control::Controller fil = bootstrap_individual(lpd, control::Topology::kFIL, 0.05, rng);
  const GenomeCoding lpd_coding(lpd), fil_coding(fil);
  EXPECT_EQ(lpd_coding.dimension(), 2 * 18 + 1);  // walking and initiation weights, t_init
  EXPECT_EQ(fil_coding.dimension(), 2 * 96 + 1);

  const Eigen::VectorXd x = fil_coding.encode(fil);
  const control::Controller back = fil_coding.decode(x);
  for (int n = 0; n < fil.network_count; ++n)
    for (int i = 0; i < fil.input_count; ++i) {
      EXPECT_DOUBLE_EQ(back.networks[n].walk[i], fil.networks[n].walk[i]);
      EXPECT_DOUBLE_EQ(back.networks[n].init[i], fil.networks[n].init[i]);
    }
  EXPECT_EQ(back.t_init, fil.t_init);

  // One unit of a coordinate moves its weight by the network's gain g_n (SPEC §6).
  Eigen::VectorXd nudged = x;
  nudged[0] += 1.0;
  const control::Controller moved = fil_coding.decode(nudged);
  EXPECT_NEAR(moved.networks[0].walk[0] - fil.networks[0].walk[0], fil.mutation_scale[0], 1e-9);

  // t_init stays in [0, 2] s.
  nudged[nudged.size() - 1] = 7.0;
  EXPECT_EQ(fil_coding.decode(nudged).t_init, 2.0);
  EXPECT_THROW(fil_coding.decode(Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

// --search initiation: only W_init and t_init are coordinates; decoding never touches a walking
// weight, whatever the sample.
TEST(GenomeCoding, InitiationSearchLeavesTheWalkingWeightsAlone) {
  Rng rng(5);
  const control::Controller fil = bootstrap_individual(random_lpd_individual(rng), control::Topology::kFIL, 0.05, rng);
  const GenomeCoding coding(fil, CmaesSearch::kInitiation);
  EXPECT_EQ(coding.dimension(), 96 + 1);
  Eigen::VectorXd x = coding.encode(fil);
  x.array() += 0.3;
  const control::Controller moved = coding.decode(x);
  int init_changed = 0;
  for (int n = 0; n < fil.network_count; ++n)
    for (int i = 0; i < fil.input_count; ++i) {
      EXPECT_EQ(moved.networks[n].walk[i], fil.networks[n].walk[i]);
      init_changed += moved.networks[n].init[i] != fil.networks[n].init[i];
    }
  EXPECT_EQ(init_changed, 96);
  EXPECT_NEAR(moved.t_init, std::clamp(fil.t_init + 0.3, 0.0, 2.0), 1e-12);
  EXPECT_EQ(cmaes_search_from_string(to_string(CmaesSearch::kInitiation)), CmaesSearch::kInitiation);
  EXPECT_THROW(cmaes_search_from_string("walking"), std::invalid_argument);
}

// Angle mode (the 3D walker): each network's kp and kd are coordinates too, relative to the
// starting controller's, so that one unit is 100 % of the gain.
TEST(GenomeCoding, AngleModeSearchesThePdGainsRelativeToTheStart) {
  const control::Controller c = io::load_controller(WALKLAB_ASSET_DIR "/controllers/3d-sil.json");
  ASSERT_EQ(c.output, control::OutputMode::kAngle);
  const GenomeCoding coding(c);
  EXPECT_EQ(coding.dimension(), 2 * c.connection_count() + 2 * c.network_count + 1);
  Eigen::VectorXd x = coding.encode(c);
  const control::Controller same = coding.decode(x);
  for (int n = 0; n < c.network_count; ++n) {
    EXPECT_DOUBLE_EQ(same.networks[n].kp, c.networks[n].kp);
    EXPECT_DOUBLE_EQ(same.networks[n].kd, c.networks[n].kd);
  }
  // Doubling every coordinate doubles the gains, and negative gains are cut to 0.
  const control::Controller doubled = coding.decode(2.0 * x);
  const control::Controller negated = coding.decode(-x);
  for (int n = 0; n < c.network_count; ++n) {
    EXPECT_NEAR(doubled.networks[n].kp, 2.0 * c.networks[n].kp, 1e-9 * c.networks[n].kp);
    EXPECT_EQ(negated.networks[n].kp, 0.0);
  }
}

}  // namespace
}  // namespace walklab::evolution

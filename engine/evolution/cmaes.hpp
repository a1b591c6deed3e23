#pragma once
// CMA-ES, WalkLab's second optimiser (`evolve --optimizer cmaes`), next to the paper's evolution
// strategy (§2.7.3). The covariance matrix adaptation evolution strategy of Hansen & Ostermeier
// (2001) in the form and with the default constants of Hansen, "The CMA Evolution Strategy: A
// Tutorial" (arXiv:1604.00772, 2016), eqs. (39) to (47): weighted recombination of the best half,
// cumulative step-size adaptation, rank-one and rank-μ covariance updates.
//
// What it searches [A]: the weights of the connected links (walking and initiation) divided by
// their network's gain g_n, the ES's mutation scale before its per-network learning rate α_n
// (SPEC §6; the ES mutates by σ0 α_n g_n, and evolved α_n drift: 0.02 to 0.2 in lpd.json, so the
// same --sigma makes CMA-ES's first steps larger); t_init in seconds (σ0 = 0.05 is the ES's
// 0.05 s); in angle mode each network's kp and kd relative to the starting controller's. The
// connection mask is fixed for a run: CMA-ES does not prune, and it has no elitism (every
// generation is λ fresh samples around the mean). It minimises nothing: fitness is maximised.
//
// `CmaesSearch::kInitiation` [A, not in the paper] searches only the gait initiation (eq. 3):
// W_init and t_init, the walking weights held at the reference's. A walker that walks well but
// falls in its first steps from the static stance (most of sil.json's falls come within 2 m)
// can mend its start without the fitness trading its gait for distance.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "control/controller.hpp"

namespace walklab::evolution {

/// Which of a controller's parameters CMA-ES searches.
enum class CmaesSearch {
  kAll,         ///< walking and initiation weights, t_init, PD gains in angle mode
  kInitiation,  ///< W_init and t_init only (2D gait initiation, paper §2.6, eq. 3)
};
std::string to_string(CmaesSearch s);
/// "all" or "initiation"; throws std::invalid_argument otherwise.
CmaesSearch cmaes_search_from_string(const std::string& s);

/// The map between a controller and the coordinates CMA-ES searches. The reference controller
/// fixes which links exist and the scale of every coordinate.
class GenomeCoding {
 public:
  explicit GenomeCoding(const control::Controller& reference, CmaesSearch search = CmaesSearch::kAll);

  int dimension() const { return static_cast<int>(coordinates_.size()); }
  Eigen::VectorXd encode(const control::Controller& c) const;
  /// The reference with the coordinates' values; t_init is clamped to [0, 2] s and PD gains to
  /// ≥ 0, so encode(decode(x)) is x (up to rounding) wherever x is feasible. A clamped sample
  /// enters the update as its clamped value (a repair; with t_init = 0 at the start, as in
  /// lpd.json, about half the first samples are clamped there).
  control::Controller decode(const Eigen::VectorXd& x) const;
  const control::Controller& reference() const { return reference_; }

 private:
  enum class Kind { kWalk, kInit, kTInit, kKp, kKd };
  struct Coordinate {
    Kind kind;
    int network;
    int input;
    double scale;  ///< value = scale · x
  };
  control::Controller reference_;
  std::vector<Coordinate> coordinates_;
};

/// The state CMA-ES carries between generations: what a checkpoint holds.
struct CmaesState {
  Eigen::VectorXd mean;        ///< m, in GenomeCoding coordinates
  double sigma = 0.05;         ///< σ, the overall step size
  Eigen::MatrixXd covariance;  ///< C
  Eigen::VectorXd path_sigma;  ///< p_σ, the conjugate evolution path
  Eigen::VectorXd path_c;      ///< p_c, the evolution path
  int updates = 0;             ///< generations told so far (the h_σ correction needs it)
};

/// The tutorial's default strategy constants for dimension n and λ samples (its Table 1).
struct CmaesConstants {
  CmaesConstants(int dimension, int lambda);
  int n, lambda, mu;
  std::vector<double> weights;  ///< w_1 ≥ … ≥ w_μ > 0, Σ w = 1
  double mu_eff, c_sigma, d_sigma, c_c, c_1, c_mu, chi_n;
};

/// A new state: mean m0, step size σ0, C = I, zero paths.
CmaesState cmaes_start(const Eigen::VectorXd& mean, double sigma);

/// B D, where C = B D² Bᵀ is the eigendecomposition of the covariance: once per generation.
Eigen::MatrixXd cmaes_square_root(const CmaesState& state);

/// A sample m + σ B D z with z ~ N(0, I) drawn from `seed` (a derive_seed of the run, the
/// generation and the sample's index, so that samples depend neither on threads nor on resuming).
Eigen::VectorXd cmaes_sample(const CmaesState& state, const Eigen::MatrixXd& square_root, std::uint64_t seed);

/// One update from a generation's samples ranked best first (at least μ of them).
void cmaes_update(CmaesState& state, const std::vector<Eigen::VectorXd>& ranked, int lambda);

}  // namespace walklab::evolution

#include "evolution/cmaes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "core/random.hpp"

namespace walklab::evolution {

using control::Controller;

std::string to_string(CmaesSearch s) { return s == CmaesSearch::kInitiation ? "initiation" : "all"; }

CmaesSearch cmaes_search_from_string(const std::string& s) {
  if (s == "all") return CmaesSearch::kAll;
  if (s == "initiation") return CmaesSearch::kInitiation;
  throw std::invalid_argument("expected all or initiation, got \"" + s + "\"");
}

GenomeCoding::GenomeCoding(const Controller& reference, CmaesSearch search) : reference_(reference) {
  const bool walking_too = search == CmaesSearch::kAll;
  for (int n = 0; n < reference.network_count; ++n) {
    const control::Network& net = reference.networks[n];
    // One unit is g_n, the ES's mutation scale of this network (SPEC §6); a network without
    // a gain (never in the shipped models) falls back to raw weights.
    const double gain = reference.mutation_scale[n] > 0 ? reference.mutation_scale[n] : 1.0;
    for (int i = 0; i < reference.input_count; ++i) {
      if (!net.mask[i]) continue;
      if (walking_too) coordinates_.push_back({Kind::kWalk, n, i, gain});
      coordinates_.push_back({Kind::kInit, n, i, gain});
    }
    if (walking_too && reference.output == control::OutputMode::kAngle) {
      // PD gains relative to the reference's, as the ES mutates them [A].
      coordinates_.push_back({Kind::kKp, n, -1, net.kp > 0 ? net.kp : 1.0});
      coordinates_.push_back({Kind::kKd, n, -1, net.kd > 0 ? net.kd : 1.0});
    }
  }
  coordinates_.push_back({Kind::kTInit, -1, -1, 1.0});
}

Eigen::VectorXd GenomeCoding::encode(const Controller& c) const {
  Eigen::VectorXd x(dimension());
  for (int k = 0; k < dimension(); ++k) {
    const Coordinate& co = coordinates_[static_cast<std::size_t>(k)];
    double value = 0.0;
    switch (co.kind) {
      case Kind::kWalk: value = c.networks[co.network].walk[co.input]; break;
      case Kind::kInit: value = c.networks[co.network].init[co.input]; break;
      case Kind::kKp: value = c.networks[co.network].kp; break;
      case Kind::kKd: value = c.networks[co.network].kd; break;
      case Kind::kTInit: value = c.t_init; break;
    }
    x[k] = value / co.scale;
  }
  return x;
}

Controller GenomeCoding::decode(const Eigen::VectorXd& x) const {
  if (x.size() != dimension()) throw std::invalid_argument("GenomeCoding::decode: wrong dimension");
  Controller c = reference_;
  for (int k = 0; k < dimension(); ++k) {
    const Coordinate& co = coordinates_[static_cast<std::size_t>(k)];
    const double value = co.scale * x[k];
    switch (co.kind) {
      case Kind::kWalk: c.networks[co.network].walk[co.input] = value; break;
      case Kind::kInit: c.networks[co.network].init[co.input] = value; break;
      case Kind::kKp: c.networks[co.network].kp = std::max(0.0, value); break;
      case Kind::kKd: c.networks[co.network].kd = std::max(0.0, value); break;
      case Kind::kTInit: c.t_init = std::clamp(value, 0.0, 2.0); break;
    }
  }
  return c;
}

CmaesConstants::CmaesConstants(int dimension, int lambda_) : n(dimension), lambda(lambda_), mu(lambda_ / 2) {
  if (n < 1 || lambda < 2) throw std::invalid_argument("CMA-ES needs a dimension ≥ 1 and λ ≥ 2");
  // Tutorial eq. (49) with only the μ positive weights: w_i ∝ ln((λ+1)/2) − ln i.
  double sum = 0.0;
  for (int i = 1; i <= mu; ++i) {
    weights.push_back(std::log((lambda + 1) / 2.0) - std::log(static_cast<double>(i)));
    sum += weights.back();
  }
  double sum_sq = 0.0;
  for (double& w : weights) {
    w /= sum;
    sum_sq += w * w;
  }
  mu_eff = 1.0 / sum_sq;
  const double nd = n;
  c_sigma = (mu_eff + 2.0) / (nd + mu_eff + 5.0);
  d_sigma = 1.0 + 2.0 * std::max(0.0, std::sqrt((mu_eff - 1.0) / (nd + 1.0)) - 1.0) + c_sigma;
  c_c = (4.0 + mu_eff / nd) / (nd + 4.0 + 2.0 * mu_eff / nd);
  c_1 = 2.0 / ((nd + 1.3) * (nd + 1.3) + mu_eff);
  c_mu = std::min(1.0 - c_1, 2.0 * (mu_eff - 2.0 + 1.0 / mu_eff) / ((nd + 2.0) * (nd + 2.0) + mu_eff));
  chi_n = std::sqrt(nd) * (1.0 - 1.0 / (4.0 * nd) + 1.0 / (21.0 * nd * nd));  // E‖N(0, I)‖
}

CmaesState cmaes_start(const Eigen::VectorXd& mean, double sigma) {
  CmaesState s;
  s.mean = mean;
  s.sigma = sigma;
  s.covariance = Eigen::MatrixXd::Identity(mean.size(), mean.size());
  s.path_sigma = Eigen::VectorXd::Zero(mean.size());
  s.path_c = Eigen::VectorXd::Zero(mean.size());
  return s;
}

namespace {

// C = B D² Bᵀ. Eigenvalues are floored so that round-off never makes D imaginary.
struct Decomposition {
  Eigen::MatrixXd basis;   ///< B
  Eigen::VectorXd scales;  ///< the diagonal of D
};

Decomposition decompose(const Eigen::MatrixXd& covariance) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(covariance);
  if (solver.info() != Eigen::Success) throw std::runtime_error("CMA-ES: the covariance matrix has no eigendecomposition");
  const double floor = 1e-20 * std::max(1.0, solver.eigenvalues().maxCoeff());
  return {solver.eigenvectors(), solver.eigenvalues().cwiseMax(floor).cwiseSqrt()};
}

}  // namespace

Eigen::MatrixXd cmaes_square_root(const CmaesState& s) {
  const Decomposition d = decompose(s.covariance);
  return d.basis * d.scales.asDiagonal();
}

Eigen::VectorXd cmaes_sample(const CmaesState& s, const Eigen::MatrixXd& square_root, std::uint64_t seed) {
  Rng rng(seed);
  Eigen::VectorXd z(s.mean.size());
  for (Eigen::Index k = 0; k < z.size(); ++k) z[k] = rng.normal();
  return s.mean + s.sigma * (square_root * z);
}

void cmaes_update(CmaesState& s, const std::vector<Eigen::VectorXd>& ranked, int lambda) {
  const CmaesConstants k(static_cast<int>(s.mean.size()), lambda);
  if (static_cast<int>(ranked.size()) < k.mu) throw std::invalid_argument("cmaes_update: fewer samples than μ");

  // Selection and recombination (eqs. 39 to 41): y_i = (x_i − m) / σ, m ← m + σ y_w.
  std::vector<Eigen::VectorXd> steps;
  steps.reserve(static_cast<std::size_t>(k.mu));
  Eigen::VectorXd step_w = Eigen::VectorXd::Zero(s.mean.size());
  for (int i = 0; i < k.mu; ++i) {
    steps.push_back((ranked[static_cast<std::size_t>(i)] - s.mean) / s.sigma);
    step_w += k.weights[static_cast<std::size_t>(i)] * steps.back();
  }
  s.mean += s.sigma * step_w;

  // Step-size control (eqs. 43, 44), with C^(-1/2) = B D⁻¹ Bᵀ of the covariance that sampled.
  const Decomposition d = decompose(s.covariance);
  const Eigen::VectorXd whitened = d.basis * (d.scales.cwiseInverse().asDiagonal() * (d.basis.transpose() * step_w));
  s.path_sigma = (1.0 - k.c_sigma) * s.path_sigma + std::sqrt(k.c_sigma * (2.0 - k.c_sigma) * k.mu_eff) * whitened;
  ++s.updates;
  const double path_norm = s.path_sigma.norm();
  const double unbias = std::sqrt(1.0 - std::pow(1.0 - k.c_sigma, 2.0 * s.updates));
  const bool h_sigma = path_norm / unbias < (1.4 + 2.0 / (k.n + 1.0)) * k.chi_n;

  // Covariance adaptation (eqs. 45 to 47): rank-one through p_c, rank-μ through the steps.
  s.path_c = (1.0 - k.c_c) * s.path_c + (h_sigma ? std::sqrt(k.c_c * (2.0 - k.c_c) * k.mu_eff) : 0.0) * step_w;
  const double lost = h_sigma ? 0.0 : k.c_1 * k.c_c * (2.0 - k.c_c);
  Eigen::MatrixXd rank_mu = Eigen::MatrixXd::Zero(s.mean.size(), s.mean.size());
  for (int i = 0; i < k.mu; ++i)
    rank_mu.selfadjointView<Eigen::Lower>().rankUpdate(steps[static_cast<std::size_t>(i)], k.weights[static_cast<std::size_t>(i)]);
  rank_mu = rank_mu.selfadjointView<Eigen::Lower>();
  s.covariance = (1.0 - k.c_1 - k.c_mu + lost) * s.covariance + k.c_1 * (s.path_c * s.path_c.transpose()) + k.c_mu * rank_mu;

  s.sigma *= std::exp(k.c_sigma / k.d_sigma * (path_norm / k.chi_n - 1.0));
}

}  // namespace walklab::evolution

#pragma once
// Kinematic density maps (paper Figures 6 and 8): for one variable, a 2D histogram of its value
// against stride phase over many strides, each time slice (phase column) normalised to its most
// frequent value, so a consistent gait shows as a thin bright line and a variable one as a
// spread.
#include <optional>
#include <string>
#include <vector>

#include "analysis/strides.hpp"

namespace walklab::analysis {

struct DensityMap {
  std::string name;
  int phase_bins = 0;
  int value_bins = 0;
  double value_min = 0.0;     ///< [rad] lower edge of value bin 0
  double value_max = 0.0;     ///< [rad] upper edge of the last value bin
  int strides = 0;            ///< strides that went into it
  std::vector<double> cells;  ///< value_bins rows × phase_bins columns, row 0 at value_min; 0..1

  double at(int value_bin, int phase_bin) const {
    return cells[static_cast<std::size_t>(value_bin) * phase_bins + phase_bin];
  }
  double& at(int value_bin, int phase_bin) {
    return cells[static_cast<std::size_t>(value_bin) * phase_bins + phase_bin];
  }
  /// The value at the centre of a value bin [rad].
  double value_of_bin(int value_bin) const {
    return value_min + (value_bin + 0.5) * (value_max - value_min) / value_bins;
  }
};

struct DensityOptions {
  int phase_bins = 100;
  int value_bins = 90;
  int samples_per_bin =
      8;  ///< sub-samples of each stride per phase column, so steep curves stay unbroken
  double margin = 0.05;  ///< range padding, as a fraction of the data's span, when not given
  /// [rad] the value range; by default the data's minimum and maximum, padded.
  std::optional<std::pair<double, double>> range;
};

/// The density map of `variable` (index into kKinematicNames) over `strides`. Each stride
/// contributes the same weight to every phase column; every column with data peaks at exactly 1.
/// An empty `strides` gives an all-zero map over the given range (or [-1, 1]).
DensityMap density_map(const std::vector<Stride>& strides, int variable,
                       const DensityOptions& options = {});

/// A map per variable of `names`, in order: by default the seven of Figure 6 (the 2D walker);
/// kKinematicNames3d gives Figure 8's for the 3D walker's strides.
std::vector<DensityMap> density_maps(const std::vector<Stride>& strides,
                                     const DensityOptions& options = {},
                                     std::span<const std::string_view> names = kKinematicNames);

}  // namespace walklab::analysis

#include "analysis/density_map.hpp"

#include <algorithm>
#include <cmath>

namespace walklab::analysis {

DensityMap density_map(const std::vector<Stride>& strides, int variable, const DensityOptions& o) {
  DensityMap map;
  if (variable < kKinematicVariables) map.name = std::string(kKinematicNames[variable]);
  map.phase_bins = std::max(1, o.phase_bins);
  map.value_bins = std::max(1, o.value_bins);
  map.cells.assign(static_cast<std::size_t>(map.phase_bins) * map.value_bins, 0.0);
  map.strides = static_cast<int>(strides.size());

  // Value range: given, or the data's, padded so the extremes do not sit on the edge.
  double lo = 1e300, hi = -1e300;
  if (o.range) {
    lo = o.range->first;
    hi = o.range->second;
  } else {
    for (const Stride& s : strides)
      for (const KinematicValues& v : s.values) {
        lo = std::min(lo, v[variable]);
        hi = std::max(hi, v[variable]);
      }
    if (lo > hi) lo = -1.0, hi = 1.0;
    const double pad = std::max(1e-3, o.margin * (hi - lo));
    lo -= pad;
    hi += pad;
  }
  map.value_min = lo;
  map.value_max = hi;
  const double bins_per_value = map.value_bins / (hi - lo);

  // Each stride adds weight 1 to each phase column, spread over its sub-samples there.
  const int sub = std::max(1, o.samples_per_bin);
  const double weight = 1.0 / sub;
  for (const Stride& s : strides)
    for (int j = 0; j < map.phase_bins; ++j)
      for (int k = 0; k < sub; ++k) {
        const double phase = (j + (k + 0.5) / sub) / map.phase_bins;
        const int bin = static_cast<int>(std::floor((s.at(variable, phase) - lo) * bins_per_value));
        if (bin >= 0 && bin < map.value_bins) map.at(bin, j) += weight;
      }

  // Each time slice relative to its most frequent state (Figure 6's caption).
  for (int j = 0; j < map.phase_bins; ++j) {
    double peak = 0.0;
    for (int b = 0; b < map.value_bins; ++b) peak = std::max(peak, map.at(b, j));
    if (peak > 0.0)
      for (int b = 0; b < map.value_bins; ++b) map.at(b, j) /= peak;
  }
  return map;
}

std::vector<DensityMap> density_maps(const std::vector<Stride>& strides,
                                     const DensityOptions& options,
                                     std::span<const std::string_view> names) {
  std::vector<DensityMap> maps;
  for (int v = 0; v < static_cast<int>(names.size()); ++v) {
    maps.push_back(density_map(strides, v, options));
    maps.back().name = std::string(names[static_cast<std::size_t>(v)]);
  }
  return maps;
}

}  // namespace walklab::analysis

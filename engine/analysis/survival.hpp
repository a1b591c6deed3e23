#pragma once
// The connection survival table (paper Table 3): for each network and input, the fraction of
// pruning runs in which that connection survived. Rows are inputs, columns networks, as in the
// paper.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "control/controller.hpp"

namespace walklab::analysis {

struct SurvivalTable {
  std::vector<std::string> inputs;    ///< row names
  std::vector<std::string> networks;  ///< column names
  std::vector<double> values;         ///< inputs × networks, row-major, each in [0, 1]
  std::vector<bool> fixed;  ///< not prunable (local angle, local rate, bias): bold in Table 3
  int controllers = 0;      ///< how many controllers it counts (0 when read from a file)

  int rows() const { return static_cast<int>(inputs.size()); }
  int columns() const { return static_cast<int>(networks.size()); }
  double at(int input, int network) const {
    return values[static_cast<std::size_t>(input) * columns() + network];
  }
  bool is_fixed(int input, int network) const {
    return fixed[static_cast<std::size_t>(input) * columns() + network];
  }
};

/// Fraction of `controllers` (the winners of pruning runs) that keep each link. They must share
/// inputs and networks; InputError otherwise or when there are none.
SurvivalTable survival_from_controllers(const std::vector<control::Controller>& controllers);

/// Reads a table: a header `input,<network>,...` then one row per input, `name,value,...`, each
/// value in [0, 1]. When the names are the 2D walker's (control/biped2d_inputs.hpp), the local
/// and bias links are marked fixed. InputError naming the file, line and problem.
SurvivalTable read_survival_csv(const std::filesystem::path& path);
/// Writes the same format.
void write_survival_csv(const std::filesystem::path& path, const SurvivalTable& table);

/// A connection mask: for each network, the inputs it keeps. The RSIL mask is the set of links
/// that survived in at least `threshold` of the pruning runs, plus the fixed ones (§2.7.5).
struct ConnectionMask {
  double threshold = 0.8;
  int controllers = 0;  ///< pruning runs behind it (0: unknown)
  std::vector<std::pair<std::string, std::vector<std::string>>> networks;  ///< network → inputs
};

/// The mask a survival table implies at `threshold` (fixed links always kept).
ConnectionMask rsil_mask(const SurvivalTable& table, double threshold = 0.8);

/// Mask files (JSON): {"format": "walklab-mask", "version": 1, "threshold", "controllers",
/// "networks": {"upper_body": ["body_angle", ...], ...}}.
void write_mask_json(const std::filesystem::path& path, const ConnectionMask& mask);
/// InputError naming the file and field on a bad file.
ConnectionMask read_mask_json(const std::filesystem::path& path);

/// Gives `controller` exactly the mask's links: links it gains start at weight 0, links it loses
/// are switched off. Every network of the controller must be listed; InputError (naming `source`)
/// for a network or input the controller does not have, or a mask without a network's local
/// angle, local rate or bias link (those are never pruned).
void apply_mask(const ConnectionMask& mask, const std::string& source, control::Controller& controller);

}  // namespace walklab::analysis

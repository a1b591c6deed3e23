#pragma once
// The connection survival table (paper Table 3): for each network and input, the fraction of
// pruning runs in which that connection survived. Rows are inputs, columns networks, as in the
// paper.
#include <filesystem>
#include <string>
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

}  // namespace walklab::analysis

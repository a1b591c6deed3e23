#include "analysis/survival.hpp"

#include <fstream>
#include <iomanip>
#include <sstream>

#include "control/biped2d_inputs.hpp"
#include "analysis/csv.hpp"
#include "core/error.hpp"

namespace walklab::analysis {

namespace {

// Marks the 2D walker's local and bias links when the table uses its names.
void mark_fixed_2d(SurvivalTable& t) {
  namespace in = control::biped2d_inputs;
  t.fixed.assign(t.values.size(), false);
  for (int n = 0; n < t.columns(); ++n) {
    int network = -1;
    for (int k = 0; k < in::kNetworkCount; ++k)
      if (t.networks[n] == in::kNetworkNames[k]) network = k;
    if (network < 0) continue;
    for (int i = 0; i < t.rows(); ++i) {
      const std::string& name = t.inputs[i];
      if (name == in::kInputNames[in::kLocalAngle[network]] ||
          name == in::kInputNames[in::kLocalRate[network]] || name == in::kInputNames[in::kBias])
        t.fixed[static_cast<std::size_t>(i) * t.columns() + n] = true;
    }
  }
}

}  // namespace

SurvivalTable survival_from_controllers(const std::vector<control::Controller>& controllers) {
  if (controllers.empty()) throw InputError("survival table: no controllers");
  const control::Controller& first = controllers.front();
  SurvivalTable t;
  for (int i = 0; i < first.input_count; ++i) t.inputs.push_back(first.input_names[i]);
  for (int n = 0; n < first.network_count; ++n) t.networks.push_back(first.network_names[n]);
  t.values.assign(static_cast<std::size_t>(t.rows()) * t.columns(), 0.0);
  t.fixed.assign(t.values.size(), false);
  for (const control::Controller& c : controllers) {
    if (c.input_count != first.input_count || c.network_count != first.network_count)
      throw InputError("survival table: controller \"" + c.name +
                       "\" has other inputs or networks than \"" + first.name + "\"");
    for (int n = 0; n < t.columns(); ++n)
      for (int i = 0; i < t.rows(); ++i) {
        t.values[static_cast<std::size_t>(i) * t.columns() + n] +=
            c.networks[n].mask[i] ? 1.0 : 0.0;
      }
  }
  for (int n = 0; n < t.columns(); ++n)
    for (int i = 0; i < t.rows(); ++i) {
      t.values[static_cast<std::size_t>(i) * t.columns() + n] /=
          static_cast<double>(controllers.size());
      t.fixed[static_cast<std::size_t>(i) * t.columns() + n] = !first.prunable(n, i);
    }
  t.controllers = static_cast<int>(controllers.size());
  return t;
}

SurvivalTable read_survival_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot read the survival table");
  std::string line;
  if (!std::getline(in, line))
    throw InputError(path.string() + ": empty file (expected a header input,<networks>)");
  const std::vector<std::string> header = split_csv_line(line);
  if (header.size() < 2) throw InputError(path.string() + ": header: expected input,<network>,...");
  SurvivalTable t;
  t.networks.assign(header.begin() + 1, header.end());
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> cells = split_csv_line(line);
    const std::string where = path.string() + ": line " + std::to_string(line_number);
    if (cells.size() != header.size())
      throw InputError(where + ": " + std::to_string(cells.size()) + " values, the header has " +
                       std::to_string(header.size()));
    t.inputs.push_back(cells[0]);
    for (std::size_t k = 1; k < cells.size(); ++k) {
      std::size_t used = 0;
      double v = 0.0;
      try {
        v = std::stod(cells[k], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != cells[k].size())
        throw InputError(where + ": " + header[k] + ": \"" + cells[k] + "\" is not a number");
      if (v < 0.0 || v > 1.0)
        throw InputError(where + ": " + header[k] + ": " + cells[k] + " is outside [0, 1]");
      t.values.push_back(v);
    }
  }
  if (t.inputs.empty()) throw InputError(path.string() + ": no rows");
  mark_fixed_2d(t);
  return t;
}

void write_survival_csv(const std::filesystem::path& path, const SurvivalTable& t) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw InputError(path.string() + ": cannot write the survival table");
  out << "input";
  for (const std::string& n : t.networks) out << ',' << n;
  out << '\n' << std::setprecision(6);
  for (int i = 0; i < t.rows(); ++i) {
    out << t.inputs[i];
    for (int n = 0; n < t.columns(); ++n) out << ',' << t.at(i, n);
    out << '\n';
  }
}

}  // namespace walklab::analysis

#include "analysis/survival.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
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

ConnectionMask rsil_mask(const SurvivalTable& table, double threshold) {
  ConnectionMask mask;
  mask.threshold = threshold;
  mask.controllers = table.controllers;
  for (int n = 0; n < table.columns(); ++n) {
    std::vector<std::string> kept;
    for (int i = 0; i < table.rows(); ++i)
      if (table.is_fixed(i, n) || table.at(i, n) >= threshold) kept.push_back(table.inputs[i]);
    mask.networks.emplace_back(table.networks[n], std::move(kept));
  }
  return mask;
}

void write_mask_json(const std::filesystem::path& path, const ConnectionMask& mask) {
  nlohmann::ordered_json networks = nlohmann::ordered_json::object();
  for (const auto& [network, inputs] : mask.networks) networks[network] = inputs;
  const nlohmann::ordered_json j = {{"format", "walklab-mask"},
                                    {"version", 1},
                                    {"threshold", mask.threshold},
                                    {"controllers", mask.controllers},
                                    {"networks", networks}};
  const std::filesystem::path temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary);
    out << j.dump(2) << "\n";
    if (!out) throw InputError(path.string() + ": cannot write the mask");
  }
  std::filesystem::rename(temporary, path);
}

ConnectionMask read_mask_json(const std::filesystem::path& path) {
  const std::string file = path.string();
  if (std::filesystem::is_directory(path)) throw InputError(file + ": a folder, not a mask file");
  std::ifstream in(path);
  if (!in) throw InputError(file + ": cannot read the mask file");
  nlohmann::ordered_json j;  // keeps the file's network order
  try {
    j = nlohmann::ordered_json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    // nlohmann's "[json.exception.parse_error.101] parse error at line 3, column 5: ...": from
    // "parse error" on, as the other loaders say it.
    const std::string what = e.what();
    const auto at = what.find("parse error");
    throw InputError(file + ": not valid JSON: " + (at == std::string::npos ? what : what.substr(at)));
  }
  auto fail = [&](const std::string& field, const std::string& problem) -> void {
    throw InputError(file + ": " + field + ": " + problem);
  };
  if (!j.is_object()) fail("(top level)", "expected an object");
  if (!j.contains("format") || j["format"] != "walklab-mask") fail("format", "expected \"walklab-mask\"");
  if (!j.contains("networks") || !j["networks"].is_object()) fail("networks", "expected an object of input lists");
  ConnectionMask mask;
  if (j.contains("threshold")) {
    if (!j["threshold"].is_number()) fail("threshold", "expected a number");
    mask.threshold = j["threshold"].get<double>();
  }
  if (j.contains("controllers")) {
    if (!j["controllers"].is_number_integer()) fail("controllers", "expected an integer");
    mask.controllers = j["controllers"].get<int>();
  }
  for (const auto& [network, inputs] : j["networks"].items()) {
    if (!inputs.is_array()) fail("networks." + network, "expected a list of input names");
    std::vector<std::string> names;
    for (const auto& input : inputs) {
      if (!input.is_string()) fail("networks." + network, "expected input names (strings)");
      names.push_back(input.get<std::string>());
    }
    mask.networks.emplace_back(network, std::move(names));
  }
  return mask;
}

void apply_mask(const ConnectionMask& mask, const std::string& source, control::Controller& c) {
  auto network_index = [&](const std::string& name) {
    for (int n = 0; n < c.network_count; ++n)
      if (c.network_names[n] == name) return n;
    throw InputError(source + ": networks." + name + ": the controller has no such network");
  };
  std::array<bool, control::kMaxNetworks> listed{};
  std::array<control::Mask, control::kMaxNetworks> masks{};
  for (const auto& [network, inputs] : mask.networks) {
    const int n = network_index(network);
    listed[n] = true;
    for (const std::string& input : inputs) {
      int found = -1;
      for (int i = 0; i < c.input_count; ++i)
        if (c.input_names[i] == input) found = i;
      if (found < 0) throw InputError(source + ": networks." + network + ": no input named \"" + input + "\"");
      masks[n][found] = true;
    }
    for (int i = 0; i < c.input_count; ++i)
      if (!c.prunable(n, i) && !masks[n][i])
        throw InputError(source + ": networks." + network + ": leaves out " + c.input_names[i] +
                         ", a local or bias link that is never pruned");
  }
  for (int n = 0; n < c.network_count; ++n)
    if (!listed[n]) throw InputError(source + ": networks: " + c.network_names[n] + " is missing");
  for (int n = 0; n < c.network_count; ++n) {
    control::Network& net = c.networks[n];
    for (int i = 0; i < c.input_count; ++i) {
      if (masks[n][i] && !net.mask[i]) net.walk[i] = net.init[i] = 0.0;
      net.mask[i] = masks[n][i];
    }
  }
}

}  // namespace walklab::analysis

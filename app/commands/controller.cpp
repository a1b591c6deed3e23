// `walklab controller from-pd|edit|show` and `walklab calibrate`: controllers in physical units.
#include <iomanip>
#include <iostream>
#include <sstream>

#include "app/commands/common.hpp"
#include "app/commands/model3d.hpp"
#include "control/biped2d_inputs.hpp"
#include "control/renormalise.hpp"
#include "core/error.hpp"
#include "io/controller_json.hpp"
#include "terrain/terrain2d.hpp"
#include "trial/calibrate.hpp"

namespace walklab::app {

namespace inputs = control::biped2d_inputs;

int run_controller_from_pd(const FromPdOptions& o, const std::string& command_line) {
  if (o.model == "3d") return run_controller_from_pd_3d(o, command_line);  // model3d.cpp
  if (o.model != "2d") throw InputError("--model: expected 2d or 3d, got \"" + o.model + "\"");
  if (!o.links.empty()) throw InputError("--link: only for --model 3d");
  auto check = [](const std::vector<double>& v, const char* flag) {
    if (v.size() != inputs::kNetworkCount)
      throw InputError(std::string(flag) + ": expected 6 values (networks upper_body, inter_leg, stance_knee, "
                       "swing_knee, stance_ankle, swing_ankle), found " + std::to_string(v.size()));
  };
  check(o.kp, "--kp");
  check(o.kd, "--kd");
  check(o.set_points, "--set-points");
  if (!o.init_set_points.empty()) check(o.init_set_points, "--init-set-points");
  if (o.t_init < 0.0 || o.t_init > 2.0) throw InputError("--t-init: must be within [0, 2] s");
  control::Controller c = inputs::make_controller(control::Topology::kLPD);
  c.name = o.name.empty() ? "lpd-from-pd" : o.name;
  c.t_init = o.t_init;
  for (int n = 0; n < inputs::kNetworkCount; ++n) {
    inputs::set_pd_weights(c, n, {o.kp[n], o.kd[n], o.set_points[n]}, true);
    const double init_set = o.init_set_points.empty() ? o.set_points[n] : o.init_set_points[n];
    inputs::set_pd_weights(c, n, {o.kp[n], o.kd[n], init_set}, false);
    if (o.kp[n] > 0.0) c.mutation_scale[n] = o.kp[n];
  }
  c.provenance.command = command_line;
  c.provenance.note = "PD gains converted to LPD weights by walklab controller from-pd";
  io::save_controller(o.out, c);
  std::cerr << "wrote " << o.out << "\n";
  return 0;
}

int run_controller_edit(const EditOptions& o, const std::string& command_line) {
  control::Controller c = io::load_controller(o.controller);
  const bool weights = !o.set.empty() || !o.add.empty() || !o.scale.empty() || o.t_init.has_value();
  if (!weights && o.name.empty() && o.topology.empty())
    throw InputError(
        "controller edit: nothing to change; give --set, --add or --scale NETWORK.INPUT=VALUE, --t-init, --name or "
        "--topology");
  if (o.t_init && !(*o.t_init >= 0.0 && *o.t_init <= 2.0))
    throw InputError("--t-init: must be within 0 to 2 s (paper §2.6)");
  if (o.t_init && c.model != "2d")
    throw InputError("--t-init: the 3D walker starts from a mid-swing state, without a gait initiation (paper §2.6)");
  if (o.init && c.model != "2d")
    throw InputError("--init: the 3D walker starts from a mid-swing state and walks on its walking weights alone, "
                     "without a gait initiation (paper §2.6)");
  const std::string which = o.init ? "init" : "walk";
  auto apply = [&](const std::vector<std::string>& edits, const char* flag, auto change) {
    for (const std::string& text : edits) {
      const NamedWeight w = parse_named_weight(c, text, flag);
      control::Network& net = c.networks[w.network];
      double& weight = o.init ? net.init[w.input] : net.walk[w.input];
      const double before = weight;
      weight = change(weight, w.value);
      std::cerr << c.network_names[w.network] << "." << c.input_names[w.input] << " (" << which << "): " << before
                << " -> " << weight << "\n";
    }
  };
  apply(o.set, "--set", [](double, double v) { return v; });
  apply(o.add, "--add", [](double w, double v) { return w + v; });
  apply(o.scale, "--scale", [](double w, double v) { return w * v; });
  std::string change = !o.set.empty() || !o.add.empty() || !o.scale.empty() ? "weights edited" : "";
  if (o.t_init) {
    std::ostringstream words;
    words << "t_init " << c.t_init << " -> " << *o.t_init << " s";
    std::cerr << words.str() << "\n";
    change += (change.empty() ? "" : ", ") + words.str();
    c.t_init = *o.t_init;
  }
  if (change.empty() && o.topology.empty()) change = "renamed";
  // The edited file keeps its source's seed and generation (its other weights came from there)
  // and says in its note what it was made from (control::edited_provenance).
  if (!o.topology.empty()) {
    const control::Topology from = c.topology;
    try {
      c.topology = control::topology_from_string(o.topology);
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string("--topology: ") + e.what());
    }
    // The links must be what the topology allows: the same check a file of it gets on loading.
    (void)io::controller_from_json(io::Field(io::to_json(c), o.controller + " as " + o.topology));
    change += (change.empty() ? "" : ", ") + std::string("topology ") + control::to_string(from) + " -> " + o.topology;
  }
  c.provenance = control::edited_provenance(c.provenance, command_line, change + " from " + o.controller, weights);
  if (!o.name.empty()) c.name = o.name;
  io::save_controller(o.out, c);
  std::cerr << "wrote " << o.out << "\n";
  return 0;
}

int run_controller_show(const ShowOptions& o) {
  const control::Controller c = io::load_controller(o.controller);
  if (o.json) {
    nlohmann::json networks = nlohmann::json::array();
    for (int n = 0; n < c.network_count; ++n) {
      const auto walk = inputs::pd_gains(c, n, true), init = inputs::pd_gains(c, n, false);
      int non_local = 0;
      for (int i = 0; i < c.input_count; ++i) non_local += c.networks[n].mask[i] && c.prunable(n, i);
      networks.push_back({{"name", c.network_names[n]},
                          {"kp", walk.kp},
                          {"kd", walk.kd},
                          {"set_point", walk.set_point},
                          {"init_set_point", init.set_point},
                          {"non_local_links", non_local}});
    }
    print_json({{"name", c.name},
                {"topology", control::to_string(c.topology)},
                {"output", control::to_string(c.output)},
                {"t_init", c.t_init},
                {"connections", c.connection_count()},
                {"parameters", c.parameter_count()},
                {"networks", networks},
                {"provenance", io::to_json(c)["provenance"]}});
    return 0;
  }
  // The 3D walker starts from a fixed mid-swing state (paper §2.6): its file's t_init is unused.
  std::ostringstream start;
  if (c.model == "3d") start << "no gait initiation (3D)";
  else start << "t_init " << c.t_init << " s";
  std::cout << c.name << ": " << control::to_string(c.topology) << ", " << control::to_string(c.output)
            << " output, " << start.str() << ", " << c.connection_count() << " connections, "
            << c.parameter_count() << " parameters\n";
  std::cout << "local PD equivalent (walking weights; non-local links not shown):\n";
  std::cout << std::left << std::setw(14) << "network" << std::right << std::setw(12) << "kp [Nm/rad]"
            << std::setw(14) << "kd [Nms/rad]" << std::setw(15) << "set point" << std::setw(11) << "non-local\n";
  for (int n = 0; n < c.network_count; ++n) {
    const auto g = inputs::pd_gains(c, n, true);
    int non_local = 0;
    for (int i = 0; i < c.input_count; ++i) non_local += c.networks[n].mask[i] && c.prunable(n, i);
    std::cout << std::left << std::setw(14) << c.network_names[n] << std::right << std::fixed << std::setprecision(3)
              << std::setw(12) << g.kp << std::setw(14) << g.kd << std::setw(11) << g.set_point << " rad"
              << std::setw(10) << non_local << "\n";
  }
  if (!c.provenance.command.empty()) {
    std::cout << "made by: " << c.provenance.command;
    if (c.provenance.generation >= 0)  // an evolved walker; a hand-made one (from-pd) has no run
      std::cout << " (seed " << c.provenance.seed << ", generation " << c.provenance.generation << ")";
    std::cout << "\n";
  }
  return 0;
}

int run_calibrate(const CalibrateOptions& o, const std::string& command_line) {
  const control::Controller c = io::load_controller(o.controller);
  if (c.model == "3d") throw InputError(o.controller + ": calibrate is for 2D controllers so far");
  const biped2d::Params params = load_model_params(o.model_params);
  const trial::TrialConfig config = trial_config(o, c);
  terrain::RoughTerrainSpec spec;
  spec.roughness = o.roughness;
  for (int attempt = 0; attempt < o.attempts; ++attempt) {
    const auto terrain = terrain::make_rough_terrain(o.seed + attempt, spec);
    if (const auto ranges = trial::measure_input_ranges(params, terrain, c, config)) {
      control::Controller out = control::renormalise(c, *ranges);
      out.provenance.note = (c.provenance.note.empty() ? "" : c.provenance.note + "; ") +
                            "renormalised by: " + command_line + " (terrain seed " + std::to_string(o.seed + attempt) + ")";
      io::save_controller(o.out, out);
      std::cerr << "calibrated on terrain seed " << o.seed + attempt << ", wrote " << o.out << "\n";
      if (o.json)
        print_json({{"controller", o.controller}, {"out", o.out}, {"terrain_seed", o.seed + attempt},
                    {"terrains_tried", attempt + 1}});
      return 0;
    }
  }
  throw InputError(o.controller + ": fell on all " + std::to_string(o.attempts) +
                   " terrains tried; calibration needs a trial that does not fall");
}

}  // namespace walklab::app

#include "io/controller_json.hpp"

#include "control/biped2d_inputs.hpp"
#include "control/biped3d_inputs.hpp"

namespace walklab::io {

using control::Controller;

namespace {

Json weights_to_json(const Controller& c, const control::Weights& w, const control::Mask& mask) {
  Json j = Json::object();
  for (int i = 0; i < c.input_count; ++i)
    if (mask[i]) j[c.input_names[i]] = w[i];
  return j;
}

int input_index(const Controller& c, const std::string& name) {
  for (int i = 0; i < c.input_count; ++i)
    if (c.input_names[i] == name) return i;
  return -1;
}

std::string known_inputs(const Controller& c) {
  std::string list;
  for (int i = 0; i < c.input_count; ++i) list += (i ? ", " : "") + c.input_names[i];
  return list;
}

}  // namespace

Json to_json(const Controller& c) {
  Json j;
  j["format"] = "walklab-controller";
  j["version"] = 1;
  j["model"] = c.model;
  j["name"] = c.name;
  j["topology"] = control::to_string(c.topology);
  j["output"] = control::to_string(c.output);
  j["t_init"] = c.t_init;
  Json norm = Json::object();
  for (int i = 0; i < c.input_count; ++i)
    if (c.normalisation.scaled[i]) norm[c.input_names[i]] = {c.normalisation.min[i], c.normalisation.max[i]};
  j["normalisation"] = norm;
  Json networks = Json::array();
  for (int n = 0; n < c.network_count; ++n) {
    const control::Network& net = c.networks[n];
    Json jn;
    jn["name"] = c.network_names[n];
    jn["walk"] = weights_to_json(c, net.walk, net.mask);
    jn["init"] = weights_to_json(c, net.init, net.mask);
    if (c.output == control::OutputMode::kAngle) {
      jn["kp"] = net.kp;
      jn["kd"] = net.kd;
    }
    jn["learning_rate"] = c.learning_rate[n];
    jn["mutation_scale"] = c.mutation_scale[n];
    networks.push_back(jn);
  }
  j["networks"] = networks;
  j["provenance"] = {{"command", c.provenance.command},
                     {"seed", c.provenance.seed},
                     {"generation", c.provenance.generation},
                     {"fitness", c.provenance.fitness},
                     {"note", c.provenance.note}};
  return j;
}

Controller controller_from_json(const Field& root, bool pruned_fil_is_sil) {
  root.only_keys({"format", "version", "model", "name", "topology", "output", "t_init", "normalisation",
                  "networks", "provenance", "description"});
  if (root.has("format") && root["format"].string() != "walklab-controller")
    root["format"].fail("expected \"walklab-controller\"");
  if (root.has("version")) root["version"].integer(1, 1);
  const std::string model = root["model"].string();
  if (model != "2d" && model != "3d") root["model"].fail("unknown model \"" + model + "\" (expected 2d or 3d)");

  control::Topology topology;
  control::OutputMode output;
  try {
    topology = control::topology_from_string(root["topology"].string());
  } catch (const std::invalid_argument& e) {
    root["topology"].fail(e.what());
  }
  try {
    output = control::output_mode_from_string(root.has("output") ? root["output"].string() : "torque");
  } catch (const std::invalid_argument& e) {
    root["output"].fail(e.what());
  }
  // The model's inputs and networks give the names the file's keys must use.
  Controller c = model == "3d" ? control::biped3d_inputs::make_controller(topology, output)
                               : control::biped2d_inputs::make_controller(topology, output);
  if (root.has("name")) c.name = root["name"].string();
  c.t_init = root["t_init"].number(0.0, 2.0);

  if (root.has("normalisation")) {
    const Field norm = root["normalisation"];
    if (!norm.json().is_object()) norm.fail("expected an object of input: [min, max]");
    for (const auto& [name, _] : norm.json().items()) {
      const Field range = norm[name];
      const int i = input_index(c, name);
      if (i < 0) range.fail("unknown input (expected one of: " + known_inputs(c) + ")");
      if (!c.normalisation.scaled[i]) range.fail("this input is not normalised");
      range.array_size(2);
      const double lo = range[0].number(), hi = range[1].number();
      if (!(hi > lo)) range.fail("max must exceed min");
      c.normalisation.set_range(i, lo, hi);
    }
  }

  const Field networks = root["networks"];
  networks.array_size(static_cast<std::size_t>(c.network_count));
  for (int n = 0; n < c.network_count; ++n) {
    const Field jn = networks[static_cast<std::size_t>(n)];
    jn.only_keys({"name", "walk", "init", "kp", "kd", "learning_rate", "mutation_scale"});
    if (jn["name"].string() != c.network_names[n])
      jn["name"].fail("expected \"" + c.network_names[n] + "\" (networks go in the paper's order)");
    control::Network& net = c.networks[n];
    net.mask = {};
    net.walk = {};
    net.init = {};
    const Field walk = jn["walk"];
    if (!walk.json().is_object()) walk.fail("expected an object of input: weight");
    for (const auto& [name, _] : walk.json().items()) {
      const int i = input_index(c, name);
      if (i < 0) walk[name].fail("unknown input (expected one of: " + known_inputs(c) + ")");
      net.mask[i] = true;
      net.walk[i] = walk[name].number(-1e7, 1e7);
    }
    for (int i : {net.local_angle, net.local_rate, c.bias_input()})
      if (!net.mask[i]) walk.fail("the local link \"" + c.input_names[i] + "\" cannot be pruned");
    if (jn.has("init")) {
      const Field init = jn["init"];
      if (!init.json().is_object()) init.fail("expected an object of input: weight");
      for (const auto& [name, _] : init.json().items()) {
        const int i = input_index(c, name);
        if (i < 0) init[name].fail("unknown input (expected one of: " + known_inputs(c) + ")");
        if (!net.mask[i]) init[name].fail("not connected in \"walk\"");
        net.init[i] = init[name].number(-1e7, 1e7);
      }
    }
    if (output == control::OutputMode::kAngle) {
      net.kp = jn["kp"].number(0.0, 1e6);
      net.kd = jn["kd"].number(0.0, 1e5);
    }
    c.learning_rate[n] = jn.has("learning_rate") ? jn["learning_rate"].number(1e-9, 1e6) : 1.0;
    if (!(c.learning_rate[n] > 0.0)) jn["learning_rate"].fail("must be positive");
    c.mutation_scale[n] = jn.has("mutation_scale") ? jn["mutation_scale"].number(0.0, 1e7) : c.mutation_scale[n];
  }
  // LPD and FIL name fixed masks: a file that says so must have them. An RSIL's links come from
  // a survival analysis (§2.7.5; `evolve --mask`, Table 3's by default), so any mask with the
  // local links is an RSIL's: the runs of WalkLab's own mask save and resume such files.
  if (pruned_fil_is_sil && c.topology == control::Topology::kFIL && !control::links_match_topology(c))
    c.topology = control::Topology::kSIL;
  if (!control::links_match_topology(c)) {
    for (int n = 0; n < c.network_count; ++n)
      if (c.networks[n].mask != (model == "3d" ? control::biped3d_inputs::topology_mask(topology, n)
                                               : control::topology_mask_2d(topology, n)))
        networks[static_cast<std::size_t>(n)]["walk"].fail("connections do not match topology " +
                                                           control::to_string(topology) + " (use SIL for any mask)");
  }

  if (root.has("provenance")) {
    const Field p = root["provenance"];
    p.only_keys({"command", "seed", "generation", "fitness", "note"});
    if (p.has("command")) c.provenance.command = p["command"].string();
    if (p.has("seed")) {
      if (!p["seed"].json().is_number_unsigned()) p["seed"].fail("expected a non-negative integer");
      c.provenance.seed = p["seed"].json().get<std::uint64_t>();
    }
    if (p.has("generation")) c.provenance.generation = p["generation"].integer(-1);
    if (p.has("fitness")) c.provenance.fitness = p["fitness"].number();
    if (p.has("note")) c.provenance.note = p["note"].string();
  }
  return c;
}

Controller load_controller(const std::filesystem::path& path) {
  const Json json = read_json_file(path);
  return controller_from_json(Field(json, path.string()));
}

void save_controller(const std::filesystem::path& path, const Controller& controller) {
  const Json json = to_json(controller);
  // What no command could load again (a weight of inf or 1e308 from `controller from-pd`, say)
  // is not written: the loader's own checks, with its words.
  try {
    (void)controller_from_json(Field(json, path.string()));
  } catch (const InputError& e) {
    throw InputError(std::string("not written, since it would not load: ") + e.what());
  }
  write_json_file_atomically(path, json);
}

}  // namespace walklab::io

#include "io/biped2d_json.hpp"

#include <optional>
#include <string>

#include "biped2d/walker.hpp"

namespace walklab::io {
namespace {

biped2d::LimbSegment limb_from_json(const Field& f) {
  f.only_keys({"mass", "length", "com_from_joint", "inertia"});
  biped2d::LimbSegment s{f["mass"].positive(), f["length"].positive(), f["com_from_joint"].number(0.0, 10.0),
                         f["inertia"].positive()};
  if (s.com_distance > s.length) f["com_from_joint"].fail("must not exceed the segment's length");
  return s;
}

Json to_json(const biped2d::LimbSegment& s) {
  return {{"mass", s.mass}, {"length", s.length}, {"com_from_joint", s.com_distance}, {"inertia", s.inertia}};
}

biped2d::JointLimit limit_from_json(const Field& f) {
  f.only_keys({"min", "max", "stiffness", "damping"});
  biped2d::JointLimit l{f["min"].number(-3.2, 3.2), f["max"].number(-3.2, 3.2), f["stiffness"].number(0.0, 1e7),
                        f["damping"].number(0.0, 1e5)};
  if (l.min > l.max) f["min"].fail("must not exceed max");
  return l;
}

Json to_json(const biped2d::JointLimit& l) {
  return {{"min", l.min}, {"max", l.max}, {"stiffness", l.stiffness}, {"damping", l.damping}};
}

constexpr const char* kSemiImplicitEuler = "semi_implicit_euler";
constexpr const char* kExplicitEuler = "explicit_euler";

/// Optional, so that files written before it (checkpoints, batches) read as they were run.
biped2d::Integrator integrator_from_json(const Field& root) {
  if (!root.has("integrator")) return biped2d::Integrator::kSemiImplicitEuler;
  const Field f = root["integrator"];
  const std::string name = f.string();
  if (name == kSemiImplicitEuler) return biped2d::Integrator::kSemiImplicitEuler;
  if (name == kExplicitEuler) return biped2d::Integrator::kExplicitEuler;
  f.fail("unknown integrator \"" + name + "\" (expected " + kSemiImplicitEuler + " or " + kExplicitEuler + ")");
}

}  // namespace

biped2d::Params biped2d_params_from_json(const Field& root) {
  root.only_keys({"description", "gravity", "time_step", "integrator", "upper_body", "thigh", "shank",
                  "foot", "joint_limits", "contact"});
  biped2d::Params p;
  p.gravity = root["gravity"].number(0.0, 100.0);
  p.time_step = root["time_step"].number(1e-6, 0.01);
  p.integrator = integrator_from_json(root);

  const Field body = root["upper_body"];
  body.only_keys({"mass", "com_above_hip", "inertia"});
  p.body = {body["mass"].positive(), body["com_above_hip"].number(0.0, 10.0), body["inertia"].positive()};
  p.thigh = limb_from_json(root["thigh"]);
  p.shank = limb_from_json(root["shank"]);

  const Field foot = root["foot"];
  foot.only_keys({"mass", "heel_to_toe", "heel_to_instep", "instep_to_ankle", "inertia"});
  p.foot = {foot["mass"].positive(), foot["heel_to_toe"].positive(), foot["heel_to_instep"].number(0.0, 10.0),
            foot["instep_to_ankle"].positive(), foot["inertia"].positive()};
  if (p.foot.heel_to_instep > p.foot.heel_to_toe)
    foot["heel_to_instep"].fail("must not exceed heel_to_toe");

  const Field limits = root["joint_limits"];
  limits.only_keys({"hip", "knee", "ankle"});
  p.hip_limit = limit_from_json(limits["hip"]);
  p.knee_limit = limit_from_json(limits["knee"]);
  p.ankle_limit = limit_from_json(limits["ankle"]);

  const Field contact = root["contact"];
  contact.only_keys({"stiffness", "damping", "static_friction", "kinetic_friction"});
  p.contact = {contact["stiffness"].positive(), contact["damping"].number(0.0, 1e7),
               contact["static_friction"].number(0.0, 10.0), contact["kinetic_friction"].number(0.0, 10.0)};
  if (p.contact.kinetic_friction > p.contact.static_friction)
    contact["kinetic_friction"].fail("must not exceed static_friction");
  return p;
}

Json to_json(const biped2d::Params& p) {
  return {
      {"gravity", p.gravity},
      {"time_step", p.time_step},
      {"integrator", p.integrator == biped2d::Integrator::kExplicitEuler ? kExplicitEuler : kSemiImplicitEuler},
      {"upper_body", {{"mass", p.body.mass}, {"com_above_hip", p.body.com_distance}, {"inertia", p.body.inertia}}},
      {"thigh", to_json(p.thigh)},
      {"shank", to_json(p.shank)},
      {"foot",
       {{"mass", p.foot.mass},
        {"heel_to_toe", p.foot.heel_to_toe},
        {"heel_to_instep", p.foot.heel_to_instep},
        {"instep_to_ankle", p.foot.instep_to_ankle},
        {"inertia", p.foot.inertia}}},
      {"joint_limits", {{"hip", to_json(p.hip_limit)}, {"knee", to_json(p.knee_limit)}, {"ankle", to_json(p.ankle_limit)}}},
      {"contact",
       {{"stiffness", p.contact.stiffness},
        {"damping", p.contact.damping},
        {"static_friction", p.contact.static_friction},
        {"kinetic_friction", p.contact.kinetic_friction}}},
  };
}

biped2d::Params load_biped2d_params(const std::filesystem::path& path) {
  const Json json = read_json_file(path);
  return biped2d_params_from_json(Field(json, path.string()));
}

biped2d::State biped2d_state_from_json(const Field& root) {
  root.only_keys({"description", "coordinates", "rates", "time"});
  biped2d::State s;
  const Field coordinates = root["coordinates"];
  std::optional<Field> rates;
  if (root.has("rates")) rates.emplace(root["rates"]);
  for (int i = 0; i < biped2d::kCoordinates; ++i) {
    const std::string name(biped2d::kCoordinateNames[i]);
    s.q[i] = coordinates[name].number(-1e4, 1e4);
    if (rates && rates->has(name)) s.qd[i] = (*rates)[name].number(-biped2d::kDivergenceSpeed, biped2d::kDivergenceSpeed);
  }
  auto check_names = [](const Field& f) {
    for (const auto& [key, _] : f.json().items()) {
      bool known = false;
      for (auto n : biped2d::kCoordinateNames) known = known || key == n;
      if (!known) Field(f.json()[key], f.file(), f.path() + "." + key).fail("unknown coordinate name");
    }
  };
  check_names(coordinates);
  if (rates) check_names(*rates);
  if (root.has("time")) s.time = root["time"].number(0.0, 1e6);
  return s;
}

Json to_json(const biped2d::State& s) {
  Json coordinates = Json::object(), rates = Json::object();
  for (int i = 0; i < biped2d::kCoordinates; ++i) {
    coordinates[std::string(biped2d::kCoordinateNames[i])] = s.q[i];
    rates[std::string(biped2d::kCoordinateNames[i])] = s.qd[i];
  }
  return {{"time", s.time}, {"coordinates", coordinates}, {"rates", rates}};
}

biped2d::State load_biped2d_state(const std::filesystem::path& path) {
  const Json json = read_json_file(path);
  return biped2d_state_from_json(Field(json, path.string()));
}

}  // namespace walklab::io

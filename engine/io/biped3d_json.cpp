#include "io/biped3d_json.hpp"

#include <cmath>
#include <string>

namespace walklab::io {
namespace {

std::array<double, 3> triple(const Field& f) {
  f.array_size(3);
  return {f[0].positive(), f[1].positive(), f[2].positive()};
}

biped3d::LimbParams limb3d_from_json(const Field& f) {
  f.only_keys({"mass", "length", "com_from_joint", "radius"});
  biped3d::LimbParams l{f["mass"].positive(), f["length"].positive(),
                        f["com_from_joint"].number(0.0, 10.0), f["radius"].positive()};
  if (l.com_from_joint > l.length) f["com_from_joint"].fail("must not exceed the segment's length");
  return l;
}

Json to_json(const biped3d::LimbParams& l) {
  return {{"mass", l.mass},
          {"length", l.length},
          {"com_from_joint", l.com_from_joint},
          {"radius", l.radius}};
}

biped3d::JointLimit limit3d_from_json(const Field& f) {
  f.only_keys({"min", "max", "stiffness", "damping"});
  biped3d::JointLimit l{f["min"].number(-3.2, 3.2), f["max"].number(-3.2, 3.2),
                        f["stiffness"].number(0.0, 1e7), f["damping"].number(0.0, 1e5)};
  if (l.min > l.max) f["min"].fail("must not exceed max");
  return l;
}

Json to_json(const biped3d::JointLimit& l) {
  return {{"min", l.min}, {"max", l.max}, {"stiffness", l.stiffness}, {"damping", l.damping}};
}

void read_named(const Field& f, biped3d::Coordinates& values, double limit) {
  if (!f.json().is_object()) f.fail("expected an object of coordinate name: value");
  for (const auto& [key, _] : f.json().items()) {
    int index = -1;
    for (int i = 0; i < biped3d::kCoordinates; ++i)
      if (key == biped3d::kCoordinateNames[i]) index = i;
    if (index < 0) f[key].fail("unknown coordinate name");
    values[index] = f[key].number(-limit, limit);
  }
}

}  // namespace

biped3d::State biped3d_state_from_json(const Field& root) {
  root.only_keys({"description", "coordinates", "rates"});
  biped3d::State s;
  // Every coordinate, as in 2D: a pose with one left out would stand the walker at a zero there
  // (a hip at height 0 falls at once). Rates left out are 0.
  const Field coordinates = root["coordinates"];
  read_named(coordinates, s.q, 1e4);
  for (const std::string_view name : biped3d::kCoordinateNames) (void)coordinates[std::string(name)];
  if (root.has("rates")) read_named(root["rates"], s.qd, biped3d::kDivergenceSpeed);
  return s;
}

Json to_json(const biped3d::State& s) {
  Json coordinates = Json::object(), rates = Json::object();
  for (int i = 0; i < biped3d::kCoordinates; ++i) {
    coordinates[std::string(biped3d::kCoordinateNames[i])] = s.q[i];
    rates[std::string(biped3d::kCoordinateNames[i])] = s.qd[i];
  }
  return {{"coordinates", coordinates}, {"rates", rates}};
}

biped3d::Params biped3d_params_from_json(const Field& root) {
  root.only_keys({"description", "gravity", "time_step", "torso", "hip_link", "thigh", "shank",
                  "foot", "ankle_roll", "joint_limits", "contact", "hip_coupling",
                  "initial_state"});
  biped3d::Params p;
  p.gravity = root["gravity"].number(0.0, 100.0);
  p.time_step = root["time_step"].number(1e-5, 0.01);
  if (root.has("hip_coupling")) {
    const Field c = root["hip_coupling"];
    c.only_keys({"stiffness", "damping"});
    p.coupling_stiffness = c["stiffness"].number(0.0, 1e7);
    p.coupling_damping = c["damping"].number(0.0, 1e5);
  }

  const Field torso = root["torso"];
  torso.only_keys({"mass", "size", "com_above_hip"});
  p.torso = {torso["mass"].positive(), triple(torso["size"]),
             torso["com_above_hip"].number(0.0, 10.0)};
  const Field link = root["hip_link"];
  link.only_keys({"mass", "lateral_offset", "size"});
  p.hip_link = {link["mass"].positive(), link["lateral_offset"].positive(),
                link["size"].positive()};
  p.thigh = limb3d_from_json(root["thigh"]);
  p.shank = limb3d_from_json(root["shank"]);

  const Field foot = root["foot"];
  foot.only_keys({"mass", "size", "ankle_behind_centre", "contact_radius"});
  p.foot = {foot["mass"].positive(), triple(foot["size"]),
            foot["ankle_behind_centre"].number(-1.0, 1.0), foot["contact_radius"].positive()};
  if (2.0 * p.foot.contact_radius > p.foot.size[2] + 1e-12)
    foot["contact_radius"].fail(
        "the corner spheres must fit in the sole's thickness (at most half of it)");
  if (std::abs(p.foot.ankle_behind_centre) >= 0.5 * p.foot.size[0])
    foot["ankle_behind_centre"].fail("the ankle must lie above the foot");

  const Field roll = root["ankle_roll"];
  roll.only_keys({"stiffness", "damping"});
  p.ankle_roll = {roll["stiffness"].number(0.0, 1e5), roll["damping"].number(0.0, 1e4)};

  const Field limits = root["joint_limits"];
  limits.only_keys({"hip", "knee", "ankle", "hip_adduction", "ankle_roll"});
  p.limits.hip = limit3d_from_json(limits["hip"]);
  p.limits.knee = limit3d_from_json(limits["knee"]);
  p.limits.ankle = limit3d_from_json(limits["ankle"]);
  p.limits.hip_adduction = limit3d_from_json(limits["hip_adduction"]);
  p.limits.ankle_roll = limit3d_from_json(limits["ankle_roll"]);

  const Field contact = root["contact"];
  contact.only_keys({"stiffness", "damping", "friction"});
  p.contact = {contact["stiffness"].positive(), contact["damping"].number(0.0, 1e7),
               contact["friction"].number(0.0, 10.0)};

  if (root.has("initial_state")) p.initial_state = biped3d_state_from_json(root["initial_state"]);
  return p;
}

Json to_json(const biped3d::Params& p) {
  return {
      {"gravity", p.gravity},
      {"time_step", p.time_step},
      {"torso",
       {{"mass", p.torso.mass}, {"size", p.torso.size}, {"com_above_hip", p.torso.com_above_hip}}},
      {"hip_link",
       {{"mass", p.hip_link.mass},
        {"lateral_offset", p.hip_link.lateral_offset},
        {"size", p.hip_link.size}}},
      {"thigh", to_json(p.thigh)},
      {"shank", to_json(p.shank)},
      {"foot",
       {{"mass", p.foot.mass},
        {"size", p.foot.size},
        {"ankle_behind_centre", p.foot.ankle_behind_centre},
        {"contact_radius", p.foot.contact_radius}}},
      {"ankle_roll", {{"stiffness", p.ankle_roll.stiffness}, {"damping", p.ankle_roll.damping}}},
      {"joint_limits",
       {{"hip", to_json(p.limits.hip)},
        {"knee", to_json(p.limits.knee)},
        {"ankle", to_json(p.limits.ankle)},
        {"hip_adduction", to_json(p.limits.hip_adduction)},
        {"ankle_roll", to_json(p.limits.ankle_roll)}}},
      {"contact",
       {{"stiffness", p.contact.stiffness},
        {"damping", p.contact.damping},
        {"friction", p.contact.friction}}},
      {"hip_coupling", {{"stiffness", p.coupling_stiffness}, {"damping", p.coupling_damping}}},
      {"initial_state", to_json(p.initial_state)}};
}

biped3d::Params load_biped3d_params(const std::filesystem::path& path) {
  const Json json = read_json_file(path);
  return biped3d_params_from_json(Field(json, path.string()));
}

}  // namespace walklab::io

// Model parameter and state files: round trips and clear errors.
#include "io/biped2d_json.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace walklab::io {
namespace {

const std::filesystem::path kModel = std::filesystem::path(WALKLAB_ASSET_DIR) / "models/biped2d.json";

TEST(Biped2DJson, BundledModelIsTable1AndTable2) {
  const biped2d::Params p = load_biped2d_params(kModel);
  const biped2d::Params defaults;
  EXPECT_EQ(to_json(p), to_json(defaults));
}

TEST(Biped2DJson, ParamsRoundTripLosslessly) {
  biped2d::Params p;
  p.knee_limit = biped2d::Params::stiff_knee_limit();
  p.foot.inertia = 0.0061;
  const Json json = to_json(p);
  EXPECT_EQ(to_json(biped2d_params_from_json(Field(json, "x.json"))), json);
}

std::string params_error_of(const Json& json) {
  try {
    biped2d_params_from_json(Field(json, "model.json"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Biped2DJson, BadFieldsNameFileFieldAndProblem) {
  const Json good = to_json(biped2d::Params{});
  Json j = good;
  j["thigh"]["mass"] = -1.0;
  EXPECT_EQ(params_error_of(j), "model.json: thigh.mass: must be positive, found -1.0");
  j = good;
  j["contact"].erase("damping");
  EXPECT_EQ(params_error_of(j), "model.json: contact.damping: missing");
  j = good;
  j["joint_limits"]["knee"]["stifness"] = 3;
  EXPECT_NE(params_error_of(j).find("joint_limits.knee.stifness: unknown field"), std::string::npos);
  j = good;
  j["gravity"] = "strong";
  EXPECT_EQ(params_error_of(j), "model.json: gravity: expected a number, found string");
}

TEST(Biped2DJson, IntegratorIsOptionalNamedAndRoundTrips) {
  Json j = to_json(biped2d::Params{});
  EXPECT_EQ(j["integrator"], "semi_implicit_euler");
  j.erase("integrator");  // files written before the field read as they were run
  EXPECT_EQ(biped2d_params_from_json(Field(j, "old.json")).integrator, biped2d::Integrator::kSemiImplicitEuler);
  j["integrator"] = "explicit_euler";
  const biped2d::Params explicit_euler = biped2d_params_from_json(Field(j, "x.json"));
  EXPECT_EQ(explicit_euler.integrator, biped2d::Integrator::kExplicitEuler);
  EXPECT_EQ(to_json(explicit_euler)["integrator"], "explicit_euler");
  j["integrator"] = "rk4";
  EXPECT_EQ(params_error_of(j),
            "model.json: integrator: unknown integrator \"rk4\" (expected semi_implicit_euler or explicit_euler)");
}

TEST(Biped2DJson, BundledExplicitEulerModelDiffersOnlyInItsIntegrator) {
  biped2d::Params p = load_biped2d_params(kModel.parent_path() / "biped2d-explicit-euler.json");
  EXPECT_EQ(p.integrator, biped2d::Integrator::kExplicitEuler);
  p.integrator = biped2d::Integrator::kSemiImplicitEuler;
  EXPECT_EQ(to_json(p), to_json(biped2d::Params{}));
}

TEST(Biped2DJson, StateRoundTripAndUnknownName) {
  biped2d::State s;
  for (int i = 0; i < biped2d::kCoordinates; ++i) {
    s.q[i] = 0.1 * i;
    s.qd[i] = -0.05 * i;
  }
  const Json json = to_json(s);
  const biped2d::State back = biped2d_state_from_json(Field(json, "s.json"));
  EXPECT_EQ(back.q, s.q);
  EXPECT_EQ(back.qd, s.qd);
  Json bad = json;
  bad["coordinates"]["hip_z"] = 1.0;
  EXPECT_THROW(biped2d_state_from_json(Field(bad, "s.json")), InputError);
}

TEST(Biped2DJson, FileProblemsAreInputErrors) {
  const auto dir = std::filesystem::temp_directory_path() / "walklab_json_test";
  std::filesystem::create_directories(dir);
  EXPECT_THROW(load_biped2d_params(dir / "missing.json"), InputError);
  EXPECT_THROW(load_biped2d_params(dir), InputError);
  std::ofstream(dir / "truncated.json") << "{\"gravity\": 9.8";
  try {
    load_biped2d_params(dir / "truncated.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace walklab::io

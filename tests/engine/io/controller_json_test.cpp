// Controller files: lossless round trips and errors that name the field.
#include "io/controller_json.hpp"

#include <gtest/gtest.h>

#include "control/biped2d_inputs.hpp"
#include "core/random.hpp"
#include "evolution/operators.hpp"

namespace walklab::io {
namespace {

namespace in = control::biped2d_inputs;

TEST(ControllerJson, RoundTripIsLossless) {
  Rng rng(1);
  control::Controller c = evolution::bootstrap_individual(evolution::random_lpd_individual(rng),
                                                          control::Topology::kFIL, 0.01, rng);
  evolution::prune_random_link(c, rng);  // SIL: an arbitrary mask
  c.normalisation.set_range(in::kBodyRate, -3.3, 7.1);
  c.provenance = {"walklab evolve --seed 4", 4, 77, 12.5, "test"};
  const Json j = to_json(c);
  const control::Controller back = controller_from_json(Field(j, "c.json"));
  EXPECT_EQ(to_json(back), j);
  for (int n = 0; n < c.network_count; ++n) {
    EXPECT_EQ(back.networks[n].mask, c.networks[n].mask);
    for (int i = 0; i < c.input_count; ++i) {
      if (c.networks[n].mask[i]) {
        EXPECT_EQ(back.networks[n].walk[i], c.networks[n].walk[i]);
      }
    }
  }
  EXPECT_EQ(back.normalisation.scale, c.normalisation.scale);
  EXPECT_EQ(back.t_init, c.t_init);
}

std::string controller_error_of(const Json& j) {
  try {
    controller_from_json(Field(j, "c.json"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ControllerJson, ErrorsNameTheField) {
  const Json good = to_json(in::make_controller(control::Topology::kLPD));
  Json j = good;
  j["networks"][2]["walk"]["stance_knee_angel"] = 1.0;
  EXPECT_NE(controller_error_of(j).find("networks[2].walk.stance_knee_angel: unknown input"), std::string::npos) << controller_error_of(j);
  j = good;
  j["networks"][0]["walk"].erase("bias");
  EXPECT_NE(controller_error_of(j).find("cannot be pruned"), std::string::npos);
  j = good;
  j["t_init"] = 3.0;
  EXPECT_NE(controller_error_of(j).find("t_init: 3 is outside [0, 2]"), std::string::npos) << controller_error_of(j);
  j = good;
  j["topology"] = "XYZ";
  EXPECT_NE(controller_error_of(j).find("topology: unknown topology"), std::string::npos);
  j = good;
  j["networks"].erase(5);
  EXPECT_NE(controller_error_of(j).find("networks: expected 6 elements, found 5"), std::string::npos);
  j = good;
  j["networks"][1]["walk"]["body_angle"] = 2.0;  // a non-local link in a file that says LPD
  EXPECT_NE(controller_error_of(j).find("do not match topology LPD"), std::string::npos);
  j = good;
  j["networks"][1]["learning_rate"] = -1.0;
  EXPECT_NE(controller_error_of(j).find("learning_rate"), std::string::npos);
}

}  // namespace
}  // namespace walklab::io

// The connection survival table (paper Table 3).
#include "analysis/survival.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "control/biped2d_inputs.hpp"
#include "core/error.hpp"

namespace walklab::analysis {
namespace {

namespace in = control::biped2d_inputs;

TEST(SurvivalTable, ReadsThePapersTable3) {
  const SurvivalTable t = read_survival_csv(WALKLAB_TEST_DATA "/paper_table3.csv");
  ASSERT_EQ(t.rows(), 16);
  ASSERT_EQ(t.columns(), 6);
  EXPECT_EQ(t.inputs[0], "body_angle");
  EXPECT_EQ(t.networks[4], "stance_ankle");
  EXPECT_DOUBLE_EQ(t.at(in::kSwingKneeAngle, in::kInterLegNetwork), 0.80);
  EXPECT_DOUBLE_EQ(t.at(in::kSwingKneeRate, in::kUpperBodyNetwork), 0.84);
  // Bold in Table 3: each network's own angle and rate, and the bias.
  int fixed = 0;
  for (int i = 0; i < t.rows(); ++i)
    for (int n = 0; n < t.columns(); ++n) {
      fixed += t.is_fixed(i, n);
      if (t.is_fixed(i, n)) {
        EXPECT_DOUBLE_EQ(t.at(i, n), 1.0) << t.inputs[i] << " " << t.networks[n];
      }
    }
  EXPECT_EQ(fixed, 18);
  // §2.7.5: links kept in at least 40 of 50 runs, not fixed, are the RSIL set: 15 of 78.
  int rsil = 0;
  for (int i = 0; i < t.rows(); ++i)
    for (int n = 0; n < t.columns(); ++n) rsil += !t.is_fixed(i, n) && t.at(i, n) >= 0.8;
  EXPECT_EQ(rsil, 15);
}

TEST(SurvivalTable, CountsMasksOfControllersAndRoundTripsThroughCsv) {
  control::Controller a = in::make_controller(control::Topology::kFIL);
  control::Controller b = a;
  b.networks[in::kUpperBodyNetwork].mask[in::kDoubleStance] = false;
  a.networks[in::kUpperBodyNetwork].mask[in::kDoubleStance] = true;
  b.networks[in::kSwingKneeNetwork].mask[in::kBodyAngle] = false;
  a.networks[in::kSwingKneeNetwork].mask[in::kBodyAngle] = false;
  const SurvivalTable t = survival_from_controllers({a, b});
  EXPECT_EQ(t.controllers, 2);
  EXPECT_DOUBLE_EQ(t.at(in::kDoubleStance, in::kUpperBodyNetwork), 0.5);
  EXPECT_DOUBLE_EQ(t.at(in::kBodyAngle, in::kSwingKneeNetwork), 0.0);
  EXPECT_DOUBLE_EQ(t.at(in::kBias, in::kSwingKneeNetwork), 1.0);
  EXPECT_TRUE(t.is_fixed(in::kStanceAnkleRate, in::kStanceAnkleNetwork));
  EXPECT_FALSE(t.is_fixed(in::kStanceAnkleRate, in::kUpperBodyNetwork));

  const auto path = std::filesystem::temp_directory_path() /
                    ("walklab-survival-" + std::to_string(::getpid()) + ".csv");
  write_survival_csv(path, t);
  const SurvivalTable back = read_survival_csv(path);
  EXPECT_EQ(back.inputs, t.inputs);
  EXPECT_EQ(back.networks, t.networks);
  EXPECT_EQ(back.values, t.values);
  EXPECT_EQ(back.fixed, t.fixed);
  std::filesystem::remove(path);

  control::Controller lpd3 = a;
  lpd3.network_count = 5;
  EXPECT_THROW(survival_from_controllers({a, lpd3}), InputError);
  EXPECT_THROW(survival_from_controllers({}), InputError);
}

TEST(SurvivalTable, BadValuesAreInputErrors) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("walklab-survival-bad-" + std::to_string(::getpid()) + ".csv");
  std::ofstream(path) << "input,a,b\nx,0.5,1.5\n";
  try {
    read_survival_csv(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2: b: 1.5 is outside [0, 1]"), std::string::npos)
        << e.what();
  }
  std::ofstream(path) << "input,a,b\nx,0.5\n";
  EXPECT_THROW(read_survival_csv(path), InputError);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace walklab::analysis

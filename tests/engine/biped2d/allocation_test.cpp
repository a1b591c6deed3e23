// DESIGN.md: a simulation step makes no heap allocation.
#include <gtest/gtest.h>

#include "biped2d/walker.hpp"
#include "support/allocation_counter.hpp"
#include "support/biped2d_fixtures.hpp"
#include "terrain/terrain2d.hpp"

namespace walklab::biped2d {
namespace {

TEST(Allocation, CounterSeesAnAllocation) {
  if (!testing::counting_enabled()) GTEST_SKIP() << "sanitizer build: its allocator replaces the counter";
  testing::reset_allocation_count();
  auto* p = new int(3);
  EXPECT_EQ(testing::allocation_count(), 1u);
  delete p;
}

TEST(Allocation, WalkerStepAllocatesNothing) {
  if (!testing::counting_enabled()) GTEST_SKIP() << "sanitizer build: its allocator replaces the counter";
  const Params p;
  const auto terrain = terrain::make_rough_terrain(5);
  const State posture = standing_state(p, terrain);
  State s = posture;
  testing::reset_allocation_count();
  for (int i = 0; i < 2000; ++i) step(p, terrain, testing::hold_posture(posture, s), s);
  EXPECT_EQ(testing::allocation_count(), 0u);
}

}  // namespace
}  // namespace walklab::biped2d

#pragma once
// Counts heap allocations made by this thread while a scope is open, for tests that guard the
// hot path (DESIGN.md: "a simulation step makes no heap allocation").
#include <cstddef>

namespace walklab::testing {

/// Number of operator new calls on this thread since the last reset.
std::size_t allocation_count();
void reset_allocation_count();
/// False in sanitizer builds, whose own allocator replaces the counting one.
bool counting_enabled();

}  // namespace walklab::testing

#include "biped3d/ode_runtime.hpp"

#include <ode/ode.h>

#include <mutex>
#include <stdexcept>

static_assert(sizeof(dReal) == sizeof(double), "WalkLab needs ODE built in double precision");

namespace walklab::biped3d {
namespace {

// ODE is never closed (dCloseODE): worlds may live until the process exits.
void init_ode_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (!dInitODE2(0)) throw std::runtime_error("ODE failed to initialise");
  });
}

struct ThreadData {
  ThreadData() {
    if (!dAllocateODEDataForThread(dAllocateMaskAll))
      throw std::runtime_error("ODE failed to allocate thread data");
  }
  ~ThreadData() { dCleanupODEAllDataForThread(); }
};

}  // namespace

void ensure_ode_thread() {
  init_ode_once();
  thread_local ThreadData data;
  (void)data;
}

}  // namespace walklab::biped3d

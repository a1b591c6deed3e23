#pragma once
// ODE's process- and thread-level set-up (DESIGN.md, facts about the stack).

namespace walklab::biped3d {

/// Makes ODE usable on the calling thread: initialises the library once per process
/// (dInitODE2) and allocates this thread's ODE data once per thread (dAllocateODEDataForThread),
/// released when the thread exits. Cheap after the first call on a thread; any thread may call.
void ensure_ode_thread();

}  // namespace walklab::biped3d

#pragma once

#include <lcm/lcm-cpp.hpp>

namespace cov::net {

/// Waits up to `timeout` seconds (µs resolution, unlike handleTimeout's ms) for a message and
/// dispatches it. @return true when one was handled.
bool handleFor(lcm::LCM& lcm, double timeout);

/// Installs SIGINT/SIGTERM handlers that set a flag (no work in the handler).
void installStopHandlers();
/// Whether SIGINT or SIGTERM arrived.
bool stopRequested();

}  // namespace cov::net

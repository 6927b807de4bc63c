// SIGINT and SIGTERM during a run: the handler only raises a flag; the time loop
// sees it at the end of the current step, writes a checkpoint and stops cleanly.
#pragma once

namespace hvisim {

// Installs the handlers (idempotent) and clears any earlier request.
void install_interrupt_handlers();

// The signal number received since installation, or 0.
int interrupt_signal();

}  // namespace hvisim

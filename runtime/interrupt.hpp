#pragma once
// A request to stop, from outside the run (Ctrl-C, SIGTERM: the command line's signal handlers make
// it): a run going on ends at its next step as `interrupted`, its outputs written as at any end, and
// batches and campaigns start no further runs. One flag per process, safe to set from a signal handler.

#include <atomic>

namespace hemuro::runtime {

void request_interrupt() noexcept;
bool interrupt_requested() noexcept;
void clear_interrupt() noexcept;  // tests

// A module (docs/design.md, "Modules") holds a copy of this library and so a flag of its own: the command
// hands it its flag, the one its signal handlers set, before it calls into the module.
std::atomic<bool>* interrupt_flag() noexcept;
void use_interrupt_flag(std::atomic<bool>* flag) noexcept;

} // namespace hemuro::runtime

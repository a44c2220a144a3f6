#pragma once
// A request to stop, from outside the run (Ctrl-C, SIGTERM: the command line's signal handlers make
// it): a run going on ends at its next step as `interrupted`, its outputs written as at any end, and
// batches and campaigns start no further runs. One flag per process, safe to set from a signal handler.

namespace hemuro::runtime {

void request_interrupt() noexcept;
bool interrupt_requested() noexcept;
void clear_interrupt() noexcept;  // tests

} // namespace hemuro::runtime

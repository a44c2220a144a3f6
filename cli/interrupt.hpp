#pragma once
// Ctrl-C and SIGTERM: the first asks what runs (a run, a batch, a campaign, a node) to stop and write
// what it has (runtime/interrupt.hpp); a second Ctrl-C ends the process at once (a second SIGTERM
// changes nothing). Either way the exit code is 130 (128 + SIGINT), as a shell's for an interrupted
// command.

namespace hemuro::cli {

inline constexpr int interrupted_exit = 130;

void stop_on_signals();

} // namespace hemuro::cli

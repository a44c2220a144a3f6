#include "cli/interrupt.hpp"

#include "runtime/interrupt.hpp"

#include <signal.h>
#include <unistd.h>

namespace hemuro::cli {

namespace {

// A second Ctrl-C quits at once; a second SIGTERM changes nothing (a dying launcher's parent-death
// signal may come more than once).
extern "C" void on_signal(int signal) {
  if (runtime::interrupt_requested()) {
    if (signal == SIGINT) _exit(interrupted_exit);
    return;
  }
  runtime::request_interrupt();
  static constexpr char text[] = "\nhemuro: interrupted: ending and writing the outputs (again to quit at once)\n";
  const ssize_t written = write(STDERR_FILENO, text, sizeof text - 1);
  (void)written;
}

} // namespace

void stop_on_signals() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

} // namespace hemuro::cli

#pragma once
// The CLI's terminal: event lines `[12.3456 s][Agent] text` (as events.log has them) and, when stdout is a
// terminal, a progress bar on the last line that the lines scroll above.

#include "runtime/batch.hpp"
#include "runtime/run.hpp"

#include <spdlog/sinks/base_sink.h>

#include <cstdio>
#include <memory>
#include <mutex>
#include <string>

namespace hemuro::cli {

class Terminal : public spdlog::sinks::base_sink<std::mutex> {
public:
  Terminal(std::FILE* out, bool progress_bar, bool event_lines);

  // Redraws the bar (no-op without a bar).
  void progress(const runtime::Progress& p);
  void progress(const runtime::BatchProgress& p);
  // Removes the bar before the CLI prints its own output.
  void finish();

protected:
  void sink_it_(const spdlog::details::log_msg& msg) override;
  void flush_() override;

private:
  void clear_bar();
  void draw_bar();
  void show_bar(double fraction, const std::string& text);

  std::FILE* out_;
  bool bar_enabled_;
  bool lines_;
  bool bar_shown_ = false;
  std::string bar_;
};

// A logger writing the event lines through `terminal`.
std::shared_ptr<spdlog::logger> make_terminal_logger(std::shared_ptr<Terminal> terminal);

} // namespace hemuro::cli

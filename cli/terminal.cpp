#include "cli/terminal.hpp"

#include <spdlog/spdlog.h>

#include <cmath>

namespace hemuro::cli {

Terminal::Terminal(std::FILE* out, bool progress_bar, bool event_lines)
  : out_(out), bar_enabled_(progress_bar), lines_(event_lines) {}

void Terminal::progress(const runtime::Progress& p) {
  if (!bar_enabled_) return;
  char text[96];
  std::snprintf(text, sizeof text, "%zu/%zu missions  t = %.1f s simulated", p.missions_done, p.missions_total, p.sim_time);
  show_bar(p.missions_total ? static_cast<double>(p.missions_done) / p.missions_total : 0.0, text);
}

void Terminal::progress(const runtime::BatchProgress& p) {
  if (!bar_enabled_) return;
  char text[96];
  const double left = p.done ? p.wall_s / p.done * (p.total - p.done) : 0.0;
  std::snprintf(text, sizeof text, "%zu/%zu runs  %.1f s, about %.0f s left", p.done, p.total, p.wall_s, left);
  show_bar(p.total ? static_cast<double>(p.done) / p.total : 0.0, text);
}

void Terminal::show_bar(double fraction, const std::string& text) {
  std::lock_guard lock{mutex_};
  constexpr int width = 30;
  const int filled = static_cast<int>(std::lround(fraction * width));
  bar_ = "[" + std::string(filled, '#') + std::string(width - filled, '-') + "] " + text;
  clear_bar();
  draw_bar();
  std::fflush(out_);
}

void Terminal::finish() {
  std::lock_guard lock{mutex_};
  clear_bar();
  bar_enabled_ = false;
  std::fflush(out_);
}

void Terminal::sink_it_(const spdlog::details::log_msg& msg) {
  if (!lines_) return;
  spdlog::memory_buf_t formatted;
  formatter_->format(msg, formatted);
  clear_bar();
  std::fwrite(formatted.data(), 1, formatted.size(), out_);
  draw_bar();
}

void Terminal::flush_() { std::fflush(out_); }

void Terminal::clear_bar() {
  if (!bar_shown_) return;
  std::fputs("\r\033[K", out_);
  bar_shown_ = false;
}

void Terminal::draw_bar() {
  if (!bar_enabled_ || bar_.empty()) return;
  std::fputs(bar_.c_str(), out_);
  bar_shown_ = true;
}

std::shared_ptr<spdlog::logger> make_terminal_logger(std::shared_ptr<Terminal> terminal) {
  auto logger = std::make_shared<spdlog::logger>("terminal", std::move(terminal));
  logger->set_pattern("%v");
  logger->set_level(spdlog::level::info);
  return logger;
}

} // namespace hemuro::cli

#pragma once
// history.jsonl: one JSON object per event, in the order they happened.
// Only the fields an event sets are written; a reader restores the defaults.

#include "history/event.hpp"

#include <filesystem>
#include <iosfwd>
#include <stdexcept>
#include <string>

namespace hemuro::history {

std::string to_json_line(const Event& event);

// Throws HistoryError naming the line and what is wrong.
Event from_json_line(const std::string& line);

void write_jsonl(std::ostream& out, const History& history);
void write_jsonl(const std::filesystem::path& file, const History& history);

// Throws HistoryError("FILE:LINE: what").
History read_jsonl(const std::filesystem::path& file);

class HistoryError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

} // namespace hemuro::history

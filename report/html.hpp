#pragma once
// The page around a report's charts and tables: one self-contained HTML file,
// styles inline, no script and nothing fetched.

#include <filesystem>
#include <string>

namespace hemuro::report {

std::string page(const std::string& title, const std::string& body);

// <tr><th>label</th><td>value</td></tr> with both escaped.
std::string row(const std::string& label, const std::string& value);

// Throws std::runtime_error naming the file when it cannot be written.
void write_file(const std::filesystem::path& file, const std::string& text);

} // namespace hemuro::report

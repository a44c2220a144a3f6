#include "report/html.hpp"

#include "report/svg.hpp"
#include "runtime/outputs.hpp"

#include <fstream>
#include <stdexcept>

namespace hemuro::report {

namespace {

constexpr const char* style = R"(
body { font-family: sans-serif; margin: 24px auto; max-width: 1000px; color: #222; line-height: 1.4; }
h1 { font-size: 1.5em; margin-bottom: 0.2em; }
h2 { font-size: 1.2em; margin-top: 2em; border-bottom: 1px solid #ddd; }
p.how { color: #555; font-size: 0.92em; margin-top: 0.2em; }
p.note { background: #fff6d6; border: 1px solid #e8d48a; padding: 6px 10px; }
table { border-collapse: collapse; font-size: 0.9em; }
th, td { border: 1px solid #ddd; padding: 3px 8px; text-align: left; }
th { background: #f4f4f4; }
td.n { text-align: right; font-variant-numeric: tabular-nums; }
table.facts th { width: 220px; }
table.missions, table.runs { font-size: 0.8em; }
.chart { overflow-x: auto; }
)";

} // namespace

std::string page(const std::string& title, const std::string& body) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + escape(title) +
         "</title>\n<style>" + style + "</style>\n</head>\n<body>\n" + body + "</body>\n</html>\n";
}

std::string row(const std::string& label, const std::string& value) {
  return "<tr><th>" + escape(label) + "</th><td>" + escape(value) + "</td></tr>\n";
}

void write_file(const std::filesystem::path& file, const std::string& text) { runtime::write_output(file, text); }

} // namespace hemuro::report

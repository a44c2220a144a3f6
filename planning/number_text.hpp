#pragma once
// Numbers in the planning layer's messages and log lines, printf-formatted ("%.2f" unless told).

#include <cstdio>
#include <string>

namespace hemuro::planning {

inline std::string number_text(double v, const char* format = "%.2f") {
  char buf[48];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

} // namespace hemuro::planning

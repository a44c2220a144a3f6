#pragma once
// A small SVG writer: elements appended to a document, text escaped, numbers
// rounded. Charts build on it (report/charts.hpp).

#include <initializer_list>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace hemuro::report {

std::string escape(const std::string& text);  // for XML text and attribute values
std::string num(double v);                    // at most two decimals, no trailing zeros

using Attributes = std::vector<std::pair<std::string, std::string>>;

class Svg {
public:
  Svg(double width, double height, const std::string& css_class);

  void open(const std::string& tag, const Attributes& attributes = {});  // a group
  void close(const std::string& tag);
  void element(const std::string& tag, const Attributes& attributes, const std::string& text = "");
  void rect(double x, double y, double w, double h, const Attributes& attributes);
  void line(double x1, double y1, double x2, double y2, const Attributes& attributes);
  void text(double x, double y, const std::string& text, const Attributes& attributes = {});
  // A title child: the tooltip of the element it is put in.
  void title(const std::string& text);

  // An attribute of the <svg> element itself (data- attributes naming what the chart shows).
  void set(const std::string& name, const std::string& value);

  std::string str() const;  // the <svg> element, with its xmlns (a file of its own or inline)

private:
  std::ostringstream body_;
  double width_, height_;
  std::string class_;
  Attributes attributes_;
};

// A linear scale from a data range to pixels.
struct Scale {
  double d0, d1, p0, p1;
  double operator()(double v) const { return d1 == d0 ? p0 : p0 + (v - d0) / (d1 - d0) * (p1 - p0); }
};

// Round tick values covering [lo, hi], about `count` of them.
std::vector<double> ticks(double lo, double hi, int count);

// The colour of the i-th series (robots, allocators), distinguishable on white.
std::string series_colour(std::size_t i);

} // namespace hemuro::report

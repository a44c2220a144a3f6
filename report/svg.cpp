#include "report/svg.hpp"

#include <array>
#include <cmath>
#include <cstdio>

namespace hemuro::report {

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
    case '&': out += "&amp;"; break;
    case '<': out += "&lt;"; break;
    case '>': out += "&gt;"; break;
    case '"': out += "&quot;"; break;
    case '\'': out += "&#39;"; break;
    default: out += c;
    }
  }
  return out;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", std::abs(v) < 0.005 ? 0.0 : v);
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

namespace {

std::string attributes_text(const Attributes& attributes) {
  std::string out;
  for (const auto& [k, v] : attributes) out += " " + k + "=\"" + escape(v) + "\"";
  return out;
}

} // namespace

Svg::Svg(double width, double height, const std::string& css_class) : width_(width), height_(height), class_(css_class) {}

void Svg::open(const std::string& tag, const Attributes& attributes) { body_ << "<" << tag << attributes_text(attributes) << ">"; }
void Svg::close(const std::string& tag) { body_ << "</" << tag << ">\n"; }

void Svg::element(const std::string& tag, const Attributes& attributes, const std::string& text) {
  body_ << "<" << tag << attributes_text(attributes);
  if (text.empty()) body_ << "/>";
  else body_ << ">" << escape(text) << "</" << tag << ">";
}

void Svg::rect(double x, double y, double w, double h, const Attributes& attributes) {
  Attributes a{{"x", num(x)}, {"y", num(y)}, {"width", num(std::max(w, 0.0))}, {"height", num(std::max(h, 0.0))}};
  a.insert(a.end(), attributes.begin(), attributes.end());
  element("rect", a);
}

void Svg::line(double x1, double y1, double x2, double y2, const Attributes& attributes) {
  Attributes a{{"x1", num(x1)}, {"y1", num(y1)}, {"x2", num(x2)}, {"y2", num(y2)}};
  a.insert(a.end(), attributes.begin(), attributes.end());
  element("line", a);
}

void Svg::text(double x, double y, const std::string& content, const Attributes& attributes) {
  Attributes a{{"x", num(x)}, {"y", num(y)}};
  a.insert(a.end(), attributes.begin(), attributes.end());
  element("text", a, content);
}

void Svg::title(const std::string& text) { element("title", {}, text); }

void Svg::set(const std::string& name, const std::string& value) { attributes_.emplace_back(name, value); }

std::string Svg::str() const {
  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"" << escape(class_) << "\"" << attributes_text(attributes_)
      << " width=\"" << num(width_)
      << "\" height=\"" << num(height_) << "\" viewBox=\"0 0 " << num(width_) << " " << num(height_)
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << body_.str() << "</svg>\n";
  return out.str();
}

std::vector<double> ticks(double lo, double hi, int count) {
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / std::max(count, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (raw <= m * magnitude) {
      step = m * magnitude;
      break;
    }
  std::vector<double> out;
  for (double v = std::ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) out.push_back(v);
  return out;
}

std::string series_colour(std::size_t i) {
  static const std::array<const char*, 8> palette{"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                                  "#ff7f0e", "#17becf", "#8c564b", "#e377c2"};
  return palette[i % palette.size()];
}

} // namespace hemuro::report

#include "report/batch_report.hpp"

#include "report/html.hpp"
#include "report/svg.hpp"
#include "runtime/batch_table.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>

namespace hemuro::report {

namespace {

// The parameter whose values are drawn as series, when it is swept.
constexpr const char* series_parameter = "allocator";
// Past this many, the chart would be a smear: the table has them.
constexpr std::size_t max_charted_configurations = 300;

std::string label_of(const runtime::BatchConfiguration& c) {
  std::string out;
  for (const auto& [k, v] : c.settings)
    if (k != series_parameter) out += (out.empty() ? "" : " ") + k + "=" + v;
  return (out.empty() ? "" : out + ", ") + std::to_string(c.missions_per_run) + " missions";
}

std::string series_of(const runtime::BatchConfiguration& c) {
  const auto it = c.settings.find(series_parameter);
  return it == c.settings.end() ? "runs" : it->second;
}

struct ScenarioChart {
  std::string scenario;
  std::vector<std::string> labels;   // x categories, in order of first appearance
  std::vector<std::string> series;
  std::vector<const runtime::BatchConfiguration*> configurations;
};

std::vector<ScenarioChart> charts_of(const std::vector<runtime::BatchConfiguration>& configurations) {
  std::vector<ScenarioChart> out;
  for (const auto& c : configurations) {
    auto it = std::find_if(out.begin(), out.end(), [&](const ScenarioChart& s) { return s.scenario == c.scenario; });
    if (it == out.end()) {
      out.push_back({c.scenario, {}, {}, {}});
      it = std::prev(out.end());
    }
    const std::string label = label_of(c), series = series_of(c);
    if (std::find(it->labels.begin(), it->labels.end(), label) == it->labels.end()) it->labels.push_back(label);
    if (std::find(it->series.begin(), it->series.end(), series) == it->series.end()) it->series.push_back(series);
    it->configurations.push_back(&c);
  }
  return out;
}

std::size_t index_of(const std::vector<std::string>& v, const std::string& s) {
  return static_cast<std::size_t>(std::find(v.begin(), v.end(), s) - v.begin());
}


std::string pct(double ours, double theirs) {
  return (ours >= theirs ? "+" : "") + num((ours - theirs) / theirs * 100.0) + " %";
}

} // namespace

std::string makespan_svg(const std::vector<runtime::BatchConfiguration>& configurations) {
  const auto charts = charts_of(configurations);
  constexpr double width = 960, panel = 330, left = 70, right = 20;
  Svg svg(width, panel * static_cast<double>(charts.size()) + 10, "makespan");
  for (std::size_t k = 0; k < charts.size(); ++k) {
    const auto& chart = charts[k];
    const double top = panel * static_cast<double>(k) + 40, bottom = top + panel - 120;
    double max_value = 1;
    for (const auto* c : chart.configurations)
      max_value = std::max({max_value, c->makespan_max, c->reference_makespan_s.value_or(0.0)});
    auto axis = ticks(0, max_value * 1.05, 5);
    if (axis.size() > 1 && axis.back() < max_value * 1.05) axis.push_back(axis.back() + (axis[1] - axis[0]));
    const Scale y{0, axis.back(), bottom, top};
    svg.text(left, top - 18, chart.scenario + ": makespan [s] over the seeds (min, median, max)",
             {{"font-weight", "bold"}});
    for (double v : axis) {
      svg.line(left, y(v), width - right, y(v), {{"stroke", "#e5e5e5"}});
      svg.text(left - 6, y(v) + 4, num(v), {{"text-anchor", "end"}});
    }
    const double group = (width - left - right) / static_cast<double>(chart.labels.size());
    const double slot = group / static_cast<double>(chart.series.size() + 1);
    // A label's words on lines of their own: configurations stay apart however many there are.
    for (std::size_t i = 0; i < chart.labels.size(); ++i) {
      std::vector<std::string> words{""};
      for (char ch : chart.labels[i]) {
        if (ch == ' ') words.emplace_back();
        else if (ch != ',') words.back() += ch;
      }
      for (std::size_t w = 0; w < words.size(); ++w)
        svg.text(left + group * (static_cast<double>(i) + 0.5), bottom + 14 + 11 * static_cast<double>(w), words[w],
                 {{"text-anchor", "middle"}, {"font-size", "9"}});
    }
    for (const auto* c : chart.configurations) {
      const std::size_t i = index_of(chart.labels, label_of(*c)), s = index_of(chart.series, series_of(*c));
      const double x = left + group * static_cast<double>(i) + slot * (static_cast<double>(s) + 1);
      svg.open("g", {{"class", "configuration"}, {"data-scenario", c->scenario}, {"data-label", chart.labels[i]},
                     {"data-series", chart.series[s]}, {"data-median", num(c->makespan_median)}});
      svg.title(c->scenario + " " + chart.labels[i] + ", " + chart.series[s] + ": min " + num(c->makespan_min) +
                ", median " + num(c->makespan_median) + ", max " + num(c->makespan_max) + " s over " +
                std::to_string(c->runs.size()) + " runs");
      svg.line(x, y(c->makespan_min), x, y(c->makespan_max),
               {{"class", "range"}, {"stroke", series_colour(s)}, {"stroke-width", "3"}});
      svg.line(x - 6, y(c->makespan_min), x + 6, y(c->makespan_min), {{"stroke", series_colour(s)}});
      svg.line(x - 6, y(c->makespan_max), x + 6, y(c->makespan_max), {{"stroke", series_colour(s)}});
      svg.element("circle", {{"class", "median"}, {"cx", num(x)}, {"cy", num(y(c->makespan_median))}, {"r", "5"},
                             {"fill", series_colour(s)}});
      svg.close("g");
    }
    // Published results: one per label (they do not depend on the series).
    std::map<std::string, const runtime::BatchConfiguration*> references;
    for (const auto* c : chart.configurations)
      if (c->reference_makespan_s) references.emplace(label_of(*c), c);
    for (const auto& [label, c] : references) {
      const double x = left + group * (static_cast<double>(index_of(chart.labels, label)) + 0.5);
      const double py = y(*c->reference_makespan_s);
      svg.open("g", {{"class", "reference"}, {"data-label", label}, {"data-value", num(*c->reference_makespan_s)}});
      svg.title(c->reference + ": " + num(*c->reference_makespan_s) + " s");
      svg.element("path", {{"d", "M" + num(x) + " " + num(py - 7) + " L" + num(x + 7) + " " + num(py) + " L" + num(x) +
                                     " " + num(py + 7) + " L" + num(x - 7) + " " + num(py) + " Z"},
                           {"fill", "none"}, {"stroke", "#000"}, {"stroke-width", "2"}});
      svg.close("g");
    }
    double lx = left;
    for (std::size_t s = 0; s < chart.series.size(); ++s) {
      svg.element("circle", {{"cx", num(lx + 5)}, {"cy", num(bottom + 66)}, {"r", "5"}, {"fill", series_colour(s)}});
      svg.text(lx + 14, bottom + 70, chart.series[s]);
      lx += 30 + 7.0 * static_cast<double>(chart.series[s].size());
    }
    if (!references.empty()) {
      svg.element("path", {{"d", "M" + num(lx + 5) + " " + num(bottom + 59) + " l7 7 l-7 7 l-7 -7 Z"}, {"fill", "none"},
                           {"stroke", "#000"}, {"stroke-width", "2"}});
      svg.text(lx + 16, bottom + 70, "published result (hover for its source)");
    }
  }
  return svg.str();
}

namespace {

std::string settings_text(const config::ParameterSettings& settings) {
  std::string out;
  for (const auto& [k, v] : settings) out += (out.empty() ? "" : ", ") + k + "=" + v;
  return out;
}

std::string runs_page_name(std::size_t page) {
  return page == 0 ? "runs.html" : "runs-" + std::to_string(page + 1) + ".html";
}

std::string facts_html(const BatchFacts& f, std::size_t configurations) {
  std::string body = "<table class=\"facts\">\n";
  body += row("runs", std::to_string(f.runs) + " in " + std::to_string(configurations) + " configurations, " +
                        std::to_string(f.jobs) + " at a time" +
                        (f.shards > 1 ? " in each of " + std::to_string(f.shards) + " shards" : ""));
  if (f.resumed > 0)
    body += row("resumed", std::to_string(f.resumed) + " runs found complete, " + std::to_string(f.made) + " made");
  body += row(f.shards > 1 ? "wall time (longest shard)" : "wall time",
              num(f.prepare_wall_s + f.wall_s) + " s (" + num(f.prepare_wall_s) + " s loading and checking, " +
                num(f.wall_s) + " s running)");
  body += row("loaded once", std::to_string(f.world_loads) + " world(s), " + std::to_string(f.urdf_loads) + " URDF(s)" +
                               (f.shards > 1 ? " per shard" : ""));
  return body + "</table>\n";
}

std::string html_of(const BatchFacts& facts, const std::vector<runtime::BatchConfiguration>& configurations,
                    const std::string& chart, const std::string& section) {
  std::string body = "<h1>Batch report</h1>\n" + facts_html(facts, configurations.size()) + section;
  body += "<h2>Makespan</h2>\n<p class=\"how\">For every configuration, the time from the start until "
          "the last mission ended, in simulated seconds: the line spans the fastest and the slowest seed, the dot "
          "is the median; one colour per allocator. A black diamond is the published result for that "
          "configuration (the thesis ran each once, in Gazebo, in real time).</p>\n";
  body += configurations.size() <= max_charted_configurations
            ? "<div class=\"chart\">" + chart + "</div>\n"
            : "<p class=\"how\">Not drawn: " + std::to_string(configurations.size()) + " configurations, more than " +
                std::to_string(max_charted_configurations) + "; the table below and summary.md have them all.</p>\n";
  body += "<h2>Configurations</h2>\n<table class=\"configurations\">\n<tr><th>scenario</th><th>parameters</th>"
          "<th>runs</th><th>min [s]</th><th>median [s]</th><th>max [s]</th><th>published [s]</th>"
          "<th>median vs published</th><th>completed / failed / lost / unfinished</th></tr>\n";
  for (const auto& c : configurations) {
    body += "<tr><td>" + escape(c.scenario) + "</td><td>" + escape(settings_text(c.settings)) + "</td><td class=\"n\">" +
            std::to_string(c.runs.size()) + "</td><td class=\"n\">" + num(c.makespan_min) + "</td><td class=\"n\">" +
            num(c.makespan_median) + "</td><td class=\"n\">" + num(c.makespan_max) + "</td><td class=\"n\">" +
            (c.reference_makespan_s ? num(*c.reference_makespan_s) : "") + "</td><td class=\"n\">" +
            (c.reference_makespan_s ? pct(c.makespan_median, *c.reference_makespan_s) : "") + "</td><td>" +
            std::to_string(c.completed) + " / " + std::to_string(c.failed) + " / " + std::to_string(c.lost) + " / " +
            std::to_string(c.unfinished) + " of " + std::to_string(c.missions) + "</td></tr>\n";
  }
  body += "</table>\n<h2>Runs</h2>\n<p class=\"how\"><a class=\"runs\" href=\"runs.html\">Every run</a> (" +
          std::to_string(facts.runs) + ", " + std::to_string(runs_per_page) +
          " to a page), each with a link to its own report (timeline, battery levels, map); table.csv has them with "
          "every figure.</p>\n";
  return page("hemuro: batch of " + std::to_string(facts.runs) + " runs", body);
}

// One page of the runs: the table's header, its rows, links to the other pages.
class RunsPages {
public:
  RunsPages(std::filesystem::path dir, std::size_t total) : dir_(std::move(dir)), pages_((total + runs_per_page - 1) / runs_per_page) {}

  void add(const runtime::RunRecord& r) {
    if (rows_ == runs_per_page) flush();
    std::string link = r.folder + "/report.html";
    body_ += "<tr class=\"run\"><td class=\"n\">" + std::to_string(r.index + 1) + "</td><td>" + escape(r.scenario) +
             "</td><td>" + escape(settings_text(r.settings)) + "</td><td class=\"n\">" + std::to_string(r.seed) +
             "</td><td class=\"n\">" + num(r.makespan_s) + "</td><td class=\"n\">" + std::to_string(r.completed) +
             " of " + std::to_string(r.missions) + "</td><td class=\"n\">" + std::to_string(r.lost) +
             "</td><td class=\"n\">" + std::to_string(r.reallocations) + "</td><td class=\"n\">" +
             std::to_string(r.charging_requests) + "</td><td><a href=\"" + escape(link) + "\">report</a></td></tr>\n";
    ++rows_;
  }

  std::size_t finish() {
    if (rows_ > 0 || page_ == 0) flush();
    return page_;
  }

private:
  void flush() {
    std::string nav = "<p class=\"pages\"><a href=\"report.html\">the batch</a> | pages:";
    for (std::size_t p = 0; p < std::max<std::size_t>(pages_, 1); ++p)
      nav += p == page_ ? " <b>" + std::to_string(p + 1) + "</b>"
                        : " <a href=\"" + runs_page_name(p) + "\">" + std::to_string(p + 1) + "</a>";
    nav += "</p>\n";
    const std::string body = "<h1>Runs " + std::to_string(page_ * runs_per_page + 1) + " to " +
                             std::to_string(page_ * runs_per_page + rows_) + "</h1>\n" + nav +
                             "<table class=\"runs\">\n<tr><th>run</th><th>scenario</th><th>parameters</th><th>seed</th>"
                             "<th>makespan [s]</th><th>completed</th><th>lost</th><th>redirections</th>"
                             "<th>charging requests</th><th>report</th></tr>\n" +
                             body_ + "</table>\n" + nav;
    write_file(dir_ / runs_page_name(page_), page("hemuro: runs, page " + std::to_string(page_ + 1), body));
    body_.clear();
    rows_ = 0;
    ++page_;
  }

  std::filesystem::path dir_;
  std::size_t pages_;
  std::size_t page_ = 0, rows_ = 0;
  std::string body_;
};

} // namespace

BatchFacts facts_of(const runtime::BatchResult& batch) {
  BatchFacts f;
  f.runs = batch.runs.size();
  f.jobs = batch.jobs;
  f.prepare_wall_s = batch.prepare_wall_s;
  f.wall_s = batch.wall_s;
  f.world_loads = batch.world_loads;
  f.urdf_loads = batch.urdf_loads;
  f.made = batch.made;
  f.resumed = batch.resumed;
  return f;
}

std::string batch_report_html(const BatchFacts& facts, const std::vector<runtime::BatchConfiguration>& configurations,
                              const std::string& section) {
  return html_of(facts, configurations, makespan_svg(configurations), section);
}

std::size_t write_runs_pages(const std::filesystem::path& dir, const runtime::RecordSource& records, std::size_t total) {
  RunsPages pages(dir, total);
  records([&](const runtime::RunRecord& r) { pages.add(r); });
  return pages.finish();
}

std::string configurations_markdown(const std::vector<runtime::BatchConfiguration>& configurations) {
  std::vector<std::string> series;
  struct Row {
    std::string scenario, label, reference;
    std::optional<double> published;
    std::map<std::string, const runtime::BatchConfiguration*> by_series;
  };
  std::vector<Row> rows;
  for (const auto& c : configurations) {
    const std::string s = series_of(c), label = label_of(c);
    if (std::find(series.begin(), series.end(), s) == series.end()) series.push_back(s);
    auto it = std::find_if(rows.begin(), rows.end(), [&](const Row& r) { return r.scenario == c.scenario && r.label == label; });
    if (it == rows.end()) {
      rows.push_back({c.scenario, label, c.reference, c.reference_makespan_s, {}});
      it = std::prev(rows.end());
    }
    it->by_series[s] = &c;
  }
  std::string out = "| scenario | configuration | published [s] |";
  std::string rule = "| --- | --- | ---: |";
  for (const auto& s : series) {
    out += " " + s + ": median [min, max] [s] | " + s + " vs published |";
    rule += " ---: | ---: |";
  }
  out += " runs complete |\n" + rule + " --- |\n";
  for (const auto& r : rows) {
    out += "| " + r.scenario + " | " + r.label + " | " + (r.published ? num(*r.published) + " (" + r.reference + ")" : "") + " |";
    bool complete = true;
    for (const auto& s : series) {
      const auto it = r.by_series.find(s);
      if (it == r.by_series.end()) {
        out += " | |";
        continue;
      }
      const auto& c = *it->second;
      complete = complete && c.completed == c.missions && c.lost == 0;
      out += " " + num(c.makespan_median) + " [" + num(c.makespan_min) + ", " + num(c.makespan_max) + "] | " +
             (r.published ? pct(c.makespan_median, *r.published) : "") + " |";
    }
    out += std::string{complete ? " all missions, 0 lost" : " **missions left or lost**"} + " |\n";
  }
  return out;
}

std::vector<runtime::BatchConfiguration> write_batch_report(const std::filesystem::path& dir, const BatchFacts& facts,
                                                          const runtime::RecordSource& records, const std::string& section) {
  const auto configurations = runtime::batch_configurations(records);
  const std::string chart = makespan_svg(configurations);
  std::filesystem::create_directories(dir);
  write_file(dir / "makespan.svg", chart);
  write_file(dir / "summary.md", configurations_markdown(configurations));
  write_file(dir / "report.html", html_of(facts, configurations, chart, section));
  write_runs_pages(dir, records, facts.runs);
  return configurations;
}

} // namespace hemuro::report

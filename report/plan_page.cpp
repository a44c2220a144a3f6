#include "report/plan_page.hpp"

#include "physics/free_space.hpp"
#include "report/html.hpp"
#include "report/svg.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <string_view>
#include <tuple>

namespace hemuro::report {

namespace {

using physics::FreeSpaceRaster;

// What a drawn block of cells shows, worst first.
enum class Ink { obstacle, margin, cut_off, reached, count };
constexpr const char* ink_colour[] = {"#555555", "#dddddd", "#f3dc8a", "#bfe3b4"};
constexpr const char* ink_label[] = {"geometry", "too close to the geometry for the footprint",
                                     "free, but cut off from every start", "free, reached from a start"};

struct Named {
  std::string name, kind;  // kind: position, start, spot, goal
  double x = 0, y = 0;
  bool problem = false;
};

// Every place of the scenario worth a label: named positions, robot starts, spots, goals given as coordinates.
std::vector<Named> places(const runtime::PreparedRun& run, const std::vector<runtime::WorkProblem>& problems) {
  const auto& s = run.scenario;
  std::vector<Named> out;
  std::map<std::string, physics::Vec3> named;
  for (const auto& [name, p] : run.world->waypoints) named[name] = p;
  for (const auto& [name, p] : s.positions) named[name] = {p.x, p.y, p.z};
  for (const auto& [name, p] : named) out.push_back({name, "position", p.x(), p.y()});
  for (const auto& r : s.robots) out.push_back({r.name, "start", r.start.value.x, r.start.value.y});
  for (const auto& st : s.stations)
    for (const auto& spot : st.spots)
      out.push_back({st.name + "/" + spot.spec.name, "spot", spot.spec.position.x, spot.spec.position.y});
  for (const auto& m : s.missions)
    for (const auto& g : m.goals)
      if (g.name.empty()) out.push_back({g.entry, "goal", g.value.x, g.value.y});
  for (auto& n : out)
    for (const auto& p : problems)
      n.problem = n.problem || (std::abs(p.at.x - n.x) < 1e-9 && std::abs(p.at.y - n.y) < 1e-9);
  return out;
}

struct ModelSpace {
  std::string model;
  std::vector<const config::RobotSpec*> robots;
  std::shared_ptr<const physics::GroundFreeSpace> space;
  std::vector<bool> reached;  // by region
};

// "reached" or why none of the model's robots reaches (x, y).
std::string verdict(const ModelSpace& m, double x, double y) {
  std::string first;
  for (const auto* r : m.robots) {
    const std::string why =
      m.space->route_problem({r->start.value.x, r->start.value.y, r->start.value.z}, {x, y, r->start.value.z});
    if (why.empty()) return "reached";
    if (first.empty()) first = why;
  }
  return first;
}

// Where a place's label goes: beside it, where it overlaps no label placed before (else where it was first tried).
class Labels {
public:
  std::tuple<double, double, const char*> place(double x, double y, std::size_t characters) {
    const double w = 6.2 * static_cast<double>(characters), h = 11;
    struct Try {
      double dx, dy;  // from the place to the label's baseline start (or end, for "end")
      const char* anchor;
    };
    for (const Try& t : {Try{6, -5, "start"}, Try{6, 13, "start"}, Try{-6, -5, "end"}, Try{-6, 13, "end"},
                         Try{6, -18, "start"}, Try{6, 26, "start"}, Try{-6, -18, "end"}, Try{-6, 26, "end"}}) {
      const double x0 = std::string_view{t.anchor} == "end" ? x + t.dx - w : x + t.dx, y0 = y + t.dy - h;
      const Box box{x0, y0, x0 + w, y0 + h};
      if (std::none_of(boxes_.begin(), boxes_.end(), [&](const Box& b) { return b.overlaps(box); })) {
        boxes_.push_back(box);
        return {x + t.dx, y + t.dy, t.anchor};
      }
    }
    return {x + 6, y - 5, "start"};
  }

private:
  struct Box {
    double x0, y0, x1, y1;
    bool overlaps(const Box& b) const { return x0 < b.x1 && b.x0 < x1 && y0 < b.y1 && b.y0 < y1; }
  };
  std::vector<Box> boxes_;
};

Ink ink_of(std::int32_t cell, const ModelSpace& m) {
  if (cell == FreeSpaceRaster::obstacle) return Ink::obstacle;
  if (cell == FreeSpaceRaster::margin) return Ink::margin;
  return m.reached[cell] ? Ink::reached : Ink::cut_off;
}

std::string drawing(const ModelSpace& m, const std::vector<Named>& named) {
  const FreeSpaceRaster& r = m.space->raster();
  // Blocks of f x f cells, at most 500 across; a block shows its worst cell.
  const int f = std::max(1, static_cast<int>(std::ceil(std::max(r.width, r.height) / 500.0)));
  const int bw = (r.width + f - 1) / f, bh = (r.height + f - 1) / f;
  const double px = std::clamp(900.0 / bw, 1.0, 8.0);  // pixels per block
  const double metre = px / (r.resolution * f);
  const double margin_left = 36, margin_bottom = 24;
  const double width = bw * px + margin_left + 8, height = bh * px + margin_bottom + 8;
  const double x1 = r.x0 + r.width * r.resolution, y1 = r.y0 + r.height * r.resolution;
  const Scale X{r.x0, x1, margin_left, margin_left + r.width * r.resolution * metre};
  const Scale Y{r.y0, y1, 8 + r.height * r.resolution * metre, 8};
  Svg svg(width, height, "plan");
  std::vector<std::string> paths(static_cast<std::size_t>(Ink::count));
  for (int j = 0; j < bh; ++j) {
    int run_start = 0;
    Ink run_ink = Ink::count;
    for (int i = 0; i <= bw; ++i) {
      Ink ink = Ink::count;
      if (i < bw) {
        ink = Ink::reached;
        for (int dy = 0; dy < f && j * f + dy < r.height; ++dy)
          for (int dx = 0; dx < f && i * f + dx < r.width; ++dx)
            ink = std::min(ink, ink_of(r.cells[static_cast<std::size_t>(j * f + dy) * r.width + i * f + dx], m));
      }
      if (ink == run_ink) continue;
      if (run_ink != Ink::count) {
        const double top = 8 + (bh - 1 - j) * px;
        paths[static_cast<std::size_t>(run_ink)] += "M" + num(margin_left + run_start * px) + " " + num(top) + "h" +
                                                    num((i - run_start) * px) + "v" + num(px) + "h" +
                                                    num(-(i - run_start) * px) + "z";
      }
      run_start = i;
      run_ink = ink;
    }
  }
  for (std::size_t k = 0; k < paths.size(); ++k)
    if (!paths[k].empty()) svg.element("path", {{"d", paths[k]}, {"fill", ink_colour[k]}});
  // A metre grid, labelled every few metres.
  for (double x = std::ceil(r.x0); x <= x1; ++x) svg.line(X(x), Y(r.y0), X(x), Y(y1), {{"stroke", "#0000001a"}});
  for (double y = std::ceil(r.y0); y <= y1; ++y) svg.line(X(r.x0), Y(y), X(x1), Y(y), {{"stroke", "#0000001a"}});
  for (double x : ticks(r.x0, x1, 8)) svg.text(X(x), height - 8, num(x), {{"text-anchor", "middle"}});
  for (double y : ticks(r.y0, y1, 8)) svg.text(margin_left - 4, Y(y) + 4, num(y), {{"text-anchor", "end"}});
  Labels labels;
  for (const auto& n : named) {
    const std::string colour = n.problem ? "#c0392b" : n.kind == "start" ? "#1f4e9c" : n.kind == "spot" ? "#8e44ad" : "#222";
    svg.open("g");
    svg.title(n.name + " (" + n.kind + ") at (" + num(n.x) + ", " + num(n.y) + "): " + verdict(m, n.x, n.y));
    if (n.kind == "spot") svg.rect(X(n.x) - 3.5, Y(n.y) - 3.5, 7, 7, {{"fill", colour}});
    else svg.element("circle", {{"cx", num(X(n.x))}, {"cy", num(Y(n.y))}, {"r", n.kind == "start" ? "4.5" : "3.5"},
                                {"fill", n.kind == "goal" ? "none" : colour}, {"stroke", colour}, {"stroke-width", "1.5"}});
    const auto [lx, ly, anchor] = labels.place(X(n.x), Y(n.y), n.name.size());
    svg.text(lx, ly, n.name, {{"fill", colour}, {"font-size", "11"}, {"text-anchor", anchor}});
    svg.close("g");
  }
  return svg.str();
}

// "p3dx (Afrodite, Athena)".
std::string heading(const ModelSpace& m) {
  std::string robots;
  for (const auto* r : m.robots) robots += (robots.empty() ? "" : ", ") + r->name;
  return m.model + " (" + robots + ")";
}

std::string legend() {
  std::string out = "<p class=\"how\">";
  for (std::size_t k = 0; k < static_cast<std::size_t>(Ink::count); ++k)
    out += "<span style=\"display:inline-block;width:12px;height:12px;background:" + std::string{ink_colour[k]} +
           ";border:1px solid #999;vertical-align:middle\"></span> " + escape(ink_label[k]) + " &nbsp; ";
  return out + "&#9679; named position &nbsp; <span style=\"color:#1f4e9c\">&#9679;</span> robot start &nbsp; "
               "<span style=\"color:#8e44ad\">&#9632;</span> charging spot &nbsp; &#9675; goal given as coordinates "
               "&nbsp; <span style=\"color:#c0392b\">red</span>: a problem. Grid lines every metre; hover a place "
               "for its coordinates.</p>\n";
}

} // namespace

std::string plan_page(const runtime::PreparedRun& run, const std::vector<runtime::WorkProblem>& problems) {
  const auto& s = run.scenario;
  const bool grid = runtime::plans_on_the_grid(run);
  std::vector<ModelSpace> models;
  std::vector<ModelSpace> flying;
  for (const auto& [name, body] : run.bodies) {
    ModelSpace m{name, {}, nullptr, {}};
    for (const auto& r : s.robots)
      if (r.model == name) m.robots.push_back(&r);
    if (m.robots.empty()) continue;
    if (body.drive == physics::DriveKind::quadrotor || !grid) {
      flying.push_back(std::move(m));
      continue;
    }
    m.space = physics::ground_free_space(run.compiled, body, m.robots.front()->start.value.z);
    m.reached.assign(static_cast<std::size_t>(m.space->raster().regions), false);
    for (const auto* r : m.robots) {
      const auto region = m.space->region_of({r->start.value.x, r->start.value.y, r->start.value.z});
      if (region >= 0) m.reached[static_cast<std::size_t>(region)] = true;
    }
    models.push_back(std::move(m));
  }
  const auto named = places(run, problems);

  std::string body = "<h1>" + escape(s.name) + ": where the robots can go</h1>\n<p class=\"how\">" +
                     escape(s.file) + ", world " + escape(s.world.kind == "sdf" ? s.world.file : "empty plane") + ", " +
                     escape(run.backend) + " backend. Drawn by <code>hemuro check --plan</code>.</p>\n";
  if (problems.empty()) body += "<p>hemuro check found no problem.</p>\n";
  else {
    body += "<h2>Problems</h2>\n<ul>\n";
    for (const auto& p : problems) body += "<li style=\"color:#c0392b\">" + escape(p.error.what()) + "</li>\n";
    body += "</ul>\n";
  }
  const auto& extent = run.world->extent;
  for (const auto& m : flying) {
    body += "<h2>" + escape(heading(m)) + "</h2>\n<p>" +
            escape(grid ? "Flies: any point inside the world's geometry is reached" : "The kinematic backend drives "
                                                                                       "straight lines: any point inside the world is reached");
    if (!extent.isEmpty())
      body += escape(" (x " + num(extent.min().x()) + ".." + num(extent.max().x()) + ", y " + num(extent.min().y()) +
                     ".." + num(extent.max().y()) + " m)");
    body += ".</p>\n";
  }
  for (const auto& m : models) {
    body += "<h2>" + escape(heading(m)) + "</h2>\n<p class=\"how\">Free cells keep " +
            num(m.space->raster().clearance) + " m from the geometry (footprint and planning margin); cells of " +
            num(m.space->raster().resolution) + " m.</p>\n";
    body += legend() + "<div class=\"chart\">" + drawing(m, named) + "</div>\n";
  }
  body += "<h2>Places</h2>\n<table>\n<tr><th>name</th><th>what</th><th>x [m]</th><th>y [m]</th>";
  for (const auto& m : models) body += "<th>" + escape(m.model) + "</th>";
  body += "</tr>\n";
  for (const auto& n : named) {
    body += "<tr><td>" + escape(n.name) + "</td><td>" + escape(n.kind) + "</td><td class=\"n\">" + num(n.x) +
            "</td><td class=\"n\">" + num(n.y) + "</td>";
    for (const auto& m : models) body += "<td>" + escape(verdict(m, n.x, n.y)) + "</td>";
    body += "</tr>\n";
  }
  body += "</table>\n";
  return page(s.name + ": where the robots can go", body);
}

void write_plan_page(const std::filesystem::path& file, const runtime::PreparedRun& run,
                     const std::vector<runtime::WorkProblem>& problems) {
  write_file(file, plan_page(run, problems));
}

} // namespace hemuro::report

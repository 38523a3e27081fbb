#include "generator/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "generator/area_decomposition.hpp"
#include "generator/geometry.hpp"

namespace auvplan::generator {
namespace {

constexpr double kWidthPx = 900.0;
constexpr double kMarginPx = 40.0;
constexpr double kLegendPx = 200.0;

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

struct Frame {
  double xmin, ymax, scale;
  double x(double xm) const { return kMarginPx + (xm - xmin) * scale; }
  double y(double ym) const { return kMarginPx + (ymax - ym) * scale; }
  std::string point(double xm, double ym) const { return fmt(x(xm)) + "," + fmt(y(ym)); }
};

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '&')
      o += "&amp;";
    else
      o += c;
  }
  return o;
}

}  // namespace

std::string to_svg(const Mission& m, const SurveyLayout& layout, const Path* path) {
  // Extent of everything drawn.
  double xmin = m.start.x_m, xmax = m.start.x_m, ymin = m.start.y_m, ymax = m.start.y_m;
  const auto grow = [&](double x, double y) {
    xmin = std::min(xmin, x);
    xmax = std::max(xmax, x);
    ymin = std::min(ymin, y);
    ymax = std::max(ymax, y);
  };
  for (const Point2& p : m.area) grow(p.x_m, p.y_m);
  for (const SurveyArea& a : m.areas) {
    for (const Point2& p : a.outline) grow(p.x_m, p.y_m);
  }
  for (const NoGoZone& z : m.no_go) {
    for (const Point2& p : z.polygon) grow(p.x_m, p.y_m);
  }
  for (const Point2& p : layout.rectangle) grow(p.x_m, p.y_m);
  for (const RevisitArea& r : layout.revisit_areas) {
    for (const Point2& p : r.outline) grow(p.x_m, p.y_m);
  }
  for (const CommArea& c : m.comm_areas) {
    for (const Point2& p : c.polygon) grow(p.x_m, p.y_m);
  }
  for (const Contact& c : m.contacts) grow(c.position.x_m, c.position.y_m);
  if (path != nullptr) {
    for (const PathSample& s : path->sample(10.0)) grow(s.x_m, s.y_m);
  }
  const double span = std::max({xmax - xmin, ymax - ymin, 1.0});
  const Frame f{xmin, ymax, (kWidthPx - 2 * kMarginPx) / span};
  const double height = 2 * kMarginPx + (ymax - ymin) * f.scale + 40.0;
  const double width = kWidthPx + kLegendPx;

  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << fmt(width) << "\" height=\"" << fmt(height)
    << "\" viewBox=\"0 0 " << fmt(width) << " " << fmt(height) << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  o << "<title>" << escape(m.name) << "</title>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  const auto polygon = [&](const Polygon2& p, const std::string& style) {
    o << "<polygon points=\"";
    for (const Point2& v : p) o << f.point(v.x_m, v.y_m) << " ";
    o << "\" " << style << "/>\n";
  };
  // Several rings as one path, even-odd filled: an area's holes (and a grown zone's) stay unfilled.
  const auto rings = [&](const SurveyArea& a, const std::string& style) {
    o << "<path fill-rule=\"evenodd\" d=\"";
    const auto ring = [&](const Polygon2& p) {
      for (std::size_t i = 0; i < p.size(); ++i) o << (i == 0 ? "M" : "L") << f.point(p[i].x_m, p[i].y_m) << " ";
      o << "Z ";
    };
    ring(a.outline);
    for (const Polygon2& h : a.holes) ring(h);
    o << "\" " << style << "/>\n";
  };
  if (m.areas.empty()) {
    polygon(m.area, "fill=\"#d8f0ee\" stroke=\"#1a8c80\" stroke-width=\"2\"");
  } else {
    for (const SurveyArea& a : m.areas) rings(a, "fill=\"#d8f0ee\" stroke=\"#1a8c80\" stroke-width=\"2\"");
  }
  const bool clearance = has_clearance(m);
  if (clearance) {
    for (const SurveyArea& g : grown_no_go(m)) rings(g, "fill=\"none\" stroke=\"#d0342c\" stroke-dasharray=\"4 3\"");
  }
  for (const NoGoZone& z : m.no_go) {
    polygon(z.polygon, "fill=\"#f6d5d3\" stroke=\"#d0342c\" stroke-width=\"1.5\"");
    const Point2 c = centroid(z.polygon);
    o << "<text x=\"" << fmt(f.x(c.x_m)) << "\" y=\"" << fmt(f.y(c.y_m)) << "\" text-anchor=\"middle\">"
      << escape(z.name) << "</text>\n";
  }
  for (std::size_t i = 0; i < layout.cells.size(); ++i) {
    const LayoutCell& c = layout.cells[i];
    polygon(c.outline, "fill=\"none\" stroke=\"#5a6fa8\" stroke-dasharray=\"8 3 2 3\"");
    const Point2 centre = centroid(c.outline);
    o << "<text x=\"" << fmt(f.x(centre.x_m)) << "\" y=\"" << fmt(f.y(centre.y_m)) << "\" fill=\"#5a6fa8\">cell " << i
      << "</text>\n";
  }
  polygon(layout.rectangle, "fill=\"none\" stroke=\"#1a8c80\" stroke-dasharray=\"6 4\"");
  for (const CommArea& c : m.comm_areas) polygon(c.polygon, "fill=\"#fff2cc\" stroke=\"#c79a00\"");
  for (const CommCentre& c : layout.comm_centres) {
    o << "<circle cx=\"" << fmt(f.x(c.centre.x_m)) << "\" cy=\"" << fmt(f.y(c.centre.y_m)) << "\" r=\""
      << fmt(c.radius_m * f.scale) << "\" fill=\"none\" stroke=\"#c79a00\" stroke-dasharray=\"3 3\"/>\n";
    o << "<text x=\"" << fmt(f.x(c.centre.x_m) + 4) << "\" y=\"" << fmt(f.y(c.centre.y_m) - 4) << "\">"
      << escape(c.name) << "</text>\n";
  }
  for (const RevisitArea& r : layout.revisit_areas) {
    polygon(r.outline, "fill=\"#eadcf5\" stroke=\"#7b3fa0\"");
    o << "<line x1=\"" << fmt(f.x(r.entry.x_m)) << "\" y1=\"" << fmt(f.y(r.entry.y_m)) << "\" x2=\""
      << fmt(f.x(r.exit.x_m)) << "\" y2=\"" << fmt(f.y(r.exit.y_m))
      << "\" stroke=\"#7b3fa0\" stroke-width=\"2\" marker-end=\"url(#arrow)\"/>\n";
    o << "<text x=\"" << fmt(f.x(r.entry.x_m)) << "\" y=\"" << fmt(f.y(r.entry.y_m) - 6) << "\">" << escape(r.name)
      << "</text>\n";
  }
  for (const Leg& leg : layout.legs) {
    const Point2 a = layout.find_waypoint(leg.a)->position, b = layout.find_waypoint(leg.b)->position;
    o << "<line x1=\"" << fmt(f.x(a.x_m)) << "\" y1=\"" << fmt(f.y(a.y_m)) << "\" x2=\"" << fmt(f.x(b.x_m))
      << "\" y2=\"" << fmt(f.y(b.y_m)) << "\" stroke=\"#888\" stroke-dasharray=\"2 3\"/>\n";
  }
  if (path != nullptr) {
    // Runs of samples with the same style become one polyline.
    const auto samples = path->sample(5.0);
    std::string style, points;
    const auto flush = [&] {
      if (!points.empty()) o << "<polyline fill=\"none\" " << style << " points=\"" << points << "\"/>\n";
      points.clear();
    };
    for (std::size_t i = 1; i < samples.size(); ++i) {
      const PathSegment& seg = path->segments[samples[i].segment];
      const std::string s = seg.sonar_on()                          ? "stroke=\"#000\" stroke-width=\"2.5\""
                            : seg.activity == Activity::GpsFix      ? "stroke=\"#d0342c\" stroke-dasharray=\"5 3\""
                            : seg.activity == Activity::Communicate ? "stroke=\"#c79a00\" stroke-width=\"1.5\""
                                                                    : "stroke=\"#333\" stroke-width=\"1\"";
      if (s != style) {
        flush();
        style = s;
        points = f.point(samples[i - 1].x_m, samples[i - 1].y_m) + " ";
      }
      points += f.point(samples[i].x_m, samples[i].y_m) + " ";
    }
    flush();
  }
  for (const Waypoint& w : layout.waypoints) {
    o << "<circle cx=\"" << fmt(f.x(w.position.x_m)) << "\" cy=\"" << fmt(f.y(w.position.y_m)) << "\" r=\"3\" fill=\""
      << (w.name == "start" ? "#1f5fbf" : "#1a8c80") << "\"/>\n";
    o << "<text x=\"" << fmt(f.x(w.position.x_m) + 4) << "\" y=\"" << fmt(f.y(w.position.y_m) + 12) << "\">"
      << escape(w.name) << "</text>\n";
  }
  for (const Contact& c : m.contacts) {
    const double x = f.x(c.position.x_m), y = f.y(c.position.y_m);
    o << "<circle cx=\"" << fmt(x) << "\" cy=\"" << fmt(y) << "\" r=\"" << fmt(std::max(2.0, c.uncertainty_m * f.scale))
      << "\" fill=\"none\" stroke=\"#7b3fa0\"/>\n";
    o << "<line x1=\"" << fmt(x) << "\" y1=\"" << fmt(y) << "\" x2=\"" << fmt(x + 12 * std::cos(c.heading_rad))
      << "\" y2=\"" << fmt(y - 12 * std::sin(c.heading_rad)) << "\" stroke=\"#7b3fa0\"/>\n";
  }
  // Scale bar: a round length near a fifth of the drawing.
  const double target = span / 5.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(target)));
  double bar = magnitude;
  for (double k : {2.0, 5.0, 10.0}) {
    if (k * magnitude <= target) bar = k * magnitude;
  }
  const double by = height - 20.0;
  o << "<line x1=\"" << fmt(kMarginPx) << "\" y1=\"" << fmt(by) << "\" x2=\"" << fmt(kMarginPx + bar * f.scale)
    << "\" y2=\"" << fmt(by) << "\" stroke=\"#000\" stroke-width=\"3\"/>\n";
  o << "<text x=\"" << fmt(kMarginPx) << "\" y=\"" << fmt(by - 6) << "\">" << fmt(bar) << " m</text>\n";
  // North arrow (the local frame is east-north).
  const double nx = kWidthPx - 20.0;
  o << "<defs><marker id=\"arrow\" markerWidth=\"8\" markerHeight=\"8\" refX=\"6\" refY=\"4\" orient=\"auto\">"
       "<path d=\"M0,0 L8,4 L0,8 z\" fill=\"context-stroke\"/></marker></defs>\n";
  o << "<line x1=\"" << fmt(nx) << "\" y1=\"60\" x2=\"" << fmt(nx) << "\" y2=\"20\" stroke=\"#000\" stroke-width=\"2\" "
    << "marker-end=\"url(#arrow)\"/><text x=\"" << fmt(nx - 4) << "\" y=\"74\" font-weight=\"bold\">N</text>\n";
  // Legend.
  const double lx = kWidthPx + 10.0;
  double ly = 30.0;
  const auto entry = [&](const std::string& swatch, const std::string& label) {
    o << "<g transform=\"translate(" << fmt(lx) << "," << fmt(ly) << ")\">" << swatch << "<text x=\"30\" y=\"4\">"
      << label << "</text></g>\n";
    ly += 20.0;
  };
  o << "<text x=\"" << fmt(lx) << "\" y=\"14\" font-weight=\"bold\">" << escape(m.name) << "</text>\n";
  entry("<rect x=\"0\" y=\"-5\" width=\"22\" height=\"10\" fill=\"#d8f0ee\" stroke=\"#1a8c80\"/>", "survey area");
  if (!m.no_go.empty()) {
    entry("<rect x=\"0\" y=\"-5\" width=\"22\" height=\"10\" fill=\"#f6d5d3\" stroke=\"#d0342c\"/>", "no-go zone");
  }
  if (clearance) {
    entry(
        "<rect x=\"0\" y=\"-5\" width=\"22\" height=\"10\" fill=\"none\" stroke=\"#d0342c\" "
        "stroke-dasharray=\"4 3\"/>",
        "no-go clearance");
  }
  if (!layout.cells.empty()) {
    entry(
        "<rect x=\"0\" y=\"-5\" width=\"22\" height=\"10\" fill=\"none\" stroke=\"#5a6fa8\" "
        "stroke-dasharray=\"8 3 2 3\"/>",
        "cell");
  }
  entry("<line x1=\"0\" y1=\"0\" x2=\"22\" y2=\"0\" stroke=\"#888\" stroke-dasharray=\"2 3\"/>", "survey legs");
  entry("<circle cx=\"11\" cy=\"0\" r=\"3\" fill=\"#1a8c80\"/>", "waypoint");
  entry("<line x1=\"0\" y1=\"0\" x2=\"22\" y2=\"0\" stroke=\"#000\" stroke-width=\"2.5\"/>", "path, sonar on");
  entry("<line x1=\"0\" y1=\"0\" x2=\"22\" y2=\"0\" stroke=\"#333\"/>", "path, transit");
  entry("<line x1=\"0\" y1=\"0\" x2=\"22\" y2=\"0\" stroke=\"#d0342c\" stroke-dasharray=\"5 3\"/>", "GPS fix");
  entry("<rect x=\"0\" y=\"-5\" width=\"22\" height=\"10\" fill=\"#eadcf5\" stroke=\"#7b3fa0\"/>", "revisit area");
  entry("<circle cx=\"11\" cy=\"0\" r=\"4\" fill=\"none\" stroke=\"#7b3fa0\"/>", "contact (heading tick)");
  entry("<rect x=\"0\" y=\"-5\" width=\"22\" height=\"10\" fill=\"#fff2cc\" stroke=\"#c79a00\"/>",
        "communication area");
  o << "<text x=\"" << fmt(lx) << "\" y=\"" << fmt(ly + 10)
    << "\">frame: " << (m.origin ? "local east-north from WGS84 origin" : "local east-north metres") << "</text>\n";
  o << "</svg>\n";
  return o.str();
}

}  // namespace auvplan::generator

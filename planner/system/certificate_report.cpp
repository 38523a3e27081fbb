#include "planner/system/certificate_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "generator/area_decomposition.hpp"
#include "generator/geometry.hpp"
#include "planner/system/outputs.hpp"
#include "verify/certificate.hpp"

namespace auvplan::system {

using nlohmann::json;

json certificate_json(const SystemResult& result, const CoverageCheck& coverage, const CertifyOptions& options) {
  json j;
  j["format"] = "auvplan-mission-certificate-1";
  const Realisation& r = *result.final;
  const bool valid = r.validation && r.validation->valid;
  j["verdict"] = valid && coverage.covered ? "certified" : "not certified";
  j["final_problem"] = {
      {"files", {"domain.pddl", "problem.pddl", "plan.pddl"}},
      {"validation", r.validation ? r.validation->summary() : "not validated"},
      {"valid", valid},
      {"metric_exact",
       r.validation && r.validation->metric ? json(r.validation->metric->exact_string()) : json(nullptr)},
      {"operation_time_s", operation_time_s(r) ? json(*operation_time_s(r)) : json(nullptr)}};
  j["coverage"] = {{"method",
                    "CGAL exact Boolean set operations: survey region (every area minus its holes minus the no-go "
                    "zones grown by their clearance) minus the union of the legs' uncertainty-shrunk swaths (band r - "
                    "u across, u the 3-sigma at the leg's end; length l along)"},
                   {"area_m2", coverage.area_m2},
                   {"uncovered_m2", coverage.uncovered_m2},
                   {"covered", coverage.covered},
                   {"credited_width_m", r.credited_width_m},
                   {"area_width_m", r.area_width_m}};
  json subs = json::array();
  for (const SubPlan& sp : result.sub_plans) {
    json s{{"label", sp.label},
           {"chosen", sp.chosen},
           {"status", to_string(sp.result.status)},
           {"planner_cost", sp.result.cost},
           {"planner_optimal", sp.result.optimal},
           {"planner_lower_bound", sp.result.lower_bound ? json(*sp.result.lower_bound) : json(nullptr)},
           {"planner_hmax_bound", sp.result.hmax_bound ? json(*sp.result.hmax_bound) : json(nullptr)},
           {"planner_search_bound", sp.result.search_bound ? json(*sp.result.search_bound) : json(nullptr)},
           {"planner_checked_bound", sp.result.checked_bound ? json(*sp.result.checked_bound) : json(nullptr)},
           {"planner_time_s", sp.result.time_s},
           {"ground_actions", sp.result.ground_actions},
           // Whether the search started from the caller's fallback (over cells: every_leg_steps), having found
           // no first plan of its own in its share of the time.
           {"planner_fallback_used", sp.result.fallback_used},
           {"total_operation_time_s", sp.total_operation_time_s ? json(*sp.total_operation_time_s) : json(nullptr)}};
    // The checked optimality certificate of the call's claim (SystemOptions::check_optimality_certificates).
    if (const auto& c = sp.result.certificate)
      s["optimality_certificate"] = {
          {"result", c->result},
          {"claim", c->claim},
          {"bound", c->bound.empty() ? json(nullptr) : json(c->bound)},
          {"derived_bound", c->derived_bound.empty() ? json(nullptr) : json(c->derived_bound)},
          {"detail", c->detail},
          {"states", c->states},
          {"check_s", c->check_s}};
    if (sp.chosen && sp.result.status == TaskPlanResult::Status::Solved && options.z3 &&
        sp.result.ground_actions <= options.max_ground_actions) {
      verify::CertificateOptions co;
      co.bound = static_cast<int>(sp.result.steps.size());
      co.timeout_ms = options.timeout_ms;
      const verify::Certificate c =
          verify::certify_plan(model::survey_domain(sp.options), sp.problem, sp.result.steps, co);
      json cj = json::parse(verify::to_json(c));
      cj["domain"].erase("pddl");
      cj["problem"].erase("pddl");
      if (cj["optimality"].is_object()) cj["optimality"].erase("smt2");
      s["z3_certificate"] = cj;
    }
    subs.push_back(s);
  }
  j["task_plans"] = subs;
  j["iterations"] = result.iterations;
  j["does_not_cover"] = {
      "The sub-plans were planned on the linearised PDDL model (constant leg length and survey growth, equidistant "
      "legs); their optimality claims hold for those problems, not for the final layout.",
      "Z3 certificates are bounded: no plan of at most 'bound' steps is cheaper; longer plans are not covered unless "
      "'global' is true.",
      "Optimality of the combination: Algorithm 3.1 keeps a prefix and re-plans the rest; the combined plan is not "
      "claimed optimal for the mission.",
      "The uncertainty model itself (3-sigma growth linear in distance up to the horizon the domain enforces, a GPS "
      "fix or revisit resets it) and the credit of r - u per leg with u at the leg's end (eq. 4-1) and l + 2u along "
      "(eq. 4-2, start-of-leg uncertainty at both ends).",
      "Currents, seafloor-dependent sonar range, the nadir gap, obstacles, battery (thesis chapter 7).",
      "Rounding: the final problem's numbers are decimals rounded in the safe direction; the path's durations are "
      "unrounded and may differ from the validated metric by these roundings."};
  return j;
}

void record_model_check(json& certificate, const json& model_check) {
  certificate["model_check"] = model_check;
  if (model_check.value("verdict", "") != "does not hold") return;
  certificate["verdict"] = "not certified";
  json because = certificate.value("not_certified_because", json::array());
  for (const auto& reason : model_check["reasons"]) because.push_back("model check: " + reason.get<std::string>());
  certificate["not_certified_because"] = because;
}

void record_no_go(json& certificate, const NoGoPathCheck& no_go) {
  json j{{"method",
          "the path sampled every metre against the no-go zones grown by their clearance (a Minkowski sum with a "
          "16-gon, generator/no_go_check.hpp); inside a grown zone is a violation, its boundary is not"},
         {"zones", no_go.zones},
         {"samples", no_go.samples},
         {"clear", no_go.clear}};
  if (no_go.first_inside) {
    const auto& in = *no_go.first_inside;
    j["first_inside"] = {
        {"segment", in.segment}, {"action", in.action}, {"x_m", in.position.x_m}, {"y_m", in.position.y_m}};
    certificate["verdict"] = "not certified";
    json because = certificate.value("not_certified_because", json::array());
    because.push_back("no-go: the path of " + in.action + " enters a no-go zone or its clearance at (" +
                      std::to_string(in.position.x_m) + ", " + std::to_string(in.position.y_m) + ")");
    certificate["not_certified_because"] = because;
  }
  certificate["no_go"] = j;
}

json optimality_summary(const json& certificate) {
  // Per chosen task plan: proven (search exhausted), bounded (Z3: no cheaper plan within the step bound), or a gap
  // (cost - lower bound) / cost with the larger of h-max at the initial state and the proving search's bound
  // (task_planning.hpp).
  bool all_proven = true, all_bounded = true, any = false;
  bool all_certified = true;  // every chosen task plan's claim has a checked optimality certificate
  double worst_gap = 0.0, worst_checked_gap = 0.0;
  bool gap_known = true, checked_gap_known = true;
  json per_task = json::array();
  for (const json& s : certificate["task_plans"]) {
    if (!s["chosen"].get<bool>()) continue;
    any = true;
    const std::string label = s["label"].get<std::string>();
    if (s.contains("z3_certificate") && s["z3_certificate"]["optimality"].is_object() &&
        s["z3_certificate"]["optimality"]["result"] == "improved") {
      return json{{"kind", "gap"}, {"gap", nullptr}, {"detail", "Z3 found a cheaper plan for " + label}};
    }
    const bool proven = s["planner_optimal"].get<bool>();
    const bool bounded = s.contains("z3_certificate") && s["z3_certificate"]["optimality"].is_object() &&
                         s["z3_certificate"]["optimality"]["result"] == "proven";
    all_proven = all_proven && proven;
    all_bounded = all_bounded && (bounded || proven);
    const double cost = s["planner_cost"].get<double>();
    json t{{"label", label}, {"cost", cost}, {"lower_bound", s["planner_lower_bound"]}};
    // A "bound" certificate certifies a proven plan only where its checked bound reaches the cost.
    const json checked_bound = s.value("planner_checked_bound", json(nullptr));
    const bool certified = s.contains("optimality_certificate") &&
                           s["optimality_certificate"]["result"] == "certified" &&
                           (s["optimality_certificate"].value("claim", "") != "bound" ||
                            (checked_bound.is_number() && checked_bound.get<double>() >= cost * (1.0 - 1e-6)));
    all_certified = all_certified && certified;
    if (s.contains("optimality_certificate")) t["optimality_certificate"] = s["optimality_certificate"]["result"];
    if (proven) {
      t["gap"] = 0.0;
    } else if (s["planner_lower_bound"].is_number() && cost > 0.0) {
      const double gap = std::max(0.0, (cost - s["planner_lower_bound"].get<double>()) / cost);
      t["gap"] = gap;
      worst_gap = std::max(worst_gap, gap);
    } else {
      t["gap"] = nullptr;
      gap_known = false;
    }
    // The gap on the bound the independent checker certified (task_planning.hpp: checked_bound), where there is one.
    const json checked = s.value("planner_checked_bound", json(nullptr));
    if (checked.is_number() && cost > 0.0) {
      const double gap = std::max(0.0, (cost - checked.get<double>()) / cost);
      t["checked_bound"] = checked;
      t["checked_gap"] = gap;
      worst_checked_gap = std::max(worst_checked_gap, gap);
    } else {
      t["checked_gap"] = nullptr;
      checked_gap_known = false;
    }
    per_task.push_back(t);
  }
  if (!any) return json{{"kind", "gap"}, {"gap", nullptr}, {"detail", "no task plan was chosen"}};
  if (all_proven) {
    // "checked": the independent checker re-established every claim from its certificate (docs/verification.md).
    return json{{"kind", "proven"},
                {"gap", 0.0},
                {"certificate", all_certified ? "checked" : "not checked"},
                {"scope", "each chosen task plan, on its own (linearised) problem"},
                {"task_plans", per_task}};
  }
  // "bound": "checked" when every chosen plan's gap rests on a certified bound (then checked_gap = gap).
  const json checked_gap = checked_gap_known ? json(worst_checked_gap) : json(nullptr);
  const std::string bound_checked =
      checked_gap_known && gap_known && worst_checked_gap <= worst_gap + 1e-12 ? "checked" : "unchecked";
  if (all_bounded) {
    return json{{"kind", "bounded"},
                {"gap", gap_known ? json(worst_gap) : json(nullptr)},
                {"checked_gap", checked_gap},
                {"bound", bound_checked},
                {"scope",
                 "each chosen task plan: proven by search, or by Z3 within its step bound; 'gap' is the "
                 "largest (cost - lower bound) / cost over the plans not proven by search (the lower bound: h-max at "
                 "the start or the proving A*'s least open f, the larger)"},
                {"task_plans", per_task}};
  }
  return json{
      {"kind", "gap"},
      {"gap", gap_known ? json(worst_gap) : json(nullptr)},
      {"checked_gap", checked_gap},
      {"bound", bound_checked},
      {"detail",
       "the anytime planner stopped before proving every chosen task plan optimal; gap = the largest "
       "(cost - lower bound) / cost, the bound being the larger of the admissible h-max value at the initial state and "
       "the least g + h left in the proving A*'s open list when it stopped; checked_gap = the same with the bounds the "
       "independent checker certified (plan --check-optimality-certificates: the bounding search's 'bound' "
       "certificates), null where a chosen plan has none; bound = checked when gap rests on them alone"},
      {"task_plans", per_task}};
}

namespace {

struct Frame {
  double xmin, ymax, scale, margin;
  double x(double v) const { return margin + (v - xmin) * scale; }
  double y(double v) const { return margin + (ymax - v) * scale; }
};

std::string fmt(const char* f, double a) {
  char b[64];
  std::snprintf(b, sizeof b, f, a);
  return b;
}

// After the gap: whether the independent checker certified its bound, and the gap it did certify when smaller.
std::string gap_check_text(const json& optimality) {
  if (optimality["kind"] == "proven" || !optimality["gap"].is_number()) return "";
  if (optimality.value("bound", "") == "checked") return ", bound checked";
  const json& checked = optimality.value("checked_gap", json(nullptr));
  return ", bound unchecked" +
         (checked.is_number() ? fmt(" (checked gap %.2f %%)", 100.0 * checked.get<double>()) : std::string());
}

std::string points(const Frame& fr, const generator::Polygon2& p) {
  std::string s;
  for (const auto& v : p) s += fmt("%.2f", fr.x(v.x_m)) + "," + fmt("%.2f", fr.y(v.y_m)) + " ";
  return s;
}

const char* colour(generator::Activity a) {
  switch (a) {
    case generator::Activity::Transit:
      return "#555555";
    case generator::Activity::Survey:
      return "#1f5fbf";
    case generator::Activity::Revisit:
      return "#1a9a3a";
    case generator::Activity::GpsFix:
      return "#d62728";
    case generator::Activity::Communicate:
      return "#8e44ad";
  }
  return "#000";
}

}  // namespace

std::string report_svg(const generator::Mission& m, const SystemResult& result, const CoverageCheck& coverage,
                       const json& certificate) {
  const Realisation& r = *result.final;
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  const auto grow = [&](double x, double y) {
    xmin = std::min(xmin, x), xmax = std::max(xmax, x), ymin = std::min(ymin, y), ymax = std::max(ymax, y);
  };
  for (const auto& a : m.areas)
    for (const auto& p : a.outline) grow(p.x_m, p.y_m);
  for (const auto& p : m.area) grow(p.x_m, p.y_m);
  for (const auto& p : r.path.sample(2.0)) grow(p.x_m, p.y_m);  // arcs and helices bulge beyond their ends
  for (const auto& a : r.layout.revisit_areas)
    for (const auto& p : a.outline) grow(p.x_m, p.y_m);
  for (const auto& c : m.comm_areas)
    for (const auto& p : c.polygon) grow(p.x_m, p.y_m);
  const double scale = 700.0 / std::max(xmax - xmin, ymax - ymin);
  const Frame fr{xmin, ymax, scale, 30.0};
  const double w = (xmax - xmin) * scale + 60.0, h = (ymax - ymin) * scale + 60.0;
  const bool checked = certificate.contains("model_check") && certificate["model_check"].contains("legs");
  const bool requirement = certificate.contains("coverage_requirement");
  const double table_h = 230.0 + (certificate.contains("model_check") ? (checked ? 51.0 : 17.0) : 0.0) +
                         (requirement ? 34.0 : 0.0),
               legend_w = 220.0;
  const double total_w = std::max(w + legend_w, 520.0);
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fmt("%.0f", total_w) + "\" height=\"" +
                  fmt("%.0f", h + table_h) + "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (const auto& sw : coverage.swaths)
    s += "<polygon points=\"" + points(fr, sw) + "\" fill=\"#9ecae1\" fill-opacity=\"0.35\" stroke=\"none\"/>\n";
  // Issue 16: every area with its holes, the no-go zones and their clearance, the cells.
  for (std::size_t i = 0; i < m.areas.size(); ++i) {
    const auto& a = m.areas[i];
    if (i > 0)  // the first is m.area, drawn below
      s += "<polygon class=\"survey_area\" points=\"" + points(fr, a.outline) +
           "\" fill=\"none\" stroke=\"#2ca02c\" stroke-width=\"2\"/>\n";
    for (const auto& hole : a.holes)
      s += "<polygon class=\"hole\" points=\"" + points(fr, hole) +
           "\" fill=\"#fff\" fill-opacity=\"0.6\" stroke=\"#2ca02c\" stroke-dasharray=\"3 2\"/>\n";
  }
  if (!m.no_go.empty()) {
    for (const auto& piece : generator::grown_no_go(m))
      s += "<polygon class=\"no_go_clearance\" points=\"" + points(fr, piece.outline) +
           "\" fill=\"none\" stroke=\"#d62728\" stroke-dasharray=\"4 3\"/>\n";
    for (const auto& z : m.no_go)
      s += "<polygon class=\"no_go_zone\" points=\"" + points(fr, z.polygon) +
           "\" fill=\"#d62728\" fill-opacity=\"0.35\" stroke=\"#d62728\"/>\n";
  }
  for (std::size_t i = 0; i < r.layout.cells.size(); ++i) {
    const auto& cell = r.layout.cells[i];
    s += "<polygon class=\"cell\" points=\"" + points(fr, cell.outline) +
         "\" fill=\"none\" stroke=\"#1f5fbf\" stroke-dasharray=\"6 3\" stroke-width=\"0.8\"/>\n";
    const generator::Point2 c = generator::centroid(cell.outline);
    s += "<text class=\"cell_label\" x=\"" + fmt("%.1f", fr.x(c.x_m)) + "\" y=\"" + fmt("%.1f", fr.y(c.y_m)) +
         "\" fill=\"#1f5fbf\">" + std::to_string(i) + "</text>\n";
  }
  s += "<polygon points=\"" + points(fr, r.layout.rectangle) +
       "\" fill=\"none\" stroke=\"#999\" stroke-dasharray=\"4 3\"/>\n";
  for (const auto& a : r.layout.revisit_areas)
    s += "<polygon points=\"" + points(fr, a.outline) +
         "\" fill=\"#1a9a3a\" fill-opacity=\"0.12\" stroke=\"#1a9a3a\"/>\n";
  for (const auto& c : m.comm_areas)
    s += "<polygon points=\"" + points(fr, c.polygon) +
         "\" fill=\"#8e44ad\" fill-opacity=\"0.12\" stroke=\"#8e44ad\"/>\n";
  for (const auto& seg : r.path.segments) {
    if (seg.kind == generator::PathSegment::Kind::SurfaceHold) continue;
    const auto samples = generator::Path{{seg}}.sample(3.0);
    std::string pts;
    for (const auto& p : samples) pts += fmt("%.2f", fr.x(p.x_m)) + "," + fmt("%.2f", fr.y(p.y_m)) + " ";
    s += std::string("<polyline points=\"") + pts + "\" fill=\"none\" stroke=\"" + colour(seg.activity) +
         "\" stroke-width=\"" + (seg.sonar_on() ? "2.5" : "1.2") + "\"" +
         (seg.activity == generator::Activity::GpsFix ? " stroke-dasharray=\"5 3\"" : "") + "/>\n";
  }
  for (const auto& seg : r.path.segments) {
    const bool surface =
        seg.activity == generator::Activity::GpsFix && seg.start_depth_m == 0.0 && seg.end_depth_m == 0.0;
    const bool comm = seg.activity == generator::Activity::Communicate;
    if (surface || comm)
      s += "<circle cx=\"" + fmt("%.2f", fr.x(seg.start.x_m)) + "\" cy=\"" + fmt("%.2f", fr.y(seg.start.y_m)) +
           "\" r=\"4\" fill=\"" + colour(seg.activity) + "\"/>\n";
  }
  // Scale bar (a round length near a fifth of the drawing), north arrow (the local frame is east-north), legend box.
  const double span = std::max(xmax - xmin, ymax - ymin);
  const double magnitude = std::pow(10.0, std::floor(std::log10(span / 5.0)));
  double bar = magnitude;
  for (double k : {2.0, 5.0, 10.0}) {
    if (k * magnitude <= span / 5.0) bar = k * magnitude;
  }
  const double by = h + 14.0;
  s += "<line x1=\"30\" y1=\"" + fmt("%.1f", by) + "\" x2=\"" + fmt("%.1f", 30.0 + bar * scale) + "\" y2=\"" +
       fmt("%.1f", by) + "\" stroke=\"#000\" stroke-width=\"3\"/>\n";
  s += "<text x=\"30\" y=\"" + fmt("%.1f", by - 6.0) + "\">" + fmt("%.0f", bar) + " m</text>\n";
  const double nx = w - 15.0;
  s += "<defs><marker id=\"arrow\" markerWidth=\"8\" markerHeight=\"8\" refX=\"6\" refY=\"4\" orient=\"auto\">"
       "<path d=\"M0,0 L8,4 L0,8 z\" fill=\"#000\"/></marker></defs>\n";
  s += "<line x1=\"" + fmt("%.1f", nx) + "\" y1=\"60\" x2=\"" + fmt("%.1f", nx) +
       "\" y2=\"22\" stroke=\"#000\" stroke-width=\"2\" marker-end=\"url(#arrow)\"/>\n";
  s += "<text x=\"" + fmt("%.1f", nx - 4.0) + "\" y=\"74\" font-weight=\"bold\">N</text>\n";
  const double lx = w + 5.0;
  double ly = 46.0;
  const bool holes =
      std::any_of(m.areas.begin(), m.areas.end(), [](const generator::SurveyArea& a) { return !a.holes.empty(); });
  const int extra_entries = (holes ? 1 : 0) + (m.no_go.empty() ? 0 : 2) + (r.layout.cells.empty() ? 0 : 1);
  s += "<g id=\"legend\"><rect x=\"" + fmt("%.1f", lx - 8.0) + "\" y=\"10\" width=\"" + fmt("%.0f", legend_w - 12.0) +
       "\" height=\"" + fmt("%.0f", 275.0 + 19.0 * extra_entries) + "\" fill=\"#fff\" stroke=\"#444\"/>\n";
  s += "<text x=\"" + fmt("%.1f", lx) + "\" y=\"28\" font-weight=\"bold\">legend</text>\n";
  const auto entry = [&](const std::string& swatch, const std::string& label) {
    s += "<g transform=\"translate(" + fmt("%.1f", lx) + "," + fmt("%.1f", ly) + ")\">" + swatch +
         "<text x=\"30\" y=\"4\">" + label + "</text></g>\n";
    ly += 19.0;
  };
  const auto stroke = [](const char* c, const char* width, const char* dash) {
    return std::string("<line x1=\"0\" y1=\"0\" x2=\"22\" y2=\"0\" stroke=\"") + c + "\" stroke-width=\"" + width +
           "\"" + (dash[0] != 0 ? std::string(" stroke-dasharray=\"") + dash + "\"" : std::string()) + "/>";
  };
  entry("<rect x=\"0\" y=\"-5\" width=\"22\" height=\"10\" fill=\"none\" stroke=\"#2ca02c\" stroke-width=\"2\"/>",
        "survey area");
  entry("<rect x=\"0\" y=\"-5\" width=\"22\" height=\"10\" fill=\"none\" stroke=\"#999\" stroke-dasharray=\"4 3\"/>",
        "bounding rectangle");
  entry("<rect x=\"0\" y=\"-5\" width=\"22\" height=\"10\" fill=\"#9ecae1\" fill-opacity=\"0.35\"/>",
        "shrunk swath (r - u)");
  entry(stroke(colour(generator::Activity::Survey), "2.5", ""), "survey leg, sonar on");
  entry(stroke(colour(generator::Activity::Transit), "1.2", ""), "transit");
  entry(stroke(colour(generator::Activity::GpsFix), "1.2", "5 3"), "GPS transit");
  entry("<circle cx=\"11\" cy=\"0\" r=\"4\" fill=\"#d62728\"/>", "at the surface (fix)");
  entry(stroke(colour(generator::Activity::Revisit), "2.5", ""), "revisit crossing, sonar on");
  entry("<rect x=\"0\" y=\"-5\" width=\"22\" height=\"10\" fill=\"#1a9a3a\" fill-opacity=\"0.12\" stroke=\"#1a9a3a\"/>",
        "revisit area");
  entry("<rect x=\"0\" y=\"-5\" width=\"22\" height=\"10\" fill=\"#8e44ad\" fill-opacity=\"0.12\" stroke=\"#8e44ad\"/>",
        "communication area");
  entry("<circle cx=\"11\" cy=\"0\" r=\"4\" fill=\"#8e44ad\"/>", "holding, communicating");
  if (holes)
    entry(
        "<rect x=\"0\" y=\"-5\" width=\"22\" height=\"10\" fill=\"#fff\" stroke=\"#2ca02c\" "
        "stroke-dasharray=\"3 2\"/>",
        "hole (not surveyed)");
  if (!m.no_go.empty()) {
    entry(
        "<rect x=\"0\" y=\"-5\" width=\"22\" height=\"10\" fill=\"#d62728\" fill-opacity=\"0.35\" "
        "stroke=\"#d62728\"/>",
        "no-go zone");
    entry(stroke("#d62728", "1", "4 3"), "no-go clearance");
  }
  if (!r.layout.cells.empty()) entry(stroke("#1f5fbf", "0.8", "6 3"), "cell (numbered)");
  s += "<text x=\"" + fmt("%.1f", lx) + "\" y=\"" + fmt("%.1f", ly + 4.0) + "\">" +
       (m.origin ? "frame: east-north, WGS84 origin" : "frame: east-north metres") + "</text></g>\n";
  // Table.
  double ty = h + 40.0;
  const auto line = [&](const std::string& text) {
    s += "<text x=\"30\" y=\"" + fmt("%.0f", ty) + "\">" + text + "</text>\n";
    ty += 17.0;
  };
  const PlanCounts c = count(result.plan);
  const auto t = operation_time_s(r);
  line("operation time: " + (t ? fmt("%.1f s", *t) : std::string("n/a")));
  line("legs: " + std::to_string(c.legs) + ", GPS fixes: " + std::to_string(c.gps_fixes) +
       ", revisits: " + std::to_string(c.revisits) + ", communications: " + std::to_string(c.comms));
  line("data per leg: " + fmt("%.1f bytes", m.data_per_leg_bytes) +
       (m.data_threshold_bytes ? ", threshold " + fmt("%.1f bytes", *m.data_threshold_bytes) : std::string()));
  line("planning time: " + fmt("%.2f s", result.planning_time_s) +
       ", iterations: " + std::to_string(result.iterations));
  line("coverage: uncovered " + fmt("%.3f m2", coverage.uncovered_m2) + " of " + fmt("%.0f m2", coverage.area_m2));
  line("validator: " + (r.validation ? r.validation->summary() : std::string("not run")));
  const json optimality = optimality_summary(certificate);
  line("certificate: " + certificate["verdict"].get<std::string>() +
       ", optimality: " + optimality["kind"].get<std::string>() +
       (optimality.value("certificate", "") == "checked" ? std::string(", certificate checked") : std::string()) +
       (optimality["gap"].is_number() ? fmt(", gap %.2f %%", 100.0 * optimality["gap"].get<double>()) : std::string()) +
       gap_check_text(optimality));
  // The model check: the plan flown in the simulated vehicle against the model the certificate rests on.
  if (certificate.contains("model_check")) {
    const json& mc = certificate["model_check"];
    line("model check: " + mc["verdict"].get<std::string>() + " (" + std::to_string(mc["runs_completed"].get<int>()) +
         " of " + std::to_string(mc["runs"].get<int>()) + " runs)");
    if (checked) {
      line("legs within the planned 3-sigma: " + std::to_string(mc["legs_within_3sigma"].get<int>()) + " of " +
           std::to_string(mc["legs"].get<int>()) + fmt(" (%.1f %%)", mc["legs_within_percent"].get<double>()) +
           fmt(", coverage mean %.2f %%", mc["coverage_mean_percent"].get<double>()) +
           fmt(", worst %.2f %%", mc["coverage_min_percent"].get<double>()));
      line(fmt("operation time flown %.1f s", mc["flown_operation_time_mean_s"].get<double>()) +
           fmt(" against planned %.1f s", mc["planned_operation_time_s"].get<double>()) +
           fmt(" (%+.2f %%)", mc["time_error_percent"].get<double>()));
    }
  }
  // A coverage requirement: which certified candidate was selected, and why (planner/cli/coverage_selection.hpp).
  if (requirement) {
    const json& q = certificate["coverage_requirement"];
    line("coverage requirement: " + q.value("verdict", std::string("?")) +
         (q["selected"].is_string() ? ", selected " + q["selected"].get<std::string>() : std::string()) +
         (q.contains("flown_path") ? ", flown " + q["flown_path"].get<std::string>() : std::string()));
    line(q.value("why", std::string()));
  }
  s += "</svg>\n";
  return s;
}

}  // namespace auvplan::system

#pragma once
// certificate.json of the plan command: the exact validator's verdict on the final problem, the geometric coverage
// check, per Task Planner call the optimality claim (the planner's exhaustive-search flag, and where the ground task
// is small enough Z3's bounded optimality certificate from verify/certificate.hpp), and what the certificate does not
// cover. report.svg: the final layout, shrunk swaths, path by activity and a table of the numbers.
#include <string>

#include <nlohmann/json.hpp>

#include "planner/system/coverage_check.hpp"
#include "planner/system/planning_system.hpp"

namespace auvplan::system {

struct CertifyOptions {
  bool z3 = true;
  unsigned timeout_ms = 1000;            // per Z3 query
  std::size_t max_ground_actions = 120;  // larger sub-problems get the planner's claim only
};

nlohmann::json certificate_json(const SystemResult& result, const CoverageCheck& coverage,
                                const CertifyOptions& options = {});

// The model check's findings (planner/cli/model_check.hpp flies the plan; this only records them) as the
// certificate's "model_check"; when the model does not hold, the verdict becomes "not certified" with its reasons in
// "not_certified_because" (the validator's and the geometry's verdicts stay in final_problem and coverage).
void record_model_check(nlohmann::json& certificate, const nlohmann::json& model_check);

// The no-go check of the planned path as the certificate's "no_go"; a path that enters a grown zone makes the verdict
// "not certified", with the segment's action and the point in "not_certified_because".
void record_no_go(nlohmann::json& certificate, const NoGoPathCheck& no_go);

// "proven" / "bounded" / "gap" with the summary's optimality object, from a certificate_json document.
nlohmann::json optimality_summary(const nlohmann::json& certificate);

// The report: the area, the swaths and the path, and a table of the certificate's verdicts (with a coverage
// requirement in the certificate, the selection's verdict and why).
std::string report_svg(const generator::Mission& mission, const SystemResult& result, const CoverageCheck& coverage,
                       const nlohmann::json& certificate);

}  // namespace auvplan::system

// Every mission in docs/examples generates, in under a second, a problem that the PDDL reader parses back and the
// grounder grounds, with the survey actions for all of its legs.
#include <chrono>
#include <filesystem>

#include <doctest/doctest.h>

#include "generator/problem_generator.hpp"
#include "model/grounding.hpp"
#include "model/pddl_reader.hpp"
#include "model/pddl_writer.hpp"

namespace auvplan::generator {
namespace {

TEST_CASE("every example mission generates a problem that reads back and grounds, in < 1 s") {
  int examples = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples")) {
    if (entry.path().extension() != ".json") continue;
    ++examples;
    CAPTURE(entry.path().filename().string());
    const auto t0 = std::chrono::steady_clock::now();
    const Mission m = load_mission(entry.path().string());
    const GeneratedProblem g = generate_problem(m);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
#if defined(AUVPLAN_SANITIZED)
    CHECK(seconds < 5.0);  // the sanitizers slow the navigation model's propagation about 50-fold
#else
    CHECK(seconds < 1.0);
#endif
    const model::Domain domain = model::survey_domain(g.options);
    const model::Problem back = model::read_problem(model::write_problem(g.problem, domain), domain);
    const model::GroundTask task = model::ground(domain, back);
    std::size_t surveys = 0;
    for (const auto& a : task.actions) surveys += a.schema == "survey";
    CHECK(surveys == 2 * g.data.legs.size());
    CHECK(g.data.transits.size() >= 2 * g.data.legs.size() - 1);
    CHECK(g.data.gps_transits.empty() == !m.gps.allowed);
    CHECK(g.layout.revisit_areas.empty() == m.contacts.empty());
    CHECK(g.layout.comm_centres.size() == m.comm_areas.size());
  }
  CHECK(examples == 19);
}

}  // namespace
}  // namespace auvplan::generator

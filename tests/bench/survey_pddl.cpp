// Writes a survey bench problem (survey_bench_problems.hpp) as PDDL, for the command-line measurements of
// docs/verification.md (optimality certificates): survey_pddl LEGS [g][r][c] DOMAIN_FILE PROBLEM_FILE.
#include <fstream>
#include <iostream>
#include <string>

#include "model/pddl_writer.hpp"
#include "model/survey_domain.hpp"
#include "model/survey_problem.hpp"
#include "tests/bench/survey_bench_problems.hpp"

int main(int argc, char** argv) {
  using namespace auvplan;
  if (argc != 5) {
    std::cerr << "usage: survey_pddl LEGS FEATURES DOMAIN_FILE PROBLEM_FILE   (FEATURES: '-' or letters of grc)\n";
    return 2;
  }
  const std::string features = argv[2];
  const bench::SurveyShape shape{std::stoi(argv[1]), features.find('g') != std::string::npos,
                                 features.find('r') != std::string::npos, features.find('c') != std::string::npos};
  const model::Domain domain = model::survey_domain();
  const model::Problem problem = model::survey_problem(bench::survey_bench_problem(shape));
  std::ofstream(argv[3]) << model::write_domain(domain);
  std::ofstream(argv[4]) << model::write_problem(problem, domain);
  std::cout << shape.name() << "\n";
  return 0;
}

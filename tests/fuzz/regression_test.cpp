// Every input the fuzzers ever crashed, hung or leaked on (tests/fuzz/regressions/<target>/) replayed through the
// same target: each must now end cleanly (a model::InputError at most, which the target swallows).
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_targets.hpp"

namespace fs = std::filesystem;

namespace {

const std::map<std::string, std::function<void(std::string_view)>>& targets() {
  static const std::map<std::string, std::function<void(std::string_view)>> all = {
      {"pddl_domain", auvplan::fuzz::pddl_domain}, {"pddl_problem", auvplan::fuzz::pddl_problem},
      {"pddl_pair", auvplan::fuzz::pddl_pair},     {"plan_file", auvplan::fuzz::plan_file},
      {"mission", auvplan::fuzz::mission},         {"imc_packet", auvplan::fuzz::imc_packet},
  };
  return all;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> files;
  if (fs::is_directory(dir)) {
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.is_regular_file() && entry.path().filename() != "README.md") files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

const fs::path kRegressions = fs::path(AUVPLAN_SOURCE_DIR) / "tests/fuzz/regressions";

}  // namespace

TEST_CASE("every regression directory names a fuzz target") {
  REQUIRE(fs::is_directory(kRegressions));
  for (const auto& entry : fs::directory_iterator(kRegressions)) {
    if (!entry.is_directory()) continue;
    INFO(entry.path().string());
    CHECK(targets().count(entry.path().filename().string()) == 1);
  }
}

TEST_CASE("fuzz regressions replay cleanly") {
  std::size_t replayed = 0;
  for (const auto& [name, target] : targets()) {
    for (const fs::path& file : files_in(kRegressions / name)) {
      INFO(file.string());
      const std::string input = slurp(file);
      const auto start = std::chrono::steady_clock::now();
      CHECK_NOTHROW(target(input));
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      CHECK(seconds < 10.0);  // the fuzzers ran with -timeout=10
      ++replayed;
    }
  }
  MESSAGE("replayed " << replayed << " regression inputs");
}

TEST_CASE("the fixed domain, problem and plan of the targets load") {
  // pddl_problem and plan_file load their fixed inputs outside the clean-error guard: a missing or unreadable fixed
  // file would throw here instead of making every fuzzed input a vacuous "clean error".
  const std::string problem = slurp(fs::path(AUVPLAN_SOURCE_DIR) / "tests/model/data/appendix_b_problem.pddl");
  CHECK_NOTHROW(auvplan::fuzz::pddl_problem(problem));
  CHECK_NOTHROW(auvplan::fuzz::plan_file(slurp(fs::path(AUVPLAN_SOURCE_DIR) / "tests/verify/data/two_legs.plan")));
}

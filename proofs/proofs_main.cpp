// auvplan_proofs: the survey domain's invariant obligations as SMT-LIB2 files, and the CI gate over them.
//   auvplan_proofs --write DIR            regenerate DIR/<set>/*.smt2 and DIR/<set>/expected.txt
//   auvplan_proofs --check DIR --z3 Z3    regenerate in memory; fail (exit 1) if any file's text or expected result
//                                         differs from the committed one, or if `Z3 FILE` does not print the
//                                         expected result for every file
// The expected result is the library's own verdict when the file is written: unsat (proven) or sat (refuted).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "model/survey_domain.hpp"
#include "model/survey_domain_variant.hpp"
#include "verify/invariants.hpp"
#include "verify/z3_version.hpp"

namespace fs = std::filesystem;
using namespace auvplan;

namespace {

struct ProofSet {
  std::string name;
  std::map<std::string, std::string> files;  // file name -> text
  std::map<std::string, std::string> expected;
};

std::string file_name(const std::string& obligation) {
  std::string s = obligation;
  for (char& c : s)
    if (c == '/') c = '.';
  return s + ".smt2";
}

std::string answer(verify::Verdict v) {
  return v == verify::Verdict::Proven ? "unsat" : v == verify::Verdict::Refuted ? "sat" : "unknown";
}

ProofSet make_set(const std::string& name, const model::SurveyModel& m,
                  const std::vector<model::NamedCondition>& assumptions, const std::string& only_invariant = "") {
  ProofSet set{name, {}, {}};
  std::vector<model::NamedCondition> invariants = m.invariants;
  const auto results = verify::prove_preservation(m.domain, invariants, assumptions);
  for (const auto& r : results) {
    if (!only_invariant.empty() && r.obligation.invariant != only_invariant) continue;
    const std::string f = file_name(r.obligation.name);
    set.files[f] = r.obligation.smt2;
    set.expected[f] = answer(r.verdict);
  }
  return set;
}

std::string set_name(model::SurveyDomainVariant v) {
  switch (v) {
    case model::SurveyDomainVariant::Original:
      return "survey";
    case model::SurveyDomainVariant::HasSurvey:
      return "survey_deadlock_free";
    case model::SurveyDomainVariant::Repaired:
      return "survey_deadlock_free_repaired";
  }
  return "survey_" + std::string(model::name(v));
}

std::vector<ProofSet> all_sets() {
  std::vector<ProofSet> sets;
  // One set per domain variant, the default (generator.domain, auvplan domain) included: a new variant cannot ship
  // without its proofs. The directories keep the names of the options they were first written for.
  for (const model::SurveyDomainVariant v : model::kSurveyDomainVariants) {
    const model::SurveyModel m = model::survey_model(model::domain_options(v));
    sets.push_back(make_set(set_name(v), m, m.assumptions));
  }
  const model::SurveyModel original = model::survey_model();
  const model::SurveyModel guarded = model::survey_model({.comm_guard = true});
  sets.push_back(make_set("survey_comm_guard", guarded, guarded.assumptions));
  // The domain the Problem Generator writes: the repaired fix with the navigation model of issue 14 (the horizon's
  // cap, with its invariant total_uncertainty_within_horizon, and legs credited at their end).
  const model::SurveyModel generated =
      model::survey_model(model::domain_options(model::kDefaultSurveyDomainVariant).with_navigation_model());
  sets.push_back(make_set("survey_navigation_model", generated, generated.assumptions));
  // The lane model of issue 15 (model/survey_lanes.hpp) on the generated domain: mid-leg fixes and per-lane relative
  // errors, with the non-negativity of its six new fluents.
  const model::SurveyModel lanes =
      model::survey_model(model::domain_options(model::kDefaultSurveyDomainVariant).with_lanes());
  sets.push_back(make_set("survey_lanes", lanes, lanes.assumptions));
  // The thesis's one failed proof (section 6-2): total_time >= 0 without survey_speed > 0.
  std::vector<model::NamedCondition> weaker = original.assumptions;
  std::erase_if(weaker, [](const auto& a) { return a.name == "survey_speed_positive"; });
  sets.push_back(make_set("survey_without_survey_speed_positive", original, weaker, "total_time_nonnegative"));
  return sets;
}

std::string expected_text(const ProofSet& s) {
  std::string t = "# obligation file, expected z3 answer (unsat = proven, sat = refuted); generated with Z3 " +
                  verify::z3_version() + "\n";
  for (const auto& [f, e] : s.expected) t += f + " " + e + "\n";
  return t;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string run_z3(const std::string& z3, const fs::path& file) {
  const std::string command = "'" + z3 + "' -T:60 '" + file.string() + "' 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return "cannot run z3";
  std::string out;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) out += buffer;
  pclose(pipe);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

int write(const fs::path& dir) {
  for (const auto& s : all_sets()) {
    const fs::path d = dir / s.name;
    fs::remove_all(d);
    fs::create_directories(d);
    for (const auto& [f, text] : s.files) std::ofstream(d / f, std::ios::binary) << text;
    std::ofstream(d / "expected.txt", std::ios::binary) << expected_text(s);
    std::cout << s.name << ": " << s.files.size() << " obligations\n";
  }
  return 0;
}

int check(const fs::path& dir, const std::string& z3) {
  int failures = 0;
  std::size_t checked = 0;
  auto fail = [&](const std::string& message) {
    if (failures < 20) std::cerr << "FAIL " << message << "\n";
    if (failures == 20) std::cerr << "(further failures not listed)\n";
    ++failures;
  };
  for (const auto& s : all_sets()) {
    const fs::path d = dir / s.name;
    if (!fs::is_directory(d)) {
      fail(d.string() + ": missing (run auvplan_proofs --write " + dir.string() + ")");
      continue;
    }
    for (const auto& entry : fs::directory_iterator(d)) {
      const std::string f = entry.path().filename().string();
      if (f != "expected.txt" && !s.files.count(f)) fail((d / f).string() + ": no longer generated");
    }
    if (read(d / "expected.txt") != expected_text(s)) fail((d / "expected.txt").string() + ": differs");
    for (const auto& [f, text] : s.files) {
      const fs::path p = d / f;
      if (!fs::exists(p)) {
        fail(p.string() + ": missing");
        continue;
      }
      if (read(p) != text) fail(p.string() + ": generated text differs from the committed file");
      const std::string got = run_z3(z3, p);
      if (got != s.expected.at(f)) fail(p.string() + ": z3 says '" + got + "', expected " + s.expected.at(f));
      ++checked;
    }
  }
  std::cout << checked << " obligation files checked, " << failures << " failures\n";
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.size() == 2 && args[0] == "--write") return write(args[1]);
    if (args.size() == 4 && args[0] == "--check" && args[2] == "--z3") return check(args[1], args[3]);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 3;
  }
  std::cerr << "usage: auvplan_proofs --write DIR | --check DIR --z3 Z3\n";
  return 2;
}

#include "planner/cli/output.hpp"

#include <fstream>
#include <iostream>
#include <sstream>

#include "model/error.hpp"
#include "model/pddl_reader.hpp"
#include "planner/cli/mpi_ranks.hpp"

namespace auvplan::cli {

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw model::InputError(path + ": cannot open file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw model::InputError(path + ": read error");
  return buffer.str();
}

void write_text_output(const std::string& path, const std::string& text) {
  if (path.empty() || path == "-") {
    std::cout << text;
    return;
  }
  if (!writes_outputs()) return;  // under mpirun every rank has the same outputs: rank 0 writes them
  std::ofstream out(path, std::ios::binary);
  if (!out) throw model::InputError(path + ": cannot open file for writing");
  out << text;
  if (!out) throw model::InputError(path + ": write error");
}

model::Problem read_problem_noting(const std::string& path, const model::Domain& domain) {
  std::vector<std::string> notes;
  model::Problem problem = model::read_problem_file(path, domain, &notes);
  for (const std::string& n : notes) std::cerr << "auvplan: note: " << n << "\n";
  return problem;
}

}  // namespace auvplan::cli

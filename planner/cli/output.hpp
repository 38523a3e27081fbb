#pragma once
// Small helpers shared by subcommands: reading files, writing text to a file or stdout.
#include <string>
#include <vector>

#include "model/domain.hpp"
#include "model/problem.hpp"

namespace auvplan::cli {

// Reads a whole file; throws model::InputError naming the file when it cannot be read.
std::string read_text_file(const std::string& path);

// Writes `text` to `path`, or to stdout when `path` is empty or "-"; throws model::InputError on failure.
void write_text_output(const std::string& path, const std::string& text);

// model::read_problem_file, its notes (what the reader accepted but ignored, model/pddl_reader.hpp) on stderr, one
// "auvplan: note: " line each: --json keeps stdout for the JSON.
model::Problem read_problem_noting(const std::string& path, const model::Domain& domain);

}  // namespace auvplan::cli

#pragma once
// Small helpers shared by subcommands: reading files, writing text to a file or stdout.
#include <string>

namespace auvplan::cli {

// Reads a whole file; throws model::InputError naming the file when it cannot be read.
std::string read_text_file(const std::string& path);

// Writes `text` to `path`, or to stdout when `path` is empty or "-"; throws model::InputError on failure.
void write_text_output(const std::string& path, const std::string& text);

}  // namespace auvplan::cli

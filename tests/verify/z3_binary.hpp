#pragma once
// Re-checks an SMT-LIB2 script with the `z3` binary (AUVPLAN_Z3_EXECUTABLE), as a user re-checks a certificate.
// The script goes to a fresh directory made by mkdtemp under the system temporary directory and removed
// afterwards, so parallel test runs (Release and ASan builds, teammates) never share or overwrite a file, and
// nothing is written into the current directory.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace auvplan::test {

// A directory of its own for one test, removed with everything in it on destruction.
class TemporaryDirectory {
public:
  TemporaryDirectory() {
    std::string pattern = (std::filesystem::temp_directory_path() / "auvplan-verify-XXXXXX").string();
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    if (mkdtemp(buffer.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + pattern);
    path_ = buffer.data();
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  ~TemporaryDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }

private:
  std::filesystem::path path_;
};

#ifdef AUVPLAN_Z3_EXECUTABLE
// The first line `z3 FILE` prints for the script ("unsat\n", "sat\n", ...), "" when it prints nothing.
inline std::string z3_first_line(const std::string& smt2) {
  const TemporaryDirectory dir;
  const std::filesystem::path file = dir.path() / "query.smt2";
  std::ofstream(file) << smt2;
  FILE* z3 = popen((std::string(AUVPLAN_Z3_EXECUTABLE) + " " + file.string()).c_str(), "r");
  if (z3 == nullptr) return "";
  char buffer[64] = {};
  const bool read = std::fgets(buffer, sizeof buffer, z3) != nullptr;
  pclose(z3);
  return read ? std::string(buffer) : std::string();
}
#endif

}  // namespace auvplan::test

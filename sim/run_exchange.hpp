#pragma once
// What one process of a RankGroup sends the others after flying its share of a Monte Carlo: the completed runs with
// their slots, bit for bit (doubles copied as bytes), a run's failure, and a key of what was flown, so that processes
// that planned different paths (or reached a different Monte Carlo) are told so instead of mixing their runs.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/monte_carlo.hpp"

namespace auvplan::sim {

struct RankShare {
  std::uint64_t key = 0;       // monte_carlo_key of the cases, runs and seed flown
  bool out_of_memory = false;  // this process's memory bound stopped its runs
  std::size_t peak_accounted_bytes = 0;
  double runs_s = 0.0;  // wall time this process took for its share (a timing, not a result)
  bool failed = false;  // a run threw: `failure` says what, `input_error` whether model::InputError
  bool input_error = false;
  std::string failure;
  std::vector<std::pair<std::size_t, RunResult>> runs;  // (slot case * runs + run, result) of the completed runs
};

// FNV-1a over the cases' names and every segment's numbers and action, the run count and the seed.
std::uint64_t monte_carlo_key(const std::vector<MonteCarloCase>& cases, int runs, std::uint64_t seed);

// The first step of the exchange, which every process reaches when its share is done (so it also measures the
// waiting for the slowest): the key alone. decode_key gives nothing for bytes that are not a key.
std::string encode_key(std::uint64_t key);
std::optional<std::uint64_t> decode_key(const std::string& bytes);

std::string encode_share(const RankShare& share);
// Throws std::runtime_error when `bytes` is not a share (e.g. another process sent something else at this point).
RankShare decode_share(const std::string& bytes);

}  // namespace auvplan::sim

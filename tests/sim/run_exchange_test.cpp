// The shares ranks exchange: runs round-trip bit for bit, anything else is refused, and the key tells Monte Carlos
// apart.
#include <doctest/doctest.h>

#include <cstring>
#include <limits>
#include <stdexcept>

#include "sim/run_exchange.hpp"
#include "tests/sim/test_paths.hpp"

namespace {

using namespace auvplan::sim;

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

}  // namespace

TEST_CASE("a share round-trips bit for bit") {
  RankShare share;
  share.key = 0x0123456789abcdefULL;
  share.out_of_memory = true;
  share.peak_accounted_bytes = 12345;
  share.runs_s = 1.25;
  share.failed = true;
  share.input_error = true;
  share.failure = "mission.json: field x";
  RunResult r;
  r.seed = 1000007;
  r.coverage = 0.1 + 0.2;  // not a short decimal: its bits must survive
  r.estimated_coverage = std::nextafter(1.0, 0.0);
  r.operation_time_s = 2361.16666666671;
  r.completed = true;
  r.trace_bytes = 987654;
  r.coverage_s = 0.03;
  share.runs = {{7, r}, {0, RunResult{}}};
  const RankShare back = decode_share(encode_share(share));
  CHECK(back.key == share.key);
  CHECK(back.out_of_memory);
  CHECK(back.peak_accounted_bytes == 12345);
  CHECK(back.runs_s == 1.25);
  CHECK(back.failed);
  CHECK(back.input_error);
  CHECK(back.failure == share.failure);
  REQUIRE(back.runs.size() == 2);
  CHECK(back.runs[0].first == 7);
  CHECK(back.runs[0].second.seed == 1000007);
  CHECK(same_bits(back.runs[0].second.coverage, r.coverage));
  CHECK(same_bits(back.runs[0].second.estimated_coverage, r.estimated_coverage));
  CHECK(same_bits(back.runs[0].second.operation_time_s, r.operation_time_s));
  CHECK(back.runs[0].second.completed);
  CHECK_FALSE(back.runs[0].second.aborted);
  CHECK(back.runs[0].second.trace_bytes == 987654);
  CHECK(back.runs[1].first == 0);
  CHECK_FALSE(back.runs[1].second.completed);
}

TEST_CASE("bytes that are not a share are refused") {
  const std::string good = encode_share(RankShare{});
  CHECK_THROWS_AS(decode_share(""), std::runtime_error);
  CHECK_THROWS_AS(decode_share("E"), std::runtime_error);  // mpi_ranks.cpp's closing exchange
  CHECK_THROWS_AS(decode_share(good.substr(0, good.size() - 1)), std::runtime_error);
  CHECK_THROWS_AS(decode_share(good + "x"), std::runtime_error);
}

TEST_CASE("the key changes with the paths, their names, the run count and the seed") {
  using testing::lawnmower;
  const std::vector<MonteCarloCase> cases{{"planned", lawnmower(200.0, 150.0, 25.0, 10.0, 1.5)}};
  const auto key = monte_carlo_key(cases, 10, 1);
  CHECK(monte_carlo_key(cases, 10, 1) == key);
  CHECK(monte_carlo_key(cases, 11, 1) != key);
  CHECK(monte_carlo_key(cases, 10, 2) != key);
  CHECK(monte_carlo_key({{"other", cases[0].path}}, 10, 1) != key);
  CHECK(monte_carlo_key({{"planned", lawnmower(200.0, 150.0, 20.0, 10.0, 1.5)}}, 10, 1) != key);
  auto moved = cases;
  moved[0].path.segments.back().end.x_m = std::nextafter(moved[0].path.segments.back().end.x_m, 1e9);
  CHECK(monte_carlo_key(moved, 10, 1) != key);
}

TEST_CASE("a key round-trips; a share, the closing bytes or nothing are not keys") {
  CHECK(decode_key(encode_key(0xfeedfacecafebeefULL)) == 0xfeedfacecafebeefULL);
  CHECK_FALSE(decode_key(""));
  CHECK_FALSE(decode_key("E"));
  CHECK_FALSE(decode_key(encode_share(RankShare{})));
}

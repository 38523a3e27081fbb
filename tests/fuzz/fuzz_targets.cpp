#include "tests/fuzz/fuzz_targets.hpp"

#include <algorithm>
#include <fstream>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "generator/mission.hpp"
#include "generator/imc/codec.hpp"
#include "generator/imc/json.hpp"
#include "model/error.hpp"
#include "model/pddl_reader.hpp"
#include "verify/plan_file.hpp"
#include "verify/validator.hpp"

namespace auvplan::fuzz {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw model::InputError("fuzz: cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const model::Domain& survey_domain() {
  static const model::Domain domain =
      model::read_domain(slurp(AUVPLAN_SOURCE_DIR "/tests/model/data/appendix_b_domain.pddl"), "appendix_b_domain");
  return domain;
}

const model::Problem& two_legs_problem() {
  static const model::Problem problem =
      model::read_problem(slurp(AUVPLAN_SOURCE_DIR "/tests/verify/data/two_legs.pddl"), survey_domain(), "two_legs");
  return problem;
}

template <class F>
void expect_clean(F&& f) {
  try {
    f();
  } catch (const model::InputError&) {
    // A clean error: what bad input must produce.
  }
}

}  // namespace

void pddl_domain(std::string_view input) {
  expect_clean([&] { (void)model::read_domain(input, "fuzz_domain"); });
}

void pddl_problem(std::string_view input) {
  const model::Domain& domain = survey_domain();
  expect_clean([&] { (void)model::read_problem(input, domain, "fuzz_problem"); });
}

void pddl_pair(std::string_view input) {
  const std::size_t at = input.find(kPairSeparator);
  const std::string_view domain_text = input.substr(0, at);
  const std::string_view problem_text =
      at == std::string_view::npos ? std::string_view{} : input.substr(at + kPairSeparator.size());
  expect_clean([&] {
    const model::Domain domain = model::read_domain(domain_text, "fuzz_domain");
    (void)model::read_problem(problem_text, domain, "fuzz_problem");
  });
}

void plan_file(std::string_view input) {
  const model::Domain& domain = survey_domain();
  const model::Problem& problem = two_legs_problem();
  expect_clean([&] {
    const std::vector<verify::PlanStep> plan = verify::parse_plan(input, "fuzz_plan");
    const verify::ValidationResult result = verify::validate(domain, problem, plan);
    (void)result.summary();
  });
  // The planner's action strings take the same path: one string per input line.
  expect_clean([&] {
    std::vector<std::string> actions;
    std::size_t begin = 0;
    while (begin <= input.size() && actions.size() < 64) {
      const std::size_t end = std::min(input.find('\n', begin), input.size());
      actions.emplace_back(input.substr(begin, end - begin));
      begin = end + 1;
    }
    (void)verify::validate(domain, problem, verify::plan_from_action_strings(actions));
  });
}

void mission(std::string_view input) {
  expect_clean([&] { (void)generator::parse_mission(std::string(input), "fuzz_mission"); });
}

void imc_packet(std::string_view input) {
  const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
  expect_clean([&] {
    const imc::Packet packet = imc::decode(bytes);
    // Every field keeps its bits (floats by bit_cast), so a decoded packet re-encodes to exactly its bytes.
    if (imc::encode(packet.message, packet.header) != std::vector<std::uint8_t>(bytes.begin(), bytes.end())) {
      throw std::logic_error("imc_packet: decoding then encoding changed the bytes");
    }
    // Text from a vehicle need not be UTF-8: printed with replacement characters.
    (void)imc::to_json(packet.message).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  });
  // Past the CRC, which mutated packets rarely pass: the first two bytes as a message id, the rest as its payload.
  if (bytes.size() >= 2) {
    expect_clean([&] {
      const auto id = static_cast<std::uint16_t>(bytes[0] | (bytes[1] << 8));
      const imc::Message m = imc::decode_payload(id, bytes.subspan(2));
      if (imc::encode_payload(m) != std::vector<std::uint8_t>(bytes.begin() + 2, bytes.end())) {
        throw std::logic_error("imc_packet: decoding then encoding a payload changed its bytes");
      }
    });
  }
  expect_clean([&] {
    for (const imc::Frame& frame : imc::split_frames(bytes)) {
      expect_clean([&] { (void)imc::decode_payload(frame.header.mgid, frame.payload); });
    }
  });
}

}  // namespace auvplan::fuzz

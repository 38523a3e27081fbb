// A test aid beside the IMC tests (not part of auvplan): looks into IMC byte streams and writes the packets the
// tests keep as data (tests/generator/imc/data/README.md says how they were captured).
//   imc_tool dump FILE [--json]          one line per packet of a file of packets (a TCP capture, an unzipped LSF
//                                        log): offset, id, name, size, source, timestamp; --json adds the message
//   imc_tool extract FILE NAME N OUT     writes the N-th (from 0) packet named NAME of FILE, byte for byte, to OUT
//   imc_tool start PLAN.imc REQUEST_ID DST OUT
//                                        writes PlanControl{REQUEST, START, plan_id, arg = the plan} to OUT, from
//                                        0x4001 to the system DST (DUNE's plan engine answers only requests sent to
//                                        its own address, e.g. 0x001E, or to its broadcast 0xFFF0)
//   imc_tool start-id PLAN_ID REQUEST_ID DST OUT
//                                        the same without a plan: start the plan of that id in the vehicle's database
//   imc_tool refused PLAN.imc FIRST_REQUEST_ID DST OUT_PREFIX
//                                        writes OUT_PREFIX<name>.imc, a START of each plan of refused_plans.hpp
// Exit 0 on success, 2 on bad input (a DecodeError says where).
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "generator/imc/codec.hpp"
#include "generator/imc/error.hpp"
#include "generator/imc/json.hpp"
#include "model/error.hpp"
#include "tests/generator/imc/refused_plans.hpp"

namespace {

using namespace auvplan;

std::vector<std::uint8_t> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw model::InputError(path + ": cannot read");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_file(const std::string& path, std::span<const std::uint8_t> bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw model::InputError(path + ": cannot write");
}

// The whole packets of a capture; a capture cut mid-packet ends with a note of the bytes left.
std::vector<imc::Frame> frames_of(std::span<const std::uint8_t> bytes, const std::string& path) {
  std::vector<imc::Frame> frames;
  std::size_t at = 0;
  while (at < bytes.size()) {
    const std::optional<std::size_t> length = imc::frame_length(bytes.subspan(at));
    if (!length || at + *length > bytes.size()) {
      std::fprintf(stderr, "imc_tool: %s: %zu bytes of an incomplete packet at the end\n", path.c_str(),
                   bytes.size() - at);
      break;
    }
    try {
      frames.push_back(imc::read_frame(bytes.subspan(at)));
    } catch (const imc::DecodeError& e) {
      throw imc::DecodeError(path + ": at byte " + std::to_string(at) + ": " + e.what());
    }
    at += *length;
  }
  return frames;
}

std::string name_of(std::uint16_t id) {
  const std::string_view n = imc::message_name(id);
  return n.empty() ? "?" : std::string(n);
}

int dump(const std::string& path, bool json) {
  const std::vector<std::uint8_t> bytes = read_file(path);
  std::size_t at = 0;
  for (const imc::Frame& f : frames_of(bytes, path)) {
    std::printf("%8zu %5u %-20s %5u src 0x%04X/%u t %.3f\n", at, f.header.mgid, name_of(f.header.mgid).c_str(),
                f.header.size, f.header.src, f.header.src_ent, f.header.timestamp);
    if (json && !imc::message_name(f.header.mgid).empty()) {
      std::cout << imc::to_json(imc::decode_payload(f.header.mgid, f.payload))
                       .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)
                << "\n";
    }
    at += f.length;
  }
  return 0;
}

int extract(const std::string& path, const std::string& name, int nth, const std::string& out) {
  const std::vector<std::uint8_t> bytes = read_file(path);
  std::size_t at = 0;
  int seen = 0;
  for (const imc::Frame& f : frames_of(bytes, path)) {
    if (name_of(f.header.mgid) == name && seen++ == nth) {
      write_file(out, std::span(bytes).subspan(at, f.length));
      return 0;
    }
    at += f.length;
  }
  std::fprintf(stderr, "imc_tool: %s has %d %s packets\n", path.c_str(), seen, name.c_str());
  return 2;
}

int start(const std::string& plan_id, const imc::InlineMessage& plan, int request_id, const std::string& dst,
          const std::string& out) {
  imc::PlanControl pc;
  pc.type = imc::PlanControlType::Request;
  pc.op = imc::PlanControlOp::Start;
  pc.request_id = static_cast<std::uint16_t>(request_id);
  pc.plan_id = plan_id;
  pc.arg = plan;
  imc::Header h;
  h.src = 0x4001;
  h.src_ent = 0xFF;
  h.dst = static_cast<std::uint16_t>(std::stoul(dst, nullptr, 0));
  write_file(out, imc::encode(pc, h));
  return 0;
}

int start(const std::string& plan_path, int request_id, const std::string& dst, const std::string& out) {
  const imc::Packet plan = imc::decode(read_file(plan_path));
  const auto* spec = plan.message.get_if<imc::PlanSpecification>();
  if (!spec) throw model::InputError(plan_path + ": not a PlanSpecification");
  return start(spec->plan_id, plan.message, request_id, dst, out);
}

int refused(const std::string& plan_path, int first_id, const std::string& dst, const std::string& prefix) {
  const imc::Packet plan = imc::decode(read_file(plan_path));
  const auto* spec = plan.message.get_if<imc::PlanSpecification>();
  if (!spec) throw model::InputError(plan_path + ": not a PlanSpecification");
  int id = first_id;
  for (const auto& [name, variant] : imc::testing::refused_plans(*spec)) {
    start(variant.plan_id, imc::Message(variant), id++, dst, prefix + name + ".imc");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> a(argv + 1, argv + argc);
  try {
    if (a.size() >= 2 && a[0] == "dump") return dump(a[1], a.size() > 2 && a[2] == "--json");
    if (a.size() == 5 && a[0] == "extract") return extract(a[1], a[2], std::atoi(a[3].c_str()), a[4]);
    if (a.size() == 5 && a[0] == "start") return start(a[1], std::atoi(a[2].c_str()), a[3], a[4]);
    if (a.size() == 5 && a[0] == "refused") return refused(a[1], std::atoi(a[2].c_str()), a[3], a[4]);
    if (a.size() == 5 && a[0] == "start-id") {
      return start(a[1], imc::InlineMessage(), std::atoi(a[2].c_str()), a[3], a[4]);
    }
    std::fprintf(stderr,
                 "usage: imc_tool dump FILE [--json] | extract FILE NAME N OUT | start PLAN.imc ID OUT | start-id "
                 "PLAN_ID ID OUT\n");
    return 2;
  } catch (const model::InputError& e) {
    std::fprintf(stderr, "imc_tool: %s\n", e.what());
    return 2;
  }
}

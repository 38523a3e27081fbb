#pragma once
// The optimality certificate's formats (docs/verification.md, "Optimality certificates"), as read by the checker.
// Written by planner/proof_log.cpp; the two share no code, only these documented formats. Version 1, all text:
//
//   auvplan-optimality-certificate 1
//   domain NAME
//   problem NAME
//   claim optimal BOUND            (or: claim unsolvable; or, since session 6 of issue 17: claim bound BOUND)
//   values (f a) (g) ...           the numeric fluents each state line lists, in order
//   states N
//   ID PARENT KIND G V1 .. Vk ACTION      one line per state, parents first; PARENT "-" and ACTION "-" for the
//                                         initial state; KIND "e" (expanded) or "r" (an ancestor only)
//   end
//
// Version 2: the same header lines with "2", then "actions M" and M lines of ground actions "(drive a b)", then
// "states N", a newline, and N binary records (little-endian), then "end\n":
//   varint  ID - PARENT (0 for the initial state, the only one without a parent)
//   byte    KIND: 'e' or 'r'
//   varint  ACTION + 1: the action's line among the M (0 for the initial state)
//   f64     G, then the k values (a NaN: undefined)
// A varint is LEB128 (7 bits a byte, low first, at most 10 bytes). Errors in the records name the byte offset.
//
// BOUND is an exact decimal or fraction ("1504.25", "10/3"): the claimed optimum's metric value (plan length without
// a metric). "optimal BOUND" and "bound BOUND" claim the same of every plan: none has a better metric than BOUND;
// "optimal" is written where a plan with that metric was found (the plan is validated apart), "bound" by a search
// stopped by a limit (the states it expanded, the frontier being their successors: docs/verification.md). G and the
// values are the search's doubles; the checker uses them only as cross-checks of its own exact values.
#include <cstdint>
#include <istream>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "verify/plan_file.hpp"
#include "verify/state.hpp"

namespace auvplan::verify {

struct CertificateState {
  std::int64_t parent = -1;
  bool expanded = false;
  double g = 0.0;
  std::int32_t action = -1;  // index into OptimalityCertificate::actions; -1 for the initial state
  int line = 0;              // version 1: the state's line (0 in version 2)
};

struct OptimalityCertificate {
  int version = 1;
  std::string domain;
  std::string problem;
  enum class Claim { Optimal, Unsolvable, Bound };
  Claim claim = Claim::Optimal;
  std::string bound;  // Claim::Optimal and Claim::Bound: the exact text
  std::vector<GroundName> value_names;
  std::vector<PlanStep> actions;  // the distinct actions the states name
  std::vector<CertificateState> states;
  std::vector<double> values;  // value_names.size() per state, in state order; NaN: undefined
  std::span<const double> values_of(std::size_t state) const {
    return {values.data() + state * value_names.size(), value_names.size()};
  }
};

// Reads versions 1 and 2. Throws model::ParseError ("FILE:LINE:COL: ...", naming the field; in version 2's records
// "at byte OFFSET (state ID): ...") on malformed input.
OptimalityCertificate read_optimality_certificate(std::istream& in, const std::string& file_name);
OptimalityCertificate read_optimality_certificate_file(const std::string& path);

}  // namespace auvplan::verify

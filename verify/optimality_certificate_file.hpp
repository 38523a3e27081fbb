#pragma once
// The optimality certificate's line format, version 1 (docs/verification.md, "Optimality certificates"), as read by
// the checker. Written by planner/proof_log.cpp; the two share no code, only this documented format:
//
//   auvplan-optimality-certificate 1
//   domain NAME
//   problem NAME
//   claim optimal BOUND            (or: claim unsolvable)
//   values (f a) (g) ...           the numeric fluents each state line lists, in order
//   states N
//   ID PARENT KIND G V1 .. Vk ACTION      one line per state, parents first; PARENT "-" and ACTION "-" for the
//                                         initial state; KIND "e" (expanded) or "r" (an ancestor only)
//   end
//
// BOUND is an exact decimal or fraction ("1504.25", "10/3"): the claimed optimum's metric value (plan length without
// a metric). G and the values are the search's doubles, "undefined" for an undefined fluent; the checker uses them
// only as cross-checks of its own exact values.
#include <cstdint>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "verify/plan_file.hpp"
#include "verify/state.hpp"

namespace auvplan::verify {

struct CertificateState {
  std::int64_t parent = -1;
  bool expanded = false;
  double g = 0.0;
  std::vector<std::optional<double>> values;  // nullopt: "undefined"
  std::optional<PlanStep> action;             // nullopt for the initial state
  int line = 0;
};

struct OptimalityCertificate {
  int version = 1;
  std::string domain;
  std::string problem;
  enum class Claim { Optimal, Unsolvable };
  Claim claim = Claim::Optimal;
  std::string bound;  // Claim::Optimal: the exact text
  std::vector<GroundName> value_names;
  std::vector<CertificateState> states;
};

// Throws model::ParseError ("FILE:LINE:COL: ...", naming the field) on malformed input.
OptimalityCertificate read_optimality_certificate(std::istream& in, const std::string& file_name);
OptimalityCertificate read_optimality_certificate_file(const std::string& path);

}  // namespace auvplan::verify

#pragma once
// The optimality certificate checker's own dominance relation, derived from the lifted domain and problem (it shares
// nothing with the planner's numeric_dominance). Every changing function that is no cost function gets a direction:
// Less (a lower value is never worse), More (the mirror image) or Equal. State s dominates t when both have the same
// atoms, the same defined fluents, equal values of Equal functions, s <= t on Less and s >= t on More functions.
//
// The directions are verified to make this a simulation with costs, by a monotonicity analysis of every expression
// (constants, static values and Equal functions are the same in s and t): every precondition and the goal hold in s
// when they hold in t; each effect's new value keeps the order (increase / assign by a value monotone in the right
// sense, scaling by a constant >= 0); conditional effects' conditions read only what is equal; every cost
// contribution is no greater from s. A direction that fails a check is demoted to Equal, with every ordered function
// the failing expression reads, until all checks pass (a greatest fixpoint). By induction every plan from t has a
// counterpart from s, step by step, no more costly, ending in a goal state.
#include <cstdint>
#include <map>
#include <set>
#include <string>

#include "model/domain.hpp"
#include "model/problem.hpp"
#include "verify/certificate_costs.hpp"
#include "verify/state.hpp"

namespace auvplan::verify {

enum class DominanceDirection { Equal, Less, More };

struct CertificateDominance {
  std::map<std::string, DominanceDirection> directions;  // per changing function that is no cost function
  bool ordered() const;                                  // some direction is not Equal
  // "total_uncertainty less, total_width more", for the report.
  std::string describe() const;
};

CertificateDominance analyse_certificate_dominance(const model::Domain& domain, const model::Problem& problem,
                                                   const CertificateCosts& costs);

// What dominating and dominated states must share (atoms, Equal values, which fluents are defined): a hash of it,
// and whether two states share it exactly.
std::uint64_t dominance_group_hash(const CertificateDominance& d, const CertificateCosts& costs, const State& s);
bool same_dominance_group(const CertificateDominance& d, const CertificateCosts& costs, const State& s, const State& t);
// Whether s dominates t; they must be in the same group.
bool dominates(const CertificateDominance& d, const CertificateCosts& costs, const State& s, const State& t);

}  // namespace auvplan::verify

// Compact states (verify/compact_state.hpp): the interner's round trip to the validator's State, and the flat
// StateStore, which must give back every state exactly as added (sizes that vary, undefined values, numbers beyond
// the inline form of Rational), also after its arrays have grown.
#include "verify/compact_state.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

using auvplan::verify::CompactState;
using auvplan::verify::CompactStateRef;
using auvplan::verify::Facts;
using auvplan::verify::GroundName;
using auvplan::verify::Rational;
using auvplan::verify::State;
using auvplan::verify::StateInterner;
using auvplan::verify::StateStore;

namespace {

// State i: i % 5 atoms (none to four), fluents 1 and 3 (and 7 for odd i), values from i; for
// i % 4 == 3 fluent 3 undefined; for i % 6 == 5 fluent 1 a number beyond 63 bits.
CompactState make(std::uint32_t i) {
  CompactState s;
  for (std::uint32_t a = 0; a < i % 5; ++a) s.atoms.push_back(2 * a + i % 2);
  s.fluents = i % 2 ? std::vector<std::uint32_t>{1, 3, 7} : std::vector<std::uint32_t>{1, 3};
  for (const std::uint32_t f : s.fluents) {
    std::optional<Rational> v = Rational(static_cast<std::int64_t>(i)) / Rational(static_cast<std::int64_t>(f + 2));
    if (f == 3 && i % 4 == 3) v.reset();
    if (f == 1 && i % 6 == 5) v = Rational::fraction("123456789012345678901234567890", std::to_string(i + 1));
    s.approx.push_back(v ? v->to_double() : std::nan(""));
    s.values.push_back(std::move(v));
  }
  return s;
}

bool same_approx(const CompactStateRef& a, const CompactState& b) {
  if (a.approx.size() != b.approx.size()) return false;
  for (std::size_t k = 0; k < a.approx.size(); ++k)
    if (!(a.approx[k] == b.approx[k] || (std::isnan(a.approx[k]) && std::isnan(b.approx[k])))) return false;
  return true;
}

}  // namespace

TEST_CASE("a state store gives back every state as added, after growing past its reservation") {
  StateStore store;
  store.reserve(4, 2, 2);  // far too small: the arrays grow
  for (std::uint32_t i = 0; i < 1000; ++i) store.add(make(i).ref());
  REQUIRE(store.size() == 1000);
  for (std::uint32_t i = 0; i < 1000; ++i) {
    const CompactState expected = make(i);
    const CompactStateRef got = store[i];
    CHECK(same_state(got, expected.ref()));
    CHECK(same_approx(got, expected));
    CHECK(got.atoms.size() == i % 5);
  }
  CHECK(store[5].values[0]->bits() > 63);  // the big number kept exactly
  CHECK(!store[3].values[1].has_value());  // and the undefined one undefined
  CHECK(!same_state(store[1], store[2]));
}

TEST_CASE("same_state compares atoms, fluents and exact values") {
  const CompactState a = make(4);
  CompactState b = make(4);
  CHECK(same_state(a.ref(), b.ref()));
  b.values[1] = *b.values[1] + Rational::fraction("1", "1000000000000000000");  // equal doubles, other value
  CHECK(!same_state(a.ref(), b.ref()));
  b = make(4);
  b.atoms.pop_back();
  CHECK(!same_state(a.ref(), b.ref()));
  b = make(4);
  b.fluents[1] = 4;
  CHECK(!same_state(a.ref(), b.ref()));
}

TEST_CASE("assign copies a stored state into a scratch state") {
  StateStore store;
  store.add(make(7).ref());
  store.add(make(8).ref());
  CompactState scratch = make(1);
  scratch.assign(store[0]);
  CHECK(scratch == make(7));
  scratch.assign(store[1]);  // shorter: the old entries are gone
  CHECK(scratch == make(8));
}

TEST_CASE("the interner's compact form expands to the same validator state") {
  auto statics = std::make_shared<Facts>();
  statics->atoms.insert(GroundName{"road", {"a", "b"}});
  StateInterner interner(statics);
  State s;
  s.atoms = {GroundName{"at", {"b"}}, GroundName{"visited", {"a"}}};
  s.fluents = {{GroundName{"fuel", {}}, Rational(5)}, {GroundName{"load", {"t"}}, std::nullopt}};
  s.statics = statics;
  const CompactState c = interner.compact(s);
  CHECK(c.atoms.size() == 2);
  CHECK(c.fluents.size() == 2);
  StateStore store;
  store.add(c.ref());
  const State back = interner.expand(store[0]);
  CHECK(back == s);
  CHECK(back.holds(GroundName{"road", {"a", "b"}}));
  CHECK(interner.compact(back) == c);
}

// The shared budget (planner/plan.hpp): a phase ends at its share of the time left, nested phases take shares of the
// enclosing one, and ending a phase restores the enclosing deadline; the memory bound of the search's own lists and of
// the whole process, and the accounting of a vector's memory.
#include "planner/plan.hpp"

#include <doctest/doctest.h>

#include <limits>
#include <thread>
#include <vector>

using namespace auvplan::planner;

namespace {
void sleep_ms(int ms) {
  std::this_thread::sleep_for(std::chrono::milliseconds(ms));
}
}  // namespace

TEST_CASE("a phase ends at its share of the time left, the run at its limit") {
  SearchLimits limits;
  limits.time_limit_s = 30.0;
  Budget budget(limits);
  {
    const BudgetPhase none(budget, 0.0);
    CHECK(budget.out_of_time());
    CHECK_FALSE(budget.out_of_total_time());
  }
  CHECK_FALSE(budget.out_of_time());
  {
    const BudgetPhase short_phase(budget, 0.001);  // 30 ms
    CHECK_FALSE(budget.out_of_time());
    sleep_ms(60);
    CHECK(budget.out_of_time());
    CHECK_FALSE(budget.out_of_total_time());
  }
  CHECK_FALSE(budget.out_of_time());
}

TEST_CASE("nested phases take shares of the enclosing phase and restore it") {
  SearchLimits limits;
  limits.time_limit_s = 30.0;
  Budget budget(limits);
  const BudgetPhase outer(budget, 0.5);  // about 15 s
  {
    const BudgetPhase inner(budget, 0.001);  // 0.1 % of the outer phase's 15 s: 15 ms, not 30 ms
    sleep_ms(22);
    CHECK(budget.out_of_time());
  }
  CHECK_FALSE(budget.out_of_time());  // the outer phase is back
  {
    const BudgetPhase whole(budget, 1.0);  // a share above the enclosing phase's end is impossible by construction
    CHECK_FALSE(budget.out_of_time());
  }
}

TEST_CASE("without a time limit a phase does not end by time") {
  Budget budget(SearchLimits{});
  const BudgetPhase none(budget, 0.0);
  CHECK_FALSE(budget.out_of_time());
  CHECK_FALSE(budget.out_of_total_time());
}

TEST_CASE("a vector's memory: its capacity, and what its next growth would add at the peak of a reallocation") {
  std::vector<int> v(100);
  REQUIRE(v.capacity() == 100);
  CHECK(vector_use(v, 0).held == 400);
  CHECK(vector_use(v, 0).growth == 0);
  // One more element: written into a new buffer of twice the capacity while the old one is still held.
  CHECK(vector_use(v, 1).held == 400);
  CHECK(vector_use(v, 1).growth == 4 + 200 * 4);
  // 250 more: 100 -> 200 -> 400 elements, the last reallocation holding 200 + 400 (100 of them held now).
  CHECK(vector_use(v, 250).growth == 250 * 4 + (200 + 400 - 100) * 4);
  v.push_back(1);
  CHECK(v.capacity() == 200);                 // the doubling the accounting assumes
  CHECK(vector_use(v, 99).growth == 99 * 4);  // room for them: no reallocation
  // Inserted 3 at a time into an empty vector: the first allocation takes the piece.
  const std::vector<double> empty;
  CHECK(vector_use(empty, 3, 3).growth == 3 * 8 + 3 * 8);
}

TEST_CASE("memory: the search's own lists with their next growth, and the process's resident memory plus that growth") {
  SearchLimits limits;
  limits.memory_limit_bytes = 1000;
  {
    const Budget own(limits);
    CHECK_FALSE(own.out_of_memory({600, 400}));  // held + growth = 1000: fits
    CHECK(own.out_of_memory({600, 401}));
    CHECK(own.out_of_memory({1001, 0}));
    CHECK(own.out_of_memory({2000, std::numeric_limits<std::size_t>::max() - 1000}));  // no wrap-around
  }
  std::size_t resident = 600;
  limits.resident_bytes = [&resident] { return resident; };
  limits.process_memory_limit_bytes = 800;
  const Budget process(limits);
  CHECK_FALSE(process.out_of_memory({100, 200}));  // 600 resident (the 100 held among them) + 200 growth = 800: fits
  CHECK(process.out_of_memory({100, 201}));        // 600 + 201
  resident = 800;
  CHECK(process.out_of_memory({}));  // the process already holds all of it
  resident = 5000;
  CHECK(process.out_of_memory({}));  // and no unsigned wrap-around past it
  resident = 0;
  CHECK_FALSE(process.out_of_memory({500, 500}));
  CHECK(process.out_of_memory({500, 501}));  // the own bound still applies
}

// The shared budget (planner/plan.hpp): a phase ends at its share of the time left, nested phases take shares of the
// enclosing one, and ending a phase restores the enclosing deadline; the memory bound of the search's own lists and of
// the whole process.
#include "planner/plan.hpp"

#include <doctest/doctest.h>

#include <thread>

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

TEST_CASE(
    "memory: the search's own lists after their next doubling, and the process's resident memory plus that growth") {
  SearchLimits limits;
  limits.memory_limit_bytes = 1000;
  {
    const Budget own(limits);
    CHECK_FALSE(own.out_of_memory(1000));  // projected: twice what the search holds
    CHECK(own.out_of_memory(1001));
  }
  std::size_t resident = 600;
  limits.resident_bytes = [&resident] { return resident; };
  limits.process_memory_limit_bytes = 800;
  const Budget process(limits);
  CHECK_FALSE(process.out_of_memory(400));  // 600 held + 200 growth = 800: fits
  CHECK(process.out_of_memory(402));        // 600 + 201
  resident = 800;
  CHECK(process.out_of_memory(0));  // the process already holds all of it
  resident = 5000;
  CHECK(process.out_of_memory(0));  // and no unsigned wrap-around past it
  resident = 0;
  CHECK_FALSE(process.out_of_memory(1000));
  CHECK(process.out_of_memory(1002));  // the own bound still applies
}

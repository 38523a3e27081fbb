#pragma once
// Which action made a consumer applicable, and what the state was then. A consumer s of proposition p needs p and
// deletes it; p's producers are the actions that add it. Along any path, each application of s has a last producer
// of p before it (or p held already in the state the path starts from), and each producer application is the last
// one for at most one consumer application (the consumer deletes p, so the next consumer needs a new producer).
//
// When no other action can be applied while p holds (every action that does not delete p and is neither producer
// nor consumer needs a proposition that h^2 proves never true together with p), the consumer applies right after its
// producer t: in a state within values_after(t, J_t), not only within J_s. The operator-counting LP then counts s
// per producer (group, below), y(s, t) with its cost and changes bounded over that state, under
// sum_s y(s, t) <= x_t per producer and sum_s y(s, before) <= [p holds now]. On the survey domain p is can_survey (or
// the vehicle at the survey's start): a survey after a GPS fix starts at 1.05 m, after a plain transit at the last
// survey's end plus the transit's growth (16.57 m), so each leg flown cheaply at high width needs a fix that costs 120
// s.
#include <vector>

#include "planner/application_bounds.hpp"

namespace auvplan::planner {

// The producers of p of one schema with the same adds (on the survey domain: the GPS transits into one waypoint,
// from any source), counted together: sum_s y(s, group) <= sum over the group of x_t is the sum of their flow rows,
// and a consumer right after any of them is within the hull of their contexts. Far fewer columns and rows than one
// per producer, at the price of the hull.
struct ProducerGroup {
  int proposition = -1;
  std::vector<int> producers;
};

struct ConsumerSplit {
  int action = -1;       // the consumer s
  int proposition = -1;  // the p it is split by
  std::vector<int> groups;
  std::vector<std::vector<Interval>> bounds;  // per group: J_s within the hull of values_after(t, J_t) over it
};

struct ProducerContexts {
  std::vector<ProducerGroup> groups;
  std::vector<ConsumerSplit> splits;
  bool empty() const { return splits.empty(); }
};

// One split per consumer whose cost or effects read a slot that some group's context narrows, with at most
// max_per_consumer groups, max_columns contexts in all. Empty when the application bounds are.
ProducerContexts producer_contexts(const CompiledTask& task, const ApplicationBounds& applies,
                                   const Interrupt& interrupt = {}, std::size_t max_per_consumer = 128,
                                   std::size_t max_columns = 20000);

}  // namespace auvplan::planner

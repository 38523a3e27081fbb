#pragma once
// Which action made a consumer applicable, and what the state was then. A consumer s of proposition p needs p and
// deletes it; p's producers are the actions that add it. Along any path, each application of s has a last producer
// of p before it (or p held already in the state the path starts from), and each producer application is the last
// one for at most one consumer application (the consumer deletes p, so the next consumer needs a new producer).
//
// When no other action can be applied while p holds (every action that does not delete p and is neither producer
// nor consumer needs a proposition that h^2 proves never true together with p), the consumer applies right after its
// producer t: in a state within values_after(t, J_t), not only within J_s. The operator-counting LP then counts s
// per producer, y(s, t) with its cost and changes bounded over that state, under sum_s y(s, t) <= x_t per producer
// and sum_s y(s, before) <= [p holds now]. On the survey domain p is can_survey (or the vehicle at the survey's
// start): a survey after a GPS fix starts at 1.05 m, after a plain transit at the last survey's end plus the
// transit's growth (16.57 m), so each leg flown cheaply at high width needs a fix that costs 120 s.
#include <vector>

#include "planner/application_bounds.hpp"

namespace auvplan::planner {

struct ConsumerSplit {
  int action = -1;       // the consumer s
  int proposition = -1;  // the p it is split by
  std::vector<int> producers;
  std::vector<std::vector<Interval>> bounds;  // per producer t: J_s within values_after(t, J_t)
};

// One split per consumer whose cost or effects read a slot that some producer's context narrows, with at most
// max_per_consumer producers, max_columns contexts in all. Empty when the application bounds are.
std::vector<ConsumerSplit> producer_contexts(const CompiledTask& task, const ApplicationBounds& applies,
                                             const Interrupt& interrupt = {}, std::size_t max_per_consumer = 128,
                                             std::size_t max_columns = 20000);

}  // namespace auvplan::planner

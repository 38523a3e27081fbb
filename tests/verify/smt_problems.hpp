#pragma once
// Survey problems for the SMT tests: the thesis's appendix C problem (the one ProB found the deadlock in) and a
// thesis-size problem (5 legs, every action type).
#include <string>

#include "model/pddl_reader.hpp"
#include "model/survey_domain.hpp"
#include "model/survey_problem.hpp"

namespace auvplan::test {

// Appendix C (figure C-7): six waypoints, legs wp0-wp1, wp2-wp3, wp4-wp5, the vehicle at wp0 ready to survey;
// sonar range 6, leg length 5, speed 1, area width 12, uncertainty growth 1 per leg, no data to hand over.
inline model::Problem appendix_c_problem(const model::SurveyDomainOptions& options = {}) {
  using N = model::Number;
  model::SurveyProblemData d;
  d.name = "appendix_c";
  d.start = "wp0";
  d.waypoints = {"wp0", "wp1", "wp2", "wp3", "wp4", "wp5"};
  d.sonar_range = N::from_integer(6);
  d.survey_speed = N::from_integer(1);
  d.area_width = N::from_integer(12);
  d.leg_length = N::from_integer(5);
  d.uncertainty_survey = N::from_integer(1);
  d.survey_data = N::from_integer(0);
  d.data_threshold = N::from_integer(100);
  d.legs = {{"wp0", "wp1"}, {"wp2", "wp3"}, {"wp4", "wp5"}};
  const struct { const char *a, *b; int t, g; } pairs[] = {{"wp1", "wp3", 1, 2}, {"wp1", "wp5", 2, 3},
                                                           {"wp3", "wp5", 1, 2}, {"wp0", "wp2", 1, 2},
                                                           {"wp0", "wp4", 2, 3}, {"wp2", "wp4", 1, 2}};
  for (const auto& p : pairs)
    for (const auto& [from, to] : {std::pair{p.a, p.b}, std::pair{p.b, p.a}}) {
      d.transits.push_back({from, to, N::from_integer(p.t), N::from_integer(0)});
      d.gps_transits.push_back({from, to, N::from_integer(p.g), N::from_integer(0)});
    }
  model::Problem problem = model::survey_problem(d, options);
  // The Event-B initialisation starts with can_survey (the survey problem builder starts with can_transit).
  for (auto& a : problem.initial_atoms)
    if (a.predicate == "can_transit") a.predicate = "can_survey";
  return problem;
}

// Five legs (wp0-wp1, ..., wp8-wp9) from a start waypoint, transits / GPS transits between the ends of different
// legs, revisits (via r0) and communication transits (via c0) between the ends of neighbouring legs; the data
// threshold forces a hand-over after three legs, and the goal needs all data handed over.
inline model::Problem thesis_size_problem(const model::SurveyDomainOptions& options = {},
                                          bool data_handover = true, int data_threshold = 100) {
  using N = model::Number;
  model::SurveyProblemData d;
  d.name = "five_legs";
  d.start = "start";
  d.waypoints = {"start"};
  for (int i = 0; i < 10; ++i) d.waypoints.push_back("wp" + std::to_string(i));
  d.areas = {"r0", "c0"};
  d.sonar_range = N::from_integer(100);
  d.survey_speed = N::parse("1.2");
  d.area_width = N::from_integer(400);
  d.leg_length = N::parse("356.27");
  d.uncertainty_survey = N::parse("6.31");
  d.survey_data = data_handover ? N::parse("31.08") : N::from_integer(0);
  d.data_threshold = N::from_integer(data_threshold);
  d.require_data_handover = data_handover;
  d.bit_rates = {{"c0", N::from_integer(10)}};
  for (int l = 0; l < 5; ++l) d.legs.push_back({"wp" + std::to_string(2 * l), "wp" + std::to_string(2 * l + 1)});
  auto leg_of = [](int w) { return w / 2; };
  auto name = [](int w) { return "wp" + std::to_string(w); };
  auto dec = [](int hundredths) { return N::parse(std::to_string(hundredths / 100) + "." +
                                                  (hundredths % 100 < 10 ? "0" : "") + std::to_string(hundredths % 100)); };
  for (int w = 0; w < 10; ++w) {
    // From the start to every leg end.
    const int t0 = 4722 + 2500 * leg_of(w) + 300 * (w % 2);
    d.transits.push_back({"start", name(w), dec(t0), dec(120 + 40 * leg_of(w))});
    d.gps_transits.push_back({"start", name(w), dec(t0 + 7571), dec(34)});
    for (int v = 0; v < 10; ++v) {
      if (leg_of(v) == leg_of(w)) continue;
      const int gap = leg_of(v) > leg_of(w) ? leg_of(v) - leg_of(w) : leg_of(w) - leg_of(v);
      const int t = 3734 + 2300 * (gap - 1) + 400 * ((v + w) % 2);
      d.transits.push_back({name(w), name(v), dec(t), dec(95 + 30 * gap)});
      d.gps_transits.push_back({name(w), name(v), dec(t + 7571), dec(34)});
      if (gap == 1) {
        d.revisits.push_back({name(w), name(v), "r0", dec(t + 5301), dec(82)});
        d.comms.push_back({name(w), name(v), "c0", dec(t + 17990), dec(554)});
      }
    }
  }
  return model::survey_problem(d, options);
}

// Two legs (wp0-wp1, wp2-wp3) from a start waypoint, plain transits from the start and between the legs'
// ends, communication transits (via c0) between the legs' ends; 10 bytes per leg, and the goal needs them handed
// over: the smallest problem with table 6-2's problem-4 shape (the last transit dumps the data).
inline model::Problem handover_problem(const model::SurveyDomainOptions& options = {}) {
  using N = model::Number;
  model::SurveyProblemData d;
  d.name = "handover";
  d.start = "start";
  d.waypoints = {"start", "wp0", "wp1", "wp2", "wp3"};
  d.areas = {"c0"};
  d.sonar_range = N::from_integer(10);
  d.survey_speed = N::from_integer(1);
  d.area_width = N::from_integer(15);
  d.leg_length = N::from_integer(20);
  d.uncertainty_survey = N::from_integer(1);
  d.survey_data = N::from_integer(10);
  d.data_threshold = N::from_integer(100);
  d.bit_rates = {{"c0", N::from_integer(5)}};
  d.legs = {{"wp0", "wp1"}, {"wp2", "wp3"}};
  d.transits = {{"start", "wp0", N::from_integer(3), N::from_integer(0)},
                {"start", "wp2", N::from_integer(4), N::from_integer(0)}};
  for (const char* a : {"wp0", "wp1"})
    for (const char* b : {"wp2", "wp3"})
      for (const auto& [from, to] : {std::pair{a, b}, std::pair{b, a}}) {
        const int t = (from[2] - '0') % 2 == (to[2] - '0') % 2 ? 6 : 5;  // wp1-wp2 and wp0-wp3 are closer
        d.transits.push_back({from, to, N::from_integer(t), N::from_integer(0)});
        d.comms.push_back({from, to, "c0", N::from_integer(t + 2), N::from_integer(1)});
      }
  return model::survey_problem(d, options);
}

}  // namespace auvplan::test

namespace auvplan::test {

// A corridor with a disjunctive goal, (and (or (at p2) (at p3)) (done)): the grounder compiles the disjunction
// into "(#goal 1)" and the auxiliary goal actions "(#goal 1 1)" (at p2) and "(#goal 1 2)" (at p3). Only p2 is an
// exit where `finish` can run, so p3 is a dead end whose goal action is still applicable. The longest execution
// is (move p0 p1) (move p1 p2) (finish p2): 3 real steps (goal actions could repeat forever).
inline const char* const kCorridorDomain = R"((define (domain corridor)
  (:requirements :strips :typing :negative-preconditions :disjunctive-preconditions)
  (:types place)
  (:predicates (at ?p - place) (link ?a ?b - place) (exit ?p - place) (done))
  (:action move :parameters (?a ?b - place)
    :precondition (and (at ?a) (link ?a ?b)) :effect (and (at ?b) (not (at ?a))))
  (:action finish :parameters (?p - place)
    :precondition (and (at ?p) (exit ?p) (not (done))) :effect (done))))";

inline const char* const kCorridorProblem = R"((define (problem corridor-1) (:domain corridor)
  (:objects p0 p1 p2 p3 - place)
  (:init (at p0) (link p0 p1) (link p1 p2) (link p1 p3) (exit p2))
  (:goal (and (or (at p2) (at p3)) (done)))))";

}  // namespace auvplan::test

namespace auvplan::test {

// A token on a ring p0 -> p1 -> p2 -> p0: executions never end (no execution-length bound), and no reachable state
// is dead, but unreachable ones are (no token anywhere). 1-induction proves it: after any move the token is
// somewhere, so a move applies.
inline const char* const kRingDomain = R"((define (domain ring)
  (:requirements :strips :typing)
  (:types place)
  (:predicates (at ?p - place) (link ?a ?b - place) (visited ?p - place))
  (:action move :parameters (?a ?b - place)
    :precondition (and (at ?a) (link ?a ?b)) :effect (and (at ?b) (not (at ?a)) (visited ?b)))))";

inline const char* const kRingProblem = R"((define (problem ring-1) (:domain ring)
  (:objects p0 p1 p2 - place)
  (:init (at p0) (link p0 p1) (link p1 p2) (link p2 p0))
  (:goal (and (visited p2) (at p1)))))";

// A counter that counts to 10 and resets exactly at 10: reachable values 0, 1, ..., 10, always one action
// applicable, so deadlock-free, and executions never end. But x = 9.5 -> 10.5 is a path from a non-dead to a dead
// state, and 9.5 - j, ..., 9.5 such paths of any length: the proof needs "x is an integer in [0, 10]", which no
// k-induction step over the reals finds. The honest answer for every bound is unknown.
inline const char* const kCounterDomain = R"((define (domain counter)
  (:requirements :strips :numeric-fluents)
  (:functions (x))
  (:action up :parameters () :precondition (< (x) 10) :effect (increase (x) 1))
  (:action reset :parameters () :precondition (= (x) 10) :effect (assign (x) 0))))";

inline const char* const kCounterProblem = R"((define (problem counter-1) (:domain counter)
  (:init (= (x) 0))
  (:goal (= (x) 7))))";

}  // namespace auvplan::test

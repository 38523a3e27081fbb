#pragma once
// Two small domains the command-line tests share (each test file brings its own problems).
namespace auvplan::cli_test {

// Roads between places, one way each, with a length: the route's cost is (total-cost).
inline constexpr const char* kRoadDomain = R"((define (domain roads)
  (:requirements :strips :typing :fluents)
  (:types place)
  (:predicates (at ?p - place) (road ?a ?b - place))
  (:functions (length ?a ?b - place) (total-cost))
  (:action drive
    :parameters (?a ?b - place)
    :precondition (and (at ?a) (road ?a ?b))
    :effect (and (not (at ?a)) (at ?b) (increase (total-cost) (length ?a ?b)))))
)";

// Hops along links, each using up fuel; no metric.
inline constexpr const char* kHopDomain = R"((define (domain hops)
  (:requirements :strips :typing :fluents)
  (:types place)
  (:predicates (at ?p - place) (link ?a ?b - place))
  (:functions (fuel) (cost ?a ?b - place))
  (:action hop
    :parameters (?a ?b - place)
    :precondition (and (at ?a) (link ?a ?b) (>= (fuel) (cost ?a ?b)))
    :effect (and (not (at ?a)) (at ?b) (decrease (fuel) (cost ?a ?b)))))
)";

}  // namespace auvplan::cli_test

#include "model/grounding.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "model/error.hpp"
#include "model/ground_printing.hpp"
#include "model/pddl_reader.hpp"
#include "model/survey_domain.hpp"
#include "model/survey_problem.hpp"

using namespace auvplan::model;

namespace {

GroundTask ground_text(const std::string& domain_text, const std::string& problem_text,
                       const GroundingOptions& options = {}) {
  const Domain domain = read_domain(domain_text, "domain.pddl");
  const Problem problem = read_problem(problem_text, domain, "problem.pddl");
  return ground(domain, problem, options);
}

std::vector<std::string> plan_names(const GroundTask& task) {
  std::vector<std::string> names;
  for (const auto& a : task.actions) names.push_back(a.to_string());
  return names;
}

std::size_t count_named(const GroundTask& task, const std::string& name) {
  const auto names = plan_names(task);
  return static_cast<std::size_t>(std::count(names.begin(), names.end(), name));
}

const GroundAction& action_named(const GroundTask& task, const std::string& name, std::size_t nth = 0) {
  for (const auto& a : task.actions)
    if (a.to_string() == name && nth-- == 0) return a;
  FAIL("no ground action " << name);
  return task.actions.front();
}

int proposition(const GroundTask& task, const std::string& name) {
  const auto it = std::find(task.propositions.begin(), task.propositions.end(), name);
  return it == task.propositions.end() ? -1 : static_cast<int>(it - task.propositions.begin());
}

bool has_variable(const GroundTask& task, const std::string& name) {
  return std::find(task.numeric_variables.begin(), task.numeric_variables.end(), name) != task.numeric_variables.end();
}

const char* const kLogistics = R"(
(define (domain logi)
  (:requirements :strips :typing :equality :negative-preconditions)
  (:types place - object location airport - place truck package - object)
  (:constants depot - location)
  (:predicates (at ?x - (either truck package) ?l - place) (road ?a ?b - place) (in ?p - package ?t - truck)
               (closed ?l - place))
  (:action drive :parameters (?t - truck ?a ?b - place)
    :precondition (and (at ?t ?a) (road ?a ?b) (not (= ?a ?b)) (not (closed ?b)))
    :effect (and (not (at ?t ?a)) (at ?t ?b)))
  (:action load :parameters (?p - package ?t - truck ?l - place)
    :precondition (and (at ?p ?l) (at ?t ?l)) :effect (and (not (at ?p ?l)) (in ?p ?t)))
  (:action unload :parameters (?p - package ?t - truck ?l - place)
    :precondition (and (in ?p ?t) (at ?t ?l)) :effect (and (at ?p ?l) (not (in ?p ?t))))
  (:action touch :parameters (?x - (either truck package) ?l - location)
    :precondition (at ?x ?l) :effect (at ?x ?l)))
)";

const char* const kLogisticsProblem = R"(
(define (problem logi1) (:domain logi)
  (:objects a b island - location port - airport t1 - truck p1 p2 - package)
  (:init (at t1 depot) (at p1 a) (at p2 island)
         (road depot a) (road a depot) (road a b) (road b a) (road b port) (road port b) (road a a) (road island a)
         (closed port))
  (:goal (at p1 b)))
)";

}  // namespace

TEST_CASE("logistics: static join, type hierarchy, constants, either, reachability") {
  const GroundTask task = ground_text(kLogistics, kLogisticsProblem);
  const auto& s = task.statistics;
  // drive 1*5*5 + load 2*1*5 + unload 2*1*5 + touch 3*4 (port is an airport, not a location).
  CHECK(s.actions_before_pruning == 57);
  CHECK(s.static_facts == 9);  // 8 roads and (closed port)
  CHECK(s.static_fluents == 0);
  // The roads minus (a a) (equality) and (b port) (closed), minus the two from places t1 never reaches.
  CHECK(count_named(task, "(drive t1 depot a)") == 1);
  CHECK(count_named(task, "(drive t1 a depot)") == 1);
  CHECK(count_named(task, "(drive t1 a b)") == 1);
  CHECK(count_named(task, "(drive t1 b a)") == 1);
  CHECK(count_named(task, "(drive t1 a a)") == 0);
  CHECK(count_named(task, "(drive t1 b port)") == 0);
  CHECK(count_named(task, "(drive t1 port b)") == 0);
  CHECK(count_named(task, "(drive t1 island a)") == 0);
  CHECK(count_named(task, "(load p2 t1 island)") == 0);  // t1 never gets to the island
  CHECK(count_named(task, "(touch p2 island)") == 1);
  CHECK(count_named(task, "(touch t1 port)") == 0);
  // 4 drive + 3 load + 3 unload + 7 touch.
  CHECK(s.actions == 17);
  CHECK(task.actions.size() == 17);
  CHECK(s.facts == 8);
  CHECK(task.propositions[0] == "(at t1 depot)");  // the initial state is numbered first
  CHECK(task.propositions[1] == "(at p1 a)");
  CHECK(task.propositions[2] == "(at p2 island)");
  CHECK(task.initial_true == std::vector<PropositionId>{0, 1, 2});
  CHECK(proposition(task, "(in p2 t1)") == -1);
  CHECK(proposition(task, "(road a b)") == -1);  // static: folded away
  CHECK(task.numeric_variables.empty());
  CHECK(task.unsolvable.empty());
  CHECK(task.goal.positive == std::vector<PropositionId>{proposition(task, "(at p1 b)")});
  const GroundAction& drive = action_named(task, "(drive t1 a b)");
  CHECK(to_string(drive.precondition, GroundNames(task)) == "(at t1 a)");
  CHECK(to_string(drive.effects, GroundNames(task)) == "(and (at t1 b) (not (at t1 a)))");
}

TEST_CASE("logistics without reachability keeps every statically possible action") {
  GroundingOptions options;
  options.relaxed_reachability = false;
  const GroundTask task = ground_text(kLogistics, kLogisticsProblem, options);
  // drive: 6 roads; load/unload: 2*5 each; touch: 12.
  CHECK(task.statistics.actions == 6 + 10 + 10 + 12);
  CHECK(count_named(task, "(drive t1 island a)") == 1);
  CHECK(count_named(task, "(drive t1 b port)") == 0);
}

TEST_CASE("an unreachable goal atom makes the task unsolvable, not an error") {
  const std::string problem = R"(
    (define (problem logi2) (:domain logi)
      (:objects a b island - location port - airport t1 - truck p1 p2 - package)
      (:init (at t1 depot) (at p1 a) (at p2 island) (road depot a) (road a depot) (closed port))
      (:goal (and (at p1 a) (at p2 depot))))
  )";
  const GroundTask task = ground_text(kLogistics, problem);
  CHECK(task.unsolvable.find("(at p2 depot)") != std::string::npos);
  const int goal_atom = proposition(task, "(at p2 depot)");
  REQUIRE(goal_atom >= 0);  // kept so that the goal stays visibly unsatisfiable
  CHECK(std::find(task.goal.positive.begin(), task.goal.positive.end(), goal_atom) != task.goal.positive.end());
}

namespace {

const char* const kTanks = R"(
(define (domain tanks)
  (:requirements :typing :fluents)
  (:types tank)
  (:functions (level ?t - tank) (cap ?t - tank) (calibrations))
  (:action drain :parameters (?t - tank) :precondition (>= (level ?t) 1) :effect (decrease (level ?t) 1))
  (:action fill :parameters (?t - tank) :precondition (< (level ?t) (cap ?t)) :effect (assign (level ?t) (cap ?t)))
  (:action overflow :parameters (?t - tank) :precondition (> (level ?t) (+ (cap ?t) 0.5))
    :effect (decrease (level ?t) 1))
  (:action calibrate :parameters () :precondition (>= 0.3 (+ 0.1 0.2)) :effect (increase (calibrations) 1))
  (:action bogus :parameters () :precondition (> 0.3 (+ 0.1 0.2)) :effect (increase (calibrations) 1))
  (:action divzero :parameters () :precondition (> (/ 1 0) 0) :effect (increase (calibrations) 1)))
)";

std::string tanks_problem(const std::string& goal) {
  return R"(
    (define (problem tanks1) (:domain tanks)
      (:objects t1 t2 t3 - tank)
      (:init (= (level t1) 3) (= (cap t1) 10) (= (cap t2) 4) (= (level t3) 2) (= (calibrations) 0))
      (:goal )" +
         goal + R"()
      (:metric minimize (calibrations))))";
}

}  // namespace

TEST_CASE("numeric: static fluents folded to exact constants, undefined ones prune, intervals prune") {
  const GroundTask task = ground_text(kTanks, tanks_problem("(<= (level t1) 0)"));
  const auto& s = task.statistics;
  CHECK(s.actions_before_pruning == 3 * 3 + 3);
  CHECK(s.static_fluents == 2);  // (cap t1), (cap t2)
  // t1: drain, fill; overflow needs level > 10.5 but fill assigns the constant 10 (joined exactly) and nothing
  // else increases it. t2: its level is undefined, so every condition reading it is false. t3: its cap is
  // undefined, so fill and overflow read an undefined static fluent. calibrate: 0.3 >= 0.1 + 0.2 holds exactly
  // (not in double); bogus: 0.3 > 0.1 + 0.2 is false; divzero divides by zero.
  CHECK(plan_names(task) == std::vector<std::string>{"(drain t1)", "(drain t3)", "(fill t1)", "(calibrate)"});
  CHECK(s.actions == 4);
  CHECK(s.facts == 0);
  CHECK(s.numeric_variables == 3);
  CHECK(has_variable(task, "(level t1)"));
  CHECK(has_variable(task, "(level t3)"));
  CHECK(has_variable(task, "(calibrations)"));
  CHECK_FALSE(has_variable(task, "(level t2)"));
  CHECK_FALSE(has_variable(task, "(cap t1)"));
  const GroundNames names(task);
  const GroundAction& fill = action_named(task, "(fill t1)");
  CHECK(to_string(fill.precondition, names) == "(< (level t1) 10)");
  CHECK(to_string(fill.effects, names) == "(assign (level t1) 10)");
  REQUIRE(fill.precondition.numeric.size() == 1);
  CHECK(fill.precondition.numeric[0].rhs.kind == GroundExpression::Kind::Constant);
  CHECK(fill.precondition.numeric[0].rhs.constant == Number::from_integer(10));
  CHECK(action_named(task, "(calibrate)").precondition == GroundConjunction{});
  for (std::size_t v = 0; v < task.numeric_variables.size(); ++v) {
    if (task.numeric_variables[v] == "(level t1)") CHECK(task.initial_values[v] == Number::from_integer(3));
    if (task.numeric_variables[v] == "(calibrations)") CHECK(task.initial_values[v] == Number::from_integer(0));
  }
  REQUIRE(task.metric.has_value());
  CHECK(task.metric->minimize);
  CHECK(to_string(task.metric->expression, names) == "(calibrations)");
  CHECK(to_string(task.goal, names) == "(<= (level t1) 0)");
  CHECK(task.unsolvable.empty());
}

TEST_CASE("numeric goals: relaxed-unreachable, statically false, statically true, negated") {
  const GroundTask high = ground_text(kTanks, tanks_problem("(>= (level t1) 11)"));
  CHECK(high.unsolvable.find("(>= (level t1) 11)") != std::string::npos);
  const GroundTask undefined = ground_text(kTanks, tanks_problem("(>= (cap t3) 1)"));
  CHECK(undefined.unsolvable.find("statically false") != std::string::npos);
  const GroundTask folded = ground_text(kTanks, tanks_problem("(and (>= (cap t1) 10) (<= (level t3) 0))"));
  CHECK(folded.unsolvable.empty());
  CHECK(to_string(folded.goal, GroundNames(folded)) == "(<= (level t3) 0)");
  const GroundTask negated = ground_text(kTanks, tanks_problem("(not (< (level t1) 3))"));
  CHECK(to_string(negated.goal, GroundNames(negated)) == "(>= (level t1) 3)");
}

TEST_CASE("a disjunctive goal becomes a goal proposition achieved by one auxiliary action per alternative") {
  // (not (= (level t1) 3)) is (or (< (level t1) 3) (> (level t1) 3)).
  const GroundTask task = ground_text(kTanks, tanks_problem("(and (not (= (level t1) 3)) (<= (level t3) 1))"));
  const GroundNames names(task);
  CHECK(task.unsolvable.empty());
  CHECK(to_string(task.goal, names) == "(and (#goal 1) (<= (level t3) 1))");
  CHECK(task.statistics.goal_actions == 2);
  const GroundAction& below = action_named(task, "(#goal 1 1)");
  const GroundAction& above = action_named(task, "(#goal 1 2)");
  CHECK(below.auxiliary);
  CHECK(above.auxiliary);
  CHECK(to_string(below.precondition, names) == "(< (level t1) 3)");
  CHECK(to_string(above.precondition, names) == "(> (level t1) 3)");
  CHECK(to_string(below.effects, names) == "(#goal 1)");
  // Whatever changes (level t1) deletes the goal proposition, so it holds at the end only if the disjunction does.
  CHECK(to_string(action_named(task, "(drain t1)").effects, names) == "(and (not (#goal 1)) (decrease (level t1) 1))");
  CHECK(to_string(action_named(task, "(fill t1)").effects, names) == "(and (not (#goal 1)) (assign (level t1) 10))");
  CHECK(to_string(action_named(task, "(drain t3)").effects, names) == "(decrease (level t3) 1)");
  CHECK_FALSE(action_named(task, "(drain t1)").auxiliary);
  // Counted among the actions, and before pruning too.
  CHECK(task.statistics.actions == 4 + 2);  // drain t1, fill t1, drain t3, calibrate, and the two goal actions
  CHECK(task.statistics.actions_before_pruning == 3 * 3 + 3 + 2);

  // A disjunction whose alternatives are all unreachable makes the task unsolvable, naming it.
  const GroundTask never = ground_text(kTanks, tanks_problem("(or (> (level t3) 5) (> (level t2) 0))"));
  CHECK(never.unsolvable == "no alternative of the goal disjunction (#goal 1) is reachable, even ignoring deletes and "
                            "numeric limits");
  // A disjunction implied by the rest of the goal needs no goal action.
  const GroundTask implied = ground_text(kTanks, tanks_problem("(and (<= (level t1) 0) (or (<= (level t1) 0) (> (level t3) 5)))"));
  CHECK(to_string(implied.goal, GroundNames(implied)) == "(<= (level t1) 0)");
  CHECK(implied.statistics.goal_actions == 0);
}

TEST_CASE("a negated numeric equality in a precondition splits into < and >") {
  const std::string domain = R"(
    (define (domain dial) (:requirements :fluents :negative-preconditions)
      (:functions (v))
      (:action turn :parameters () :precondition (not (= (v) 5)) :effect (increase (v) 1)))
  )";
  const GroundTask task =
      ground_text(domain, "(define (problem d1) (:domain dial) (:init (= (v) 0)) (:goal (>= (v) 7)))");
  REQUIRE(task.actions.size() == 2);
  const GroundNames names(task);
  CHECK(task.actions[0].to_string() == "(turn)");
  CHECK(task.actions[1].to_string() == "(turn)");
  CHECK(to_string(task.actions[0].precondition, names) == "(< (v) 5)");
  CHECK(to_string(task.actions[1].precondition, names) == "(> (v) 5)");
  CHECK(task.statistics.actions_before_pruning == 1);
}

namespace {

const char* const kRobots = R"(
(define (domain robots)
  (:requirements :adl :typing)
  (:types block robot)
  (:predicates (holding ?r - robot ?b - block) (clean ?b - block) (painted ?b - block) (heavy ?b - block)
               (strong ?r - robot) (ready ?r - robot) (wet ?b - block))
  (:action paint :parameters (?r - robot)
    :precondition (exists (?b - block) (holding ?r ?b))
    :effect (forall (?b - block) (and (when (clean ?b) (painted ?b)) (when (holding ?r ?b) (wet ?b)))))
  (:action pick :parameters (?r - robot ?b - block)
    :precondition (and (ready ?r) (imply (heavy ?b) (strong ?r)) (forall (?x - block) (not (holding ?r ?x))))
    :effect (holding ?r ?b))
  (:action drop :parameters (?r - robot ?b - block)
    :precondition (or (holding ?r ?b) (wet ?b))
    :effect (not (holding ?r ?b))))
)";

const char* const kRobotsProblem = R"(
(define (problem robots1) (:domain robots)
  (:objects b1 b2 b3 - block r1 r2 - robot)
  (:init (clean b1) (heavy b3) (strong r1) (ready r1) (ready r2))
  (:goal (and (painted b1) (wet b3))))
)";

}  // namespace

TEST_CASE("quantifiers, imply, disjunctive preconditions and conditional effects") {
  const GroundTask task = ground_text(kRobots, kRobotsProblem);
  const auto& s = task.statistics;
  const GroundNames names(task);
  CHECK(s.actions_before_pruning == 2 + 6 + 6);
  CHECK(s.static_facts == 5);
  // pick: (imply (heavy b3) (strong r2)) is false, so (pick r2 b3) is pruned; the forall became 3 negatives.
  CHECK(count_named(task, "(pick r2 b3)") == 0);
  const GroundAction& pick = action_named(task, "(pick r1 b2)");
  CHECK(to_string(pick.precondition, names) ==
        "(and (not (holding r1 b1)) (not (holding r1 b2)) (not (holding r1 b3)))");
  // paint: the exists split into one action per block, same name and arguments; (holding r2 b3) is unreachable.
  CHECK(count_named(task, "(paint r1)") == 3);
  CHECK(count_named(task, "(paint r2)") == 2);
  const GroundAction& paint = action_named(task, "(paint r1)", 2);
  CHECK(to_string(paint.precondition, names) == "(holding r1 b3)");
  // (when (clean b1) ...) is static and true: unconditional; (clean b2), (clean b3) are false: dropped.
  CHECK(to_string(paint.effects, names) == "(painted b1)");
  REQUIRE(paint.conditional_effects.size() == 3);
  CHECK(to_string(paint.conditional_effects[0].condition, names) == "(holding r1 b1)");
  CHECK(to_string(paint.conditional_effects[0].effects, names) == "(wet b1)");
  CHECK(action_named(task, "(paint r2)").conditional_effects.size() == 2);  // (holding r2 b3) never holds
  // drop: split in two, (holding r2 b3) unreachable removes one alternative.
  CHECK(count_named(task, "(drop r1 b1)") == 2);
  CHECK(count_named(task, "(drop r2 b3)") == 1);
  CHECK(to_string(action_named(task, "(drop r2 b3)").precondition, names) == "(wet b3)");
  CHECK(s.actions == 5 + 5 + 11);
  CHECK(s.facts == 9);  // 5 holding, (painted b1), 3 wet
  CHECK(proposition(task, "(painted b2)") == -1);
  CHECK(task.unsolvable.empty());
  CHECK(to_string(task.goal, names) == "(and (painted b1) (wet b3))");
}

TEST_CASE("a disjunctive 'when' over atoms becomes one conditional effect per alternative") {
  std::string when_or = kRobots;
  when_or.replace(when_or.find("(when (holding ?r ?b) (wet ?b))"), 31,
                  "(when (or (holding ?r ?b) (painted ?b)) (wet ?b))");
  const GroundTask task = ground_text(when_or, kRobotsProblem);
  const GroundNames names(task);
  // b1: both alternatives; b2, b3: (painted b2), (painted b3) are never added, so only (holding r1 b).
  const GroundAction& paint = action_named(task, "(paint r1)", 2);
  REQUIRE(paint.conditional_effects.size() == 4);
  CHECK(to_string(paint.conditional_effects[0].condition, names) == "(holding r1 b1)");
  CHECK(to_string(paint.conditional_effects[1].condition, names) == "(painted b1)");
  CHECK(to_string(paint.conditional_effects[1].effects, names) == "(wet b1)");
  CHECK(to_string(paint.conditional_effects[3].condition, names) == "(holding r1 b3)");
}

TEST_CASE("unsupported disjunctions are clear InputErrors") {
  // Split, a numeric effect would be applied once per alternative that holds.
  const char* const counter = R"((define (domain counter) (:requirements :adl :fluents)
  (:predicates (a) (b)) (:functions (n))
  (:action set :parameters () :effect (and (a) (b)))
  (:action tick :parameters () :effect (when (or (a) (b)) (increase (n) 1)))))";
  const char* const counter_problem = "(define (problem c) (:domain counter) (:init (= (n) 0)) (:goal (> (n) 0)))";
  CHECK_THROWS_WITH_AS(ground_text(counter, counter_problem),
                       doctest::Contains("(tick): unsupported feature: a disjunctive 'when' condition (2 alternatives) "
                                         "over numeric effects"),
                       InputError);

  GroundingOptions small;
  small.max_disjuncts = 4;
  std::string forall_or = kRobots;
  forall_or.replace(forall_or.find("(or (holding ?r ?b) (wet ?b))"), 29,
                    "(forall (?x - block) (or (holding ?r ?x) (wet ?x)))");
  CHECK_THROWS_WITH_AS(ground_text(forall_or, kRobotsProblem, small),
                       doctest::Contains("(drop r1 b1): disjunctive condition too large"), InputError);
  CHECK_NOTHROW(ground_text(forall_or, kRobotsProblem));  // 2^3 = 8 alternatives: within the default 64

  // A goal disjunction is compiled into goal actions (one per alternative), each part within the limit; a part
  // beyond it is still refused.
  std::string goal_or = kRobotsProblem;
  goal_or.replace(goal_or.find("(and (painted b1) (wet b3))"), 27, "(or (painted b1) (wet b3))");
  const GroundTask either = ground_text(kRobots, goal_or);
  const GroundNames names(either);
  CHECK(to_string(either.goal, names) == "(#goal 1)");
  CHECK(either.statistics.goal_actions == 2);
  CHECK(to_string(action_named(either, "(#goal 1 1)").precondition, names) == "(painted b1)");
  CHECK(to_string(action_named(either, "(#goal 1 2)").precondition, names) == "(wet b3)");
  // paint adds (painted b1) and, conditionally, (wet b3): it deletes the goal proposition.
  const auto& paint = action_named(either, "(paint r1)").effects.del;
  CHECK(std::count(paint.begin(), paint.end(), proposition(either, "(#goal 1)")) == 1);
  std::string wide = kRobotsProblem;
  wide.replace(wide.find("(and (painted b1) (wet b3))"), 27,
               "(or (painted b1) (wet b1) (painted b2) (wet b2) (painted b3) (wet b3))");
  CHECK_THROWS_WITH_AS(ground_text(kRobots, wide, small),
                       "unsupported feature: disjunctive goal: a part of it has more than 4 alternatives in "
                       "disjunctive normal form (GroundingOptions::max_disjuncts)",
                       InputError);
  // forall splits the goal into parts: (painted b1) for the clean block; the others' parts are statically true.
  std::string all = kRobotsProblem;
  all.replace(all.find("(and (painted b1) (wet b3))"), 27, "(forall (?b - block) (or (painted ?b) (not (clean ?b))))");
  const GroundTask each = ground_text(kRobots, all);
  CHECK(to_string(each.goal, GroundNames(each)) == "(painted b1)");
  CHECK(each.statistics.goal_actions == 0);
}

TEST_CASE("the ground-action bound is an InputError") {
  GroundingOptions tiny;
  tiny.max_ground_actions = 5;
  CHECK_THROWS_WITH_AS(ground_text(kLogistics, kLogisticsProblem, tiny), doctest::Contains("grounding too large"),
                       InputError);
}

namespace {

SurveyProblemData small_survey() {
  SurveyProblemData d;
  d.waypoints = {"start", "a1", "a2", "b1", "b2"};
  d.areas = {"r0", "c0"};
  d.area_width = Number::parse("310.79");
  d.leg_length = Number::parse("356.27");
  d.uncertainty_survey = Number::parse("6.31");
  d.survey_data = Number::parse("31.08");
  d.data_threshold = Number::from_integer(100);
  d.legs = {{"a1", "a2"}, {"b1", "b2"}};
  const Number t = Number::from_integer(60), u = Number::parse("1.5");
  d.transits = {
      {"start", "a1", t, u}, {"start", "b1", t, u}, {"a2", "b1", t, u}, {"b2", "a1", t, u}, {"a1", "b1", t, u}};
  d.gps_transits = {{"a2", "b2", Number::from_integer(300), Number::from_integer(2)}};
  d.revisits = {{"a2", "b1", "r0", Number::from_integer(200), Number::from_integer(3)}};
  d.comms = {{"b2", "a1", "c0", Number::from_integer(250), Number::from_integer(4)}};
  d.bit_rates = {{"c0", Number::from_integer(10)}};
  return d;
}

}  // namespace

TEST_CASE("the survey domain grounds to its legs and moves") {
  const Domain domain = survey_domain();
  const GroundTask task = ground(domain, survey_problem(small_survey()));
  const auto& s = task.statistics;
  CHECK(s.actions_before_pruning == 25 + 25 + 25 + 50 + 50);
  // 4 leg directions, 5 transits, 1 GPS transit, 1 revisit, 1 communication.
  CHECK(s.actions == 4 + 5 + 1 + 1 + 1);
  CHECK(count_named(task, "(survey a1 a2)") == 1);
  CHECK(count_named(task, "(survey a1 b1)") == 0);  // not a leg
  CHECK(count_named(task, "(transit_revisit a2 b1 r0)") == 1);
  CHECK(count_named(task, "(transit_comm b2 a1 c0)") == 1);
  CHECK(s.facts == 5 + 4 + 2);  // auv_at, is_survey (deleted by survey), can_survey, can_transit
  CHECK(s.static_facts == 5 + 1 + 1 + 1);
  CHECK(task.numeric_variables ==
        std::vector<std::string>{"(total_time)", "(total_uncertainty)", "(total_data)", "(total_width)"});
  const GroundNames names(task);
  const GroundAction& survey = action_named(task, "(survey a1 a2)");
  REQUIRE(survey.precondition.numeric.size() == 2);
  CHECK(to_string(survey.precondition.numeric[0], names) == "(> 100 (total_uncertainty))");
  CHECK(to_string(survey.precondition.numeric[1], names) == "(< (+ (total_data) 31.08) 100)");
  // With the navigation model (issue 14): the guard and the credit at the leg's end, and the horizon's cap.
  const GroundTask with = ground(survey_domain(SurveyDomainOptions{}.with_navigation_model()),
                                 survey_problem(small_survey(), SurveyDomainOptions{}.with_navigation_model()));
  const GroundAction& leg = action_named(with, "(survey a1 a2)");
  REQUIRE(leg.precondition.numeric.size() == 3);
  CHECK(to_string(leg.precondition.numeric[0], names) == "(> 100 (+ (total_uncertainty) 6.31))");
  CHECK(to_string(leg.precondition.numeric[2], names) == "(<= (+ (total_uncertainty) 6.31) 1000000)");
  const GroundAction& comm = action_named(task, "(transit_comm b2 a1 c0)");
  CHECK(to_string(comm.effects.numeric[0], names) == "(increase (total_time) (+ 250 (/ (total_data) 10)))");
  CHECK(to_string(task.goal, names) == "(and (>= (total_width) 310.79) (<= (total_data) 0))");
  CHECK(task.unsolvable.empty());
}

TEST_CASE("GroundingOptions::interrupt stops a long instantiation with GroundingInterrupted") {
  // One schema of 4 untyped parameters over 12 objects: 20 736 ground actions.
  const char* const domain = R"((define (domain wide) (:predicates (q ?a) (p ?a ?b))
  (:action act :parameters (?a ?b ?c ?d) :precondition (and (q ?a) (q ?b) (q ?c) (q ?d)) :effect (p ?a ?d))))";
  std::string problem = "(define (problem w) (:domain wide) (:objects";
  std::string init;
  for (int i = 0; i < 12; ++i) {
    problem += " o" + std::to_string(i);
    init += " (q o" + std::to_string(i) + ")";
  }
  problem += ") (:init" + init + ") (:goal (p o0 o11)))";
  GroundingOptions options;
  int calls = 0;
  options.interrupt = [&] { return ++calls == 3; };
  CHECK_THROWS_AS(ground_text(domain, problem, options), GroundingInterrupted);
  CHECK(calls == 3);
  // Never interrupting: 12 + 12^2 + 12^3 + 12^4 = 22 620 candidate bindings, one poll per 1024 (22), one before
  // reachability, then one per 4096 of the 20 736 actions (5) in each of the 2 rounds of reachability and in each of
  // the 2 passes of the renumbering.
  calls = 0;
  options.interrupt = [&] { return ++calls < 0; };
  const GroundTask task = ground_text(domain, problem, options);
  CHECK(task.actions.size() == 20736);
  CHECK(calls == 22 + 1 + 2 * 5 + 2 * 5);
  // Firing in the reachability analysis and in the renumbering stops those too.
  for (int fire_at : {22 + 1 + 1, 22 + 1 + 10, 22 + 1 + 10 + 1, 43}) {
    CAPTURE(fire_at);
    calls = 0;
    options.interrupt = [&] { return ++calls == fire_at; };
    CHECK_THROWS_AS(ground_text(domain, problem, options), GroundingInterrupted);
    CHECK(calls == fire_at);
  }
}

TEST_CASE("GroundingOptions::interrupt is polled while a goal of thousands of disjunctions is compiled") {
  // 64 objects: a goal of 64^2 = 4096 quantified parts, 4032 of them disjunctions of 2 alternatives, each a goal
  // action; the 4096 ordinary actions each delete the goal propositions they touch.
  const char* const domain = R"((define (domain pairs) (:predicates (r ?a ?b))
  (:action link :parameters (?a ?b) :precondition (and) :effect (r ?a ?b))))";
  const auto problem = [](const std::string& goal) {
    std::string p = "(define (problem w) (:domain pairs) (:objects";
    for (int i = 0; i < 64; ++i) p += " o" + std::to_string(i);
    return p + ") (:init) (:goal " + goal + "))";
  };
  const auto polls = [&](const std::string& goal) {
    GroundingOptions options;
    int calls = 0;
    options.interrupt = [&] { return ++calls < 0; };
    ground_text(domain, problem(goal), options);
    return calls;
  };
  const std::string disjunctive = "(forall (?a ?b) (or (r ?a ?b) (r ?b ?a)))";
  const int plain = polls("(r o0 o1)");
  const int with_disjunctions = polls(disjunctive);
  // The goal's parts (4096: 4 polls), its disjunctions (4032: 3) and the actions they delete from (4096: 1), and
  // the 4032 goal actions the reachability and the renumbering go through (in rounds of 4096 actions).
  CHECK(with_disjunctions - plain >= 4 + 3 + 1);
  // Firing at any of them stops the grounding.
  for (int fire_at = plain; fire_at <= with_disjunctions; ++fire_at) {
    CAPTURE(fire_at);
    GroundingOptions options;
    int calls = 0;
    options.interrupt = [&] { return ++calls == fire_at; };
    CHECK_THROWS_AS(ground_text(domain, problem(disjunctive), options), GroundingInterrupted);
    CHECK(calls == fire_at);
  }
}

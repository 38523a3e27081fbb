# Generates the malformed-input tables of tests/model/pddl_reader_test.cpp (python3 malformed_cases.py > table).
# Each text marks the offending token with a '^'; its line:column is computed here, not taken from the reader.
H = "(define (domain d) (:requirements :strips :typing :fluents)\n  (:types wp area) (:predicates (at ?w - wp) (link ?a ?b - wp))\n  (:functions (cost) (dist ?a ?b - wp))\n"
def A(body): return H + body + ")\n"
cases = [
 # (kind, text with a single '^' before the token the error must point at, message prefix)
 ("unbalanced parentheses", H + "  (:action go :parameters (?a - wp) :effect (and)))\n^)\n", "unbalanced parentheses: ')' without matching '('"),
 ("unexpected end of file", H + "  (:action go :parameters (?a - wp) :effect (and (at ?a))\n^", "unexpected end of file: missing ')' for the '(' at 4:3"),
 ("unknown type", A("  (:action go :parameters (?a - ^place) :effect (and))"), "unknown type 'place'"),
 ("undeclared predicate", A("  (:action go :parameters (?a - wp) :precondition (^adj ?a) :effect (and))"), "undeclared predicate 'adj'"),
 ("wrong arity", A("  (:action go :parameters (?a - wp) :precondition ^(link ?a) :effect (and))").replace("^(link", "(^link"), "predicate 'link' takes 2 arguments, got 1"),
 ("argument of the wrong type", A("  (:action go :parameters (?a - wp ?r - area) :effect (and (link ?a ^?r)))"), "argument 2 of predicate 'link' is '?r' of type 'area', expected 'wp'"),
 ("duplicate predicate", "(define (domain d) (:predicates (p) (q)\n   (^p ?x)))\n", "duplicate predicate 'p'"),
 ("duplicate action", A("  (:action go :effect (and))\n  (:action ^go :effect (and))"), "duplicate action 'go' (first at 4:12)"),
 ("undeclared variable", A("  (:action go :parameters (?a - wp) :effect (and (at ^?b)))"), "undeclared variable '?b'"),
 ("number where a term is expected", A("  (:action go :parameters (?a - wp) :effect (and (link ?a ^3)))"), "expected a term (object, constant or variable), got number '3'"),
 ("unsupported requirement", "(define (domain d)\n  (:requirements :strips ^:durative-actions))\n", "unsupported feature :durative-actions"),
 ("unknown requirement", "(define (domain d)\n  (:requirements ^:strip))\n", "unknown requirement ':strip'"),
 ("unsupported section", A("  (^:derived (p) (and))"), "unsupported feature :derived-predicates"),
 ("durative action", A("  (^:durative-action go :parameters () :duration (= ?duration 1))"), "unsupported feature :durative-actions"),
 ("malformed number", A("  (:action go :parameters (?a - wp) :effect (and (increase (cost) ^1.5.2)))"), "malformed number '1.5.2'"),
 ("undeclared function", A("  (:action go :parameters (?a - wp) :effect (and (increase (^fuel) 1)))"), "undeclared function 'fuel'"),
 ("predicate used as a function", A("  (:action go :parameters (?a - wp) :precondition (> (^at ?a) 1) :effect (and))"), "'at' is a predicate, not a function"),
 ("type hierarchy cycle", "(define (domain d)\n  (:types ^a - b b - a))\n", "the type hierarchy has a cycle through 'a'"),
 ("object fluent", "(define (domain d) (:types wp)\n  (:functions (next ?w - wp) - ^wp))\n", "unsupported feature object fluents"),
 ("unexpected action keyword", A("  (:action go ^:params (?a - wp) :effect (and))"), "expected :parameters, :precondition or :effect, got ':params'"),
 ("appendix-B damage ': parameters'", A("  (:action go ^: parameters (?a - wp) :effect (and))"), "expected a keyword after ':'"),
 ("condition where an effect is expected", A("  (:action go :parameters (?a - wp) :effect (and (^or (at ?a))))"), "expected an effect, got 'or' (a condition)"),
 ("missing precondition value", A("  (:action go :parameters (?a - wp) :precondition^)"), "expected a value after :precondition before ')'"),
 ("reserved name", "(define (domain d)\n  (:predicates (^either ?x)))\n", "reserved name 'either' used as a predicate name"),
 ("not a define", "^(domain d)\n", "expected (define (domain NAME) ...), got '(domain ...)'"),
 ("empty file", "; nothing here\n^", "unexpected end of file: expected (define (domain NAME) ...)"),
 ("total-time in an effect", A("  (:action go :effect (and (increase (^total-time) 1)))"), "unsupported feature total-time (it needs durative actions)"),
]
D = "(define (domain d) (:requirements :strips :typing :fluents)\n  (:types wp area) (:constants base - wp)\n  (:predicates (at ?w - wp) (link ?a ?b - wp)) (:functions (cost) (dist ?a ?b - wp)))\n"
P = "(define (problem p) (:domain d)\n"
pcases = [
 ("duplicate object", P + "  (:objects a b - wp ^a - area) (:init) (:goal (and)))\n", "duplicate object 'a'"),
 ("object clashing with a constant", P + "  (:objects a ^base - wp) (:init) (:goal (and)))\n", "duplicate object 'base' (also a constant of the domain)"),
 ("unknown object", P + "  (:objects a - wp) (:init (at ^b)) (:goal (and)))\n", "unknown object or constant 'b'"),
 ("object of an unknown type", P + "  (:objects a - ^place) (:init) (:goal (and)))\n", "unknown type 'place'"),
 ("wrong :domain name", "(define (problem p) (:domain ^e)\n  (:init) (:goal (and)))\n", "problem is for domain 'e' but the domain read is 'd'"),
 ("total-time in the metric", P + "  (:init) (:goal (and)) (:metric minimize (+ (* 2 (^total-time)) (cost))))\n", "unsupported feature total-time (it needs durative actions)"),
 ("initial value given twice", P + "  (:init (= (cost) 0)\n   ^(= (cost) 1)) (:goal (and)))\n", "fluent (cost) is given an initial value twice (first at 2:10)"),
 ("initial value not a number", P + "  (:init (= (cost) ^(cost))) (:goal (and)))\n", "expected a number as the initial value of (cost), got '(cost ...)'"),
 ("missing goal", P + "  (:init)\n^)\n", "expected (:goal ...) in the problem before ')'"),
 ("timed initial literal", P + "  (:init (^at 10 (at base))) (:goal (and)))\n", "unsupported feature :timed-initial-literals"),
 ("wrong metric direction", P + "  (:init) (:goal (and)) (:metric ^minimise (cost)))\n", "expected 'minimize' or 'maximize', got 'minimise'"),
 ("number where a term is expected in a goal", P + "  (:init) (:goal (= base ^1)))\n", "expected a term (object, constant or variable), got number '1'"),
 ("variable in the init", P + "  (:init (at ^?x)) (:goal (and)))\n", "undeclared variable '?x'"),
]
def pos(text):
    i = text.index("^")
    before = text[:i]
    line = before.count("\n") + 1
    col = i - (before.rfind("\n") + 1) + 1
    return text.replace("^", "", 1), line, col
def cpp(s):
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
out = []
for name, table in (("kDomainCases", cases), ("kProblemCases", pcases)):
    out.append(f"const MalformedCase {name}[] = {{")
    for kind, text, msg in table:
        t, l, c = pos(text)
        out.append(f"    {{{cpp(kind)}, {cpp(t)}, {l}, {c}, {cpp(msg)}}},")
    out.append("};")
out.append("const char* const kProblemDomain = " + cpp(D) + ";")
print("\n".join(out))

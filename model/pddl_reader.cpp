#include "model/pddl_reader.hpp"

#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "model/pddl_reader_internal.hpp"
#include "model/requirements.hpp"

namespace auvplan::model {

namespace pddl_reading {

namespace {

const std::map<std::string_view, std::string_view> kUnsupportedRequirements = {
    {":durative-actions", ""},
    {":duration-inequalities", ""},
    {":continuous-effects", ""},
    {":derived-predicates", ""},
    {":timed-initial-literals", ""},
    {":timed-initial-fluents", ""},
    {":preferences", ""},
    {":constraints", ""},
    {":object-fluents", ""},
    {":time", " (PDDL+)"},
    {":domain-axioms", ""},
    {":safety-constraints", ""},
    {":expression-evaluation", ""},
    {":open-world", ""},
    {":true-negation", ""},
    {":ucpop", ""},
    {":foreach-expansions", ""},
    {":dag-expansions", ""},
    {":subgoals-through-axioms", ""},
    {":multi-agent", ""},
    {":non-deterministic", ""},
};

std::string key_of(const FluentTerm& f) {
  std::string s = "(" + f.function;
  for (const Term& t : f.arguments) s += " " + t.name;
  return s + ")";
}

// An initial value of a function the domain does not declare (nor has as a predicate) cannot affect any action,
// goal or metric, all of which are checked: it is skipped (markettrader's IPC 2023 instances assign (fuel-used) and
// (fuel), which its domain never declares).
bool skippable_value(const SExpr& target, const Domain& domain) {
  if (!target.is_list() || target.items.empty() || !is_plain_name(target.items.front())) return false;
  const std::string& f = target.items.front().token.text;
  return domain.find_function(f) == nullptr && domain.find_predicate(f) == nullptr && f != "total-time";
}

std::string at(Position p) {
  return std::to_string(p.line) + ":" + std::to_string(p.column);
}

}  // namespace

std::string describe(const SExpr& e) {
  if (e.is_list()) {
    if (e.items.empty()) return "'()'";
    const SExpr& head = e.items.front();
    return head.is_list() ? "a list" : "'(" + head.token.text + " ...)'";
  }
  if (e.is_number()) return "number '" + e.token.text + "'";
  return "'" + e.token.text + "'";
}

bool is_plain_name(const SExpr& e) {
  if (!e.is_symbol()) return false;
  const char c = e.token.text.front();
  return c >= 'a' && c <= 'z';
}

void Reader::requirement(const SExpr& e) const {
  if (!e.is_symbol() || e.token.text.front() != ':') fail(e, "expected a requirement (:name), got " + describe(e));
  const std::string& r = e.token.text;
  if (is_supported_requirement(r)) return;
  const auto it = kUnsupportedRequirements.find(r);
  if (it != kUnsupportedRequirements.end()) fail(e, "unsupported feature " + r + std::string(it->second));
  fail(e, "unknown requirement '" + r + "'");
}

Reader::Definition Reader::definition(const pddl::SExprFile& file, std::string_view header) const {
  const std::string expected = "(define (" + std::string(header) + " NAME) ...)";
  if (file.items.empty()) fail(file.end, "unexpected end of file: expected " + expected);
  const SExpr& root = file.items.front();
  if (!root.is_list() || root.items.empty() || !root.items.front().is_symbol("define")) {
    fail(root, "expected " + expected + ", got " + describe(root));
  }
  if (file.items.size() > 1) fail(file.items[1], "unexpected " + describe(file.items[1]) + " after the definition");
  Definition def;
  def.root = &root;
  const SExpr& head = list(item(root, 1, "(" + std::string(header) + " NAME)"), "(" + std::string(header) + " NAME)");
  if (head.items.empty() || !head.items.front().is_symbol(header)) {
    fail(head, "expected (" + std::string(header) + " NAME), got " + describe(head));
  }
  def.name = name(item(head, 1, "the " + std::string(header) + " name"), "the " + std::string(header) + " name");
  check_name(head.items[1], header);
  no_more(head, 2, "after the " + std::string(header) + " name");
  for (std::size_t i = 2; i < root.items.size(); ++i) {
    const SExpr& section = root.items[i];
    if (!section.is_list() || section.items.empty() || !section.items.front().is_symbol() ||
        section.items.front().token.text.front() != ':') {
      fail(section, "expected a section such as (:" + std::string(header == "domain" ? "action" : "init") +
                        " ...), got " + describe(section));
    }
    const std::string& keyword = section.items.front().token.text;
    if (keyword == ":action") {
      def.actions.push_back(&section);
      continue;
    }
    const auto [it, fresh] = def.sections.emplace(keyword, &section);
    // Durative actions, axioms, processes and events may repeat like :action; the caller reports the first one as
    // an unsupported feature, so a second one is not a "duplicate section".
    const bool repeatable =
        keyword == ":durative-action" || keyword == ":derived" || keyword == ":process" || keyword == ":event";
    if (!fresh && !repeatable) {
      fail(section, "duplicate section " + keyword + " (first at " + at(it->second->position()) + ")");
    }
  }
  return def;
}

std::vector<Reader::Entry> Reader::entries(const SExpr& l, std::size_t start, bool variables, bool either) const {
  std::vector<Entry> out;
  std::size_t pending = 0;  // entries at the end of `out` still waiting for a type
  for (std::size_t i = start; i < l.items.size(); ++i) {
    const SExpr& e = l.items[i];
    if (!e.is_symbol("-")) {
      variables ? (void)variable(e) : (void)name(e, "a name");
      out.push_back(Entry{&e, {"object"}, nullptr});
      ++pending;
      continue;
    }
    if (pending == 0) fail(e, "expected a " + std::string(variables ? "variable" : "name") + " before '-'");
    const SExpr& t = item(l, ++i, "a type after '-'");
    std::vector<std::string> types;
    if (t.is_list()) {
      if (!either || t.items.empty() || !t.items.front().is_symbol("either")) {
        fail(t, either ? "expected a type or (either TYPE...), got " + describe(t)
                       : "expected a type name, got " + describe(t));
      }
      for (std::size_t k = 1; k < t.items.size(); ++k) types.push_back(name(t.items[k], "a type name"));
      if (types.empty()) fail(t.end, "expected at least one type in (either ...)");
    } else {
      types.push_back(name(t, "a type name after '-'"));
    }
    for (std::size_t k = out.size() - pending; k < out.size(); ++k) {
      out[k].types = types;
      out[k].type = &t;
    }
    pending = 0;
  }
  return out;
}

std::vector<TypedName> Reader::typed_names(const SExpr& l, std::size_t start, bool variables, std::string_view what,
                                           const Domain& domain) const {
  std::vector<TypedName> out;
  std::unordered_set<std::string> seen;
  for (const Entry& e : entries(l, start, variables, variables)) {
    check_name(*e.name, what);
    if (!seen.insert(e.name->token.text).second) fail(*e.name, rules::duplicate_message(what, e.name->token.text));
    for (std::size_t k = 0; k < e.types.size(); ++k) {
      if (auto issue = rules::type_issue(domain, e.types[k])) {
        const SExpr& where = e.type->is_list() ? e.type->items[k + 1] : *e.type;
        fail(where, *issue);
      }
    }
    out.push_back(TypedName{e.name->token.text, e.types});
  }
  return out;
}

void Reader::types(const SExpr& section, Domain& d) const {
  std::unordered_map<std::string, const SExpr*> declared;
  std::vector<std::pair<std::string, const SExpr*>> parents;  // implicit parents, first mention order
  for (const Entry& e : entries(section, 1, false, false)) {
    const std::string& n = e.name->token.text;
    const std::string& parent = e.types.front();
    if (n == "object") {
      if (parent != "object") fail(*e.name, "type 'object' cannot have a parent type");
      continue;
    }
    check_name(*e.name, "type");
    if (!declared.emplace(n, e.name).second) fail(*e.name, rules::duplicate_message("type", n));
    if (e.type != nullptr && parent != "object") check_name(*e.type, "type");
    d.types.push_back(TypeDecl{n, parent});
    if (parent != "object") parents.emplace_back(parent, e.type);
  }
  for (const auto& [parent, where] : parents) {
    if (!declared.contains(parent)) {
      declared.emplace(parent, where);
      d.types.push_back(TypeDecl{parent, "object"});
    }
  }
  for (const TypeDecl& t : d.types) {
    std::string current = t.name;
    for (std::size_t steps = 0; current != "object"; ++steps) {
      if (steps > d.types.size()) fail(*declared.at(t.name), "the type hierarchy has a cycle through '" + t.name + "'");
      current = d.find_type(current)->parent;
    }
  }
}

template <typename Decl>
void Reader::declarations(const SExpr& section, std::vector<Decl>& out, std::string_view what, const Domain& d) const {
  const bool functions = what == "function";
  std::unordered_set<std::string> seen;
  for (std::size_t i = 1; i < section.items.size(); ++i) {
    const SExpr& e = section.items[i];
    if (functions && e.is_symbol("-")) {
      const SExpr& t = item(section, ++i, "a type after '-'");
      if (!t.is_symbol("number")) {
        fail(t, "unsupported feature object fluents (a function of type " + describe(t) + "; only 'number')");
      }
      if (i < 2 || !section.items[i - 2].is_list()) fail(section.items[i - 1], "expected a function before '-'");
      continue;
    }
    const SExpr& decl = list(e, "(" + std::string(what) + " ?parameter ...)");
    const SExpr& head = item(decl, 0, "a " + std::string(what) + " name");
    // Some published domains (normalised IPC sokoban) declare the built-in equality, (= ?x - object ?y - object):
    // the parameters are checked, the declaration adds nothing.
    if (!functions && head.is_symbol("=")) {
      if (typed_names(decl, 1, true, "parameter", d).size() != 2)
        fail(head, "the built-in equality '=' takes 2 arguments");
      continue;
    }
    const std::string n = name(head, "a " + std::string(what) + " name");
    check_name(head, what);
    if (!seen.insert(n).second) fail(head, rules::duplicate_message(what, n));
    out.push_back(Decl{n, typed_names(decl, 1, true, "parameter", d)});
  }
}

Action Reader::action(const SExpr& e, const Domain& d) const {
  Action a;
  const SExpr& head = item(e, 1, "the action name");
  a.name = name(head, "the action name");
  check_name(head, "action");
  const SExpr* parameters = nullptr;
  const SExpr* precondition = nullptr;
  const SExpr* effect_list = nullptr;
  for (std::size_t i = 2; i < e.items.size(); i += 2) {
    const SExpr& k = e.items[i];
    const SExpr** slot = nullptr;
    if (k.is_symbol(":parameters")) {
      slot = &parameters;
    } else if (k.is_symbol(":precondition")) {
      slot = &precondition;
    } else if (k.is_symbol(":effect")) {
      slot = &effect_list;
    } else if (k.is_symbol(":duration") || k.is_symbol(":condition")) {
      fail(k, "unsupported feature :durative-actions (" + k.token.text + ")");
    } else {
      fail(k, "expected :parameters, :precondition or :effect, got " + describe(k));
    }
    if (*slot != nullptr) fail(k, "duplicate " + k.token.text + " in action '" + a.name + "'");
    *slot = &item(e, i + 1, "a value after " + k.token.text);
  }
  if (parameters != nullptr)
    a.parameters = typed_names(list(*parameters, "a parameter list (?p - type ...)"), 0, true, "parameter", d);
  Scope scope(d);
  scope.push(a.parameters);
  if (precondition != nullptr) a.precondition = condition(*precondition, scope);
  if (effect_list != nullptr) effect(*effect_list, scope, a.effects);
  return a;
}

Domain Reader::domain(std::string_view text) {
  const pddl::SExprFile file = pddl::parse_sexprs(text, file_);
  const Definition def = definition(file, "domain");
  Domain d;
  d.name = def.name;
  const auto section = [&](const std::string& keyword) -> const SExpr* {
    const auto it = def.sections.find(keyword);
    return it == def.sections.end() ? nullptr : it->second;
  };
  for (const auto& [keyword, s] : def.sections) {
    static const std::map<std::string_view, std::string_view> kUnsupportedSections = {
        {":durative-action", ":durative-actions"},
        {":derived", ":derived-predicates"},
        {":constraints", ":constraints"},
        {":process", ":time (PDDL+ processes)"},
        {":event", ":time (PDDL+ events)"}};
    if (const auto it = kUnsupportedSections.find(keyword); it != kUnsupportedSections.end()) {
      fail(s->items.front(), "unsupported feature " + std::string(it->second));
    }
    if (keyword != ":requirements" && keyword != ":types" && keyword != ":constants" && keyword != ":predicates" &&
        keyword != ":functions") {
      fail(s->items.front(), "unexpected section " + keyword +
                                 " in a domain (expected :requirements, :types, :constants, :predicates, :functions "
                                 "or :action)");
    }
  }
  // Sections are read in the canonical order, whatever their order in the file.
  if (const SExpr* s = section(":requirements")) {
    for (std::size_t i = 1; i < s->items.size(); ++i) {
      requirement(s->items[i]);
      d.requirements.push_back(s->items[i].token.text);
    }
  }
  if (const SExpr* s = section(":types")) types(*s, d);
  if (const SExpr* s = section(":constants")) {
    d.constants = typed_names(*s, 1, false, "constant", d);
  }
  if (const SExpr* s = section(":predicates")) declarations(*s, d.predicates, "predicate", d);
  if (const SExpr* s = section(":functions")) declarations(*s, d.functions, "function", d);
  std::unordered_map<std::string, Position> actions;
  for (const SExpr* a : def.actions) {
    Action parsed = action(*a, d);
    const auto [it, fresh] = actions.emplace(parsed.name, a->items[1].position());
    if (!fresh)
      fail(a->items[1], rules::duplicate_message("action", parsed.name) + " (first at " + at(it->second) + ")");
    d.actions.push_back(std::move(parsed));
  }
  return d;
}

Problem Reader::problem(std::string_view text, const Domain& domain) {
  const pddl::SExprFile file = pddl::parse_sexprs(text, file_);
  const Definition def = definition(file, "problem");
  Problem p;
  p.name = def.name;
  if (!def.actions.empty()) fail(def.actions.front()->items.front(), "unexpected section :action in a problem");
  for (const auto& [keyword, s] : def.sections) {
    if (keyword == ":constraints") fail(s->items.front(), "unsupported feature :constraints");
    if (keyword == ":length") fail(s->items.front(), "unsupported feature :length");
    if (keyword != ":domain" && keyword != ":requirements" && keyword != ":objects" && keyword != ":init" &&
        keyword != ":goal" && keyword != ":metric") {
      fail(s->items.front(), "unexpected section " + keyword +
                                 " in a problem (expected :domain, :requirements, :objects, :init, :goal or :metric)");
    }
  }
  const auto section = [&](const std::string& keyword, bool required) -> const SExpr* {
    const auto it = def.sections.find(keyword);
    if (it != def.sections.end()) return it->second;
    if (required) fail(def.root->end, "expected (" + keyword + " ...) in the problem before ')'");
    return nullptr;
  };
  const SExpr& dom = *section(":domain", true);
  const SExpr& dom_name = item(dom, 1, "the domain name");
  p.domain_name = name(dom_name, "the domain name");
  no_more(dom, 2, "after the domain name");
  if (p.domain_name != domain.name) {
    fail(dom_name, "problem is for domain '" + p.domain_name + "' but the domain read is '" + domain.name + "'");
  }
  if (const SExpr* s = section(":requirements", false)) {
    for (std::size_t i = 1; i < s->items.size(); ++i) requirement(s->items[i]);
  }
  if (const SExpr* s = section(":objects", false)) {
    std::unordered_set<std::string_view> constants;
    for (const TypedName& c : domain.constants) constants.insert(c.name);
    p.objects = typed_names(*s, 1, false, "object", domain);
    std::size_t k = 0;
    for (const Entry& e : entries(*s, 1, false, false)) {
      if (constants.contains(p.objects[k++].name)) {
        fail(*e.name, rules::duplicate_message("object", e.name->token.text) + " (also a constant of the domain)");
      }
    }
  }
  Scope scope(domain, &p.objects);
  std::unordered_map<std::string, Position> assigned;
  if (const SExpr* s = section(":init", false)) {
    for (std::size_t i = 1; i < s->items.size(); ++i) {
      const SExpr& e = list(s->items[i], "an initial atom or (= (fluent ...) NUMBER)");
      if (e.items.size() == 3 && e.items[0].is_symbol("at") && e.items[1].is_number()) {
        fail(e.items[0], "unsupported feature :timed-initial-literals");
      }
      if (!e.items.empty() && e.items[0].is_symbol("=")) {
        const SExpr& target = item(e, 1, "a fluent after '='");
        if (skippable_value(target, domain)) {
          std::string text;
          for (const SExpr& x : target.items)
            text += (text.empty() ? "" : " ") + (x.is_list() ? "(...)" : x.token.text);
          note(target, "the initial value of (" + text + ") is ignored: the domain declares no function '" +
                           target.items.front().token.text + "' (no action, goal or metric can read it)");
          continue;
        }
        FluentTerm f = fluent(target, scope);
        const SExpr& v = item(e, 2, "the initial value of " + key_of(f));
        if (!v.is_number()) fail(v, "expected a number as the initial value of " + key_of(f) + ", got " + describe(v));
        no_more(e, 3, "after the initial value");
        const auto [it, fresh] = assigned.emplace(key_of(f), e.position());
        if (!fresh) {
          fail(e, "fluent " + key_of(f) + " is given an initial value twice (first at " + at(it->second) + ")");
        }
        p.initial_values.push_back(FluentValue{std::move(f), Number::parse(v.token.text)});
      } else if (!e.items.empty() && e.items[0].is_symbol("not")) {
        (void)atom(item(e, 1, "an atom after 'not'"), scope);  // closed world: a negative literal adds nothing
        no_more(e, 2, "('not' takes one atom)");
      } else {
        p.initial_atoms.push_back(atom(e, scope));
      }
    }
  }
  {
    const SExpr& g = *section(":goal", true);
    p.goal = condition(item(g, 1, "the goal condition"), scope);
    no_more(g, 2, "after the goal condition (combine goals with 'and')");
  }
  if (const SExpr* s = section(":metric", false)) {
    const SExpr& direction = item(*s, 1, "'minimize' or 'maximize'");
    if (!direction.is_symbol("minimize") && !direction.is_symbol("maximize")) {
      fail(direction, "expected 'minimize' or 'maximize', got " + describe(direction));
    }
    const SExpr& value = item(*s, 2, "the metric expression");
    p.metric = Metric{direction.is_symbol("minimize"), expression(value, scope, true)};
    no_more(*s, 3, "after the metric expression");
  }
  return p;
}

}  // namespace pddl_reading

namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError("cannot read file '" + path + "'");
  return text.str();
}

}  // namespace

Domain read_domain(std::string_view text, std::string file_name) {
  return pddl_reading::Reader(std::move(file_name)).domain(text);
}

Problem read_problem(std::string_view text, const Domain& domain, std::string file_name,
                     std::vector<std::string>* notes) {
  return pddl_reading::Reader(std::move(file_name), notes).problem(text, domain);
}

Domain read_domain_file(const std::string& path) {
  return read_domain(read_file(path), path);
}

Problem read_problem_file(const std::string& path, const Domain& domain, std::vector<std::string>* notes) {
  return read_problem(read_file(path), domain, path, notes);
}

}  // namespace auvplan::model
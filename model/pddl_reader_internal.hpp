#pragma once
// Internal to the PDDL reader (model/pddl_reader.cpp reads definitions and sections, model/pddl_formula_reader.cpp
// conditions, effects and expressions). Not part of the model's interface.
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "model/check.hpp"
#include "model/domain.hpp"
#include "model/error.hpp"
#include "model/pddl_lexer.hpp"
#include "model/problem.hpp"

namespace auvplan::model::pddl_reading {

using pddl::Position;
using pddl::SExpr;
using rules::Scope;

// "'foo'", "number '3'", "'(and ...)'": how a piece of text is named in messages.
std::string describe(const SExpr& e);
// A symbol that is a name (starts with a letter): not a ?variable, :keyword or operator.
bool is_plain_name(const SExpr& e);

class Reader {
 public:
  explicit Reader(std::string file, std::vector<std::string>* notes = nullptr)
      : file_(std::move(file)), notes_(notes) {}

  Domain domain(std::string_view text);
  Problem problem(std::string_view text, const Domain& domain);

 private:
  // --- errors and small expectations -------------------------------------------------------------------------
  [[noreturn]] void fail(Position p, const std::string& message) const {
    throw ParseError(file_, p.line, p.column, message);
  }
  [[noreturn]] void fail(const SExpr& e, const std::string& message) const { fail(e.position(), message); }
  // What was accepted but ignored, for the caller to show (read_problem's `notes`).
  void note(const SExpr& e, const std::string& message) const {
    if (notes_ != nullptr) {
      notes_->push_back(file_ + ":" + std::to_string(e.position().line) + ":" + std::to_string(e.position().column) +
                        ": " + message);
    }
  }

  // string_view parameters: the messages are built only on failure, which keeps the frames of the recursive
  // formula readers small (they are the stack-depth bottleneck under ASan).
  const SExpr& item(const SExpr& list, std::size_t i, std::string_view what) const {
    if (i >= list.items.size()) fail(list.end, "expected " + std::string(what) + " before ')'");
    return list.items[i];
  }
  void no_more(const SExpr& list, std::size_t count, std::string_view context) const {
    if (list.items.size() > count) {
      fail(list.items[count], "unexpected " + describe(list.items[count]) + " " + std::string(context));
    }
  }
  const SExpr& list(const SExpr& e, std::string_view what) const {
    if (!e.is_list()) fail(e, "expected " + std::string(what) + ", got " + describe(e));
    return e;
  }
  std::string name(const SExpr& e, std::string_view what) const {
    if (!is_plain_name(e)) fail(e, "expected " + std::string(what) + ", got " + describe(e));
    return e.token.text;
  }
  std::string variable(const SExpr& e) const {
    if (!e.is_symbol() || e.token.text.front() != '?') fail(e, "expected a variable (?name), got " + describe(e));
    return e.token.text;
  }
  void check_name(const SExpr& e, std::string_view what) const {
    if (auto issue = rules::name_issue(e.token.text, what)) fail(e, *issue);
  }
  void requirement(const SExpr& e) const;

  // The sections of a (define ...): "(define (HEADER NAME) (:section ...) ...)".
  struct Definition {
    std::string name;
    const SExpr* root = nullptr;
    std::map<std::string, const SExpr*> sections;
    std::vector<const SExpr*> actions;
  };
  Definition definition(const pddl::SExprFile& file, std::string_view header) const;

  // --- typed lists -----------------------------------------------------------------------------------------
  struct Entry {
    const SExpr* name;
    std::vector<std::string> types{"object"};
    const SExpr* type = nullptr;  // where the type was written
  };
  std::vector<Entry> entries(const SExpr& list, std::size_t start, bool variables, bool either) const;
  std::vector<TypedName> typed_names(const SExpr& list, std::size_t start, bool variables, std::string_view what,
                                     const Domain& domain) const;

  // --- domain sections -------------------------------------------------------------------------------------
  void types(const SExpr& section, Domain& d) const;
  template <typename Decl>
  void declarations(const SExpr& section, std::vector<Decl>& out, std::string_view what, const Domain& d) const;
  Action action(const SExpr& e, const Domain& d) const;

  // --- formulas --------------------------------------------------------------------------------------------
  Term term(const SExpr& e) const;
  std::vector<Term> terms(const SExpr& list) const;
  Atom atom(const SExpr& e, const Scope& scope) const;
  // `in_metric`: inside a problem's metric, where `(total-time)` (the plan length) is allowed.
  FluentTerm fluent(const SExpr& e, const Scope& scope, bool in_metric = false) const;
  Expression expression(const SExpr& e, const Scope& scope, bool in_metric = false) const;
  Condition condition(const SExpr& e, Scope& scope) const;
  // The branches of condition(), kept out of line so that each level of nesting costs only one branch's frame.
  Condition junction(const SExpr& l, Scope& scope) const;
  Condition connective(const SExpr& l, Scope& scope) const;
  Condition quantifier(const SExpr& l, Scope& scope) const;
  Condition comparison(const SExpr& l, Scope& scope) const;
  void effect(const SExpr& e, Scope& scope, std::vector<Effect>& out) const;
  std::vector<TypedName> quantified(const SExpr& e, Scope& scope) const;
  void unsupported_timing(const SExpr& e) const;

  std::string file_;
  std::vector<std::string>* notes_ = nullptr;  // read_problem's, when given
};

}  // namespace auvplan::model::pddl_reading

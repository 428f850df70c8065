// Readable forms of results for people and papers (internal to the emitters): the spec's `let`
// names put back where their values occur. The expressions are equal, only written shorter.
#pragma once

#include <ginac/ginac.h>

#include <utility>
#include <map>
#include <string>
#include <vector>

#include "idapbc/spec/spec.hpp"

namespace idapbc::emit {

// The spec's lets as display symbols (named as in the spec) with their values, longest first.
struct Lets {
  std::vector<std::pair<GiNaC::symbol, GiNaC::ex>> values;
  explicit Lets(const spec::Spec& s);
  bool empty() const { return values.empty(); }
};

// e with every subexpression equal to a let's value (after expansion) written as its name, and
// for a let that is a square root, every subexpression equal to its square as name^2.
GiNaC::ex with_lets(const GiNaC::ex& e, const Lets& lets);

// The shortest printed of a few equal forms of e (as it is, its common factors collected, and
// when it is small its normal form and that factored), with every radical's argument in one
// canonical form (factored, so that sqrt(2*(a + b)*c) and sqrt(2*a*c + 2*b*c) print alike).
GiNaC::ex shortest(const GiNaC::ex& e);

// shortest for several expressions that share subexpressions (H_d and the inputs share their
// denominators): the sums rewritten with sin^2 + cos^2 = 1 are remembered from one to the next.
class Shortener {
 public:
  GiNaC::ex operator()(const GiNaC::ex& e);
  // The shortest form as printed (expr::print), which choosing it printed already.
  std::string text(const GiNaC::ex& e);

 private:
  std::pair<GiNaC::ex, std::string> chosen(const GiNaC::ex& e);
  std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less> trig_;
};

// Common subexpressions named: sums (and powers of sums) that occur at least twice in `exprs`
// and print long, replaced by w1, w2, ... (names the spec does not use), the largest saving
// first. `exprs` are rewritten in place; the definitions come back in the order introduced
// (an earlier one may use a later name).
struct Abbreviation {
  GiNaC::symbol name;
  GiNaC::ex value;
};
std::vector<Abbreviation> abbreviate(std::vector<GiNaC::ex>& exprs, const spec::Spec& s, std::size_t max_count = 12,
                                     std::size_t min_length = 24);

}  // namespace idapbc::emit

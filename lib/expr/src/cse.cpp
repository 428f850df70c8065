// Common subexpressions (see cse.hpp).
#include "idapbc/expr/cse.hpp"

#include <fmt/format.h>

#include <map>

namespace idapbc::expr {

namespace {

using GiNaC::ex;

bool leaf(const ex& e) {
  return GiNaC::is_a<GiNaC::symbol>(e) || GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::constant>(e);
}

class Sharer {
 public:
  explicit Sharer(const std::set<std::string>& taken) : taken_(taken) {}

  void count(const ex& e) {
    if (leaf(e)) return;
    if (++uses_[e] > 1) return;  // children counted once per distinct node
    for (std::size_t i = 0; i < e.nops(); ++i) count(e.op(i));
  }

  ex rebuild(const ex& e) {
    if (leaf(e)) return e;
    if (auto it = done_.find(e); it != done_.end()) return it->second;
    struct Map : GiNaC::map_function {
      Sharer* s;
      explicit Map(Sharer* s) : s(s) {}
      ex operator()(const ex& x) override { return s->rebuild(x); }
    } map(this);
    ex r = e.map(map);
    if (uses_[e] > 1 && !trivial(e)) {
      GiNaC::symbol t(fresh());
      program.temporaries.emplace_back(t, r);
      r = t;
    }
    done_[e] = r;
    return r;
  }

  Program program;

 private:
  // -x and 2*x are cheaper written out than named.
  static bool trivial(const ex& e) {
    return GiNaC::is_a<GiNaC::mul>(e) && e.nops() == 2 &&
           ((GiNaC::is_a<GiNaC::numeric>(e.op(1)) && leaf(e.op(0))) ||
            (GiNaC::is_a<GiNaC::numeric>(e.op(0)) && leaf(e.op(1))));
  }

  std::string fresh() {
    for (;;) {
      std::string n = fmt::format("t{}", ++next_);
      if (!taken_.count(n)) return n;
    }
  }

  std::set<std::string> taken_;
  std::map<ex, int, GiNaC::ex_is_less> uses_;
  std::map<ex, ex, GiNaC::ex_is_less> done_;
  int next_ = 0;
};

}  // namespace

Program common_subexpressions(const std::vector<GiNaC::ex>& outputs, const std::set<std::string>& taken) {
  Sharer s(taken);
  for (const ex& e : outputs) s.count(e);
  for (const ex& e : outputs) s.program.outputs.push_back(s.rebuild(e));
  return std::move(s.program);
}

}  // namespace idapbc::expr

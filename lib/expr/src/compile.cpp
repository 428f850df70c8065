// The stack machine of compile.hpp.
#include "idapbc/expr/compile.hpp"
#include "idapbc/expr/builtins.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "idapbc/expr/cse.hpp"

namespace idapbc::expr {

Compiled::Compiled(const std::vector<GiNaC::ex>& outputs, const std::vector<GiNaC::symbol>& inputs) {
  std::set<std::string> taken;
  for (const auto& s : inputs) taken.insert(s.get_name());
  Program prog = common_subexpressions(outputs, taken);
  GiNaC::exmap slots;
  for (const auto& s : inputs) slots[s] = static_cast<int>(slots.size());
  int depth = 0, max_depth = 0;
  for (const auto& [t, e] : prog.temporaries) {
    emit(e, slots, depth, max_depth);
    int slot = static_cast<int>(slots.size());
    code_.push_back({Op::store, slot});
    --depth;
    slots[t] = slot;
  }
  for (std::size_t k = 0; k < prog.outputs.size(); ++k) {
    emit(prog.outputs[k], slots, depth, max_depth);
    code_.push_back({Op::output, static_cast<int>(k)});
    --depth;
  }
  slots_ = slots.size();
  inputs_ = inputs.size();
  outputs_ = prog.outputs.size();
  memory_.resize(slots_);
  stack_.resize(static_cast<std::size_t>(max_depth) + 1);
}

void Compiled::emit(const GiNaC::ex& e, const GiNaC::exmap& slots, int& depth, int& max_depth) {
  auto push = [&](Instr i) {
    code_.push_back(i);
    max_depth = std::max(max_depth, ++depth);
  };
  auto reduce = [&](Op op, int operands) {
    code_.push_back({op, operands});
    depth -= operands - 1;
  };
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    const auto& n = GiNaC::ex_to<GiNaC::numeric>(e);
    if (!n.is_real()) throw std::invalid_argument("complex number in a compiled expression");
    push({Op::constant, 0, n.to_double()});
  } else if (GiNaC::is_a<GiNaC::symbol>(e)) {
    auto it = slots.find(e);
    if (it == slots.end())
      throw std::invalid_argument("no value for '" + GiNaC::ex_to<GiNaC::symbol>(e).get_name() + "'");
    push({Op::slot, GiNaC::ex_to<GiNaC::numeric>(it->second).to_int()});
  } else if (GiNaC::is_a<GiNaC::constant>(e)) {
    push({Op::constant, 0, GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)).to_double()});
  } else if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    for (std::size_t i = 0; i < e.nops(); ++i) emit(e.op(i), slots, depth, max_depth);
    reduce(GiNaC::is_a<GiNaC::add>(e) ? Op::add : Op::mul, static_cast<int>(e.nops()));
  } else if (GiNaC::is_a<GiNaC::power>(e)) {
    const GiNaC::ex& x = e.op(1);
    emit(e.op(0), slots, depth, max_depth);
    if (GiNaC::is_a<GiNaC::numeric>(x) && GiNaC::ex_to<GiNaC::numeric>(x).is_integer() &&
        GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(x)) <= 64) {
      code_.push_back({Op::powi, GiNaC::ex_to<GiNaC::numeric>(x).to_int()});
    } else if (x == GiNaC::numeric(1, 2)) {
      code_.push_back({Op::sqrt});
    } else {
      emit(x, slots, depth, max_depth);
      reduce(Op::pow, 2);
    }
  } else if (GiNaC::is_a<GiNaC::function>(e) && e.nops() == 1) {
#define IDAPBC_BUILTIN_OP(n) {#n, Op::n},
    static const std::map<std::string, Op> ops = {IDAPBC_BUILTIN_FUNCTIONS(IDAPBC_BUILTIN_OP)};
#undef IDAPBC_BUILTIN_OP
    auto it = ops.find(GiNaC::ex_to<GiNaC::function>(e).get_name());
    if (it == ops.end())
      throw std::invalid_argument("cannot evaluate the function '" + GiNaC::ex_to<GiNaC::function>(e).get_name() + "'");
    emit(e.op(0), slots, depth, max_depth);
    code_.push_back({it->second});
  } else {
    throw std::invalid_argument("cannot compile an expression of this kind");
  }
}

void Compiled::operator()(const double* in, double* out) const {
  double* m = memory_.data();
  std::copy(in, in + inputs_, m);
  double* s = stack_.data();
  int top = -1;  // s[top] is the top of the stack
  for (const Instr& c : code_) {
    switch (c.op) {
      case Op::constant: s[++top] = c.value; break;
      case Op::slot: s[++top] = m[c.arg]; break;
      case Op::store: m[c.arg] = s[top--]; break;
      case Op::output: out[c.arg] = s[top--]; break;
      case Op::add: {
        double v = s[top];
        for (int k = 1; k < c.arg; ++k) v += s[top - k];
        top -= c.arg - 1;
        s[top] = v;
        break;
      }
      case Op::mul: {
        double v = s[top];
        for (int k = 1; k < c.arg; ++k) v *= s[top - k];
        top -= c.arg - 1;
        s[top] = v;
        break;
      }
      case Op::powi: {
        double b = s[top], v = 1;
        for (int k = 0; k < std::abs(c.arg); ++k) v *= b;
        s[top] = c.arg < 0 ? 1 / v : v;
        break;
      }
      case Op::pow: s[top - 1] = std::pow(s[top - 1], s[top]); --top; break;
      case Op::sqrt: s[top] = std::sqrt(s[top]); break;
      case Op::sin: s[top] = std::sin(s[top]); break;
      case Op::cos: s[top] = std::cos(s[top]); break;
      case Op::tan: s[top] = std::tan(s[top]); break;
      case Op::exp: s[top] = std::exp(s[top]); break;
      case Op::log: s[top] = std::log(s[top]); break;
      case Op::asin: s[top] = std::asin(s[top]); break;
      case Op::acos: s[top] = std::acos(s[top]); break;
      case Op::atan: s[top] = std::atan(s[top]); break;
      case Op::sinh: s[top] = std::sinh(s[top]); break;
      case Op::cosh: s[top] = std::cosh(s[top]); break;
      case Op::tanh: s[top] = std::tanh(s[top]); break;
      case Op::abs: s[top] = std::abs(s[top]); break;
    }
  }
}

}  // namespace idapbc::expr

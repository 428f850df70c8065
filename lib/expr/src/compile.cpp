// The compiled expressions of compile.hpp.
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
  inputs_ = inputs.size();
  values_.resize(inputs_);
  for (const auto& [t, e] : prog.temporaries) slots[t] = emit(e, slots);
  for (const auto& e : prog.outputs) outputs_.push_back(emit(e, slots));
}

int Compiled::constant(double v) {
  values_.push_back(v);
  return static_cast<int>(values_.size()) - 1;
}

int Compiled::emit(const GiNaC::ex& e, const GiNaC::exmap& slots) {
  // One new value for the result of an operation on the given operand slots.
  auto node = [&](Op op, const std::vector<int>& operands, int count) {
    const int out = static_cast<int>(values_.size());
    values_.push_back(0);
    code_.push_back({op, out, static_cast<int>(args_.size()), count});
    args_.insert(args_.end(), operands.begin(), operands.end());
    return out;
  };
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    const auto& n = GiNaC::ex_to<GiNaC::numeric>(e);
    if (!n.is_real()) throw std::invalid_argument("complex number in a compiled expression");
    return constant(n.to_double());
  }
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    auto it = slots.find(e);
    if (it == slots.end())
      throw std::invalid_argument("no value for '" + GiNaC::ex_to<GiNaC::symbol>(e).get_name() + "'");
    return GiNaC::ex_to<GiNaC::numeric>(it->second).to_int();
  }
  if (GiNaC::is_a<GiNaC::constant>(e)) return constant(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)).to_double());
  if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    std::vector<int> operands;
    for (std::size_t i = 0; i < e.nops(); ++i) operands.push_back(emit(e.op(i), slots));
    // Summed (multiplied) from the last operand to the first, as the stack machine before did:
    // the same rounding, so the same values.
    std::reverse(operands.begin(), operands.end());
    return node(GiNaC::is_a<GiNaC::add>(e) ? Op::add : Op::mul, operands, static_cast<int>(operands.size()));
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    const GiNaC::ex& x = e.op(1);
    const int base = emit(e.op(0), slots);
    if (GiNaC::is_a<GiNaC::numeric>(x) && GiNaC::ex_to<GiNaC::numeric>(x).is_integer() &&
        GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(x)) <= 64)
      return node(Op::powi, {base}, GiNaC::ex_to<GiNaC::numeric>(x).to_int());
    if (x == GiNaC::numeric(1, 2)) return node(Op::sqrt, {base}, 1);
    const int exponent = emit(x, slots);
    return node(Op::pow, {base, exponent}, 2);
  }
  if (GiNaC::is_a<GiNaC::function>(e) && e.nops() == 1) {
#define IDAPBC_BUILTIN_OP(n) {#n, Op::n},
    static const std::map<std::string, Op> ops = {IDAPBC_BUILTIN_FUNCTIONS(IDAPBC_BUILTIN_OP)};
#undef IDAPBC_BUILTIN_OP
    auto it = ops.find(GiNaC::ex_to<GiNaC::function>(e).get_name());
    if (it == ops.end())
      throw std::invalid_argument("cannot evaluate the function '" + GiNaC::ex_to<GiNaC::function>(e).get_name() + "'");
    const int arg = emit(e.op(0), slots);
    return node(it->second, {arg}, 1);
  }
  throw std::invalid_argument("cannot compile an expression of this kind");
}

void Compiled::operator()(const double* in, double* out) const {
  double* v = values_.data();
  std::copy(in, in + inputs_, v);
  const int* args = args_.data();
  for (const Node& c : code_) {
    const int* a = args + c.first;
    double r = 0;
    switch (c.op) {
      case Op::add:
        r = v[a[0]];
        for (int k = 1; k < c.count; ++k) r += v[a[k]];
        break;
      case Op::mul:
        r = v[a[0]];
        for (int k = 1; k < c.count; ++k) r *= v[a[k]];
        break;
      case Op::powi: {
        const double b = v[a[0]];
        double p = 1;
        for (int k = 0; k < std::abs(c.count); ++k) p *= b;
        r = c.count < 0 ? 1 / p : p;
        break;
      }
      case Op::pow: r = std::pow(v[a[0]], v[a[1]]); break;
      case Op::sqrt: r = std::sqrt(v[a[0]]); break;
      case Op::sin: r = std::sin(v[a[0]]); break;
      case Op::cos: r = std::cos(v[a[0]]); break;
      case Op::tan: r = std::tan(v[a[0]]); break;
      case Op::exp: r = std::exp(v[a[0]]); break;
      case Op::log: r = std::log(v[a[0]]); break;
      case Op::asin: r = std::asin(v[a[0]]); break;
      case Op::acos: r = std::acos(v[a[0]]); break;
      case Op::atan: r = std::atan(v[a[0]]); break;
      case Op::sinh: r = std::sinh(v[a[0]]); break;
      case Op::cosh: r = std::cosh(v[a[0]]); break;
      case Op::tanh: r = std::tanh(v[a[0]]); break;
      case Op::abs: r = std::abs(v[a[0]]); break;
    }
    v[c.out] = r;
  }
  for (std::size_t k = 0; k < outputs_.size(); ++k) out[k] = v[outputs_[k]];
}

}  // namespace idapbc::expr

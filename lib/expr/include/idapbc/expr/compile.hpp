// Expressions compiled for fast repeated evaluation in double precision
// (the closed loop in a simulation): common subexpressions shared, each
// operation reading its operands from a table of values (inputs, constants
// and results), in the order of the expression tree.
#pragma once

#include <ginac/ginac.h>

#include <cstdint>
#include <vector>

namespace idapbc::expr {

class Compiled {
 public:
  // Every symbol of `outputs` must be one of `inputs`; functions are the
  // built-ins (sin ... tanh, abs). Throws std::invalid_argument otherwise.
  Compiled(const std::vector<GiNaC::ex>& outputs, const std::vector<GiNaC::symbol>& inputs);

  // out[k] = outputs[k](in). Not thread-safe (uses internal buffers).
  void operator()(const double* in, double* out) const;
  std::size_t size() const { return outputs_.size(); }

 private:
  enum class Op : std::uint8_t {
    add, mul, powi, pow, sqrt,
    sin, cos, tan, exp, log, asin, acos, atan, sinh, cosh, tanh, abs
  };
  // values_[out] = op(values_[args_[first]], ...): add and mul take `count` operands, in the
  // order they are listed; powi takes one and the integer exponent `count`.
  struct Node {
    Op op;
    int out;
    int first;
    int count;
  };
  int emit(const GiNaC::ex& e, const GiNaC::exmap& slots);
  int constant(double v);

  std::vector<Node> code_;
  std::vector<int> args_, outputs_;
  std::size_t inputs_ = 0;
  mutable std::vector<double> values_;
};

}  // namespace idapbc::expr

// Expressions compiled for fast repeated evaluation in double precision
// (the closed loop in a simulation): common subexpressions shared, each
// expression a short program for a stack machine.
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
  std::size_t size() const { return outputs_; }

 private:
  enum class Op : std::uint8_t {
    constant, slot, store, output, add, mul, powi, pow, sqrt,
    sin, cos, tan, exp, log, asin, acos, atan, sinh, cosh, tanh, abs
  };
  struct Instr {
    Op op;
    int arg = 0;       // slot, count of operands, integer exponent
    double value = 0;  // constant
  };
  void emit(const GiNaC::ex& e, const GiNaC::exmap& slots, int& depth, int& max_depth);

  std::vector<Instr> code_;
  std::size_t slots_ = 0, outputs_ = 0, inputs_ = 0;
  mutable std::vector<double> memory_, stack_;
};

}  // namespace idapbc::expr

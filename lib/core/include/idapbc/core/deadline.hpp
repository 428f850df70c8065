// A cooperative time limit: long loops call check(), which throws Timeout
// once the deadline has passed; the solver catches it and reports what it has.
#pragma once

#include <chrono>
#include <stdexcept>

namespace idapbc {

struct Timeout : std::runtime_error {
  Timeout() : std::runtime_error("time limit reached") {}
};

class Deadline {
 public:
  using clock = std::chrono::steady_clock;
  Deadline() : end_(clock::time_point::max()) {}
  explicit Deadline(double seconds)
      : end_(seconds <= 0 ? clock::time_point::max()
                          : clock::now() + std::chrono::microseconds(static_cast<long long>(seconds * 1e6))) {}
  bool expired() const { return clock::now() >= end_; }
  void check() const {
    if (expired()) throw Timeout();
  }

 private:
  clock::time_point end_;
};

}  // namespace idapbc

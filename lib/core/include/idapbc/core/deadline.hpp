// A cooperative time limit: long loops call check(), which throws Timeout
// once the deadline has passed; the stage that catches it keeps what it has
// and says which stage reached the limit.
//
// Timeout is deliberately not a std::exception: a method that catches what the
// computer algebra throws (std::runtime_error, std::logic_error, ...) must never
// turn a time limit into "this method found nothing".
#pragma once

#include <chrono>

namespace idapbc {

struct Timeout {
  const char* what() const noexcept { return "time limit reached"; }
};

class Deadline {
 public:
  using clock = std::chrono::steady_clock;
  Deadline() : end_(clock::time_point::max()) {}
  explicit Deadline(double seconds)
      : end_(seconds <= 0 ? clock::time_point::max()
                          : clock::now() + std::chrono::microseconds(static_cast<long long>(seconds * 1e6))) {}
  // A deadline that has already passed (tests: a stage that meets its limit at once).
  static Deadline passed() {
    Deadline d;
    d.end_ = clock::time_point::min();
    return d;
  }
  bool expired() const { return clock::now() >= end_; }
  void check() const {
    if (expired()) throw Timeout();
  }

 private:
  clock::time_point end_;
};

}  // namespace idapbc

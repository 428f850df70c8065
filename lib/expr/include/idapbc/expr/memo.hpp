// A memo for pure functions of expressions: the same arguments (compared structurally) give
// the stored value. Bounded (cleared when full); GiNaC is used from one thread, and so is this.
#pragma once

#include <ginac/ginac.h>

#include <cstddef>
#include <map>
#include <vector>

namespace idapbc::expr {

template <class Value>
class Memo {
 public:
  explicit Memo(std::size_t capacity = 4096) : capacity_(capacity) {}

  // The stored value for `key`, else nullptr.
  const Value* find(const std::vector<GiNaC::ex>& key) const {
    auto it = values_.find(key);
    return it == values_.end() ? nullptr : &it->second;
  }
  const Value& store(std::vector<GiNaC::ex> key, Value v) {
    if (values_.size() >= capacity_) values_.clear();
    return values_.insert_or_assign(std::move(key), std::move(v)).first->second;
  }

 private:
  struct Less {
    bool operator()(const std::vector<GiNaC::ex>& a, const std::vector<GiNaC::ex>& b) const {
      if (a.size() != b.size()) return a.size() < b.size();
      for (std::size_t i = 0; i < a.size(); ++i)
        if (const int c = a[i].compare(b[i]); c != 0) return c < 0;
      return false;
    }
  };
  std::size_t capacity_;
  std::map<std::vector<GiNaC::ex>, Value, Less> values_;
};

}  // namespace idapbc::expr

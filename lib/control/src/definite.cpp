// Exact (or margin-checked 60-digit) positive definiteness; see definite.hpp.
#include "definite.hpp"

#include <optional>

namespace idapbc::control::detail {

namespace {

using GiNaC::ex;
using GiNaC::numeric;

std::optional<numeric> real_number(const ex& e) {
  if (!GiNaC::is_a<numeric>(e)) return std::nullopt;
  const numeric& n = GiNaC::ex_to<numeric>(e);
  if (!n.is_real()) return std::nullopt;
  return n;
}

}  // namespace

Definiteness positive_definite(const std::vector<std::vector<ex>>& m, const GiNaC::exmap& values) {
  const std::size_t n = m.size();
  std::vector<std::vector<ex>> c(n, std::vector<ex>(n));
  bool rational = true;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      c[i][j] = m[i][j].subs(values, GiNaC::subs_options::no_pattern);
      auto v = real_number(c[i][j]);
      if (!v || !v->is_rational()) rational = false;
    }
  Definiteness d;
  if (n == 0) return d;
  // Entries as numbers: exact rationals, or 60-digit floats.
  std::vector<std::vector<numeric>> a(n, std::vector<numeric>(n));
  Precision digits(60);
  numeric scale = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      auto v = real_number(rational ? c[i][j] : c[i][j].evalf());
      if (!v) return d;  // no numeric value: undecided
      a[i][j] = *v;
      if (GiNaC::abs(*v) > scale) scale = GiNaC::abs(*v);
    }
  const numeric margin = rational ? numeric(0) : numeric(1, 10).power(40) * scale;
  d.exact = rational;
  for (std::size_t k = 0; k < n; ++k) {
    const numeric p = a[k][k];
    if (p <= -margin || (rational && p <= 0)) {
      d.verdict = Definite::not_positive;
      return d;
    }
    if (p <= margin) return d;  // zero up to rounding: undecided
    for (std::size_t i = k + 1; i < n; ++i) {
      const numeric f = a[i][k] / p;
      for (std::size_t j = k + 1; j < n; ++j) a[i][j] -= f * a[k][j];
    }
  }
  d.verdict = Definite::positive;
  return d;
}

}  // namespace idapbc::control::detail

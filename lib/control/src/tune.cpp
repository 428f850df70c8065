// The design search (see tune.hpp).
#include "tune.hpp"

#include <algorithm>
#include <cmath>

namespace idapbc::control::detail {

namespace {

// Grid points per dimension: about 200 evaluations in one dimension, 2000 in three.
std::size_t per_dimension(std::size_t d) {
  switch (d) {
    case 1: return 201;
    case 2: return 41;
    case 3: return 13;
    case 4: return 7;
    default: return 4;
  }
}

struct Candidate {
  std::vector<double> t;
  Landscape::Score score;
};

// Better: feasible over infeasible, then the larger margin; on a tie the earlier (stable sort).
bool better(const Landscape::Score& a, const Landscape::Score& b) {
  if (a.feasible() != b.feasible()) return a.feasible();
  if (a.defined != b.defined) return a.defined;
  if (a.gradient != b.gradient) return a.gradient;
  return a.margin > b.margin;
}

}  // namespace

Search search(const Landscape& l, const std::vector<Range>& box, const Deadline& deadline) {
  Search out;
  const std::size_t d = box.size();
  auto eval = [&](const std::vector<double>& t) {
    ++out.evaluations;
    return l.score(t);
  };
  // 1. The grid (every point of the box's lattice, corners included) and the written values.
  // A range with lo == hi is a fixed value (one admissible value of M_d's family constant).
  auto fixed = [&](std::size_t i) { return box[i].lo == box[i].hi; };
  std::size_t open = 0;
  for (std::size_t i = 0; i < d; ++i) open += fixed(i) ? 0 : 1;
  const std::size_t N = per_dimension(std::max<std::size_t>(open, 1));
  std::vector<Candidate> seen;
  std::vector<std::size_t> index(d, 0);
  for (;;) {
    if (seen.size() % 256 == 0) deadline.check();
    std::vector<double> t(d);
    for (std::size_t i = 0; i < d; ++i)
      t[i] = fixed(i) ? box[i].lo
                      : box[i].lo + (box[i].hi - box[i].lo) * static_cast<double>(index[i]) / static_cast<double>(N - 1);
    seen.push_back({t, eval(t)});
    std::size_t i = 0;
    while (i < d && ++index[i] == (fixed(i) ? 1 : N)) index[i++] = 0;
    if (i == d) break;
  }
  bool all_start = true;
  std::vector<double> start(d);
  for (std::size_t i = 0; i < d; ++i) {
    if (!box[i].start) all_start = false;
    else start[i] = *box[i].start;
  }
  if (all_start && open > 0) seen.push_back({start, eval(start)});
  out.grid = seen.size();
  std::stable_sort(seen.begin(), seen.end(), [](const Candidate& a, const Candidate& b) { return better(a.score, b.score); });
  if (seen.empty() || !seen.front().score.feasible()) {
    if (!seen.empty()) {
      out.best = seen.front().t;
      out.best_margin = seen.front().score.margin;
      out.best_gradient = seen.front().score.gradient;
    }
    return out;
  }
  // 2. A compass search from each of the best few feasible grid points.
  Candidate best = seen.front();
  for (std::size_t s = 0; s < std::min<std::size_t>(4, seen.size()) && seen[s].score.feasible(); ++s) {
    Candidate c = seen[s];
    std::vector<double> step(d);
    for (std::size_t i = 0; i < d; ++i) step[i] = (box[i].hi - box[i].lo) / static_cast<double>(N - 1);
    for (int round = 0; round < 60; ++round) {
      deadline.check();
      bool moved = false;
      for (std::size_t i = 0; i < d; ++i)
        for (double sign : {1.0, -1.0}) {
          if (fixed(i)) continue;
          std::vector<double> t = c.t;
          t[i] = std::clamp(t[i] + sign * step[i], box[i].lo, box[i].hi);
          if (t[i] == c.t[i]) continue;
          const auto sc = eval(t);
          if (sc.feasible() && sc.margin > c.score.margin) {
            c = {t, sc};
            moved = true;
          }
        }
      if (!moved) {
        bool small = true;
        for (std::size_t i = 0; i < d; ++i) {
          step[i] /= 2;
          if (!fixed(i) && step[i] > 1e-6 * (box[i].hi - box[i].lo)) small = false;
        }
        if (small) break;
      }
    }
    if (better(c.score, best.score)) best = c;
  }
  // 3. Short values: each coordinate in turn, the fewest digits keeping 90% of the margin.
  std::vector<GiNaC::numeric> values(d);
  std::vector<double> t = best.t;
  for (std::size_t i = 0; i < d; ++i) {
    values[i] = decimal(t[i], 12);
    if (fixed(i)) continue;
    // A floating residue of the search next to 0 (|t| below 1e-9 of the box): 0 itself.
    if (std::abs(t[i]) < 1e-9 * (box[i].hi - box[i].lo) && box[i].lo <= 0 && 0 <= box[i].hi) {
      std::vector<double> u = t;
      u[i] = 0;
      const auto sc = eval(u);
      if (sc.feasible() && sc.margin >= 0.9 * best.score.margin) {
        values[i] = 0;
        t = u;
        continue;
      }
    }
    for (int digits = 1; digits <= 12; ++digits) {
      GiNaC::numeric r = decimal(best.t[i], digits);
      const double rv = r.to_double();
      if (rv < box[i].lo || rv > box[i].hi) continue;
      std::vector<double> u = t;
      u[i] = rv;
      const auto sc = eval(u);
      if (sc.feasible() && sc.margin >= 0.9 * best.score.margin) {
        values[i] = r;
        t = u;
        break;
      }
    }
  }
  out.found = true;
  out.values = values;
  out.margin = eval(t).margin;
  return out;
}

}  // namespace idapbc::control::detail

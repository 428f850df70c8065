// The figure of a simulation (see simulate.hpp): SVG, and a LaTeX picture for the report.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "idapbc/simulate/simulate.hpp"

namespace idapbc::simulate {

namespace {

struct Panel {
  std::size_t column;
  std::string label;
  std::optional<double> target;  // x* for a state
  double lo = 0, hi = 1;
  std::vector<double> ticks;
};

struct Layout {
  double t1 = 1;
  std::vector<double> t_ticks;
  std::vector<std::size_t> rows;  // the samples drawn
  std::vector<Panel> panels;
};

// About `count` round ticks (1, 2, 5 times a power of ten) in [lo, hi].
std::vector<double> ticks(double lo, double hi, int count = 4) {
  const double raw = (hi - lo) / count;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  double step = p;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) {
      step = m * p;
      break;
    }
  std::vector<double> out;
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) out.push_back(std::abs(v) < 1e-12 * step ? 0 : v);
  return out;
}

Layout layout(const Simulation& s, std::size_t points) {
  Layout l;
  l.t1 = shown_span(s);
  std::vector<std::size_t> shown;
  for (std::size_t k = 0; k < s.rows.size(); ++k)
    if (s.rows[k][0] <= l.t1 * (1 + 1e-12)) shown.push_back(k);
  const std::size_t every = std::max<std::size_t>(1, shown.size() / points);
  for (std::size_t k = 0; k < shown.size(); k += every) l.rows.push_back(shown[k]);
  if (!shown.empty() && l.rows.back() != shown.back()) l.rows.push_back(shown.back());
  l.t_ticks = ticks(0, l.t1, 5);
  const std::size_t n = s.x_star.size();
  for (std::size_t c = 1; c < s.columns.size(); ++c) {
    Panel p{c, s.columns[c], c <= n ? std::optional<double>(s.x_star[c - 1]) : std::nullopt};
    double lo = 1e300, hi = -1e300;
    for (auto k : l.rows) lo = std::min(lo, s.rows[k][c]), hi = std::max(hi, s.rows[k][c]);
    if (p.target) lo = std::min(lo, *p.target), hi = std::max(hi, *p.target);
    const double size = std::max(std::abs(lo), std::abs(hi));
    if (!(hi - lo > 1e-9 * std::max(size, 1e-300))) {
      const double pad = size > 0 ? 0.1 * size : 1;
      lo -= pad, hi += pad;
    }
    const double pad = 0.06 * (hi - lo);
    p.lo = lo - pad, p.hi = hi + pad;
    p.ticks = ticks(p.lo, p.hi, 3);
    l.panels.push_back(std::move(p));
  }
  return l;
}

std::string escape_xml(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return out;
}

}  // namespace

double shown_span(const Simulation& s) {
  const double all = std::max(s.t_reached, 1e-12);
  if (!s.converged || s.rows.empty() || s.initial_distance <= 0) return all;
  const std::size_t n = s.x_star.size();
  double settled = 0;  // the last time the state is farther than 1% of the initial distance
  for (const auto& r : s.rows) {
    double d = 0;
    for (std::size_t i = 0; i < n; ++i) d += (r[i + 1] - s.x_star[i]) * (r[i + 1] - s.x_star[i]);
    if (std::sqrt(d) > 0.01 * s.initial_distance) settled = r[0];
  }
  return std::min(all, std::max(1.5 * settled, all / 1000));
}

std::string svg(const Simulation& s, const std::string& title) {
  const Layout l = layout(s, 800);
  const double W = 760, left = 90, right = 20, top = 44, ph = 96, gap = 34;
  const double pw = W - left - right;
  const double H = top + l.panels.size() * (ph + gap) + 20;
  std::ostringstream os;
  os << fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" font-family=\"sans-serif\" "
                    "font-size=\"11\">\n",
                    W, H);
  os << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  os << fmt::format("<text x=\"{}\" y=\"22\" font-size=\"14\">{}</text>\n", left, escape_xml(title));
  auto X = [&](double t) { return left + pw * t / l.t1; };
  for (std::size_t k = 0; k < l.panels.size(); ++k) {
    const Panel& p = l.panels[k];
    const double y0 = top + k * (ph + gap);
    auto Y = [&](double v) { return y0 + ph * (1 - (v - p.lo) / (p.hi - p.lo)); };
    os << fmt::format("<g class=\"panel\" data-column=\"{}\">\n", escape_xml(p.label));
    for (double v : p.ticks) {
      os << fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#dddddd\"/>\n", left, Y(v),
                        left + pw, Y(v));
      os << fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\">{:.4g}</text>\n", left - 4, Y(v) + 4, v);
    }
    for (double t : l.t_ticks) {
      os << fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#dddddd\"/>\n", X(t), y0, X(t),
                        y0 + ph);
      os << fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{:.4g}</text>\n", X(t), y0 + ph + 13, t);
    }
    os << fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>\n", left, y0, pw, ph);
    os << fmt::format("<text x=\"14\" y=\"{:.1f}\" font-size=\"13\" transform=\"rotate(-90 14 {:.1f})\" "
                      "text-anchor=\"middle\">{}</text>\n",
                      y0 + ph / 2, y0 + ph / 2, escape_xml(p.label));
    if (p.target)
      os << fmt::format("<line class=\"target\" x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#d62728\" "
                        "stroke-dasharray=\"6,4\"/>\n",
                        left, Y(*p.target), left + pw, Y(*p.target));
    os << "<polyline class=\"series\" fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"1.4\" points=\"";
    for (auto r : l.rows) os << fmt::format("{:.2f},{:.2f} ", X(s.rows[r][0]), Y(s.rows[r][p.column]));
    os << "\"/>\n</g>\n";
  }
  os << fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\" font-size=\"13\">t</text>\n", left + pw / 2,
                    H - 4);
  os << "</svg>\n";
  return os.str();
}

std::string latex_figure(const Simulation& s, const std::vector<std::string>& tex_columns) {
  const Layout l = layout(s, 160);
  // mm; at most 200 mm tall, so that it fits a page
  const double left = 22, pw = 140, gap = 9;
  const double ph = std::min(22.0, 200.0 / static_cast<double>(std::max<std::size_t>(l.panels.size(), 1)) - gap);
  const double H = l.panels.size() * (ph + gap) + 8;
  std::ostringstream os;
  os << "\\begin{center}\n\\setlength{\\unitlength}{1mm}\n"
     << fmt::format("\\begin{{picture}}({},{})\n", left + pw + 4, H);
  auto X = [&](double t) { return left + pw * t / l.t1; };
  for (std::size_t k = 0; k < l.panels.size(); ++k) {
    const Panel& p = l.panels[k];
    const double y0 = H - (k + 1) * (ph + gap) + 4;  // the panel's bottom
    auto Y = [&](double v) { return y0 + ph * (v - p.lo) / (p.hi - p.lo); };
    auto segment = [&](double x1, double y1, double x2, double y2) {
      os << fmt::format("\\qbezier({:.2f},{:.2f})({:.2f},{:.2f})({:.2f},{:.2f})\n", x1, y1, (x1 + x2) / 2, (y1 + y2) / 2,
                        x2, y2);
    };
    os << fmt::format("\\put({},{}){{\\framebox({},{}){{}}}}\n", left, y0, pw, ph);
    for (double v : p.ticks)
      os << fmt::format("\\put({:.2f},{:.2f}){{\\makebox(0,0)[r]{{\\tiny {:.4g}}}}}\n", left - 1, Y(v), v);
    for (double t : l.t_ticks)
      os << fmt::format("\\put({:.2f},{:.2f}){{\\makebox(0,0)[t]{{\\tiny {:.4g}}}}}\n", X(t), y0 - 1, t);
    const std::string name = p.column < tex_columns.size() ? tex_columns[p.column] : p.label;
    os << fmt::format("\\put(2,{:.2f}){{\\makebox(0,0)[l]{{\\small ${}$}}}}\n", y0 + ph / 2, name);
    if (p.target)
      for (double x = left; x < left + pw - 1e-9; x += 3) segment(x, Y(*p.target), std::min(x + 1.6, left + pw), Y(*p.target));
    for (std::size_t r = 1; r < l.rows.size(); ++r)
      segment(X(s.rows[l.rows[r - 1]][0]), Y(s.rows[l.rows[r - 1]][p.column]), X(s.rows[l.rows[r]][0]),
              Y(s.rows[l.rows[r]][p.column]));
  }
  os << fmt::format("\\put({:.2f},0){{\\makebox(0,0)[b]{{$t$}}}}\n", left + pw / 2);
  os << "\\end{picture}\n\\end{center}\n";
  return os.str();
}

}  // namespace idapbc::simulate

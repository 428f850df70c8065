// LaTeX displays that fit the page (see display.hpp).
#include "display.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

namespace idapbc::emit {

namespace {

using GiNaC::ex;

// The argument of the command at `i` (text[i] == '{'), and the index after its '}'.
std::pair<std::string, std::size_t> group(const std::string& t, std::size_t i) {
  int depth = 0;
  for (std::size_t j = i; j < t.size(); ++j) {
    if (t[j] == '{') ++depth;
    if (t[j] == '}' && --depth == 0) return {t.substr(i + 1, j - i - 1), j + 1};
  }
  return {t.substr(i + 1), t.size()};
}

bool is_sum(const ex& e) { return GiNaC::is_a<GiNaC::add>(e); }

}  // namespace

double Displays::width(const std::string& t) {
  double w = 0;
  for (std::size_t i = 0; i < t.size();) {
    const char c = t[i];
    if (c == '\\') {
      std::size_t j = i + 1;
      while (j < t.size() && std::isalpha(static_cast<unsigned char>(t[j]))) ++j;
      if (j == i + 1) j = std::min(t.size(), j + 1);  // \, \{ ...
      const std::string cmd = t.substr(i + 1, j - i - 1);
      i = j;
      if (cmd == "frac" && i < t.size() && t[i] == '{') {
        auto [num, a] = group(t, i);
        auto [den, b] = a < t.size() && t[a] == '{' ? group(t, a) : std::make_pair(std::string(), a);
        w += std::max(width(num), width(den)) + 0.6;
        i = b;
      } else if (cmd == "sqrt") {
        w += 1.2;
      } else if (cmd == "left" || cmd == "right" || cmd == "Bigl" || cmd == "Bigr" || cmd == "bigl" ||
                 cmd == "bigr" || cmd == "mathit" || cmd == "mathrm" || cmd == "text" || cmd == "quad") {
        w += cmd == "quad" ? 2 : 0;
        if (i < t.size() && (t[i] == '(' || t[i] == ')' || t[i] == '.' || t[i] == '|' || t[i] == '[' || t[i] == ']'))
          w += 0.8, ++i;
      } else if (cmd == "," || cmd == ";") {
        w += 0.3;
      } else if (cmd == "sin" || cmd == "cos" || cmd == "tan" || cmd == "exp" || cmd == "log" || cmd == "sinh" ||
                 cmd == "cosh" || cmd == "tanh" || cmd == "arcsin" || cmd == "arccos" || cmd == "arctan") {
        w += static_cast<double>(cmd.size()) * 0.9 + 0.3;
      } else {
        w += 1;  // \theta, \partial, \cdot, ...
      }
    } else if ((c == '^' || c == '_') && i + 1 < t.size()) {
      if (t[i + 1] == '{') {
        auto [inner, next] = group(t, i + 1);
        w += 0.7 * width(inner);
        i = next;
      } else {
        w += 0.7;
        i += 2;
      }
    } else if (c == '{' || c == '}' || c == ' ' || c == '&') {
      ++i;
    } else if (c == '+' || c == '-' || c == '=' || c == '<' || c == '>') {
      w += 2.4;
      ++i;
    } else if (c == ',') {
      w += 0.6;
      ++i;
    } else {
      w += 1;
      ++i;
    }
  }
  return w;
}

Displays::Displays(const expr::TexNames& names, const expr::SymbolTable& table, double line)
    : names_(names), table_(table), line_(line) {}

ex Displays::named(const ex& e) {
  const GiNaC::symbol a = table_.internal_symbol(fmt::format("A{}", next_++));
  pending_.emplace_back(a, e);
  return a;
}

void Displays::append(std::vector<Piece>& out, const ex& e) {
  // A sum is opened early (its terms pack the lines); anything else is kept whole if it fits.
  const std::string whole = tex(e);
  if (width(whole) <= line_ * (is_sum(e) ? 0.45 : 0.9)) {
    out.push_back({whole, false});
    return;
  }
  const auto [neg, a] = expr::printed_sign(e);
  if (neg) {
    out.push_back({"-", false});
    append(out, a);
    return;
  }
  if (is_sum(e)) {
    bool first = true;
    for (const auto& [minus, term] : expr::printed_terms(e, names_)) {
      if (!first || minus) out.push_back({minus ? "-" : "+", !first});
      append(out, term);
      first = false;
    }
    return;
  }
  const bool quotient = GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1)) &&
                        GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_negative();
  if (GiNaC::is_a<GiNaC::mul>(e) || quotient) {
    GiNaC::numeric c = 1;
    std::vector<ex> num, den;
    const ex factors = GiNaC::is_a<GiNaC::mul>(e) ? e : GiNaC::ex(GiNaC::lst{e});
    for (std::size_t i = 0; i < factors.nops(); ++i) {
      const ex f = factors.op(i);
      if (GiNaC::is_a<GiNaC::numeric>(f)) c *= GiNaC::ex_to<GiNaC::numeric>(f);
      else if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::numeric>(f.op(1)) &&
               GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_negative())
        den.push_back(GiNaC::pow(f.op(0), -f.op(1)));
      else
        num.push_back(f);
    }
    auto by_text = [&](std::vector<ex>& v) {
      std::stable_sort(v.begin(), v.end(), [&](const ex& x, const ex& y) { return tex(x) < tex(y); });
    };
    // Every sum factor with its canonical sign (as the printer writes it), the signs in c.
    for (ex& f : num)
      if (is_sum(f) && expr::leading_minus(f)) f = -f, c = -c;
    by_text(num);
    by_text(den);
    if (c.is_negative()) {
      out.push_back({"-", false});
      c = -c;
    }
    ex d = 1;
    for (const ex& f : den) d *= f;
    const GiNaC::numeric p = c.numer(), q = c.denom();
    if (!den.empty() || !q.is_equal(1)) {
      std::string dt = den.empty() ? "" : tex(d);
      if (width(dt) > line_ * 0.5) dt = tex(named(d));
      const std::string qt = q.is_equal(1) ? "" : tex(q);
      out.push_back({fmt::format("\\frac{{{}}}{{{}{}{}}}", tex(p), qt, qt.empty() || dt.empty() ? "" : " ", dt), false});
    } else if (!p.is_equal(1)) {
      out.push_back({tex(p), false});
    }
    for (const ex& f : num) {
      const std::string ft = tex(f);
      if (width(ft) <= line_ * (is_sum(f) ? 0.45 : 0.9)) {
        out.push_back({is_sum(f) ? "\\left(" + ft + "\\right)" : ft, false});
      } else if (is_sum(f)) {  // a line may start with the factor (a product continued)
        out.push_back({"\\Bigl(", true});
        append(out, f);
        out.push_back({"\\Bigr)", false});
      } else if (GiNaC::is_a<GiNaC::power>(f) && is_sum(f.op(0)) && GiNaC::is_a<GiNaC::numeric>(f.op(1)) &&
                 GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_pos_integer()) {
        out.push_back({"\\Bigl(", true});
        append(out, f.op(0));
        out.push_back({"\\Bigr)^{" + tex(f.op(1)) + "}", false});
      } else {
        out.push_back({tex(named(f)), false});
      }
    }
    return;
  }
  // A function or a power that is too wide: its arguments (or base) named.
  if (GiNaC::is_a<GiNaC::power>(e)) {
    out.push_back({tex(GiNaC::pow(named(e.op(0)), e.op(1))), false});
    return;
  }
  if (GiNaC::is_a<GiNaC::function>(e)) {
    GiNaC::exmap args;
    for (std::size_t i = 0; i < e.nops(); ++i)
      if (width(tex(e.op(i))) > line_ * 0.3) args[e.op(i)] = named(e.op(i));
    out.push_back({tex(e.subs(args, GiNaC::subs_options::no_pattern)), false});
    return;
  }
  out.push_back({whole, false});
}

std::vector<Displays::Piece> Displays::pieces(const ex& e) {
  std::vector<Piece> out;
  append(out, e);
  return out;
}

std::vector<std::string> Displays::lines(const std::vector<Piece>& ps, double first) {
  std::vector<std::string> out(1);
  double w = first;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const auto& p = ps[i];
    const double pw = width(p.tex);
    // The run that must stay on the line if it does not break here: up to the next break.
    double run = pw;
    for (std::size_t j = i + 1; j < ps.size() && !ps[j].break_before; ++j) run += width(ps[j].tex);
    if (p.break_before && w + run > line_ && !out.back().empty()) {
      out.emplace_back();
      w = 3;  // the \quad of a continued line
    }
    if (!out.back().empty()) out.back() += " ";
    out.back() += p.tex;
    w += pw;
  }
  return out;
}

// Lines of one display kept in a split (which cannot break across pages): about half a page.
constexpr std::size_t kSplitLines = 24;

std::string Displays::display(const std::vector<Piece>& ps, bool numbered) {
  const auto ls = lines(ps, 0);
  const std::string env = numbered ? "equation" : "equation*";
  std::string s = "\\begin{" + env + "}\n";
  if (ls.size() == 1) {
    s += "  " + ls[0] + "\n";
  } else if (ls.size() > kSplitLines) {
    // Longer than a page can hold: split cannot break across pages, align can (the
    // preamble's \allowdisplaybreaks), numbered once, on its last line.
    const std::string al = numbered ? "align" : "align*";
    std::string a = "\\begin{" + al + "}\n";
    for (std::size_t i = 0; i < ls.size(); ++i)
      a += (i == 0 ? "  &" : "  &\\quad ") + ls[i] + (i + 1 < ls.size() ? (numbered ? " \\notag \\\\\n" : " \\\\\n") : "\n");
    return a + "\\end{" + al + "}\n";
  } else {
    s += "\\begin{split}\n";
    for (std::size_t i = 0; i < ls.size(); ++i)
      s += (i == 0 ? "  &" : "  &\\quad ") + ls[i] + (i + 1 < ls.size() ? " \\\\\n" : "\n");
    s += "\\end{split}\n";
  }
  return s + "\\end{" + env + "}\n";
}

std::string Displays::equation(const std::string& lhs, const ex& rhs, bool numbered) {
  std::vector<Piece> ps{{lhs, false}, {"=", false}};
  for (auto& p : pieces(rhs)) ps.push_back(std::move(p));
  return display(ps, numbered);
}

std::string Displays::relation(const ex& lhs, const std::string& rel, const ex& rhs, bool numbered) {
  std::vector<Piece> ps = pieces(lhs);
  ps.push_back({rel, true});
  for (auto& p : pieces(rhs)) ps.push_back(std::move(p));
  return display(ps, numbered);
}

std::string Displays::chain(const std::vector<std::string>& parts, bool numbered) {
  std::vector<Piece> ps;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i) ps.push_back({"=", true});
    ps.push_back({parts[i], false});
  }
  return display(ps, numbered);
}

std::string Displays::fraction(const std::string& top, const ex& bottom) {
  std::string b = tex(bottom);
  if (width(b) > line_ * 0.4) b = tex(named(bottom));
  return fmt::format("\\frac{{{}}}{{{}}}", top, b);
}

std::string Displays::entry(const ex& e) {
  const std::string t = tex(e);
  return width(t) > line_ * 0.35 ? tex(named(e)) : t;
}

std::string Displays::where() {
  std::string s;
  bool first = true;
  while (!pending_.empty()) {
    const auto [a, value] = pending_.front();
    pending_.erase(pending_.begin());
    if (first) s += "where\n";
    first = false;
    s += equation(tex(a), value, false);
  }
  return s;
}

}  // namespace idapbc::emit

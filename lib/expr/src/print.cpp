// Canonical printing in input syntax and LaTeX (see print.hpp).
#include "idapbc/expr/print.hpp"
#include "idapbc/expr/builtins.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <map>
#include <sstream>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "idapbc/expr/tex_name.hpp"

namespace idapbc::expr {

namespace {

enum Prec { kAdd = 1, kMul = 2, kPow = 3, kAtom = 4 };

bool natural_less(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
      std::size_t i2 = i, j2 = j;
      while (i2 < a.size() && std::isdigit(static_cast<unsigned char>(a[i2]))) ++i2;
      while (j2 < b.size() && std::isdigit(static_cast<unsigned char>(b[j2]))) ++j2;
      std::string_view x(a.data() + i, i2 - i), y(b.data() + j, j2 - j);
      if (x.size() != y.size()) return x.size() < y.size();
      if (x != y) return x < y;
      i = i2;
      j = j2;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

class Printer;
// The sign decisions of one print call. A sum's sign is that of its first term in canonical
// order, found by printing it: without the memo every nested sum was printed again at every
// level above it (62% of a controller run). `input` prints in Style::input with this memo.
struct SignMemo {
  std::map<GiNaC::ex, bool, GiNaC::ex_is_less> leads;
  Printer* input = nullptr;
};
bool add_leads_with_minus(const GiNaC::ex& e, SignMemo* memo = nullptr);  // below: the canonical order of its terms

// A sum factor is printed with its canonical sign (x - y, never -x + y: the printed form must
// not follow GiNaC's term order, which decides which of the two it keeps); flips(f) says
// whether that changes the sign of the factor f: a sum that leads with a minus, or such a sum
// to an odd integer power.
bool flips(const GiNaC::ex& f, SignMemo* memo = nullptr) {
  if (GiNaC::is_a<GiNaC::add>(f)) return add_leads_with_minus(f, memo);
  if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::add>(f.op(0)) && GiNaC::is_a<GiNaC::numeric>(f.op(1))) {
    const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(f.op(1));
    return n.is_integer() && n.is_odd() && add_leads_with_minus(f.op(0), memo);
  }
  return false;
}

// The negative sign of a term, if any, and what is printed after it: for a number its absolute
// value; for a product or a power the expression itself (product() and power() print the
// absolute value of the coefficient and every sum factor with its canonical sign).
std::pair<bool, GiNaC::ex> split_sign(const GiNaC::ex& e, SignMemo* memo = nullptr) {
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(e);
    if (n.is_real() && n.is_negative()) return {true, -e};
    return {false, e};
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    bool neg = false;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      const GiNaC::ex& f = e.op(i);
      if (GiNaC::is_a<GiNaC::numeric>(f)) {
        const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(f);
        if (n.is_real() && n.is_negative()) neg = !neg;
      } else if (flips(f, memo)) {
        neg = !neg;
      }
    }
    return {neg, e};
  }
  if (GiNaC::is_a<GiNaC::power>(e)) return {flips(e, memo), e};
  return {false, e};  // a sum prints the signs of its terms itself
}

// The degree by which a sum's terms are ordered (symbols and calls count 1). Expressions share
// subtrees (a controller repeats its denominators), so each distinct subexpression is measured
// once (`memo`).
struct ExHash {
  std::size_t operator()(const GiNaC::ex& e) const { return e.gethash(); }
};
using DegreeMemo = std::unordered_map<GiNaC::ex, int, ExHash, GiNaC::ex_is_equal>;
int degree(const GiNaC::ex& e, DegreeMemo& memo) {
  if (GiNaC::is_a<GiNaC::symbol>(e) || GiNaC::is_a<GiNaC::function>(e)) return 1;
  if (e.nops() == 0) return 0;
  if (auto it = memo.find(e); it != memo.end()) return it->second;
  int d = 0;
  if (GiNaC::is_a<GiNaC::power>(e)) {
    const GiNaC::ex& x = e.op(1);
    d = degree(e.op(0), memo);
    if (GiNaC::is_a<GiNaC::numeric>(x) && GiNaC::ex_to<GiNaC::numeric>(x).is_integer())
      d *= GiNaC::ex_to<GiNaC::numeric>(x).to_int();
  } else if (GiNaC::is_a<GiNaC::mul>(e)) {
    for (std::size_t i = 0; i < e.nops(); ++i) d += degree(e.op(i), memo);
  } else if (GiNaC::is_a<GiNaC::add>(e)) {
    for (std::size_t i = 0; i < e.nops(); ++i) d = std::max(d, degree(e.op(i), memo));
  }
  memo.emplace(e, d);
  return d;
}

std::string num_str(const GiNaC::numeric& n) {
  std::ostringstream os;
  os << n;
  return os.str();
}

bool is_builtin(const std::string& n) { return is_builtin_function(n); }

std::string latex_function(const std::string& n) {
  if (n == "asin") return "\\arcsin";
  if (n == "acos") return "\\arccos";
  if (n == "atan") return "\\arctan";
  return "\\" + n;
}

class Printer {
 public:
  explicit Printer(Style s, SignMemo* memo = nullptr, const TexNames* names = nullptr)
      : style_(s), latex_(s == Style::latex), memo_(memo), names_(names) {}

  std::string str(const GiNaC::ex& e, int context = 0) {
    auto [neg, a] = split_sign(e, memo_);
    if (neg) {
      std::string s = "-" + body(a, kMul);
      return context > kAdd ? paren(s) : s;
    }
    return body(e, context);
  }

  struct Term {
    int deg;
    bool neg;
    std::string text;
    GiNaC::ex value;  // without its sign
  };
  // Terms of a sum in canonical order, with their signs.
  std::vector<Term> sorted_terms(const GiNaC::ex& e) {
    std::vector<Term> ts;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      auto [neg, a] = split_sign(e.op(i), memo_);
      ts.push_back({degree(a, degree_memo_), neg, body(a, kAdd), a});
    }
    std::sort(ts.begin(), ts.end(), [](const Term& x, const Term& y) {
      if (x.deg != y.deg) return x.deg > y.deg;
      return natural_less(x.text, y.text);
    });
    return ts;
  }
  std::vector<std::pair<bool, std::string>> terms(const GiNaC::ex& e) {
    std::vector<std::pair<bool, std::string>> out;
    if (auto it = terms_memo_.find(e); it != terms_memo_.end()) return it->second;
    for (auto& t : sorted_terms(e)) out.emplace_back(t.neg, t.text);
    if (memo_) terms_memo_[e] = out;
    return out;
  }

 private:
  std::string paren(const std::string& s) const {
    return latex_ ? "\\left(" + s + "\\right)" : "(" + s + ")";
  }

  std::string body(const GiNaC::ex& e, int context) {
    if (GiNaC::is_a<GiNaC::add>(e)) {
      std::string s;
      for (const auto& [neg, t] : terms(e)) {
        if (s.empty()) s = neg ? "-" + t : t;
        else s += (neg ? " - " : " + ") + t;
      }
      return context > kAdd ? paren(s) : s;
    }
    if (GiNaC::is_a<GiNaC::mul>(e) || GiNaC::is_a<GiNaC::power>(e)) {
      // Products and powers recur (a controller's denominators): each printed once per context.
      if (!memo_) return GiNaC::is_a<GiNaC::mul>(e) ? product(e, context) : power(e, context);
      auto key = std::make_pair(e, context);
      if (auto it = body_memo_.find(key); it != body_memo_.end()) return it->second;
      std::string out = GiNaC::is_a<GiNaC::mul>(e) ? product(e, context) : power(e, context);
      body_memo_.emplace(std::move(key), out);
      return out;
    }
    if (GiNaC::is_a<GiNaC::numeric>(e)) return number(GiNaC::ex_to<GiNaC::numeric>(e), context);
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
      const std::string& n = GiNaC::ex_to<GiNaC::symbol>(e).get_name();
      return latex_ ? tex(n) : n;
    }
    if (e == GiNaC::Pi) {
      switch (style_) {
        case Style::latex: return "\\pi";
        case Style::c: return "3.14159265358979323846";
        case Style::python: return "np.pi";
        case Style::matlab: return "pi";
        case Style::input: break;
      }
      return "Pi";
    }
    if (GiNaC::is_a<GiNaC::fderivative>(e)) return derivative(e);
    if (GiNaC::is_a<GiNaC::function>(e)) return call(e);
    std::ostringstream os;
    if (latex_) os << GiNaC::latex << e;
    else os << GiNaC::dflt << e;
    return context > kAdd ? paren(os.str()) : os.str();
  }

  std::string number(const GiNaC::numeric& n, int context) {
    if (n.is_rational() && !n.is_integer()) {
      std::string p = integer(n.numer()), q = integer(n.denom());
      if (latex_) return "\\frac{" + p + "}{" + q + "}";
      return context >= kMul || code() ? "(" + p + "/" + q + ")" : p + "/" + q;
    }
    std::string s = n.is_integer() ? integer(n) : num_str(n);
    if (n.is_real() && n.is_negative() && context > kAdd) return paren(s);
    return s;
  }

  std::string call(const GiNaC::ex& e) {
    const std::string n = GiNaC::ex_to<GiNaC::function>(e).get_name();
    std::string args;
    for (std::size_t i = 0; i < e.nops(); ++i) args += (i ? ", " : "") + str(e.op(i));
    if (style_ == Style::c && n == "abs") return "fabs(" + args + ")";
    if (style_ == Style::python && is_builtin(n)) {
      std::string f = n == "asin" ? "arcsin" : n == "acos" ? "arccos" : n == "atan" ? "arctan" : n;
      return "np." + f + "(" + args + ")";
    }
    if (!latex_) return n + "(" + args + ")";
    if (n == "exp") return "e^{" + args + "}";
    if (n == "abs") return "\\left|" + args + "\\right|";
    std::string head = is_builtin(n) ? latex_function(n) : tex(n);
    return head + "\\left(" + args + "\\right)";
  }

  // A derivative of an unknown function at its arguments. Input syntax (and code):
  // diff(f, i, j, ...)(args), the 1-based indices of the arguments differentiated by, as the
  // parser reads it back. LaTeX: f'(x), f''(x) for one argument, D_{i,j} f(x, y) for several.
  std::string derivative(const GiNaC::ex& e) {
    const auto& d = GiNaC::ex_to<GiNaC::fderivative>(e);
    const std::string n = d.get_name();
    std::vector<unsigned> by(d.derivatives().begin(), d.derivatives().end());
    std::sort(by.begin(), by.end());
    std::string args, indices;
    for (std::size_t i = 0; i < e.nops(); ++i) args += (i ? ", " : "") + str(e.op(i));
    for (std::size_t i = 0; i < by.size(); ++i) indices += (i ? "," : "") + std::to_string(by[i] + 1);
    if (!latex_) return "diff(" + n + ", " + replace_commas(indices) + ")(" + args + ")";
    const std::string head = tex(n);
    if (e.nops() == 1)
      return head + (by.size() <= 3 ? std::string(by.size(), '\'') : "^{(" + std::to_string(by.size()) + ")}") +
             "\\left(" + args + "\\right)";
    return "D_{" + indices + "}" + head + "\\left(" + args + "\\right)";
  }

  static std::string replace_commas(std::string s) {
    std::string out;
    for (char c : s) out += c == ',' ? std::string(", ") : std::string(1, c);
    return out;
  }

  std::string power(const GiNaC::ex& e, int context) {
    const GiNaC::ex& x = e.op(1);
    // An integer power of a sum: the sum with its canonical sign ((-a)^n = (-1)^n a^n, the
    // sign of odd n accounted for by split_sign).
    const bool integer_exp = GiNaC::is_a<GiNaC::numeric>(x) && GiNaC::ex_to<GiNaC::numeric>(x).is_integer();
    const GiNaC::ex b = integer_exp && GiNaC::is_a<GiNaC::add>(e.op(0)) && add_leads_with_minus(e.op(0), memo_)
                            ? GiNaC::ex(-e.op(0))
                            : e.op(0);
    if (GiNaC::is_a<GiNaC::numeric>(x) && GiNaC::ex_to<GiNaC::numeric>(x).is_negative())
      return product(e, context);  // 1/b^-x (product() puts the sum's sign right)
    if (x == GiNaC::numeric(1, 2))
      return latex_ ? "\\sqrt{" + str(b) + "}" : (style_ == Style::python ? "np.sqrt(" : "sqrt(") + str(b) + ")";
    if (style_ == Style::c) return "pow(" + str(b) + ", " + str(x) + ")";
    std::string xs;
    bool simple_exp = GiNaC::is_a<GiNaC::symbol>(x) ||
                      (GiNaC::is_a<GiNaC::numeric>(x) && GiNaC::ex_to<GiNaC::numeric>(x).is_pos_integer());
    if (latex_) {
      xs = str(x);
      if (GiNaC::is_a<GiNaC::function>(b) && is_builtin(GiNaC::ex_to<GiNaC::function>(b).get_name()) &&
          GiNaC::ex_to<GiNaC::function>(b).get_name() != "exp" &&
          GiNaC::ex_to<GiNaC::function>(b).get_name() != "abs" && simple_exp) {
        std::string f = call(b);
        std::size_t open = f.find("\\left(");
        return f.substr(0, open) + "^{" + xs + "}" + f.substr(open);
      }
      return base(b) + "^{" + xs + "}";
    }
    xs = simple_exp ? str(x, kAtom) : "(" + str(x) + ")";
    return base(b) + (style_ == Style::python ? "**" : "^") + xs;
  }

  std::string base(const GiNaC::ex& b) {
    bool wrap = GiNaC::is_a<GiNaC::add>(b) || GiNaC::is_a<GiNaC::mul>(b) || GiNaC::is_a<GiNaC::power>(b) ||
                (GiNaC::is_a<GiNaC::numeric>(b) &&
                 (!GiNaC::ex_to<GiNaC::numeric>(b).is_integer() || GiNaC::ex_to<GiNaC::numeric>(b).is_negative()));
    if (wrap) return paren(str(b));
    if (latex_ && GiNaC::is_a<GiNaC::function>(b)) return paren(str(b));
    return str(b, kPow);
  }

  // A product (sign already split off), as numerator / denominator.
  // A factor of a product, without its sign (split_sign accounted for it).
  std::string factor(const GiNaC::ex& f) {
    if (GiNaC::is_a<GiNaC::add>(f) && add_leads_with_minus(f, memo_)) return body(-f, kMul);
    if (GiNaC::is_a<GiNaC::power>(f)) return body(f, kMul);
    return str(f, kMul);
  }

  std::string product(const GiNaC::ex& e, int context) {
    GiNaC::numeric coeff = 1;
    std::vector<GiNaC::ex> num, den;
    auto add_factor = [&](const GiNaC::ex& f) {
      if (GiNaC::is_a<GiNaC::numeric>(f)) {
        coeff *= GiNaC::ex_to<GiNaC::numeric>(f);
      } else if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::numeric>(f.op(1)) &&
                 GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_negative()) {
        den.push_back(GiNaC::pow(f.op(0), -f.op(1)));
      } else {
        num.push_back(f);
      }
    };
    if (GiNaC::is_a<GiNaC::mul>(e)) {
      for (std::size_t i = 0; i < e.nops(); ++i) add_factor(e.op(i));
    } else {
      add_factor(e);
    }
    auto join = [&](std::vector<GiNaC::ex>& fs, const GiNaC::numeric& c) {
      std::vector<std::string> parts;
      for (const auto& f : fs) parts.push_back(factor(f));
      std::sort(parts.begin(), parts.end(), natural_less);
      if (c != 1 || parts.empty()) parts.insert(parts.begin(), integer(c));
      // LaTeX: a thin space next to a multi-letter name (\mathit{xdp}\mathit{xd} would run together).
      auto multi = [](const std::string& t) { return t.rfind("\\mathit{", 0) == 0; };
      std::string s;
      for (std::size_t i = 0; i < parts.size(); ++i) {
        if (i > 0) s += !latex_ ? "*" : (multi(parts[i]) || multi(parts[i - 1])) ? "\\, " : " ";
        s += parts[i];
      }
      return std::make_pair(s, parts.size());
    };
    if (coeff.is_real() && coeff.is_negative()) coeff = -coeff;  // the sign is printed by str()
    GiNaC::numeric p = coeff.is_rational() ? coeff.numer() : coeff;
    GiNaC::numeric q = coeff.is_rational() ? coeff.denom() : GiNaC::numeric(1);
    auto [top, ntop] = join(num, p);
    std::string s;
    if (den.empty() && q == 1) {
      s = top;
      (void)ntop;
    } else {
      auto [bottom, nbottom] = join(den, q);
      if (latex_) {
        s = "\\frac{" + top + "}{" + bottom + "}";
      } else {
        s = top + "/" + (nbottom == 1 ? bottom : "(" + bottom + ")");
      }
    }
    if (!latex_ && context >= kPow) return "(" + s + ")";
    return s;
  }

  std::string tex(const std::string& n) const {
    if (names_)
      if (auto it = names_->find(n); it != names_->end()) return it->second;
    return tex_name(n);
  }

  bool code() const { return style_ == Style::c || style_ == Style::python || style_ == Style::matlab; }

  // Integers: in C as doubles (1.0), so that no division is integer division.
  std::string integer(const GiNaC::numeric& n) const {
    std::string s = num_str(n);
    if (style_ == Style::c && n.is_integer()) s += ".0";
    return s;
  }

  Style style_;
  bool latex_;
  SignMemo* memo_;  // shared by the printers of one print call, if any
  const TexNames* names_ = nullptr;
  std::map<GiNaC::ex, std::vector<std::pair<bool, std::string>>, GiNaC::ex_is_less> terms_memo_;
  DegreeMemo degree_memo_;
  struct KeyLess {
    bool operator()(const std::pair<GiNaC::ex, int>& a, const std::pair<GiNaC::ex, int>& b) const {
      if (a.second != b.second) return a.second < b.second;
      return GiNaC::ex_is_less()(a.first, b.first);
    }
  };
  std::map<std::pair<GiNaC::ex, int>, std::string, KeyLess> body_memo_;
};

bool add_leads_with_minus(const GiNaC::ex& e, SignMemo* memo) {
  if (!memo) {
    Printer p(Style::input);
    auto ts = p.terms(e);
    return !ts.empty() && ts.front().first;
  }
  if (auto it = memo->leads.find(e); it != memo->leads.end()) return it->second;
  auto ts = memo->input->terms(e);
  const bool lead = !ts.empty() && ts.front().first;
  memo->leads[e] = lead;
  return lead;
}

}  // namespace

std::string print(const GiNaC::ex& e, Style style) {
  SignMemo memo;
  Printer input(Style::input, &memo);
  memo.input = &input;
  if (style == Style::input) return input.str(e);
  return Printer(style, &memo).str(e);
}

std::string print_latex(const GiNaC::ex& e, const TexNames& names) {
  SignMemo memo;
  Printer input(Style::input, &memo);
  memo.input = &input;
  return Printer(Style::latex, &memo, &names).str(e);
}

std::vector<std::pair<bool, GiNaC::ex>> printed_terms(const GiNaC::ex& sum, const TexNames& names) {
  SignMemo memo;
  Printer input(Style::input, &memo);
  memo.input = &input;
  std::vector<std::pair<bool, GiNaC::ex>> out;
  for (auto& t : Printer(Style::latex, &memo, &names).sorted_terms(sum)) out.push_back(printed_sign(t.neg ? -t.value : t.value));
  return out;
}

std::pair<bool, GiNaC::ex> printed_sign(const GiNaC::ex& e) {
  auto [neg, a] = split_sign(e);
  // split_sign gives a number's absolute value but a product or power as it is.
  return {neg, neg && !GiNaC::is_a<GiNaC::numeric>(e) ? GiNaC::ex(-a) : a};
}

bool leading_minus(const GiNaC::ex& e) {
  if (GiNaC::is_a<GiNaC::add>(e)) return add_leads_with_minus(e);
  return split_sign(e).first;
}

std::string print_numbers(const std::vector<GiNaC::numeric>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + print(v[i]);
  return s;
}

}  // namespace idapbc::expr

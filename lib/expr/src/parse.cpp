// Recursive-descent parser for spec expressions (see parse.hpp).
//
// Grammar:  sum     := product (('+' | '-') product)*
//           product := unary (('*' | '/') unary)*
//           unary   := ('+' | '-') unary | power
//           power   := primary ('^' unary)?          (right associative)
//           primary := number | name | name '(' sum (',' sum)* ')' | '(' sum ')'
#include "idapbc/expr/parse.hpp"
#include "idapbc/expr/builtins.hpp"

#include <algorithm>
#include <cctype>
#include <fmt/format.h>

#include <functional>
#include <optional>
#include <sstream>

#include "idapbc/core/errors.hpp"
#include "idapbc/core/suggest.hpp"

namespace idapbc::expr {

namespace {

enum class Tok { number, name, op, lparen, rparen, comma, end };

struct Token {
  Tok kind;
  std::string text;
  std::size_t pos;
};

using Builtin = GiNaC::ex (*)(const GiNaC::ex&);

#define IDAPBC_BUILTIN_WRAPPER(n) \
  GiNaC::ex b_##n(const GiNaC::ex& x) { return GiNaC::n(x); }
IDAPBC_BUILTIN_FUNCTIONS(IDAPBC_BUILTIN_WRAPPER)
#undef IDAPBC_BUILTIN_WRAPPER

Builtin find_builtin(const std::string& n) {
#define IDAPBC_BUILTIN_ENTRY(n) {#n, b_##n},
  static const std::pair<const char*, Builtin> table[] = {IDAPBC_BUILTIN_FUNCTIONS(IDAPBC_BUILTIN_ENTRY)};
#undef IDAPBC_BUILTIN_ENTRY
  for (const auto& [name, f] : table)
    if (n == name) return f;
  return nullptr;
}

class Parser {
 public:
  Parser(const std::string& text, const SymbolTable& table, const SourceLocation& where,
         const ParseLimits& limits)
      : text_(text), table_(table), where_(where), limits_(limits) {}

  GiNaC::ex run() {
    if (text_.size() > limits_.max_length)
      throw errors::expression_too_long(at(0), limits_.max_length);
    tokenize();
    if (tokens_[0].kind == Tok::end) throw errors::expr_syntax(at(0), "empty expression");
    GiNaC::ex e = sum(0);
    if (peek().kind != Tok::end) unexpected(peek());
    return e;
  }

  SourceLocation at(std::size_t pos) const {
    SourceLocation l = where_;
    for (std::size_t k = 0; k < pos && k < text_.size(); ++k) {
      if (text_[k] == '\n') {
        ++l.line;
        l.column = 1;
      } else {
        ++l.column;
      }
    }
    return l;
  }

 private:
  void tokenize() {
    std::size_t i = 0;
    const std::size_t n = text_.size();
    while (i < n) {
      char c = text_[i];
      if (std::isspace(static_cast<unsigned char>(c))) {
        ++i;
      } else if (std::isdigit(static_cast<unsigned char>(c)) ||
                 (c == '.' && i + 1 < n && std::isdigit(static_cast<unsigned char>(text_[i + 1])))) {
        std::size_t s = i;
        while (i < n && std::isdigit(static_cast<unsigned char>(text_[i]))) ++i;
        if (i < n && text_[i] == '.') {
          ++i;
          while (i < n && std::isdigit(static_cast<unsigned char>(text_[i]))) ++i;
        }
        if (i < n && (text_[i] == 'e' || text_[i] == 'E')) {
          std::size_t k = i + 1;
          if (k < n && (text_[k] == '+' || text_[k] == '-')) ++k;
          if (k < n && std::isdigit(static_cast<unsigned char>(text_[k]))) {
            i = k;
            while (i < n && std::isdigit(static_cast<unsigned char>(text_[i]))) ++i;
          }
        }
        tokens_.push_back({Tok::number, text_.substr(s, i - s), s});
      } else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
        std::size_t s = i;
        while (i < n && (std::isalnum(static_cast<unsigned char>(text_[i])) || text_[i] == '_')) ++i;
        tokens_.push_back({Tok::name, text_.substr(s, i - s), s});
      } else if (c == '*' && i + 1 < n && text_[i + 1] == '*') {
        throw errors::expr_syntax(at(i), "'**' is not an operator; write powers with '^'");
      } else if (c == '+' || c == '-' || c == '*' || c == '/' || c == '^') {
        tokens_.push_back({Tok::op, std::string(1, c), i++});
      } else if (c == '(') {
        tokens_.push_back({Tok::lparen, "(", i++});
      } else if (c == ')') {
        tokens_.push_back({Tok::rparen, ")", i++});
      } else if (c == ',') {
        tokens_.push_back({Tok::comma, ",", i++});
      } else {
        if (auto look_alike = ascii_look_alike(i))
          throw errors::expr_syntax(at(i), *look_alike);
        std::string shown = (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f)
                                ? "non-ASCII or control character"
                                : "character '" + std::string(1, c) + "'";
        throw errors::expr_syntax(at(i), "unexpected " + shown + " in expression");
      }
    }
    tokens_.push_back({Tok::end, "", n});
  }

  // A Unicode character that stands for an ASCII operator (text pasted from a paper or a word
  // processor), named with its fix; nullopt otherwise.
  std::optional<std::string> ascii_look_alike(std::size_t i) const {
    static const struct {
      const char* utf8;
      const char* name;
      const char* fix;
    } table[] = {
        {"\u2212", "U+2212 MINUS SIGN", "-"},       {"\u2013", "U+2013 EN DASH", "-"},
        {"\u2014", "U+2014 EM DASH", "-"},          {"\u00d7", "U+00D7 MULTIPLICATION SIGN", "*"},
        {"\u22c5", "U+22C5 DOT OPERATOR", "*"},     {"\u00b7", "U+00B7 MIDDLE DOT", "*"},
        {"\u2217", "U+2217 ASTERISK OPERATOR", "*"}, {"\u00f7", "U+00F7 DIVISION SIGN", "/"},
        {"\u2215", "U+2215 DIVISION SLASH", "/"},   {"\u00b2", "U+00B2 SUPERSCRIPT TWO", "^2"},
        {"\u00b3", "U+00B3 SUPERSCRIPT THREE", "^3"}, {"\u03c0", "U+03C0 GREEK SMALL LETTER PI", "Pi"},
        {"\u00a0", "U+00A0 NO-BREAK SPACE", "a space"},
    };
    for (const auto& t : table) {
      const std::string u = t.utf8;
      if (text_.compare(i, u.size(), u) == 0)
        return fmt::format("'{}' ({}) in expression: write {}", u, t.name,
                           std::string(t.fix) == "a space" ? "a space" : "'" + std::string(t.fix) + "'");
    }
    return std::nullopt;
  }

  const Token& peek() const { return tokens_[next_]; }
  const Token& take() { return tokens_[next_++]; }
  bool is_op(char c) const { return peek().kind == Tok::op && peek().text[0] == c; }

  [[noreturn]] void unexpected(const Token& t) const {
    if (t.kind == Tok::end) throw errors::expr_syntax(at(t.pos), "unexpected end of expression");
    throw errors::expr_syntax(at(t.pos), "unexpected '" + t.text + "'");
  }

  void enter(int depth, std::size_t pos) const {
    if (depth > limits_.max_depth) throw errors::expression_too_deep(at(pos), limits_.max_depth);
  }

  // Runs a GiNaC operation, turning its exceptions into located errors.
  GiNaC::ex guarded(std::size_t pos, const std::string& what,
                    const std::function<GiNaC::ex()>& op) const {
    try {
      return op();
    } catch (const GiNaC::pole_error& e) {
      if (std::string(e.what()).find("division by zero") != std::string::npos)
        throw errors::division_by_zero(at(pos));
      throw errors::undefined_value(at(pos), what);
    } catch (const std::overflow_error&) {
      throw errors::division_by_zero(at(pos));
    } catch (const std::domain_error&) {
      throw errors::undefined_value(at(pos), what);
    }
  }

  // `depth` counts open parentheses, signs, exponents and calls.
  GiNaC::ex sum(int depth) {
    GiNaC::ex e = product(depth);
    while (is_op('+') || is_op('-')) {
      char op = take().text[0];
      GiNaC::ex r = product(depth);
      e = op == '+' ? e + r : e - r;
    }
    return e;
  }

  GiNaC::ex product(int depth) {
    GiNaC::ex e = unary(depth);
    while (is_op('*') || is_op('/')) {
      const Token& t = take();
      GiNaC::ex r = unary(depth);
      if (t.text[0] == '*') {
        e = e * r;
      } else {
        if (r.is_zero()) throw errors::division_by_zero(at(t.pos));
        e = guarded(t.pos, "the quotient", [&] { return e / r; });
      }
      check_numbers(e, t.pos);
    }
    return e;
  }

  GiNaC::ex unary(int depth) {
    if (is_op('-') || is_op('+')) {
      const Token& t = take();
      enter(depth + 1, t.pos);
      GiNaC::ex e = unary(depth + 1);
      return t.text[0] == '-' ? -e : e;
    }
    return power(depth);
  }

  GiNaC::ex power(int depth) {
    GiNaC::ex base = primary(depth);
    if (!is_op('^')) return base;
    const Token& t = take();
    enter(depth + 1, t.pos);
    std::size_t epos = peek().pos;
    GiNaC::ex expo = unary(depth + 1);
    check_exponent(expo, epos);
    check_power_size(base, expo, t.pos);
    if (base.is_zero() && GiNaC::is_a<GiNaC::numeric>(expo) &&
        !GiNaC::ex_to<GiNaC::numeric>(expo).is_positive())
      throw errors::division_by_zero(at(t.pos));
    GiNaC::ex e = guarded(t.pos, "the power", [&] { return GiNaC::pow(base, expo); });
    check_numbers(e, t.pos);
    return e;
  }

  void check_exponent(const GiNaC::ex& expo, std::size_t pos) const {
    if (!GiNaC::is_a<GiNaC::numeric>(expo)) return;
    const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(expo);
    const GiNaC::numeric lim(limits_.max_exponent);
    bool big = !n.is_rational() || GiNaC::abs(n.numer()) > lim || GiNaC::abs(n.denom()) > lim;
    if (big) {
      std::ostringstream os;
      os << n;
      std::string s = os.str();
      if (s.size() > 40) s = s.substr(0, 20) + "...";
      throw errors::exponent_too_large(at(pos), s, limits_.max_exponent);
    }
  }

  // GiNaC computes with numbers at once: it raises them (and a product's
  // numeric factor) to integer powers, and multiplies numeric factors into
  // a product's coefficient or a sum's terms. So ((99^100)^100)^100 or
  // 99^100*99^100*... would build numbers of millions of digits before any
  // limit saw them. Numbers computed at the top two levels of a product or
  // power (the only places GiNaC combines them) are limited to
  // max_value_digits, and a power that would surely exceed it is refused
  // before it is computed.
  void check_power_size(const GiNaC::ex& base, const GiNaC::ex& expo, std::size_t pos) const {
    if (!GiNaC::is_a<GiNaC::numeric>(expo)) return;
    const GiNaC::numeric k = GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(expo).numer());
    // A number of b bits is at least 2^(b-1); its k-th power at least 2^(k(b-1)).
    long b = max_bits(base, -1);
    if (b > 1 && k.to_double() * static_cast<double>(b - 1) >
                     3.3219281 * static_cast<double>(limits_.max_value_digits))
      throw errors::number_too_long(at(pos), limits_.max_value_digits);
  }

  void check_numbers(const GiNaC::ex& e, std::size_t pos, int depth = 2) {
    if (GiNaC::is_a<GiNaC::numeric>(e)) {
      const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(e);
      for (const GiNaC::numeric& part : {n.real(), n.imag()})
        if (part.is_rational() && (too_long(part.numer()) || too_long(part.denom())))
          throw errors::number_too_long(at(pos), limits_.max_value_digits);
      return;
    }
    if (depth == 0) return;
    for (std::size_t i = 0; i < e.nops(); ++i) check_numbers(e.op(i), pos, depth - 1);
  }

  // |n| >= 10^max_value_digits, decided by its bit length where it can be.
  bool too_long(const GiNaC::numeric& n) {
    const double bits = static_cast<double>(n.int_length());
    const double limit = 3.3219281 * static_cast<double>(limits_.max_value_digits);
    if (bits < limit - 1) return false;
    if (bits > limit + 1) return true;
    if (!value_limit_)
      value_limit_ = GiNaC::ex_to<GiNaC::numeric>(GiNaC::pow(GiNaC::numeric(10), limits_.max_value_digits));
    return GiNaC::abs(n) >= *value_limit_;
  }

  // The largest bit length of a numerator or denominator among the numbers
  // of `e`, down to `depth` levels (-1: all).
  static long max_bits(const GiNaC::ex& e, int depth) {
    if (GiNaC::is_a<GiNaC::numeric>(e)) {
      const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(e);
      long bits = 0;
      for (const GiNaC::numeric& part : {n.real(), n.imag()})
        if (part.is_rational())
          bits = std::max<long>({bits, part.numer().int_length(), part.denom().int_length()});
      return bits;
    }
    long bits = 0;
    if (depth == 0) return bits;
    for (std::size_t i = 0; i < e.nops(); ++i) bits = std::max(bits, max_bits(e.op(i), depth - 1));
    return bits;
  }

  GiNaC::ex number(const Token& t) const {
    const std::string& s = t.text;
    std::size_t epos = s.find_first_of("eE");
    std::string mant = s.substr(0, epos);
    long exp10 = 0;
    if (epos != std::string::npos) {
      std::string ex = s.substr(epos + 1);
      if (ex.size() > 6) throw errors::number_too_long(at(t.pos), limits_.max_digits);
      exp10 = std::stol(ex);
    }
    std::string digits;
    std::size_t dot = mant.find('.');
    if (dot != std::string::npos) {
      digits = mant.substr(0, dot) + mant.substr(dot + 1);
      exp10 -= static_cast<long>(mant.size() - dot - 1);
    } else {
      digits = mant;
    }
    if (digits.size() > limits_.max_digits ||
        std::labs(exp10) > static_cast<long>(limits_.max_digits))
      throw errors::number_too_long(at(t.pos), limits_.max_digits);
    std::size_t nz = digits.find_first_not_of('0');
    digits = nz == std::string::npos ? "0" : digits.substr(nz);
    GiNaC::numeric v(digits.c_str());
    return v * GiNaC::pow(GiNaC::numeric(10), GiNaC::numeric(exp10));
  }

  GiNaC::ex primary(int depth) {
    const Token& t = take();
    switch (t.kind) {
      case Tok::number:
        return number(t);
      case Tok::lparen: {
        enter(depth + 1, t.pos);
        GiNaC::ex e = sum(depth + 1);
        if (peek().kind != Tok::rparen) {
          if (peek().kind == Tok::end)
            throw errors::expr_syntax(at(t.pos), "unbalanced '(': missing ')'");
          unexpected(peek());
        }
        take();
        return e;
      }
      case Tok::name:
        return name(t, depth);
      default:
        unexpected(t);
    }
  }

  std::vector<GiNaC::ex> arguments(int depth) {
    const Token& open = take();  // '('
    enter(depth + 1, open.pos);
    std::vector<GiNaC::ex> args;
    if (peek().kind == Tok::rparen) {
      take();
      return args;
    }
    while (true) {
      args.push_back(sum(depth + 1));
      if (peek().kind == Tok::comma) {
        take();
        continue;
      }
      if (peek().kind == Tok::rparen) {
        take();
        return args;
      }
      if (peek().kind == Tok::end)
        throw errors::expr_syntax(at(open.pos), "unbalanced '(': missing ')'");
      unexpected(peek());
    }
  }

  GiNaC::ex name(const Token& t, int depth) {
    const std::string& n = t.text;
    bool call = peek().kind == Tok::lparen;
    if (n == "Pi") {
      if (call) throw errors::not_a_function(at(t.pos), n);
      return GiNaC::Pi;
    }
    if (n == "diff") return derivative(t, depth);
    if (Builtin f = find_builtin(n)) {
      if (!call) throw errors::missing_arguments(at(t.pos), n);
      auto args = arguments(depth);
      if (args.size() != 1) throw errors::arity(at(t.pos), n, 1, args.size());
      std::ostringstream shown;
      shown << n << "(" << args[0] << ")";
      std::string what = shown.str();
      if (what.size() > 60) what = n + "(...)";
      return guarded(t.pos, what, [&] { return f(args[0]); });
    }
    const NameEntry* e = table_.find(n);
    if (!e) {
      if (call) throw errors::unknown_function(at(t.pos), n, closest(n, function_names()));
      throw errors::unknown_symbol(at(t.pos), n, closest(n, table_.names()));
    }
    if (e->kind == NameKind::function) {
      if (!call) throw errors::missing_arguments(at(t.pos), n);
      auto args = arguments(depth);
      if (args.size() != e->arity) throw errors::arity(at(t.pos), n, e->arity, args.size());
      return GiNaC::function(e->serial, GiNaC::exvector(args.begin(), args.end()));
    }
    if (call) throw errors::not_a_function(at(t.pos), n);
    return e->value;
  }

  // diff(f, i, j, ...)(args): the derivative of the unknown function f by its arguments i, j,
  // ... (1-based), at args; the form in which every output prints derivatives.
  GiNaC::ex derivative(const Token& t, int depth) {
    auto bad = [&](const std::string& why) {
      return errors::expr_syntax(at(t.pos), "diff(f, i, ...)(args) " + why);
    };
    if (peek().kind != Tok::lparen) throw errors::missing_arguments(at(t.pos), "diff");
    take();
    const Token& f = take();
    const NameEntry* e = f.kind == Tok::name ? table_.find(f.text) : nullptr;
    if (!e || e->kind != NameKind::function) throw bad("needs an unknown function as its first argument");
    GiNaC::paramset by;
    while (peek().kind == Tok::comma) {
      take();
      const Token& k = take();
      if (k.kind != Tok::number || k.text.find_first_not_of("0123456789") != std::string::npos)
        throw bad("needs the positions of the arguments, 1, 2, ...");
      const unsigned long i = k.text.size() > 3 ? 0 : std::stoul(k.text);
      if (i < 1 || i > e->arity) throw bad(fmt::format("'{}' has {} argument(s), not {}", f.text, e->arity, k.text));
      by.insert(static_cast<unsigned>(i - 1));
    }
    if (by.empty()) throw bad("needs at least one argument position");
    if (peek().kind != Tok::rparen) throw bad("needs ')' after the positions");
    take();
    if (peek().kind != Tok::lparen) throw bad("needs the arguments: diff(f, 1)(x)");
    auto args = arguments(depth);
    if (args.size() != e->arity) throw errors::arity(at(f.pos), f.text, e->arity, args.size());
    return GiNaC::fderivative(e->serial, by, GiNaC::exvector(args.begin(), args.end()));
  }

  std::vector<std::string> function_names() const {
    std::vector<std::string> out(std::begin(kBuiltinFunctions), std::end(kBuiltinFunctions));
    for (const auto& [n, e] : table_.entries())
      if (e.kind == NameKind::function) out.push_back(n);
    return out;
  }

  const std::string& text_;
  const SymbolTable& table_;
  SourceLocation where_;
  ParseLimits limits_;
  std::vector<Token> tokens_;
  std::size_t next_ = 0;
  std::optional<GiNaC::numeric> value_limit_;  // 10^max_value_digits, made when needed
};

// Counts tree nodes up to `cap`; reports oversize exponents.
struct LimitWalker {
  const ParseLimits& limits;
  const SourceLocation& where;
  std::size_t count = 0;

  void walk(const GiNaC::ex& e) {
    if (++count > limits.max_nodes) throw errors::expression_too_large(where, limits.max_nodes);
    if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1))) {
      const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(e.op(1));
      const GiNaC::numeric lim(limits.max_exponent);
      if (!n.is_rational() || GiNaC::abs(n.numer()) > lim || GiNaC::abs(n.denom()) > lim) {
        std::ostringstream os;
        os << n;
        throw errors::exponent_too_large(where, os.str().substr(0, 40), limits.max_exponent);
      }
    }
    for (std::size_t i = 0; i < e.nops(); ++i) walk(e.op(i));
  }
};

}  // namespace

GiNaC::ex parse(const std::string& text, const SymbolTable& table, const SourceLocation& where,
                const ParseLimits& limits) {
  Parser p(text, table, where, limits);
  GiNaC::ex e = p.run();
  check_limits(e, where, limits);
  return e;
}

void check_limits(const GiNaC::ex& e, const SourceLocation& where, const ParseLimits& limits) {
  LimitWalker w{limits, where};
  w.walk(e);
}

}  // namespace idapbc::expr

// The spec reader: YAML and JSON (both through yaml-cpp, so both give
// positions), strict about structure: every key known, no duplicates,
// every identifier declared, every expression parsed at its location.
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <string_view>
#include <map>
#include <set>
#include <sstream>

#include "idapbc/core/errors.hpp"
#include "idapbc/core/suggest.hpp"
#include "idapbc/expr/parse.hpp"
#include "idapbc/spec/spec.hpp"

namespace idapbc::spec {

std::string describe(Kind kind) {
  switch (kind) {
    case Kind::pch: return "port-Hamiltonian";
    case Kind::mechanical: return "mechanical";
    case Kind::pde: return "pde";
  }
  return "";
}

std::string id(Kind kind) {
  switch (kind) {
    case Kind::pch: return "pch";
    case Kind::mechanical: return "mechanical";
    case Kind::pde: return "pde";
  }
  return "";
}

GiNaC::matrix Matrix::to_ginac() const {
  GiNaC::matrix m(static_cast<unsigned>(nrows()), static_cast<unsigned>(ncols()));
  for (std::size_t i = 0; i < nrows(); ++i)
    for (std::size_t j = 0; j < rows[i].size() && j < ncols(); ++j)
      m(static_cast<unsigned>(i), static_cast<unsigned>(j)) = rows[i][j].value;
  return m;
}

namespace {

constexpr int kMaxNesting = 64;
constexpr std::size_t kMaxCoordinates = 32;  // states, q or pde variables
// Expression and name text read per spec. Without aliases it is at most the file
// (1 MiB); a YAML alias repeats a node without repeating its text, so
// [&r [x1, x1, ...], *r, *r, ...] asks for quadratically many parses.
constexpr std::size_t kMaxExpanded = 1 << 20;

using Keys = std::vector<std::string>;

const Keys kTopKeys = {"name", "title", "source", "parameters", "assume", "let", "unknowns",
                       "states", "H", "J", "R", "g", "design", "mechanical", "pde", "expect", "latex"};
const Keys kMechanicalKeys = {"q", "p", "M", "V", "G"};
const Keys kPdeKeys = {"variables", "unknown", "equations"};
const Keys kEquationKeys = {"coefficients", "rhs"};
const Keys kDesignKeys = {"J_d", "R_d", "M_d", "Md_Minv", "equilibrium", "Phi", "Kv", "tune", "kappa"};
const Keys kAssumeKeys = {"positive", "nonzero"};
const Keys kExpectKeys = {"status", "invariants", "assignable"};

std::string type_name(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "null";
    case YAML::NodeType::Scalar: return "a scalar";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    default: return "undefined";
  }
}

// Rejects documents nested too deeply before yaml-cpp recurses into them.
// Counts flow brackets and block levels (indentation and "- " items; the
// root map is level 0), skipping quoted text, comments and block scalars.
class NestingScanner {
 public:
  explicit NestingScanner(const SourceText& src) : src_(src) {}

  void run() {
    std::size_t i = 0, n = src_.text.size();
    while (i < n) {
      std::size_t e = src_.text.find('\n', i);
      if (e == std::string::npos) e = n;
      line(std::string_view(src_.text).substr(i, e - i));
      ++line_no_;
      i = e + 1;
    }
  }

 private:
  void fail(std::size_t col) const {
    throw errors::nesting_too_deep({src_.file, line_no_, static_cast<int>(col) + 1, ""}, kMaxNesting);
  }

  void line(std::string_view l) {
    std::size_t indent = l.find_first_not_of(' ');
    bool blank = indent == std::string_view::npos || l[indent] == '#' || l[indent] == '\r';
    std::size_t pos = 0;
    if (quote_ == 0 && flow_ == 0 && !blank) {
      if (scalar_parent_ >= 0 && static_cast<long>(indent) > scalar_parent_) return;  // block scalar text
      scalar_parent_ = -1;
      while (!indents_.empty() && indents_.back() > indent) indents_.pop_back();
      if (indents_.empty() || indent > indents_.back()) indents_.push_back(indent);
      int depth = static_cast<int>(indents_.size()) - 1;
      if (depth > kMaxNesting) fail(indent);
      pos = indent;
      // "- - - x": each item marker opens one more level.
      int k = 0;
      while (pos + 1 <= l.size() && l[pos] == '-' && (pos + 1 == l.size() || l[pos + 1] == ' ')) {
        if (depth + k > kMaxNesting) fail(pos);
        ++k;
        pos += 2;
        while (pos < l.size() && l[pos] == ' ') ++pos;
      }
      block_depth_ = depth + k;
    } else if (blank && quote_ == 0) {
      return;
    }
    char prev = 0;  // previous non-space character on this line
    for (std::size_t c = pos; c < l.size(); ++c) {
      char ch = l[c];
      if (quote_ == '"') {
        if (ch == '\\') ++c;
        else if (ch == '"') quote_ = 0;
        continue;
      }
      if (quote_ == '\'') {
        if (ch == '\'' && c + 1 < l.size() && l[c + 1] == '\'') ++c;
        else if (ch == '\'') quote_ = 0;
        continue;
      }
      if (ch == '#' && (c == 0 || l[c - 1] == ' ' || l[c - 1] == '\t')) break;
      if ((ch == '"' || ch == '\'') &&
          (prev == 0 || prev == ':' || prev == '[' || prev == '{' || prev == ',' || prev == '-' ||
           prev == '?')) {
        quote_ = ch;
      } else if (ch == '[' || ch == '{') {
        if (block_depth_ + ++flow_ > kMaxNesting) fail(c);
      } else if ((ch == ']' || ch == '}') && flow_ > 0) {
        --flow_;
      }
      if (ch != ' ' && ch != '\t') prev = ch;
    }
    // A line ending in a block scalar indicator: the following, more
    // indented lines are text.
    if (quote_ == 0 && flow_ == 0) {
      std::string_view t = l.substr(0, l.find(" #"));
      while (!t.empty() && (t.back() == ' ' || t.back() == '\r')) t.remove_suffix(1);
      while (!t.empty() && (t.back() == '-' || t.back() == '+' || std::isdigit(static_cast<unsigned char>(t.back()))))
        t.remove_suffix(1);
      if (!t.empty() && (t.back() == '|' || t.back() == '>') && t.size() >= 2 &&
          (t[t.size() - 2] == ' ' || t[t.size() - 2] == ':'))
        scalar_parent_ = static_cast<long>(indent == std::string_view::npos ? 0 : indent);
    }
  }

  const SourceText& src_;
  int line_no_ = 1;
  std::vector<std::size_t> indents_;
  int block_depth_ = 0;
  int flow_ = 0;
  char quote_ = 0;
  long scalar_parent_ = -1;
};

void check_nesting(const SourceText& src) { NestingScanner(src).run(); }

struct Entry {
  std::string key;
  YAML::Node key_node;
  YAML::Node value;
  std::string path;
};

class Reader {
 public:
  Reader(const SourceText& src, Spec& spec) : src_(src), spec_(spec) {}

  SourceLocation loc(const YAML::Node& n, const std::string& path) const {
    if (n.IsNull())
      if (auto k = key_locs_.find(path); k != key_locs_.end()) return k->second;
    YAML::Mark m = n.Mark();
    if (m.is_null()) return {src_.file, 1, 1, path.empty() ? "/" : path};
    return {src_.file, m.line + 1, m.column + 1, path.empty() ? "/" : path};
  }

  // Where the text of a scalar starts (after an opening quote).
  SourceLocation text_loc(const YAML::Node& n, const std::string& path) const {
    SourceLocation l = loc(n, path);
    if (n.Tag() == "!") ++l.column;
    return l;
  }

  // The entries of a map in document order; rejects duplicates and keys not in `allowed`.
  std::vector<Entry> entries(const YAML::Node& n, const std::string& path, const std::string& what,
                             const Keys* allowed) {
    if (!n.IsMap()) throw errors::wrong_type(loc(n, path), what, "a map", type_name(n));
    std::vector<Entry> out;
    std::map<std::string, int> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const YAML::Node k = it->first;
      std::string sub = path + "/";
      if (!k.IsScalar()) throw errors::wrong_type(loc(k, path), "a key of " + what, "a name", type_name(k));
      std::string key = k.Scalar();
      sub += key;
      if (auto s = seen.find(key); s != seen.end())
        throw errors::duplicate_key(loc(k, sub), key, s->second);
      seen[key] = k.Mark().line + 1;
      if (allowed && std::find(allowed->begin(), allowed->end(), key) == allowed->end())
        throw errors::unknown_key(loc(k, sub), key, closest(key, *allowed));
      key_locs_.emplace(sub, loc(k, sub));
      out.push_back({key, k, it->second, sub});
    }
    return out;
  }

  std::string scalar(const YAML::Node& n, const std::string& path, const std::string& what) {
    if (!n.IsScalar()) throw errors::wrong_type(loc(n, path), what, "a string", type_name(n));
    return n.Scalar();
  }

  std::vector<std::pair<std::string, SourceLocation>> names(const YAML::Node& n,
                                                            const std::string& path,
                                                            const std::string& what) {
    if (!n.IsSequence())
      throw errors::wrong_type(loc(n, path), what, "a list of names", type_name(n));
    std::vector<std::pair<std::string, SourceLocation>> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
      std::string p = fmt::format("{}/{}", path, i);
      const YAML::Node e = n[i];
      if (!e.IsScalar()) throw errors::wrong_type(loc(e, p), what, "a list of names", "a list containing " + type_name(e));
      spend(e, p);
      out.emplace_back(e.Scalar(), loc(e, p));
    }
    return out;
  }

  std::vector<GiNaC::symbol> declare_all(const YAML::Node& n, const std::string& path,
                                         const std::string& what, expr::NameKind kind) {
    std::vector<GiNaC::symbol> out;
    for (const auto& [name, where] : names(n, path, what))
      out.push_back(spec_.symbols.declare_symbol(name, kind, where));
    if (out.empty()) throw errors::bad_value(loc(n, path), fmt::format("'{}' must not be empty", what));
    // Matrices are n x n and eliminations cubic in n: a bound keeps every stage finite.
    if (kind != expr::NameKind::momentum && out.size() > kMaxCoordinates)
      throw errors::bad_value(loc(n, path), fmt::format("'{}' has {} names; at most {} are supported", what,
                                                        out.size(), kMaxCoordinates));
    return out;
  }

  Expr expression(const YAML::Node& n, const std::string& path, const std::string& what) {
    if (!n.IsScalar())
      throw errors::wrong_type(loc(n, path), what, "an expression", type_name(n));
    SourceLocation where = text_loc(n, path);
    spend(n, path);
    return {expr::parse(n.Scalar(), spec_.symbols, where), loc(n, path)};
  }

  // evalf, with a pole or a number beyond CLN's floats (exp(exp(exp(100)))
  // throws cln::runtime_exception "Out of virtual memory") as a located error.
  static GiNaC::ex evaluate(const GiNaC::ex& e, const SourceLocation& where, const std::string& what) {
    try {
      return GiNaC::evalf(e);
    } catch (const GiNaC::pole_error&) {
      throw errors::undefined_value(where, what);
    } catch (const std::runtime_error&) {
      throw errors::bad_value(where, fmt::format("{} is too large to evaluate", what));
    }
  }

  // Charges a scalar's text to the budget of parsed text (kMaxExpanded):
  // every expression and every name in a list.
  void spend(const YAML::Node& n, const std::string& path) {
    expanded_ += n.Scalar().size() + 1;
    if (expanded_ > kMaxExpanded) throw errors::expanded_too_large(loc(n, path), kMaxExpanded);
  }

  Matrix matrix(const YAML::Node& n, const std::string& path, const std::string& what,
                bool column_ok = false) {
    Matrix m;
    m.name = what;
    m.where = loc(n, path);
    if (!n.IsSequence())
      throw errors::wrong_type(m.where, what, "a matrix (a list of rows)", type_name(n));
    bool flat = n.size() > 0 && n[0].IsScalar();
    if (flat && !column_ok)
      throw errors::wrong_type(m.where, what, "a matrix (a list of rows)", "a flat list");
    for (std::size_t i = 0; i < n.size(); ++i) {
      std::string p = fmt::format("{}/{}", path, i);
      const YAML::Node row = n[i];
      std::vector<Expr> r;
      if (flat) {
        if (!row.IsScalar())
          throw errors::wrong_type(loc(row, p), what, "a column (a list of entries)", type_name(row));
        r.push_back(expression(row, p, what));
      } else {
        if (!row.IsSequence())
          throw errors::wrong_type(loc(row, p), what, "a matrix (a list of rows)",
                                   "a list containing " + type_name(row));
        for (std::size_t j = 0; j < row.size(); ++j)
          r.push_back(expression(row[j], fmt::format("{}/{}", p, j), what));
      }
      if (!m.rows.empty() && r.size() != m.rows[0].size())
        throw errors::matrix_shape(loc(row, p),
                                   fmt::format("row {} of '{}' has {} entries, but row 1 has {}",
                                               i + 1, what, r.size(), m.rows[0].size()));
      m.rows.push_back(std::move(r));
    }
    if (m.rows.empty() || m.ncols() == 0)
      throw errors::matrix_shape(m.where, fmt::format("'{}' is empty", what));
    return m;
  }

  void read(const YAML::Node& root) {
    spec_.where = loc(root, "");
    if (root.IsNull() || !root.IsDefined()) throw errors::empty_spec({src_.file, 1, 1, ""});
    if (!root.IsMap()) throw errors::wrong_type(loc(root, ""), "the spec", "a map", type_name(root));
    std::map<std::string, Entry> top;
    for (auto& e : entries(root, "", "the spec", &kTopKeys)) top.emplace(e.key, e);
    auto has = [&](const char* k) { return top.count(k) > 0; };

    if (!has("name")) throw errors::missing_key(loc(root, ""), "name");
    spec_.name = scalar(top.at("name").value, "/name", "name");
    if (spec_.name.empty() || spec_.name.find_first_of("/\\ \t\n") != std::string::npos)
      throw errors::bad_value(loc(top.at("name").value, "/name"),
                              "'name' must be a short id without spaces or slashes");
    if (has("title")) spec_.title = scalar(top.at("title").value, "/title", "title");
    if (has("source")) spec_.source = scalar(top.at("source").value, "/source", "source");

    // The problem kind.
    const Entry* kind_entry = nullptr;
    for (const char* k : {"states", "mechanical", "pde"}) {
      if (!has(k)) continue;
      const Entry& e = top.at(k);
      if (kind_entry) throw errors::conflicting_kind(loc(e.key_node, e.path), kind_entry->key, k);
      kind_entry = &e;
    }
    if (!kind_entry) throw errors::missing_kind(loc(root, ""));
    spec_.kind = kind_entry->key == "states" ? Kind::pch
                 : kind_entry->key == "mechanical" ? Kind::mechanical
                                                   : Kind::pde;
    if (spec_.kind != Kind::pch)
      for (const char* k : {"H", "J", "R", "g"})
        if (has(k))
          throw errors::key_not_allowed(loc(top.at(k).key_node, top.at(k).path), k,
                                        describe(spec_.kind));

    if (has("parameters")) read_parameters(top.at("parameters"));

    // Independent variables come before everything that may use them.
    std::map<std::string, Entry> mech, pde;
    if (spec_.kind == Kind::pch) {
      spec_.states = declare_all(top.at("states").value, "/states", "states", expr::NameKind::state);
    } else if (spec_.kind == Kind::mechanical) {
      const Entry& m = top.at("mechanical");
      for (auto& e : entries(m.value, m.path, "mechanical", &kMechanicalKeys)) mech.emplace(e.key, e);
      if (!mech.count("q")) throw errors::missing_key(loc(m.value, m.path), "q");
      spec_.q = declare_all(mech.at("q").value, mech.at("q").path, "q", expr::NameKind::state);
      if (mech.count("p")) {
        const Entry& p = mech.at("p");
        spec_.p = declare_all(p.value, p.path, "p", expr::NameKind::momentum);
        if (spec_.p.size() != spec_.q.size())
          throw errors::matrix_shape(loc(p.value, p.path),
                                     fmt::format("'p' must name {} momenta, one per coordinate, not {}",
                                                 spec_.q.size(), spec_.p.size()));
      } else {
        for (std::size_t i = 0; i < spec_.q.size(); ++i)
          spec_.p.push_back(spec_.symbols.declare_symbol(fmt::format("p{}", i + 1),
                                                         expr::NameKind::momentum, loc(m.key_node, m.path)));
      }
    } else {
      const Entry& d = top.at("pde");
      for (auto& e : entries(d.value, d.path, "pde", &kPdeKeys)) pde.emplace(e.key, e);
      if (!pde.count("variables")) throw errors::missing_key(loc(d.value, d.path), "variables");
      spec_.variables = declare_all(pde.at("variables").value, pde.at("variables").path,
                                    "variables", expr::NameKind::variable);
      std::string u = "u";
      SourceLocation uloc = loc(d.key_node, d.path);
      if (pde.count("unknown")) {
        u = scalar(pde.at("unknown").value, pde.at("unknown").path, "unknown");
        uloc = loc(pde.at("unknown").value, pde.at("unknown").path);
      }
      spec_.unknown = spec_.symbols.declare_symbol(u, expr::NameKind::unknown, uloc);
    }

    if (has("unknowns")) read_unknowns(top.at("unknowns"));
    if (has("assume")) read_assume(top.at("assume"));
    if (has("let")) read_lets(top.at("let"));

    if (spec_.kind == Kind::pch) {
      if (!has("H")) throw errors::missing_key(loc(root, ""), "H");
      if (!has("J")) throw errors::missing_key(loc(root, ""), "J");
      if (!has("g")) throw errors::missing_key(loc(root, ""), "g");
      spec_.H = expression(top.at("H").value, "/H", "H");
      spec_.J = matrix(top.at("J").value, "/J", "J");
      if (has("R")) {
        spec_.R = matrix(top.at("R").value, "/R", "R");
      } else {  // no dissipation
        spec_.R.name = "R";
        spec_.R.where = spec_.where;
        spec_.R.rows.assign(spec_.states.size(),
                            std::vector<Expr>(spec_.states.size(), Expr{0, spec_.where}));
      }
      spec_.g = matrix(top.at("g").value, "/g", "g", true);
    } else if (spec_.kind == Kind::mechanical) {
      const Entry& m = top.at("mechanical");
      for (const char* k : {"M", "V", "G"})
        if (!mech.count(k)) throw errors::missing_key(loc(m.value, m.path), k);
      spec_.M = matrix(mech.at("M").value, mech.at("M").path, "M");
      spec_.V = expression(mech.at("V").value, mech.at("V").path, "V");
      spec_.G = matrix(mech.at("G").value, mech.at("G").path, "G", true);
    } else {
      const Entry& d = top.at("pde");
      if (!pde.count("equations")) throw errors::missing_key(loc(d.value, d.path), "equations");
      read_equations(pde.at("equations"));
    }

    if (has("design")) read_design(top.at("design"));
    if (has("expect")) read_expect(top.at("expect"));
    if (has("latex")) read_latex(top.at("latex"));
  }

  // latex: name -> LaTeX, for the declared names (checked after every declaration).
  void read_latex(const Entry& e) {
    for (auto& l : entries(e.value, e.path, "latex", nullptr)) {
      if (!spec_.symbols.find(l.key))
        throw errors::unknown_symbol(loc(l.key_node, l.path), l.key, closest(l.key, spec_.symbols.names()));
      const std::string tex = scalar(l.value, l.path, "the LaTeX of '" + l.key + "'");
      if (tex.empty()) throw errors::bad_value(loc(l.value, l.path), fmt::format("the LaTeX of '{}' is empty", l.key));
      spec_.latex[l.key] = tex;
    }
  }

  void read_parameters(const Entry& e) {
    expr::SymbolTable constants;  // values may use numbers, Pi and functions only
    for (auto& p : entries(e.value, e.path, "parameters", nullptr)) {
      Parameter par;
      par.name = p.key;
      par.where = loc(p.key_node, p.path);
      par.symbol = spec_.symbols.declare_symbol(p.key, expr::NameKind::parameter, par.where);
      if (!p.value.IsNull()) {
        if (!p.value.IsScalar()) throw errors::parameter_not_numeric(loc(p.value, p.path), p.key);
        GiNaC::ex v;
        spend(p.value, p.path);
        try {
          v = expr::parse(p.value.Scalar(), constants, text_loc(p.value, p.path));
        } catch (const UserError& err) {
          if (err.id() == "unknown_symbol" || err.id() == "expression_syntax" ||
              err.id() == "unknown_function" || err.id() == "missing_arguments")
            throw errors::parameter_not_numeric(loc(p.value, p.path), p.key);
          throw;
        }
        GiNaC::ex f = evaluate(v, loc(p.value, p.path), fmt::format("the value of parameter '{}'", p.key));
        if (!GiNaC::is_a<GiNaC::numeric>(f) || !GiNaC::ex_to<GiNaC::numeric>(f).is_real())
          throw errors::parameter_not_numeric(loc(p.value, p.path), p.key);
        par.value = GiNaC::ex_to<GiNaC::numeric>(GiNaC::is_a<GiNaC::numeric>(v) ? v : f);
      }
      spec_.parameters.push_back(std::move(par));
    }
  }

  void read_unknowns(const Entry& e) {
    for (auto& u : entries(e.value, e.path, "unknowns", nullptr)) {
      UnknownFunction f;
      f.name = u.key;
      f.where = loc(u.key_node, u.path);
      for (const auto& [arg, where] : names(u.value, u.path, "the arguments of '" + u.key + "'")) {
        const expr::NameEntry* a = spec_.symbols.find(arg);
        if (!a) throw errors::unknown_symbol(where, arg, closest(arg, spec_.symbols.names()));
        if (a->kind != expr::NameKind::state && a->kind != expr::NameKind::variable &&
            a->kind != expr::NameKind::momentum)
          throw errors::bad_value(where, fmt::format("the arguments of '{}' must be states, but '{}' is {}",
                                                     u.key, arg, expr::describe(a->kind)));
        f.arguments.push_back(GiNaC::ex_to<GiNaC::symbol>(a->value));
      }
      spec_.symbols.declare_function(u.key, static_cast<unsigned>(f.arguments.size()), f.where);
      spec_.unknowns.push_back(std::move(f));
    }
  }

  void read_assume(const Entry& e) {
    for (auto& a : entries(e.value, e.path, "assume", &kAssumeKeys)) {
      auto& out = a.key == "positive" ? spec_.positive : spec_.nonzero;
      for (const auto& [n, where] : names(a.value, a.path, a.key)) {
        const expr::NameEntry* s = spec_.symbols.find(n);
        if (!s || !GiNaC::is_a<GiNaC::symbol>(s->value))
          throw errors::unknown_symbol(where, n, closest(n, spec_.symbols.names()));
        out.push_back(GiNaC::ex_to<GiNaC::symbol>(s->value));
      }
    }
  }

  void read_lets(const Entry& e) {
    for (auto& l : entries(e.value, e.path, "let", nullptr)) {
      Expr v = expression(l.value, l.path, l.key);
      spec_.symbols.declare_let(l.key, v.value, loc(l.key_node, l.path));
      spec_.lets.emplace_back(l.key, v);
    }
  }

  void read_equations(const Entry& e) {
    spec_.equations_where = loc(e.value, e.path);
    if (!e.value.IsSequence() || e.value.size() == 0)
      throw errors::wrong_type(loc(e.value, e.path), "equations", "a non-empty list of equations",
                               e.value.IsSequence() ? "an empty list" : type_name(e.value));
    for (std::size_t i = 0; i < e.value.size(); ++i) {
      std::string p = fmt::format("{}/{}", e.path, i);
      Equation eq;
      eq.where = loc(e.value[i], p);
      std::map<std::string, Entry> keys;
      for (auto& k : entries(e.value[i], p, "an equation", &kEquationKeys)) keys.emplace(k.key, k);
      if (!keys.count("coefficients")) throw errors::missing_key(eq.where, "coefficients");
      if (!keys.count("rhs")) throw errors::missing_key(eq.where, "rhs");
      const Entry& c = keys.at("coefficients");
      if (!c.value.IsSequence())
        throw errors::wrong_type(loc(c.value, c.path), "coefficients", "a list of expressions",
                                 type_name(c.value));
      for (std::size_t j = 0; j < c.value.size(); ++j)
        eq.coefficients.push_back(expression(c.value[j], fmt::format("{}/{}", c.path, j), "coefficient"));
      eq.rhs = expression(keys.at("rhs").value, keys.at("rhs").path, "rhs");
      spec_.equations.push_back(std::move(eq));
    }
  }

  void read_design(const Entry& e) {
    for (auto& d : entries(e.value, e.path, "design", &kDesignKeys)) {
      bool pch_only = d.key == "J_d" || d.key == "R_d";
      bool mech_only = d.key == "M_d" || d.key == "Md_Minv" || d.key == "Kv";
      if ((pch_only && spec_.kind != Kind::pch) || (mech_only && spec_.kind != Kind::mechanical) ||
          (spec_.kind == Kind::pde && d.key != "Phi"))
        throw errors::key_not_allowed(loc(d.key_node, d.path), d.key, describe(spec_.kind));
      if (d.key == "J_d") spec_.J_d = matrix(d.value, d.path, "J_d");
      else if (d.key == "R_d") spec_.R_d = matrix(d.value, d.path, "R_d");
      else if (d.key == "M_d") spec_.M_d = matrix(d.value, d.path, "M_d");
      else if (d.key == "Md_Minv") spec_.Md_Minv = matrix(d.value, d.path, "Md_Minv");
      else if (d.key == "Kv") {
        if (d.value.IsScalar()) {
          Matrix k;
          k.name = "Kv";
          k.where = loc(d.value, d.path);
          k.rows = {{expression(d.value, d.path, "Kv")}};
          spec_.Kv = k;
        } else {
          spec_.Kv = matrix(d.value, d.path, "Kv");
        }
      } else if (d.key == "Phi") {
        spec_.Phi = Text{scalar(d.value, d.path, "Phi"), text_loc(d.value, d.path)};
      } else if (d.key == "equilibrium") {
        read_equilibrium(d);
      } else if (d.key == "tune") {
        read_tune(d);
      } else if (d.key == "kappa") {
        spec_.kappa = number(d.value, d.path, "kappa");
        spec_.kappa_where = loc(d.value, d.path);
        if (!spec_.kappa->is_positive())
          throw errors::bad_value(spec_.kappa_where, "'kappa' must be positive");
      }
    }
    if (spec_.M_d && spec_.Md_Minv)
      throw errors::conflicting_design(key_locs_.at(e.path + "/Md_Minv"), "M_d", "Md_Minv");
  }

  // A real number: digits, Pi, functions of them (as a parameter's value).
  GiNaC::numeric number(const YAML::Node& n, const std::string& path, const std::string& what) {
    if (!n.IsScalar()) throw errors::wrong_type(loc(n, path), what, "a number", type_name(n));
    expr::SymbolTable constants;
    spend(n, path);
    GiNaC::ex v;
    try {
      v = expr::parse(n.Scalar(), constants, text_loc(n, path));
    } catch (const UserError& err) {
      if (err.id() == "unknown_symbol" || err.id() == "expression_syntax" || err.id() == "unknown_function" ||
          err.id() == "missing_arguments")
        throw errors::wrong_type(loc(n, path), what, "a number", "an expression");
      throw;
    }
    GiNaC::ex f = evaluate(v, loc(n, path), what);
    if (!GiNaC::is_a<GiNaC::numeric>(f) || !GiNaC::ex_to<GiNaC::numeric>(f).is_real())
      throw errors::wrong_type(loc(n, path), what, "a real number", "an expression");
    return GiNaC::ex_to<GiNaC::numeric>(GiNaC::is_a<GiNaC::numeric>(v) ? v : f);
  }

  // design.tune: parameter -> [lo, hi].
  void read_tune(const Entry& d) {
    for (auto& t : entries(d.value, d.path, "tune", nullptr)) {
      const SourceLocation where = loc(t.key_node, t.path);
      const expr::NameEntry* s = spec_.symbols.find(t.key);
      if (!s) throw errors::unknown_symbol(where, t.key, closest(t.key, spec_.symbols.names()));
      if (s->kind != expr::NameKind::parameter)
        throw errors::bad_value(where, fmt::format("'{}' under 'tune' must be a parameter, but it is {}", t.key,
                                                   expr::describe(s->kind)));
      const std::string what = fmt::format("the range of '{}'", t.key);
      if (!t.value.IsSequence() || t.value.size() != 2)
        throw errors::wrong_type(loc(t.value, t.path), what, "a list [lo, hi]",
                                 t.value.IsSequence() ? fmt::format("a list of {}", t.value.size()) : type_name(t.value));
      Tuned tuned{GiNaC::ex_to<GiNaC::symbol>(s->value), number(t.value[0], t.path + "/0", what),
                  number(t.value[1], t.path + "/1", what), where};
      if (!(tuned.lo < tuned.hi))
        throw errors::bad_value(loc(t.value, t.path), fmt::format("{} must have lo < hi", what));
      spec_.tune.push_back(std::move(tuned));
    }
  }

  void read_equilibrium(const Entry& d) {
    spec_.equilibrium_where = loc(d.value, d.path);
    const auto& coords = spec_.kind == Kind::pch ? spec_.states : spec_.q;
    std::set<std::string> given;
    for (auto& a : entries(d.value, d.path, "equilibrium", nullptr)) {
      const expr::NameEntry* s = spec_.symbols.find(a.key);
      bool ok = s && GiNaC::is_a<GiNaC::symbol>(s->value) &&
                std::find(coords.begin(), coords.end(), s->value) != coords.end();
      if (!ok && s)
        throw errors::not_a_state(loc(a.key_node, a.path), a.key, expr::describe(s->kind));
      if (!ok) {
        std::vector<std::string> cand;
        for (const auto& c : coords) cand.push_back(c.get_name());
        throw errors::unknown_key(loc(a.key_node, a.path), a.key, closest(a.key, cand));
      }
      Expr v = expression(a.value, a.path, a.key);
      for (const auto& c : coords)
        if (v.value.has(c))
          throw errors::state_dependent(v.where, fmt::format("the equilibrium value of '{}' must not depend on the states", a.key));
      GiNaC::exmap values;
      for (const auto& p : spec_.parameters)
        if (p.value) values[p.symbol] = *p.value;
      const std::string what = fmt::format("the equilibrium value of '{}'", a.key);
      GiNaC::ex at_values;
      try {
        at_values = v.value.subs(values);
      } catch (const GiNaC::pole_error&) {
        throw errors::undefined_value(v.where, what);
      }
      GiNaC::ex f = evaluate(at_values, v.where, what);
      if (GiNaC::is_a<GiNaC::numeric>(f) && !GiNaC::ex_to<GiNaC::numeric>(f).is_real()) {
        std::ostringstream os;
        os << at_values;
        throw errors::bad_value(v.where, fmt::format("{} must be real, not {}", what, os.str()));
      }
      given.insert(a.key);
      spec_.equilibrium.push_back({GiNaC::ex_to<GiNaC::symbol>(s->value), v});
    }
    for (const auto& c : coords)
      if (!given.count(c.get_name())) throw errors::missing_key(spec_.equilibrium_where, c.get_name());
  }

  void read_expect(const Entry& e) {
    for (auto& x : entries(e.value, e.path, "expect", &kExpectKeys)) {
      if (x.key == "status") {
        spec_.expect.status = scalar(x.value, x.path, "status");
      } else if (x.key == "assignable") {
        try {
          spec_.expect.assignable = x.value.as<bool>();
        } catch (const YAML::Exception&) {
          throw errors::wrong_type(loc(x.value, x.path), "assignable", "true or false",
                                   x.value.IsScalar() ? "'" + x.value.Scalar() + "'" : type_name(x.value));
        }
      } else {
        try {
          spec_.expect.invariants = x.value.as<int>();
        } catch (const YAML::Exception&) {
          throw errors::wrong_type(loc(x.value, x.path), "invariants", "an integer",
                                   x.value.IsScalar() ? "'" + x.value.Scalar() + "'" : type_name(x.value));
        }
      }
    }
  }

 private:
  const SourceText& src_;
  Spec& spec_;
  std::map<std::string, SourceLocation> key_locs_;  // path -> position of its key
  std::size_t expanded_ = 0;                         // text parsed so far
};

}  // namespace

namespace {

bool is_json(const std::string& file) {
  return file.size() >= 5 && file.compare(file.size() - 5, 5, ".json") == 0;
}

// A .json file is JSON, strictly (a trailing comma or a comment is an error, not YAML): checked
// by nlohmann's parser, its error located by line and column; yaml-cpp then reads it (JSON is
// YAML) for the positions of every node.
void check_json(const SourceText& src) {
  try {
    const auto parsed = nlohmann::json::parse(src.text);
    (void)parsed;
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is one past the last character read: the end of the offending token; the error is
    // located at its start (the opening quote of a string, the first character of a literal).
    std::size_t at = e.byte > 0 ? std::min<std::size_t>(e.byte - 1, src.text.size()) : 0;
    if (at < src.text.size() && src.text[at] == '"' && at > 0) {
      std::size_t k = at - 1;
      while (k > 0 && !(src.text[k] == '"' && src.text[k - 1] != '\\')) --k;
      if (src.text[k] == '"') at = k;
    } else {
      while (at > 0 && at < src.text.size() && std::isalnum(static_cast<unsigned char>(src.text[at - 1])) &&
             std::isalnum(static_cast<unsigned char>(src.text[at])))
        --at;
    }
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i < at && i < src.text.size(); ++i) {
      if (src.text[i] == '\n') ++line, col = 1;
      else ++col;
    }
    std::string what = e.what();
    if (auto at = what.find(": syntax error "); at != std::string::npos) what = what.substr(at + 2);
    else if (auto colon = what.rfind("] "); colon != std::string::npos) what = what.substr(colon + 2);
    throw errors::json_syntax({src.file, static_cast<int>(line), static_cast<int>(col), ""}, what);
  }
}

}  // namespace

Spec read_spec(const SourceText& src) {
  Spec spec;
  spec.file = src.file;
  bool blank = src.text.find_first_not_of(" \t\r\n") == std::string::npos;
  if (blank) throw errors::empty_spec({src.file, 1, 1, ""});
  if (src.text.find('\0') != std::string::npos)
    throw errors::syntax({src.file, 1, 1, ""}, "the file contains NUL bytes (is it binary?)");
  check_nesting(src);
  if (is_json(src.file)) check_json(src);
  YAML::Node root;
  try {
    root = YAML::Load(src.text);
  } catch (const YAML::Exception& e) {
    // YAML indents with spaces; a tab in the indentation is the commonest cause, named here.
    std::size_t line = 1, start = 0;
    for (std::size_t i = 0; i <= src.text.size(); ++i) {
      if (i < src.text.size() && src.text[i] != '\n') continue;
      const std::string l = src.text.substr(start, i - start);
      const std::size_t indent = l.find_first_not_of(" \t");
      const std::size_t tab = l.find('\t');
      if (tab != std::string::npos && (indent == std::string::npos || tab < indent))
        throw errors::yaml_tab({src.file, static_cast<int>(line), static_cast<int>(tab + 1), ""});
      ++line;
      start = i + 1;
    }
    throw errors::syntax({src.file, e.mark.line + 1, e.mark.column + 1, ""}, e.msg);
  }
  Reader(src, spec).read(root);
  return spec;
}

}  // namespace idapbc::spec

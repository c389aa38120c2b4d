// Reading a .dml file: pugixml parses it in place (one buffer, offsets kept for
// messages), then each element is turned into variables, tables and tapes.
#include "daveml/model.hpp"

#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <unordered_map>

#include "engine/kernel/error.hpp"
#include "engine/kernel/input_cache.hpp"

namespace arfds::daveml {
namespace {

// One level deeper for the life of a recursive call (MathML, initialValue arithmetic),
// whose callers refuse to go past their limit.
struct Nesting {
  int& depth;
  explicit Nesting(int& d) : depth(++d) {}
  ~Nesting() { --depth; }
  Nesting(const Nesting&) = delete;
  Nesting& operator=(const Nesting&) = delete;
};

constexpr double kInf = std::numeric_limits<double>::infinity();

// The element's local name (a MathML prefix such as `mml:` dropped).
std::string local(const pugi::xml_node& n) {
  std::string s = n.name();
  const auto c = s.find(':');
  return c == std::string::npos ? s : s.substr(c + 1);
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

// Every text child of n, concatenated (data tables interleave comments with numbers).
std::string text_of(const pugi::xml_node& n) {
  std::string s;
  for (const auto& c : n.children())
    if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) s.append(c.value()).push_back(' ');
  return s;
}

// The shortest decimal that reads back as the same double (for the infix text).
std::string fmt(double v) {
  char b[40];
  for (int p = 15; p <= 17; ++p) {
    std::snprintf(b, sizeof b, "%.*g", p, v);
    if (std::strtod(b, nullptr) == v) break;
  }
  return b;
}

class Reader {
 public:
  Reader(const std::string& xml, std::string file) : xml_(xml), file_(std::move(file)) {
    for (std::size_t i = 0; i < xml_.size(); ++i)
      if (xml_[i] == '\n') newlines_.push_back(i);
  }

  SourceLocation where(std::ptrdiff_t offset) const {
    const auto it = std::lower_bound(newlines_.begin(), newlines_.end(), static_cast<std::size_t>(offset));
    const int line = static_cast<int>(it - newlines_.begin()) + 1;
    const std::size_t start = it == newlines_.begin() ? 0 : *(it - 1) + 1;
    return {file_, line, static_cast<int>(static_cast<std::size_t>(offset) - start) + 1};
  }
  int line(const pugi::xml_node& n) const { return where(n.offset_debug()).line; }
  [[noreturn]] void fail(const pugi::xml_node& n, const std::string& msg) const {
    throw LoadError(where(n.offset_debug()), "", "<" + std::string(n.name()) + ">: " + msg);
  }

  std::vector<double> numbers(const pugi::xml_node& n) const {
    std::string s = text_of(n);
    std::replace(s.begin(), s.end(), ',', ' ');
    std::vector<double> v;
    std::istringstream in(s);
    std::string tok;
    while (in >> tok) {
      char* end = nullptr;
      const double x = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || *end != '\0' || !std::isfinite(x)) fail(n, "'" + tok + "' is not a finite number");
      v.push_back(x);
    }
    return v;
  }
  double number_attr(const pugi::xml_node& n, const char* attr, double dflt) const {
    const pugi::xml_attribute a = n.attribute(attr);
    if (!a) return dflt;
    const std::string s = trim(a.value());
    char* end = nullptr;
    const double x = std::strtod(s.c_str(), &end);
    if (!s.empty() && *end == '\0' && std::isfinite(x)) return x;
    // NASA's orbital_sphere_inertia.dml writes initialValue="(2/5)π": accept constant
    // arithmetic (+ - * / parentheses, π or pi, implicit products).
    ConstExpr e{s, 0};
    const auto v = e.parse();
    if (e.too_deep)
      fail(n, std::string("attribute ") + attr + ": parentheses and signs nested deeper than " +
                  std::to_string(ConstExpr::kMaxDepth) + " levels");
    if (!v) fail(n, std::string("attribute ") + attr + "=\"" + a.value() + "\" is not a finite number");
    return *v;
  }

  struct ConstExpr {
    // factor() recurses once per '(' or sign: 30,000 of them overflowed the stack.
    static constexpr int kMaxDepth = 200;
    const std::string& s;
    std::size_t i;
    int depth = 0;
    bool too_deep = false;
    void ws() {
      while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    }
    bool pi_next() {
      return s.compare(i, 2, "\xCF\x80") == 0 || s.compare(i, 2, "pi") == 0;
    }
    std::optional<double> parse() {
      auto v = sum();
      ws();
      if (!v || i != s.size() || !std::isfinite(*v)) return std::nullopt;
      return v;
    }
    std::optional<double> sum() {
      auto v = product();
      while (v) {
        ws();
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) {
          const char op = s[i++];
          const auto w = product();
          if (!w) return std::nullopt;
          v = op == '+' ? *v + *w : *v - *w;
        } else {
          break;
        }
      }
      return v;
    }
    std::optional<double> product() {
      auto v = factor();
      while (v) {
        ws();
        if (i < s.size() && (s[i] == '*' || s[i] == '/')) {
          const char op = s[i++];
          const auto w = factor();
          if (!w) return std::nullopt;
          v = op == '*' ? *v * *w : *v / *w;
        } else if (i < s.size() && (s[i] == '(' || pi_next())) {
          const auto w = factor();  // implicit product: (2/5)π
          if (!w) return std::nullopt;
          v = *v * *w;
        } else {
          break;
        }
      }
      return v;
    }
    std::optional<double> factor() {
      ws();
      if (i >= s.size()) return std::nullopt;
      if (depth >= kMaxDepth) {
        too_deep = true;
        return std::nullopt;
      }
      const Nesting nest(depth);
      if (s[i] == '-' || s[i] == '+') {
        const char op = s[i++];
        const auto v = factor();
        if (!v) return std::nullopt;
        return op == '-' ? -*v : *v;
      }
      if (s[i] == '(') {
        ++i;
        const auto v = sum();
        ws();
        if (!v || i >= s.size() || s[i] != ')') return std::nullopt;
        ++i;
        return v;
      }
      if (pi_next()) {
        i += 2;
        return M_PI;
      }
      const char* b = s.c_str() + i;
      char* e = nullptr;
      const double x = std::strtod(b, &e);
      if (e == b) return std::nullopt;
      i += static_cast<std::size_t>(e - b);
      return x;
    }
  };

  // The points of an ungriddedTableDef (each dataPoint: the inputs' coordinates in the
  // function's order, then the value) made into a table of `dims` inputs.
  std::shared_ptr<const UngriddedTable> ungridded(const pugi::xml_node& def, std::size_t dims) const {
    if (dims < 1 || dims > 2)
      fail(def, "an ungridded table of " + std::to_string(dims) + " inputs; one or two are supported");
    std::vector<double> pts;
    for (const auto& dp : def.children()) {
      if (dp.type() != pugi::node_element || local(dp) != "dataPoint") continue;
      const auto v = numbers(dp);
      if (v.size() != dims + 1)
        fail(dp, "has " + std::to_string(v.size()) + " numbers; " + std::to_string(dims) + " coordinates and a value expected");
      pts.insert(pts.end(), v.begin(), v.end());
    }
    if (pts.empty()) fail(def, "no dataPoint");
    try {
      return build_ungridded(std::move(pts), dims);
    } catch (const std::invalid_argument& e) {
      fail(def, e.what());
    }
  }

  // MathML -> tape; returns the infix text (muparser syntax). Recursive, one level per
  // element: 1,000 nested <apply>s overflowed the stack under ASan, so deeper is refused.
  std::string compile(const pugi::xml_node& n, std::vector<Op>& ops);
  static constexpr int kMaxMathDepth = 200;
  int math_depth_ = 0;

  const std::string& xml_;
  std::string file_;
  std::vector<std::size_t> newlines_;
  std::unordered_map<std::string, std::uint32_t> ids_;  // varID -> index
  bool export_ok_ = true;  // every construct has a muparser spelling
};

struct Un {
  const char* name;
  OpCode code;
  const char* infix;  // muparser function, or nullptr when it has none
};
const Un kUnary[] = {{"abs", OpCode::Abs, "abs"},     {"sin", OpCode::Sin, "sin"},
                     {"cos", OpCode::Cos, "cos"},     {"tan", OpCode::Tan, "tan"},
                     {"arcsin", OpCode::Asin, "asin"}, {"arccos", OpCode::Acos, "acos"},
                     {"arctan", OpCode::Atan, "atan"}, {"sinh", OpCode::Sinh, "sinh"},
                     {"cosh", OpCode::Cosh, "cosh"},  {"tanh", OpCode::Tanh, "tanh"},
                     {"sqrt", OpCode::Sqrt, "sqrt"},  {"exp", OpCode::Exp, "exp"},
                     {"ln", OpCode::Ln, "ln"},        {"floor", OpCode::Floor, nullptr},
                     {"ceiling", OpCode::Ceil, nullptr}};
struct Bin {
  const char* name;
  OpCode code;
  const char* infix;
};
const Bin kCompare[] = {{"lt", OpCode::Lt, "<"}, {"leq", OpCode::Le, "<="}, {"gt", OpCode::Gt, ">"},
                        {"geq", OpCode::Ge, ">="}, {"eq", OpCode::Eq, "=="}, {"neq", OpCode::Ne, "!="}};

std::string Reader::compile(const pugi::xml_node& n, std::vector<Op>& ops) {
  if (math_depth_ >= kMaxMathDepth)
    fail(n, "MathML nested deeper than " + std::to_string(kMaxMathDepth) + " levels");
  const Nesting nest(math_depth_);
  const std::string tag = local(n);
  if (tag == "math") {
    pugi::xml_node only;
    int count = 0;
    for (const auto& c : n.children())
      if (c.type() == pugi::node_element) only = c, ++count;
    if (count != 1) fail(n, "expected exactly one expression inside <math>, found " + std::to_string(count));
    return compile(only, ops);
  }
  if (tag == "ci") {
    const std::string id = trim(text_of(n));
    const auto it = ids_.find(id);
    if (it == ids_.end()) fail(n, "no variableDef has varID '" + id + "'");
    ops.push_back({OpCode::Var, it->second, 0.0});
    return id;
  }
  if (tag == "cn") {
    const std::string type = n.attribute("type").value();
    double v;
    if (type == "e-notation") {
      const pugi::xml_node sep = n.child("sep");
      if (!sep) fail(n, "e-notation without <sep/>");
      auto num = [&](const std::string& t) {
        char* end = nullptr;
        const double x = std::strtod(t.c_str(), &end);
        if (t.empty() || *end != '\0' || !std::isfinite(x)) fail(n, "e-notation needs <cn>mantissa<sep/>exponent</cn>");
        return x;
      };
      v = num(trim(n.first_child().value())) * std::pow(10.0, num(trim(sep.next_sibling().value())));
      if (!std::isfinite(v)) fail(n, "e-notation value is not finite");
    } else if (type.empty() || type == "real" || type == "integer" || type == "double") {
      const auto vals = numbers(n);
      if (vals.size() != 1) fail(n, "expected one number");
      v = vals[0];
    } else {
      fail(n, "cn type '" + type + "' is not supported (real, integer, e-notation are)");
    }
    ops.push_back({OpCode::Const, 0, v});
    return v < 0 ? "(" + fmt(v) + ")" : fmt(v);
  }
  if (tag == "pi" || tag == "exponentiale" || tag == "true" || tag == "false" || tag == "notanumber" ||
      tag == "infinity") {
    const double v = tag == "pi" ? M_PI : tag == "exponentiale" ? M_E : tag == "true" ? 1.0
                   : tag == "false" ? 0.0 : tag == "infinity" ? kInf : std::numeric_limits<double>::quiet_NaN();
    ops.push_back({OpCode::Const, 0, v});
    if (tag == "infinity" || tag == "notanumber") export_ok_ = false;
    return fmt(v);
  }
  if (tag == "piecewise") {
    std::vector<std::size_t> to_end;
    std::string infix, close;
    bool otherwise = false;
    for (const auto& c : n.children()) {
      if (c.type() != pugi::node_element) continue;
      const std::string ct = local(c);
      std::vector<pugi::xml_node> parts;
      for (const auto& p : c.children())
        if (p.type() == pugi::node_element) parts.push_back(p);
      if (ct == "piece") {
        if (otherwise) fail(c, "<piece> after <otherwise>");
        if (parts.size() != 2) fail(c, "a piece needs a value and a condition");
        const std::string cond = compile(parts[1], ops);
        const std::size_t jf = ops.size();
        ops.push_back({OpCode::JumpIfFalse, 0, 0.0});
        const std::string val = compile(parts[0], ops);
        to_end.push_back(ops.size());
        ops.push_back({OpCode::Jump, 0, 0.0});
        ops[jf].a = static_cast<std::uint32_t>(ops.size());
        infix += "(" + cond + " ? " + val + " : ";
        close += ")";
      } else if (ct == "otherwise") {
        if (parts.size() != 1) fail(c, "otherwise needs one value");
        infix += compile(parts[0], ops);
        otherwise = true;
      } else {
        fail(c, "unexpected inside <piecewise> (piece, otherwise are)");
      }
    }
    if (to_end.empty() && !otherwise) fail(n, "empty piecewise");
    if (!otherwise) {  // MathML leaves it undefined: NaN, which the engine reports
      ops.push_back({OpCode::Const, 0, std::numeric_limits<double>::quiet_NaN()});
      infix += "(0/0)";
    }
    for (const auto j : to_end) ops[j].a = static_cast<std::uint32_t>(ops.size());
    return infix + close;
  }
  if (tag != "apply") fail(n, "MathML element not supported here");

  std::vector<pugi::xml_node> kids;
  for (const auto& c : n.children())
    if (c.type() == pugi::node_element) kids.push_back(c);
  if (kids.empty()) fail(n, "empty apply");
  const pugi::xml_node opn = kids[0];
  std::string op = local(opn);
  std::vector<pugi::xml_node> args(kids.begin() + 1, kids.end());
  if (op == "csymbol") {
    const std::string url = opn.attribute("definitionURL").value();
    const std::string txt = trim(text_of(opn));
    if (txt == "atan2" || (url.size() >= 5 && url.compare(url.size() - 5, 5, "atan2") == 0)) op = "atan2";
    else fail(opn, "csymbol '" + txt + "' (" + url + ") is not supported (atan2 is)");
  }
  if (op == "piecewise" && args.empty()) return compile(opn, ops);
  // Drop qualifiers that are not arguments.
  pugi::xml_node degree, logbase;
  std::vector<pugi::xml_node> real;
  for (const auto& a : args) {
    const std::string at = local(a);
    if (at == "degree") degree = a;
    else if (at == "logbase") logbase = a;
    else real.push_back(a);
  }
  args = real;
  auto need = [&](std::size_t k) {
    if (args.size() != k)
      fail(opn, "takes " + std::to_string(k) + " argument" + (k == 1 ? "" : "s") + ", given " + std::to_string(args.size()));
  };
  auto at_least = [&](std::size_t k) {
    if (args.size() < k) fail(opn, "takes at least " + std::to_string(k) + " arguments, given " + std::to_string(args.size()));
  };
  auto nary = [&](OpCode code, const char* infix_op, bool fn) {
    std::vector<std::string> parts;
    for (std::size_t i = 0; i < args.size(); ++i) {
      parts.push_back(compile(args[i], ops));
      if (i > 0) ops.push_back({code, 0, 0.0});
    }
    std::string s = fn ? std::string(infix_op) + "(" : "(";
    for (std::size_t i = 0; i < parts.size(); ++i) {
      if (i) s += fn ? ", " : std::string(" ") + infix_op + " ";
      s += parts[i];
    }
    return s + ")";
  };
  if (op == "plus") {
    if (args.empty()) {
      ops.push_back({OpCode::Const, 0, 0.0});
      return "0";
    }
    return nary(OpCode::Add, "+", false);
  }
  if (op == "times") {
    at_least(1);
    return nary(OpCode::Mul, "*", false);
  }
  if (op == "minus") {
    if (args.size() == 1) {
      const std::string a = compile(args[0], ops);
      ops.push_back({OpCode::Neg, 0, 0.0});
      return "(-" + a + ")";
    }
    need(2);
    return nary(OpCode::Sub, "-", false);
  }
  if (op == "divide") {
    need(2);
    return nary(OpCode::Div, "/", false);
  }
  if (op == "power") {
    need(2);
    return nary(OpCode::Pow, "^", false);
  }
  if (op == "atan2") {
    need(2);
    return nary(OpCode::Atan2, "atan2", true);
  }
  if (op == "min" || op == "max") {
    at_least(1);
    return nary(op == "min" ? OpCode::Min : OpCode::Max, op.c_str(), true);
  }
  if (op == "and" || op == "or" || op == "xor") {
    at_least(1);
    if (op == "xor") export_ok_ = false;
    // Each operand becomes 0/1 first so the result is a truth value.
    return nary(op == "and" ? OpCode::And : op == "or" ? OpCode::Or : OpCode::Xor,
                op == "and" ? "&&" : op == "or" ? "||" : "xor", false);
  }
  if (op == "not") {
    need(1);
    const std::string a = compile(args[0], ops);
    ops.push_back({OpCode::Not, 0, 0.0});
    return "(" + a + " == 0)";
  }
  for (const auto& c : kCompare)
    if (op == c.name) {
      need(2);
      return nary(c.code, c.infix, false);
    }
  if (op == "root") {
    need(1);
    const std::string a = compile(args[0], ops);
    if (!degree) {
      ops.push_back({OpCode::Sqrt, 0, 0.0});
      return "sqrt(" + a + ")";
    }
    fail(degree, "root with <degree> is not supported (use power)");
  }
  if (op == "log") {
    need(1);
    if (logbase) fail(logbase, "log with <logbase> is not supported (log is base 10, ln natural)");
    const std::string a = compile(args[0], ops);
    ops.push_back({OpCode::Log10, 0, 0.0});
    return "log10(" + a + ")";
  }
  for (const auto& u : kUnary)
    if (op == u.name) {
      need(1);
      const std::string a = compile(args[0], ops);
      ops.push_back({u.code, 0, 0.0});
      if (!u.infix) {
        export_ok_ = false;
        return std::string(u.name) + "(" + a + ")";
      }
      return std::string(u.infix) + "(" + a + ")";
    }
  fail(opn, "MathML operator not supported (plus, minus, times, divide, power, abs, min, max, sin, cos, tan, "
            "arcsin, arccos, arctan, sinh, cosh, tanh, root, sqrt, exp, ln, log, floor, ceiling, atan2, "
            "piecewise, lt, leq, gt, geq, eq, neq, and, or, xor, not are)");
}

// Second derivatives of the natural cubic spline through (b, y) (zero at both ends):
// the tridiagonal system of continuous slopes, by the Thomas algorithm.
std::vector<double> natural_spline(const std::vector<double>& b, const std::vector<double>& y) {
  const std::size_t n = b.size();
  std::vector<double> m(n, 0.0), c(n, 0.0), d(n, 0.0);
  if (n < 3) return m;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = b[i] - b[i - 1], h1 = b[i + 1] - b[i];
    const double a = h0 / 6.0, diag = (h0 + h1) / 3.0, up = h1 / 6.0;
    const double rhs = (y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0;
    const double den = diag - a * c[i - 1];
    c[i] = up / den;
    d[i] = (rhs - a * d[i - 1]) / den;
  }
  for (std::size_t i = n - 1; i-- > 1;) m[i] = d[i] - c[i] * m[i + 1];
  return m;
}

// Stack slots a tape needs: a linear walk, which over-counts piecewise branches (safe).
std::uint32_t depth_of(const std::vector<Op>& ops) {
  long d = 0, m = 0;
  for (const auto& o : ops) {
    switch (o.code) {
      case OpCode::Var:
      case OpCode::Const: ++d; break;
      case OpCode::Jump: break;
      case OpCode::JumpIfFalse: --d; break;
      default:
        if (o.code >= OpCode::Neg && o.code <= OpCode::Not) break;  // unary
        --d;  // binary
    }
    m = std::max(m, d);
  }
  return static_cast<std::uint32_t>(m);
}

}  // namespace

Model Model::load(const std::string& path) {
  // Through the input reader (regular files only, bounded, and logged for
  // engine/kernel/loaded_models.hpp: a changed .dml file rebuilds the diagram).
  return parse(input_cache::read_input_file(path, kMaxInputFileBytes, "DAVE-ML"), path);
}

Model Model::parse(const std::string& xml, const std::string& file_name) {
  Model m;
  m.file_ = file_name;
  Reader r(xml, file_name);
  pugi::xml_document doc;
  const pugi::xml_parse_result res = doc.load_buffer(xml.data(), xml.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!res) throw LoadError(r.where(res.offset), "", std::string("XML: ") + res.description());
  // XML has no NUL character, but pugixml turns &#0; into one, and the text then ends
  // there: "20&#0;55" was read as 20, hiding a value count that did not match.
  for (std::size_t p = xml.find("&#"); p != std::string::npos; p = xml.find("&#", p + 2)) {
    std::size_t q = p + 2;
    const bool hex = q < xml.size() && (xml[q] == 'x' || xml[q] == 'X');
    if (hex) ++q;
    while (q < xml.size() && xml[q] == '0') ++q;
    if (q < xml.size() && xml[q] == ';' && q > p + 2 + (hex ? 1 : 0))
      throw LoadError(r.where(static_cast<std::ptrdiff_t>(p)), "", "XML: a character reference to NUL (&#0;) is not allowed");
  }
  const pugi::xml_node root = doc.document_element();
  if (local(root) != "DAVEfunc") r.fail(root, "the root element of a DAVE-ML file is <DAVEfunc>");

  // Pass 1: variables (calculations may name variables defined later).
  for (const auto& n : root.children()) {
    if (n.type() != pugi::node_element || local(n) != "variableDef") continue;
    Variable v;
    v.name = n.attribute("name").value();
    v.id = trim(n.attribute("varID").value());
    v.units = n.attribute("units").value();
    v.line = r.line(n);
    v.description = trim(text_of(n.child("description")));
    if (v.id.empty()) r.fail(n, "variableDef without varID");
    if (n.attribute("initialValue")) {
      v.initial = r.number_attr(n, "initialValue", 0.0);
      v.has_initial = true;
    }
    v.min = r.number_attr(n, "minValue", -kInf);
    v.max = r.number_attr(n, "maxValue", kInf);
    if (!(v.min <= v.max)) r.fail(n, "minValue is above maxValue");
    v.is_input = static_cast<bool>(n.child("isInput"));
    v.is_output = static_cast<bool>(n.child("isOutput"));
    if (r.ids_.count(v.id)) r.fail(n, "varID '" + v.id + "' is defined twice");
    r.ids_[v.id] = static_cast<std::uint32_t>(m.vars_.size());
    m.vars_.push_back(std::move(v));
  }
  m.infix_.assign(m.vars_.size(), "");
  std::vector<std::vector<Op>> calcs(m.vars_.size());
  std::vector<int> defined_by(m.vars_.size(), 0);  // 0 none, 1 calculation, 2 table
  std::map<std::string, std::vector<double>> bps;
  std::map<std::string, std::string> bp_units;
  std::map<std::string, std::pair<std::vector<std::string>, std::vector<double>>> grids;  // gtID -> (bpIDs, values)
  std::map<std::string, int> grid_lines;
  std::map<std::string, pugi::xml_node> ungridded;  // utID -> its ungriddedTableDef

  auto read_grid = [&](const pugi::xml_node& g) {
    std::vector<std::string> refs;
    const pugi::xml_node br = g.child("breakpointRefs");
    if (!br) r.fail(g, "griddedTableDef without breakpointRefs");
    for (const auto& b : br.children("bpRef")) {
      const std::string id = b.attribute("bpID").value();
      if (!bps.count(id)) r.fail(b, "no breakpointDef has bpID '" + id + "' (define it before the table)");
      refs.push_back(id);
    }
    if (refs.empty()) r.fail(br, "no bpRef");
    if (refs.size() > TableND::kMaxDims)
      r.fail(g, std::to_string(refs.size()) + " dimensions; at most " + std::to_string(TableND::kMaxDims) + " are supported");
    const pugi::xml_node dt = g.child("dataTable");
    if (!dt) r.fail(g, "griddedTableDef without dataTable");
    std::vector<double> vals = r.numbers(dt);
    std::size_t want = 1;  // stops growing past the values given (no overflow on absurd grids)
    for (const auto& id : refs) want = want > vals.size() ? want : want * bps[id].size();
    if (vals.size() != want)
      r.fail(dt, "has " + std::to_string(vals.size()) + " values; the breakpoints make a grid of " + std::to_string(want));
    return std::make_pair(refs, vals);
  };

  // Pass 2: breakpoints and tables, in file order.
  for (const auto& n : root.children()) {
    if (n.type() != pugi::node_element) continue;
    const std::string tag = local(n);
    if (tag == "breakpointDef") {
      const std::string id = n.attribute("bpID").value();
      if (id.empty()) r.fail(n, "breakpointDef without bpID");
      std::vector<double> v = r.numbers(n.child("bpVals"));
      if (v.empty()) r.fail(n, "no breakpoint values");
      if (bps.count(id)) r.fail(n, "bpID '" + id + "' is defined twice");
      for (std::size_t i = 1; i < v.size(); ++i)
        if (!(v[i] > v[i - 1])) r.fail(n.child("bpVals"), "breakpoints must increase strictly (value " + std::to_string(i + 1) + ")");
      // -1e308 .. 1e308: the span is inf, and every interpolation fraction 0.
      if (!std::isfinite(v.back() - v.front()))
        r.fail(n.child("bpVals"), "the breakpoints span more than a double holds (last - first is not finite)");
      bps[id] = v;
      bp_units[id] = n.attribute("units").value();
    } else if (tag == "griddedTableDef") {
      const std::string id = n.attribute("gtID").value();
      if (id.empty()) r.fail(n, "griddedTableDef at top level without gtID");
      if (grids.count(id)) r.fail(n, "gtID '" + id + "' is defined twice");
      grids[id] = read_grid(n);
      grid_lines[id] = r.line(n);
    } else if (tag == "ungriddedTableDef") {
      const std::string id = n.attribute("utID").value();
      if (id.empty()) r.fail(n, "ungriddedTableDef at top level without utID");
      if (ungridded.count(id)) r.fail(n, "utID '" + id + "' is defined twice");
      if (!n.find_child([](const pugi::xml_node& c) { return local(c) == "dataPoint"; })) r.fail(n, "no dataPoint");
      ungridded[id] = n;
    } else if (tag != "fileHeader" && tag != "variableDef" && tag != "function" && tag != "checkData") {
      r.fail(n, "element not supported in <DAVEfunc> (fileHeader, variableDef, breakpointDef, griddedTableDef, "
                "ungriddedTableDef, function, checkData are)");
    }
  }
  if (const auto h = root.child("fileHeader")) m.title_ = h.attribute("name").value();

  // Pass 3: calculations and functions.
  for (const auto& n : root.children()) {
    if (n.type() != pugi::node_element) continue;
    const std::string tag = local(n);
    if (tag == "variableDef") {
      const pugi::xml_node calc = n.child("calculation");
      if (!calc) continue;
      const std::uint32_t v = r.ids_[trim(n.attribute("varID").value())];
      const pugi::xml_node math = calc.find_child([](const pugi::xml_node& c) { return local(c) == "math"; });
      if (!math) r.fail(calc, "calculation without <math>");
      // A function before it in the file may have defined it already (after it, the
      // function's own check refuses it).
      if (defined_by[v]) r.fail(calc, "variable '" + m.vars_[v].id + "' is already defined by a function");
      r.export_ok_ = true;
      m.infix_[v] = r.compile(math, calcs[v]);
      if (!r.export_ok_) m.infix_[v].insert(0, "!");  // marks: no muparser spelling
      defined_by[v] = 1;
    } else if (tag == "function") {
      TableFunction f;
      f.name = n.attribute("name").value();
      std::vector<pugi::xml_node> ivar_nodes;
      pugi::xml_node ut;  // an ungridded definition
      for (const auto& c : n.children()) {
        if (c.type() != pugi::node_element) continue;
        const std::string ct = local(c);
        if (ct == "independentVarRef") {
          const std::string id = c.attribute("varID").value();
          if (!r.ids_.count(id)) r.fail(c, "no variableDef has varID '" + id + "'");
          f.inputs.push_back(r.ids_[id]);
          f.lo.push_back(r.number_attr(c, "min", -kInf));
          f.hi.push_back(r.number_attr(c, "max", kInf));
          const std::string ex = c.attribute("extrapolate").value();
          if (!ex.empty() && ex != "neither" && ex != "min" && ex != "max" && ex != "both")
            r.fail(c, "extrapolate=\"" + ex + "\" (neither, min, max, both are allowed)");
          f.extrap_lo.push_back(ex == "min" || ex == "both");
          f.extrap_hi.push_back(ex == "max" || ex == "both");
          const std::string in = c.attribute("interpolate").value();
          Interp how = Interp::Linear;
          if (in == "discrete") how = Interp::Discrete;
          else if (in == "floor") how = Interp::Floor;
          else if (in == "ceiling") how = Interp::Ceiling;
          else if (in == "cubicSpline") how = Interp::CubicSpline;
          else if (in == "quadraticSpline")
            r.fail(c, "interpolate=\"quadraticSpline\" is not supported: DAVE-ML leaves the choice of quadratic "
                      "open (discrete, floor, ceiling, linear, cubicSpline are)");
          else if (!in.empty() && in != "linear")
            r.fail(c, "interpolate=\"" + in + "\" (discrete, floor, ceiling, linear, cubicSpline are allowed)");
          if (how == Interp::CubicSpline && !ex.empty() && ex != "neither")
            r.fail(c, "interpolate=\"cubicSpline\" with extrapolate=\"" + ex + "\" is not supported (the natural "
                      "spline, held at the ends, is)");
          f.interp.push_back(how);
          ivar_nodes.push_back(c);
        } else if (ct == "dependentVarRef") {
          const std::string id = c.attribute("varID").value();
          if (!r.ids_.count(id)) r.fail(c, "no variableDef has varID '" + id + "'");
          f.output = r.ids_[id];
          if (defined_by[f.output]) r.fail(c, "variable '" + id + "' is already defined by another calculation or function");
          defined_by[f.output] = 2;
        } else if (ct == "functionDefn") {
          pugi::xml_node def;
          for (const auto& d : c.children())
            if (d.type() == pugi::node_element) def = d;
          if (!def) r.fail(c, "empty functionDefn");
          const std::string dt = local(def);
          std::pair<std::vector<std::string>, std::vector<double>> grid;
          if (dt == "griddedTableRef") {
            f.table_id = def.attribute("gtID").value();
            if (!grids.count(f.table_id)) r.fail(def, "no griddedTableDef has gtID '" + f.table_id + "'");
            grid = grids[f.table_id];
          } else if (dt == "griddedTableDef") {
            f.table_id = def.attribute("gtID").value();
            if (f.table_id.empty()) f.table_id = def.attribute("name").value();
            grid = read_grid(def);
          } else if (dt == "ungriddedTableRef") {
            f.table_id = def.attribute("utID").value();
            if (!ungridded.count(f.table_id)) r.fail(def, "no ungriddedTableDef has utID '" + f.table_id + "'");
            ut = ungridded[f.table_id];
          } else if (dt == "ungriddedTableDef") {
            f.table_id = def.attribute("utID").value();
            if (f.table_id.empty()) f.table_id = def.attribute("name").value();
            ut = def;
          } else {
            r.fail(def, "function definitions other than gridded and ungridded tables are not supported");
          }
          if (!ut) {
            std::vector<std::vector<double>> axes;
            for (const auto& id : grid.first) axes.push_back(bps[id]);
            f.table = std::make_shared<const TableND>(TableND::from_grid(grid.first, axes, grid.second));
          }
        } else if (ct == "independentVarPts" || ct == "dependentVarPts") {
          r.fail(c, "the simple (DAVE-ML 1) function form is not supported; use griddedTableDef");
        } else if (ct != "description" && ct != "provenance" && ct != "provenanceRef") {
          r.fail(c, "element not supported in <function>");
        }
      }
      if (ut) {
        for (std::size_t k = 0; k < f.inputs.size(); ++k) {
          if (f.extrap_lo[k] || f.extrap_hi[k])
            r.fail(ivar_nodes[k], "an ungridded table is held at the hull of its points; extrapolate must be neither");
          if (f.interp[k] != Interp::Linear)
            r.fail(ivar_nodes[k], "an ungridded table is interpolated linearly (on its triangulation); interpolate must be linear");
        }
        f.ungridded = r.ungridded(ut, f.inputs.size());
        f.linear = false;
        if (defined_by[f.output] != 2) r.fail(n, "function without a dependentVarRef");
        m.tables_.push_back(std::move(f));
        continue;
      }
      if (!f.table) r.fail(n, "function without a functionDefn");
      if (f.inputs.size() != f.table->dims())
        r.fail(n, std::to_string(f.inputs.size()) + " independentVarRefs for a table of " +
                      std::to_string(f.table->dims()) + " dimensions");
      if (defined_by[f.output] != 2) r.fail(n, "function without a dependentVarRef");
      for (std::size_t k = 0; k < f.inputs.size(); ++k)
        if (f.interp[k] != Interp::Linear) f.linear = false;
      for (std::size_t k = 0; k < f.inputs.size(); ++k)
        if (f.interp[k] == Interp::CubicSpline) {
          if (f.inputs.size() != 1)
            r.fail(ivar_nodes[k], "interpolate=\"cubicSpline\" is supported on one-dimensional tables only");
          f.spline_m = natural_spline(f.table->breakpoints(0), f.table->values());
        }
      f.hint_slot = m.n_hints_;
      m.n_hints_ += static_cast<std::uint32_t>(f.inputs.size());
      m.tables_.push_back(std::move(f));
    }
  }
  for (std::size_t i = 0; i < m.vars_.size(); ++i) {
    m.vars_[i].computed = defined_by[i] != 0;
    if (m.vars_[i].computed) m.vars_[i].is_input = false;
    if (!m.vars_[i].computed && (m.vars_[i].min > -kInf || m.vars_[i].max < kInf))
      m.limited_inputs_.push_back(static_cast<std::uint32_t>(i));
  }

  // Order: each variable after everything it reads (depth-first, cycles reported).
  std::vector<int> table_of(m.vars_.size(), -1);
  for (std::size_t t = 0; t < m.tables_.size(); ++t) table_of[m.tables_[t].output] = static_cast<int>(t);
  std::vector<std::uint8_t> mark(m.vars_.size(), 0);  // 0 new, 1 visiting, 2 done
  std::vector<std::uint32_t> order;
  // Depth-first with its own stack: a chain of 30,000 calculations overflowed the call stack.
  struct Frame {
    std::uint32_t v;
    std::size_t k;  // the next of v's operands (tape ops or table inputs) to look at
  };
  auto next_read = [&](Frame& f) -> std::optional<std::uint32_t> {
    if (defined_by[f.v] == 1) {
      const auto& ops = calcs[f.v];
      while (f.k < ops.size()) {
        const Op& o = ops[f.k++];
        if (o.code == OpCode::Var) return o.a;
      }
    } else if (defined_by[f.v] == 2) {
      const auto& in = m.tables_[static_cast<std::size_t>(table_of[f.v])].inputs;
      if (f.k < in.size()) return in[f.k++];
    }
    return std::nullopt;
  };
  std::vector<Frame> stack;
  for (std::uint32_t root = 0; root < m.vars_.size(); ++root) {
    if (mark[root]) continue;
    mark[root] = 1;
    stack.push_back({root, 0});
    while (!stack.empty()) {
      const auto r = next_read(stack.back());
      if (!r) {
        const std::uint32_t v = stack.back().v;
        stack.pop_back();
        mark[v] = 2;
        if (defined_by[v]) order.push_back(v);
      } else if (mark[*r] == 1) {
        throw LoadError({file_name, m.vars_[*r].line, 1}, "", "variable '" + m.vars_[*r].id + "' depends on itself");
      } else if (mark[*r] == 0) {
        mark[*r] = 1;
        stack.push_back({*r, 0});
      }
    }
  }
  for (const auto v : order) {
    if (defined_by[v] == 2) {
      m.steps_.push_back({true, static_cast<std::uint32_t>(table_of[v]), 0, v, m.vars_[v].min, m.vars_[v].max,
                          m.vars_[v].min > -kInf || m.vars_[v].max < kInf});
    } else {
      const auto start = static_cast<std::uint32_t>(m.tape_.size());
      m.tape_.insert(m.tape_.end(), calcs[v].begin(), calcs[v].end());
      m.max_depth_ = std::max(m.max_depth_, depth_of(calcs[v]));
      m.steps_.push_back({false, start, static_cast<std::uint32_t>(calcs[v].size()), v, m.vars_[v].min, m.vars_[v].max,
                          m.vars_[v].min > -kInf || m.vars_[v].max < kInf});
    }
  }

  for (std::uint32_t i = 0; i < m.vars_.size(); ++i) {  // the first of a name or varID wins
    m.by_name_.emplace(m.vars_[i].name, i);
    m.by_id_.emplace(m.vars_[i].id, i);
  }

  // checkData.
  for (const auto& cd : root.children("checkData")) {
    for (const auto& shot : cd.children()) {
      if (shot.type() != pugi::node_element) continue;
      if (local(shot) != "staticShot") r.fail(shot, "only staticShot check cases are supported");
      CheckCase cc;
      cc.name = shot.attribute("name").value();
      cc.line = r.line(shot);
      auto read = [&](const pugi::xml_node& group, std::vector<CheckSignal>& into) {
        for (const auto& s : group.children("signal")) {
          std::string key = trim(s.child_value("signalName"));
          if (key.empty()) key = trim(s.child_value("varID"));
          auto v = m.find(key);
          if (!v) r.fail(s, "check signal '" + key + "' names no variable");
          CheckSignal cs;
          cs.var = *v;
          const auto val = r.numbers(s.child("signalValue"));
          if (val.size() != 1) r.fail(s, "signalValue must be one number");
          cs.value = val[0];
          if (const auto t = s.child("tol")) {
            const auto tv = r.numbers(t);
            if (tv.size() != 1) r.fail(t, "tol must be one number");
            cs.tol = tv[0];
          }
          into.push_back(cs);
        }
      };
      read(shot.child("checkInputs"), cc.inputs);
      read(shot.child("internalValues"), cc.internals);
      read(shot.child("checkOutputs"), cc.outputs);
      m.checks_.push_back(std::move(cc));
    }
  }
  return m;
}

std::optional<std::uint32_t> Model::find(const std::string& key) const {
  if (const auto it = by_name_.find(key); it != by_name_.end()) return it->second;
  if (const auto it = by_id_.find(key); it != by_id_.end()) return it->second;
  return std::nullopt;
}

std::vector<std::uint32_t> Model::inputs() const {
  std::vector<std::uint32_t> v;
  for (std::uint32_t i = 0; i < vars_.size(); ++i)
    if (vars_[i].is_input) v.push_back(i);
  return v;
}
std::vector<std::uint32_t> Model::outputs() const {
  std::vector<std::uint32_t> v;
  for (std::uint32_t i = 0; i < vars_.size(); ++i)
    if (vars_[i].is_output) v.push_back(i);
  return v;
}

void Model::reset(double* scratch) const {
  for (std::size_t i = 0; i < vars_.size(); ++i) scratch[i] = vars_[i].initial;
  for (std::size_t i = vars_.size(); i < scratch_size(); ++i) scratch[i] = 0.0;
}

double Model::eval_table(const TableFunction& f, const double* vars, double* hints) const {
  if (!f.linear) [[unlikely]] return eval_table_other(f, vars, hints);
  TableND::AxisPoint at[TableND::kMaxDims];
  const std::size_t nd = f.inputs.size();
  for (std::size_t k = 0; k < nd; ++k) {
    double x = vars[f.inputs[k]];
    if (x < f.lo[k]) x = f.lo[k];  // the file's limits (NaN passes to the table: NaN out)
    if (x > f.hi[k]) x = f.hi[k];
    const std::vector<double>& b = f.table->breakpoints(k);
    const std::size_t n = b.size();
    double& hd = hints[f.hint_slot + k];
    std::uint32_t h = static_cast<std::uint32_t>(hd);
    const bool outside = TableND::locate_hinted(b.data(), n, x, h, at[k]);
    hd = static_cast<double>(h);
    if (outside && n >= 2) {  // the file's extrapolation: the end segment's line, continued
      if (x < b[0] && f.extrap_lo[k]) at[k] = {0, (x - b[0]) / (b[1] - b[0])};
      else if (x > b[n - 1] && f.extrap_hi[k]) at[k] = {n - 2, (x - b[n - 2]) / (b[n - 1] - b[n - 2])};
    }
  }
  return f.table->eval_located(at);
}

// Ungridded tables, and gridded ones with an input not interpolated linearly.
double Model::eval_table_other(const TableFunction& f, const double* vars, double* hints) const {
  TableND::AxisPoint at[TableND::kMaxDims];
  const std::size_t nd = f.inputs.size();
  if (f.ungridded) {
    double in[2];
    for (std::size_t k = 0; k < nd; ++k) {
      const double x = vars[f.inputs[k]];
      in[k] = x < f.lo[k] ? f.lo[k] : x > f.hi[k] ? f.hi[k] : x;  // NaN passes: NaN out
    }
    return f.ungridded->eval(in);
  }
  for (std::size_t k = 0; k < nd; ++k) {
    double x = vars[f.inputs[k]];
    if (x < f.lo[k]) x = f.lo[k];
    if (x > f.hi[k]) x = f.hi[k];
    const std::vector<double>& b = f.table->breakpoints(k);
    const std::size_t n = b.size();
    double& hd = hints[f.hint_slot + k];
    std::uint32_t h = static_cast<std::uint32_t>(hd);
    const bool outside = TableND::locate_hinted(b.data(), n, x, h, at[k]);
    hd = static_cast<double>(h);
    const Interp how = f.interp[k];
    if (how == Interp::Linear) {
      if (outside && n >= 2) {
        if (x < b[0] && f.extrap_lo[k]) at[k] = {0, (x - b[0]) / (b[1] - b[0])};
        else if (x > b[n - 1] && f.extrap_hi[k]) at[k] = {n - 2, (x - b[n - 2]) / (b[n - 1] - b[n - 2])};
      }
    } else if (how == Interp::CubicSpline) {  // one-dimensional tables only (checked at load)
      if (n < 2 || std::isnan(at[k].frac)) return f.table->eval_located(at);
      const std::size_t i = at[k].index;
      const double A = 1.0 - std::min(std::max(at[k].frac, 0.0), 1.0), B = 1.0 - A, hi = b[i + 1] - b[i];
      const double* y = f.table->values().data();
      return A * y[i] + B * y[i + 1] + ((A * A * A - A) * f.spline_m[i] + (B * B * B - B) * f.spline_m[i + 1]) * hi * hi / 6.0;
    } else {  // a breakpoint's value: frac 0 or 1 (extrapolation does not apply)
      double& fr = at[k].frac;
      if (!std::isnan(fr)) {
        fr = std::min(std::max(fr, 0.0), 1.0);
        if (how == Interp::Discrete) fr = fr >= 0.5 ? 1.0 : 0.0;
        else if (how == Interp::Floor) fr = fr < 1.0 ? 0.0 : 1.0;
        else fr = fr > 0.0 ? 1.0 : 0.0;
      }
    }
  }
  return f.table->eval_located(at);
}

void Model::evaluate(double* scratch) const {
  double* stack = scratch + vars_.size();
  double* hints = stack + max_depth_;
  for (const std::uint32_t i : limited_inputs_)  // minValue / maxValue (NaN passes)
    scratch[i] = scratch[i] < vars_[i].min ? vars_[i].min : scratch[i] > vars_[i].max ? vars_[i].max : scratch[i];
  for (const Step& s : steps_) {
    double y = s.table ? eval_table(tables_[s.index], scratch, hints)
                       : run_tape(tape_.data() + s.index, s.n, scratch, stack);
    if (s.limited) [[unlikely]] y = y < s.min ? s.min : y > s.max ? s.max : y;
    scratch[s.dest] = y;
  }
}

}  // namespace arfds::daveml

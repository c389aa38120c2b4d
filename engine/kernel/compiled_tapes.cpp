#include "engine/kernel/compiled_tapes.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace arfds {
namespace {

std::vector<CompiledTape>& registry() {
  static std::vector<CompiledTape> r;
  return r;
}

// A double as a C++ hexadecimal floating literal: exact, -0 included.
std::string hex(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

std::string sig(std::uint32_t i) { return "s[" + std::to_string(i) + "]"; }
std::string par(std::uint32_t i) { return "p[" + std::to_string(i) + "]"; }

// The literal an operand name of ARFDS_LOWERED_OPS stands for in o, or "" for any other word.
std::string operand(const std::string& w, const LoweredOp& o) {
  if (w == "IN_A") return sig(o.a);
  if (w == "IN_B") return sig(o.b);
  if (w == "IN_C") return sig(o.c);
  if (w == "PAR_0") return par(o.p0);
  if (w == "PAR_1") return par(o.p1);
  if (w.size() == 3 && w[0] == 'K' && w[1] == '_' && w[2] >= '0' && w[2] <= '3') return hex(o.k[w[2] - '0']);
  return {};
}

// An operation's expression (the text of its ARFDS_LOWERED_OPS line) with the operands as literals.
std::string expression(const char* text, const LoweredOp& o) {
  std::string out;
  for (const char* c = text; *c;) {
    if (std::isalpha(static_cast<unsigned char>(*c)) || *c == '_') {
      const char* e = c;
      while (std::isalnum(static_cast<unsigned char>(*e)) || *e == '_') ++e;
      const std::string w(c, e);
      const std::string lit = operand(w, o);
      out += lit.empty() ? w : lit;
      c = e;
    } else {
      out += *c++;
    }
  }
  return out;
}

std::string statement(const LoweredOp& o) {
  switch (o.code) {
#define ARFDS_LOWERED_STATEMENT(name, expr) \
  case LoweredOp::name: return "  " + sig(o.y) + " = " + expression(#expr, o) + ";";
    ARFDS_LOWERED_OPS(ARFDS_LOWERED_STATEMENT)
#undef ARFDS_LOWERED_STATEMENT
  }
  return {};
}

const char* code_name(LoweredOp::Code c) {
  switch (c) {
#define ARFDS_LOWERED_NAME(name, expr) \
  case LoweredOp::name: return #name;
    ARFDS_LOWERED_OPS(ARFDS_LOWERED_NAME)
#undef ARFDS_LOWERED_NAME
  }
  return "Copy";
}

bool finite_constants(const std::vector<LoweredOp>& ops) {
  for (const auto& o : ops)
    for (double k : o.k)
      if (!std::isfinite(k)) return false;
  return true;
}

}  // namespace

CompiledTapeRegistrar::CompiledTapeRegistrar(const CompiledTape* tapes, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) registry().push_back(tapes[i]);
}

CompiledTapeFn find_compiled_tape(const std::vector<LoweredOp>& ops) {
  for (const CompiledTape& t : registry()) {
    if (t.n_ops != ops.size()) continue;
    bool same = true;
    for (std::size_t i = 0; same && i < ops.size(); ++i) same = same_op(t.ops[i], ops[i]);
    if (same) return t.fn;
  }
  return nullptr;
}

std::string compiled_tapes_source(const std::vector<std::vector<LoweredOp>>& tapes,
                                  const std::string& what) {
  std::ostringstream o;
  std::string shown = what;  // a newline in the path would end the comment: stray code after it
  for (char& c : shown)
    if (static_cast<unsigned char>(c) < 0x20) c = ' ';
  o << "// Generated from " << shown << " by `arfds codegen` (or the build's arfds_codegen): do not edit.\n"
    << "// The pass plan's runs of lowered blocks as straight-line code (engine/kernel/compiled_tapes.hpp).\n"
    << "// A run uses its function only when its operations equal the table beside it exactly.\n"
    << "#include \"engine/kernel/compiled_tapes.hpp\"\n\n"
    << "namespace arfds {\nnamespace {\n";
  std::vector<std::size_t> kept;
  for (std::size_t t = 0; t < tapes.size(); ++t) {
    if (!finite_constants(tapes[t])) continue;
    kept.push_back(t);
    o << "\nconstexpr LoweredOp kOps" << t << "[] = {\n";
    for (const LoweredOp& op : tapes[t])
      o << "    {.code = LoweredOp::" << code_name(op.code) << ", .y = " << op.y << ", .a = " << op.a
        << ", .b = " << op.b << ", .c = " << op.c << ", .p0 = " << op.p0 << ", .p1 = " << op.p1 << ", .k = {"
        << hex(op.k[0]) << ", " << hex(op.k[1]) << ", " << hex(op.k[2]) << ", " << hex(op.k[3]) << "}},\n";
    o << "};\n"
      << "void tape" << t << "(double* __restrict s, [[maybe_unused]] const double* __restrict p) {\n";
    for (const LoweredOp& op : tapes[t]) o << statement(op) << "\n";
    o << "}\n";
  }
  if (kept.empty()) {
    o << "\nconst CompiledTapeRegistrar registrar{nullptr, 0};\n";
  } else {
    o << "\nconstexpr CompiledTape kTapes[] = {\n";
    for (std::size_t t : kept)
      o << "    {.ops = kOps" << t << ", .n_ops = " << tapes[t].size() << ", .fn = tape" << t << "},\n";
    o << "};\n"
      << "const CompiledTapeRegistrar registrar{kTapes, " << kept.size() << "};\n";
  }
  o << "\n}  // namespace\n}  // namespace arfds\n";
  return o.str();
}

}  // namespace arfds

#include "daveml/export_yaml.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <system_error>
#include <utility>

#include "engine/kernel/error.hpp"
#include "engine/kernel/input_file.hpp"

namespace arfds::daveml {
namespace {

// The shortest decimal that reads back as the same double (0.6, not 0.59999999999999998).
std::string num(double v) {
  char b[40];
  for (int p = 15; p <= 17; ++p) {
    std::snprintf(b, sizeof b, "%.*g", p, v);
    if (std::strtod(b, nullptr) == v) break;
  }
  return b;
}
bool identifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}
std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    q += c;
  }
  return q + "\"";
}
std::string one_line(std::string s) {
  for (auto& c : s)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  std::string o;
  for (char c : s)
    if (!(c == ' ' && !o.empty() && o.back() == ' ')) o += c;
  while (!o.empty() && o.back() == ' ') o.pop_back();
  return o;
}

}  // namespace

std::vector<ExportedFile> to_yaml(const Model& m, const std::filesystem::path& out_dir) {
  const auto& vars = m.variables();
  auto fail = [&](std::uint32_t v, const std::string& msg) -> void {
    throw LoadError({m.file(), vars[v].line, 1}, "", "variable '" + vars[v].id + "': " + msg);
  };
  for (std::uint32_t v = 0; v < vars.size(); ++v) {
    if (!identifier(vars[v].id)) fail(v, "the varID is not an identifier (letters, digits, _), so it cannot name a block");
    if (vars[v].id == "_pi" || vars[v].id == "_e")
      fail(v, "the varID is one of the expression language's constants (_pi, _e); use the daveml block instead");
  }
  std::set<std::string> ids;
  for (const auto& var : vars) ids.insert(var.id);
  // Names this writer makes up (limiters, tables) must not be a varID already.
  auto made_up = [&](std::uint32_t v, const std::string& name) {
    if (ids.count(name)) fail(v, "the block name '" + name + "' this import makes is also a varID; use the daveml block instead");
    return name;
  };

  // The diagram's name and its files' names: the file's stem with anything but letters,
  // digits, '_', '-' and '.' made '_' (a ':' or '#' in it broke the YAML).
  std::string stem = std::filesystem::path(m.file()).stem().string();
  for (auto& c : stem)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') c = '_';
  if (stem.empty() || stem[0] == '.' || stem[0] == '-') stem.insert(0, "m");
  std::vector<ExportedFile> files;
  std::string y;
  y += "# " + one_line(std::filesystem::path(m.file()).filename().string()) +
       " (DAVE-ML) as an arfds diagram, written by `arfds import daveml`.\n";
  if (!m.title().empty()) y += "# " + one_line(m.title()) + "\n";
  y += "# Block names are the file's varIDs; each block's output is in the file's units.\n";
  y += "diagram: " + stem + "\n";
  y += "inputs: [";
  bool first = true;
  for (const auto v : m.inputs()) {
    y += (first ? "" : ", ") + vars[v].id;
    first = false;
  }
  y += "]\nblocks:\n";
  auto units = [&](std::uint32_t v) {
    return vars[v].units.empty() ? std::string() : ", units: {y: " + quoted(vars[v].units) + "}";
  };
  auto doc = [&](std::uint32_t v) {
    std::string d = vars[v].name;
    if (!vars[v].description.empty()) d += ": " + vars[v].description;
    return ", doc: " + quoted(one_line(d));
  };
  // minValue / maxValue: a limiter after each limited input (read as <varID>__limit), a
  // limited constant written already limited, a limited result limited where it is made.
  auto limited = [&](std::uint32_t w) { return vars[w].min > -DBL_MAX || vars[w].max < DBL_MAX; };
  auto lim_params = [&](std::uint32_t w) {
    return "params: {min: " + num(std::max(vars[w].min, -DBL_MAX)) + ", max: " + num(std::min(vars[w].max, DBL_MAX)) + "}";
  };
  auto sig = [&](std::uint32_t w) { return vars[w].is_input && limited(w) ? vars[w].id + "__limit" : vars[w].id; };
  for (const auto v : m.inputs())
    if (limited(v)) y += "  - {name: " + made_up(v, sig(v)) + ", type: limiter, inputs: {u: " + vars[v].id + "}, " + lim_params(v) + units(v) + "}\n";
  std::vector<int> table_of(vars.size(), -1);
  for (std::size_t t = 0; t < m.tables().size(); ++t) table_of[m.tables()[t].output] = static_cast<int>(t);
  std::set<std::string> csv_names;

  for (std::uint32_t v = 0; v < vars.size(); ++v) {
    const Variable& var = vars[v];
    if (var.is_input) continue;
    if (!var.computed) {
      y += "  - {name: " + var.id + ", type: constant, params: {value: " + num(std::min(std::max(var.initial, var.min), var.max)) + "}" +
           units(v) + doc(v) + "}\n";
      continue;
    }
    if (table_of[v] < 0) {
      std::string e = m.infix(v);
      if (!e.empty() && e[0] == '!')
        fail(v, "the calculation uses floor, ceiling, xor, infinity or NaN, which an expression block cannot write; "
                "use the daveml block instead");
      // The expression's variables: every varID it reads, each an input of the block.
      // Each whole word of the text that is a varID (they are all identifiers, checked above),
      // found in one pass over the text: a search per varID was quadratic (200,000
      // calculations ran for over a minute).
      std::set<std::string> reads;
      auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
      for (std::size_t p = 0; p < e.size();) {
        if (!word(e[p])) {
          ++p;
          continue;
        }
        std::size_t q = p;
        while (q < e.size() && word(e[q])) ++q;
        const std::string w = e.substr(p, q - p);
        if (ids.count(w)) reads.insert(w);
        p = q;
      }
      if (limited(v))
        e = "min(max(" + e + ", " + num(std::max(var.min, -DBL_MAX)) + "), " + num(std::min(var.max, DBL_MAX)) + ")";
      y += "  - {name: " + var.id + ", type: expression, inputs: {";
      first = true;
      for (const auto& r : reads) {
        y += (first ? "" : ", ") + r + ": " + sig(*m.find(r));
        first = false;
      }
      y += "}, params: {expr: " + quoted(std::as_const(e)) + "}" + units(v) + doc(v) + "}\n";
      continue;
    }
    const TableFunction& f = m.tables()[static_cast<std::size_t>(table_of[v])];
    if (f.ungridded) fail(v, "function '" + f.name + "' is an ungridded table, which the lookup block cannot read; use the daveml block instead");
    std::vector<std::string> ins;
    for (std::size_t k = 0; k < f.inputs.size(); ++k) {
      if (f.interp[k] != Interp::Linear)
        fail(v, "function '" + f.name + "' interpolates other than linearly, which the lookup block cannot; "
                "use the daveml block instead");
      if (f.extrap_lo[k] || f.extrap_hi[k])
        fail(v, "function '" + f.name + "' extrapolates its table, which the lookup block (clamped) cannot; "
                "use the daveml block instead");
      const auto& b = f.table->breakpoints(k);
      std::string in = sig(f.inputs[k]);
      if (f.lo[k] > b.front() || f.hi[k] < b.back()) {  // the file's limits act inside the table
        const std::string lim = made_up(v, var.id + "__limit" + std::to_string(k + 1));
        y += "  - {name: " + lim + ", type: limiter, inputs: {u: " + in + "}, params: {min: " +
             num(std::isfinite(f.lo[k]) ? f.lo[k] : -DBL_MAX) + ", max: " + num(std::isfinite(f.hi[k]) ? f.hi[k] : DBL_MAX) + "}}\n";
        in = lim;
      }
      ins.push_back(in);
    }
    std::string csv = stem + "_" + var.id + ".csv";
    if (!csv_names.insert(csv).second) fail(v, "two tables would share the file " + csv);
    const std::string look = limited(v) ? made_up(v, var.id + "__table") : var.id;
    y += "  - {name: " + look + ", type: lookup, inputs: [";
    for (std::size_t k = 0; k < ins.size(); ++k) y += (k ? ", " : "") + ins[k];
    y += "], params: {file: " + csv + "}" + units(v) + doc(v) + "}\n";
    if (limited(v)) y += "  - {name: " + var.id + ", type: limiter, inputs: {u: " + look + "}, " + lim_params(v) + units(v) + "}\n";

    std::string c = "# name: " + var.id + "\n# meaning: " + one_line(var.name + (var.description.empty() ? "" : ": " + var.description)) +
                    "\n# units: " + (var.units.empty() ? "-" : var.units) + "\n# source: " +
                    std::filesystem::path(m.file()).filename().string() + ", function '" + one_line(f.name) + "', table '" +
                    f.table_id + "'\n";
    for (std::size_t k = 0; k < f.inputs.size(); ++k) c += (k ? "," : "") + vars[f.inputs[k]].id;
    c += ",value\n";
    const std::size_t nd = f.inputs.size();
    std::vector<std::size_t> idx(nd, 0);
    for (const double val : f.table->values()) {
      for (std::size_t k = 0; k < nd; ++k) c += num(f.table->breakpoints(k)[idx[k]]) + ",";
      c += num(val) + "\n";
      for (std::size_t k = nd; k-- > 0;) {  // last axis fastest
        if (++idx[k] < f.table->breakpoints(k).size()) break;
        idx[k] = 0;
      }
    }
    if (c.size() > kMaxInputFileBytes)
      fail(v, "its table would be a CSV file of " + std::to_string(c.size()) + " bytes, over the tables' limit of " +
                  std::to_string(kMaxInputFileBytes) + "; use the daveml block instead");
    files.push_back({out_dir / csv, c});
  }
  // What arfds would refuse to load is not written.
  if (y.size() > kMaxDiagramFileBytes)
    throw LoadError({m.file(), 0, 0}, "",
                    "the diagram would be " + std::to_string(y.size()) + " bytes of YAML, over the diagrams' limit of " +
                        std::to_string(kMaxDiagramFileBytes) + "; use the daveml block instead");
  files.insert(files.begin(), ExportedFile{out_dir / (stem + ".yaml"), y});
  return files;
}

std::filesystem::path write_yaml(const Model& m, const std::filesystem::path& out_dir) {
  const auto files = to_yaml(m, out_dir);
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw LoadError({out_dir.string(), 0, 0}, "", "cannot create the folder: " + ec.message());
  std::vector<std::filesystem::path> tmps;
  auto cleanup = [&] {
    std::error_code ignored;  // keeps ec: the reason the message gives
    for (const auto& t : tmps) std::filesystem::remove(t, ignored);
  };
  // Every target must be free to take a file (not a folder) before any is renamed: a
  // failed rename used to leave the YAML renamed beside the previous import's tables.
  for (const auto& f : files)
    if (std::filesystem::exists(f.path, ec) && !std::filesystem::is_regular_file(f.path, ec))
      throw LoadError({f.path.string(), 0, 0}, "", "cannot write the file: something other than a file is there");
  for (const auto& f : files) {
    const auto tmp = f.path.string() + ".tmp";
    tmps.push_back(tmp);
    std::ofstream o(tmp, std::ios::binary | std::ios::trunc);
    o << f.text;
    o.close();
    if (!o) {
      cleanup();
      throw LoadError({f.path.string(), 0, 0}, "", "cannot write the file");
    }
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::filesystem::rename(tmps[i], files[i].path, ec);
    if (ec) {
      cleanup();
      throw LoadError({files[i].path.string(), 0, 0}, "", "cannot write the file: " + ec.message());
    }
  }
  return files.front().path;
}

}  // namespace arfds::daveml

// A DAVE-ML (AIAA S-119) model loaded from a .dml file with pugixml: its variables, its
// gridded tables (blocks/table_nd.hpp's TableND, with the file's extrapolation and
// min/max limits per axis) and its MathML calculations compiled to expression tapes
// (daveml/tape.hpp), sorted so each variable is computed after what it reads.
//
// A Model is immutable after load and may be shared by runs and threads. evaluate()
// works on a caller-owned array of scratch_size() doubles: the first variables().size()
// hold the variables (inputs set by the caller, the rest computed), the remainder is
// the expression stack and table search hints. It does not allocate or look up a name.
//
// Anything the reader does not support (quadraticSpline, ungridded tables of more than
// two inputs, an unknown MathML element...) throws LoadError naming the element and its line.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "blocks/table_nd.hpp"
#include "daveml/tape.hpp"

namespace arfds::daveml {

struct Variable {
  std::string name;   // the `name` attribute (checkData signals use it)
  std::string id;     // the `varID` attribute (ports and expressions use it)
  std::string units;  // as the file writes them ("deg", "ft", "nd"...)
  std::string description;
  double initial = 0.0;  // initialValue, or 0
  bool has_initial = false;
  bool is_input = false, is_output = false;
  bool computed = false;  // defined by a calculation or a function (table)
  double min = -std::numeric_limits<double>::infinity();  // minValue / maxValue: the value is
  double max = std::numeric_limits<double>::infinity();   // limited to them (inputs and results)
  int line = 0;
};

// How a table is read between breakpoints along one axis (independentVarRef `interpolate`).
// The discrete forms follow DAVE-ML 2.0.2 section 6.3: discrete = nearest breakpoint (a
// midpoint goes up), floor = the last breakpoint at or below the input, ceiling = the
// first at or above it. CubicSpline is the natural cubic spline (zero second derivative at
// both ends), the one the standard suggests; one-dimensional tables only.
enum class Interp : std::uint8_t { Linear, Discrete, Floor, Ceiling, CubicSpline };

// An ungridded table (ungriddedTableDef): values at scattered points. The standard leaves
// the interpolation to the tool; this one is piecewise linear on the Delaunay triangulation
// of the points (in one dimension: between the neighbouring points in order), and outside
// their convex hull the value at the nearest point of the hull (held, like `neither`).
struct UngriddedTable {
  std::size_t dims = 1;               // 1 or 2 inputs
  std::vector<double> x;              // dims coordinates per point (1-D: increasing)
  std::vector<double> v;              // the value at each point
  std::vector<std::uint32_t> tri;     // 2-D: three point indices per triangle
  std::vector<std::uint32_t> hull;    // 2-D: two point indices per convex-hull edge
  double lo[2] = {0, 0}, scale[2] = {1, 1};  // 2-D: x holds (input - lo) * scale
  double eval(const double* in) const;  // in[dims]; allocates nothing; O(points) in 2-D
};
constexpr std::size_t kMaxUngriddedPoints = 4096;  // two-input tables
// pts: dims coordinates then the value, per point. Throws std::invalid_argument (two
// points at one place, all points on a line).
std::shared_ptr<const UngriddedTable> build_ungridded(std::vector<double> pts, std::size_t dims);

// One table lookup: a DAVE-ML <function> whose definition is a gridded table.
struct TableFunction {
  std::string name;
  std::shared_ptr<const TableND> table;
  std::vector<std::uint32_t> inputs;  // variable per axis, in the table's axis order
  std::vector<double> lo, hi;         // the independentVarRef min/max (+-inf when absent)
  std::vector<std::uint8_t> extrap_lo, extrap_hi;  // linear extrapolation allowed below/above
  std::uint32_t output = 0;
  std::vector<Interp> interp;         // per axis
  bool linear = true;                 // gridded, every axis Linear (the fast path)
  std::vector<double> spline_m;       // CubicSpline: second derivative at each breakpoint
  std::shared_ptr<const UngriddedTable> ungridded;  // set instead of `table` for one
  std::uint32_t hint_slot = 0;  // first of its inputs.size() search hints in the scratch array
  std::string table_id;  // the gtID or utID (or the function name for an anonymous table)
};

struct CheckSignal {
  std::uint32_t var = 0;
  double value = 0.0;
  std::optional<double> tol;  // the file's absolute tolerance
};
struct CheckCase {
  std::string name;
  std::vector<CheckSignal> inputs, outputs, internals;
  int line = 0;
};

class Model {
 public:
  static Model load(const std::string& path);  // throws LoadError
  static Model parse(const std::string& xml, const std::string& file_name);

  const std::string& file() const { return file_; }
  const std::string& title() const { return title_; }
  const std::vector<Variable>& variables() const { return vars_; }
  std::optional<std::uint32_t> find(const std::string& name_or_id) const;
  std::vector<std::uint32_t> inputs() const;
  std::vector<std::uint32_t> outputs() const;
  const std::vector<TableFunction>& tables() const { return tables_; }
  const std::vector<CheckCase>& checks() const { return checks_; }
  // The MathML calculation of a variable as an infix expression (for `arfds import`),
  // empty if the variable has none.
  const std::string& infix(std::uint32_t var) const { return infix_[var]; }

  // Variables, then the expression stack, then one search hint per table axis (the segment
  // found last time, kept as a double: a flight condition moves little between passes).
  std::size_t scratch_size() const { return vars_.size() + max_depth_ + n_hints_; }
  // Sets every non-input variable to its initial value (constants) in scratch.
  void reset(double* scratch) const;
  // Computes every computed variable from the inputs already in scratch[0..].
  void evaluate(double* scratch) const;

 private:
  struct Step {
    bool table;
    std::uint32_t index;  // into tables_, or into calc_ (tape start)
    std::uint32_t n;      // tape length
    std::uint32_t dest;
    double min, max;      // the variable's minValue / maxValue
    bool limited;         // either is finite
  };
  double eval_table(const TableFunction& f, const double* vars, double* hints) const;
  double eval_table_other(const TableFunction& f, const double* vars, double* hints) const;

  std::string file_, title_;
  std::vector<Variable> vars_;
  std::vector<TableFunction> tables_;
  std::vector<Op> tape_;
  std::vector<Step> steps_;
  std::vector<std::string> infix_;
  std::vector<CheckCase> checks_;
  std::vector<std::uint32_t> limited_inputs_;  // inputs with a minValue or maxValue
  std::uint32_t max_depth_ = 0;
  std::uint32_t n_hints_ = 0;
  // find(): by name first, then by varID (60,000 check signals scanned 60,000 variables each).
  std::unordered_map<std::string, std::uint32_t> by_name_, by_id_;
};

}  // namespace arfds::daveml

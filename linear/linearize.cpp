#include "linear/linearize.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/kernel/discrete_state.hpp"

namespace arfds::linear {

namespace {

struct Io {
  std::vector<std::uint32_t> in, out;
};

Io resolve(const Diagram& d, const std::vector<std::string>& inputs, const std::vector<std::string>& outputs) {
  Io io;
  auto add = [&](std::vector<std::uint32_t>& ids, const std::string& n, const char* role) {
    const auto id = real_signal(d, n, role);
    // Each signal once: a repeat adds nothing but a copy of a column or row (and, for
    // 40,000 repeats, minutes of quadratic work).
    if (std::find(ids.begin(), ids.end(), id) != ids.end())
      throw LinearError(std::string(role) + " signal '" + n + "' is listed twice");
    ids.push_back(id);
  };
  for (const auto& n : inputs) add(io.in, n, "input");
  for (const auto& n : outputs) add(io.out, n, "output");
  return io;
}

double step_of(double v, const LinearizeOptions& o) { return o.rel_step * std::max(std::fabs(v), o.floor); }

// Kink test: the second difference against the first (see LinearModel::warnings).
void check_kink(const Eigen::VectorXd& fp, const Eigen::VectorXd& fm, const Eigen::VectorXd& f0,
                const std::vector<std::string>& rows, const std::string& col, std::vector<std::string>& w) {
  for (Eigen::Index i = 0; i < f0.size(); ++i) {
    const double second = std::fabs(fp[i] + fm[i] - 2.0 * f0[i]);
    const double first = std::fabs(fp[i] - fm[i]);
    const double noise = 1e-9 * (std::fabs(f0[i]) + 1e-300) + 1e-12;
    if (second > noise && second > 0.1 * first) {
      std::ostringstream m;
      m << "d(" << rows[static_cast<std::size_t>(i)] << ")/d(" << col << "): one-sided differences " << (fp[i] - f0[i])
        << " and " << (f0[i] - fm[i]) << " disagree (not in the linear range here)";
      w.push_back(m.str());
    }
  }
}

void force_inputs(Simulation& sim, const Io& io, const Eigen::VectorXd& u) {
  for (std::size_t j = 0; j < io.in.size(); ++j) sim.override_signal(io.in[j], u[static_cast<Eigen::Index>(j)]);
}

Eigen::VectorXd read_outputs(const Simulation& sim, const Io& io) {
  Eigen::VectorXd y(static_cast<Eigen::Index>(io.out.size()));
  for (std::size_t i = 0; i < io.out.size(); ++i) y[static_cast<Eigen::Index>(i)] = sim.computed_value(io.out[i]);
  return y;
}

std::vector<std::string> state_names(const Diagram& d) { return continuous_state_names(d); }

// Why a block's memory is held rather than linearised.
std::string held_reason(const std::string& type, bool continuous) {
  if (type == "hysteresis" || type == "quantizer_hysteresis")
    return "piecewise constant (a latched branch: zero slope inside the band, a jump at its edges), held, not linearised";
  if (type == "up_down_counter")
    return "piecewise constant (an integer count that moves in whole steps), held, not linearised";
  if (type == "entry_guidance")
    return "its persistent variables (phase, filters, latches) are held; hold its commands (--hold) so that it does not "
           "answer the perturbations";
  if (continuous)
    return "its continuous states are in the model; what it keeps from step to step beside them is held (the type "
           "registers no discrete state)";
  return "its memory is held at the operating point (the type registers no discrete state)";
}

void check_finite(const Eigen::MatrixXd& m, const char* what) {
  if (!m.allFinite())
    throw LinearError(std::string("the ") + what + " matrix has non-finite entries: the diagram is not differentiable here");
}

}  // namespace

std::vector<std::string> continuous_state_names(const Diagram& d) {
  std::vector<std::string> n(d.n_cstate());
  for (const auto& b : d.blocks())
    if (b->has_derivatives())
      for (std::size_t i = 0; i < b->n_cstate(); ++i)
        n[b->cstate_offset() + i] = b->path() + ".x[" + std::to_string(i) + "]";
  return n;
}

long continuous_state_index(const Diagram& d, const std::string& name) {
  if (name.size() < 5 || name.back() != ']' || name.find(".x[") == std::string::npos) return -1;
  const auto names = continuous_state_names(d);
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<long>(i);
  return -1;
}

LinearModel linearize_continuous(OperatingPoint& op, const std::vector<std::string>& inputs,
                                 const std::vector<std::string>& outputs, const LinearizeOptions& opt) {
  const Io io = resolve(op.diagram(), inputs, outputs);
  Simulation& sim = op.sim();
  LinearModel m;
  m.t_s = op.time();
  m.states = state_names(op.diagram());
  m.inputs = inputs;
  m.outputs = outputs;
  const auto nx = static_cast<Eigen::Index>(m.states.size());
  const auto nu = static_cast<Eigen::Index>(io.in.size());
  const auto ny = static_cast<Eigen::Index>(io.out.size());
  op.restore();
  m.x0 = Eigen::Map<const Eigen::VectorXd>(sim.context().x.data(), nx);
  m.u0.resize(nu);
  for (Eigen::Index j = 0; j < nu; ++j) m.u0[j] = sim.computed_value(io.in[static_cast<std::size_t>(j)]);
  // f = [xdot; y] at (x, u)
  auto eval = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
    op.restore();
    force_inputs(sim, io, u);
    std::copy(x.data(), x.data() + nx, sim.context().x.begin());
    sim.reevaluate();
    Eigen::VectorXd f(nx + ny);
    for (Eigen::Index i = 0; i < nx; ++i) f[i] = sim.context().xdot[static_cast<std::size_t>(i)];
    f.tail(ny) = read_outputs(sim, io);
    return f;
  };
  std::vector<std::string> rows = m.states;
  for (auto& r : rows) r = "d" + r + "/dt";
  rows.insert(rows.end(), outputs.begin(), outputs.end());
  const Eigen::VectorXd f0 = eval(m.x0, m.u0);
  m.y0 = f0.tail(ny);
  Eigen::MatrixXd J(nx + ny, nx + nu);
  for (Eigen::Index j = 0; j < nx + nu; ++j) {
    Eigen::VectorXd x = m.x0, u = m.u0;
    double& v = j < nx ? x[j] : u[j - nx];
    const double base = v, d = step_of(base, opt);
    v = base + d;
    const Eigen::VectorXd fp = eval(x, u);
    v = base - d;
    const Eigen::VectorXd fm = eval(x, u);
    J.col(j) = (fp - fm) / (2.0 * d);
    check_kink(fp, fm, f0, rows, j < nx ? m.states[static_cast<std::size_t>(j)] : inputs[static_cast<std::size_t>(j - nx)],
               m.warnings);
  }
  op.restore();
  for (auto id : io.in)
    if (!op.is_held(id)) sim.release_signal(id);
  m.A = J.topLeftCorner(nx, nx);
  m.B = J.topRightCorner(nx, nu);
  m.C = J.bottomLeftCorner(ny, nx);
  m.D = J.bottomRightCorner(ny, nu);
  check_finite(J, "Jacobian");
  return m;
}

LinearModel linearize_discrete(OperatingPoint& op, const std::vector<std::string>& inputs,
                               const std::vector<std::string>& outputs, const LinearizeOptions& opt) {
  if (opt.steps_per_sample < 1 || opt.steps_per_sample > 100000)
    throw LinearError("steps per sample must be 1 .. 100000");
  const Io io = resolve(op.diagram(), inputs, outputs);
  Simulation& sim = op.sim();
  const Diagram& d = op.diagram();
  LinearModel m;
  m.t_s = op.time();
  m.states = state_names(d);
  m.inputs = inputs;
  m.outputs = outputs;
  const std::size_t ncx = m.states.size();
  op.restore();
  // The discrete states: pointers into the run's work area (restore() keeps its address).
  std::vector<double*> dz;
  const auto& table = discrete_state_table();
  for (const auto& b : d.blocks()) {
    auto it = table.find(b->type());
    if (it == table.end()) {
      // Memory from step to step: what a sample or update keeps, or the guidance's state
      // (it runs its own sampling inside the work area).
      if (b->has_update() || b->has_sample() || b->type() == "entry_guidance")
        m.held.push_back(b->path() + " (" + b->type() + "): " + held_reason(b->type(), b->has_derivatives()));
      continue;
    }
    double* p[16];
    const std::size_t n = it->second(*b, sim.context(), p, 16);
    for (std::size_t i = 0; i < n && i < 16; ++i) {
      dz.push_back(p[i]);
      m.states.push_back(b->path() + ".z[" + std::to_string(i) + "]");
    }
  }
  const auto nz = static_cast<Eigen::Index>(m.states.size());
  const auto nu = static_cast<Eigen::Index>(io.in.size());
  const auto ny = static_cast<Eigen::Index>(io.out.size());
  auto get_z = [&] {
    Eigen::VectorXd z(nz);
    for (std::size_t i = 0; i < ncx; ++i) z[static_cast<Eigen::Index>(i)] = sim.context().x[i];
    for (std::size_t i = 0; i < dz.size(); ++i) z[static_cast<Eigen::Index>(ncx + i)] = *dz[i];
    return z;
  };
  auto set_z = [&](const Eigen::VectorXd& z) {
    for (std::size_t i = 0; i < ncx; ++i) sim.context().x[i] = z[static_cast<Eigen::Index>(i)];
    for (std::size_t i = 0; i < dz.size(); ++i) *dz[i] = z[static_cast<Eigen::Index>(ncx + i)];
  };
  m.x0 = get_z();
  m.u0.resize(nu);
  for (Eigen::Index j = 0; j < nu; ++j) m.u0[j] = sim.computed_value(io.in[static_cast<std::size_t>(j)]);
  m.h_s = sim.context().h * opt.steps_per_sample;
  // f = [z(k+1); y(k)] at (z(k), u)
  auto eval = [&](const Eigen::VectorXd& z, const Eigen::VectorXd& u) {
    op.restore();
    force_inputs(sim, io, u);
    set_z(z);
    sim.reevaluate();
    Eigen::VectorXd f(nz + ny);
    f.tail(ny) = read_outputs(sim, io);
    for (int s = 0; s < opt.steps_per_sample; ++s) {
      sim.step();
      sim.evaluate();
    }
    f.head(nz) = get_z();
    return f;
  };
  std::vector<std::string> rows = m.states;
  for (auto& r : rows) r += "(k+1)";
  rows.insert(rows.end(), outputs.begin(), outputs.end());
  Eigen::VectorXd f0;
  try {
    f0 = eval(m.x0, m.u0);
  } catch (const std::exception& e) {
    op.restore();
    throw LinearError(std::string("stepping from the operating point: ") + e.what());
  }
  m.y0 = f0.tail(ny);
  Eigen::MatrixXd J(nz + ny, nz + nu);
  try {
    for (Eigen::Index j = 0; j < nz + nu; ++j) {
      Eigen::VectorXd z = m.x0, u = m.u0;
      double& v = j < nz ? z[j] : u[j - nz];
      const double base = v, dv = step_of(base, opt);
      v = base + dv;
      const Eigen::VectorXd fp = eval(z, u);
      v = base - dv;
      const Eigen::VectorXd fm = eval(z, u);
      J.col(j) = (fp - fm) / (2.0 * dv);
      check_kink(fp, fm, f0, rows, j < nz ? m.states[static_cast<std::size_t>(j)] : inputs[static_cast<std::size_t>(j - nz)],
                 m.warnings);
    }
  } catch (const LinearError&) {
    throw;
  } catch (const std::exception& e) {
    op.restore();
    throw LinearError(std::string("a perturbed step failed: ") + e.what());
  }
  op.restore();
  for (auto id : io.in)
    if (!op.is_held(id)) sim.release_signal(id);
  m.A = J.topLeftCorner(nz, nz);
  m.B = J.topRightCorner(nz, nu);
  m.C = J.bottomLeftCorner(ny, nz);
  m.D = J.bottomRightCorner(ny, nu);
  check_finite(J, "Jacobian");
  return m;
}

}  // namespace arfds::linear

#include "linear/output.hpp"

#include "linear/operating_point.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

namespace arfds::linear {

MarginRow margin_row(OperatingPoint& op, const std::string& loop, const LinearizeOptions& lo, double qbar_psf,
                     std::uint32_t mach_signal, LinearModel* model) {
  MarginRow r;
  r.t_s = op.time();
  LinearModel m;
  try {
    m = linearize_discrete(op, {loop}, {loop}, lo);
    r.m = loop_margins(m, 0, 0, 1e-3, 1e3, 400);
  } catch (const LinearError& e) {  // say where in the sweep
    char at[64];
    std::snprintf(at, sizeof at, "t = %.6g s, ", r.t_s);
    throw LinearError(at + ("loop '" + loop + "': ") + e.what());
  }
  r.mach = op.sim().signal(mach_signal);
  r.qbar_psf = qbar_psf;
  r.loop = loop;
  r.warnings = m.warnings.size();
  if (model) *model = std::move(m);
  return r;
}

namespace {
std::string g17(double v) {
  if (!std::isfinite(v)) return v > 0 ? "\"inf\"" : (v < 0 ? "\"-inf\"" : "\"nan\"");
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}
std::string csvnum(double v) {
  if (!std::isfinite(v)) return v > 0 ? "inf" : (v < 0 ? "-inf" : "nan");
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}
std::string matrix_json(const Eigen::MatrixXd& M) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    s += i ? ",\n    [" : "\n    [";
    for (Eigen::Index j = 0; j < M.cols(); ++j) s += (j ? "," : "") + g17(M(i, j));
    s += "]";
  }
  return s + "]";
}
std::string names_json(const std::vector<std::string>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", \"" : "\"") + json_escape(v[i]) + "\"";
  return s + "]";
}
}  // namespace

void write_file_atomic(const std::filesystem::path& p, const std::string& text) {
  const auto tmp = p.string() + ".tmp";
  std::error_code ec;
  auto fail = [&](const std::string& why) {
    std::filesystem::remove(tmp, ec);  // a failed write leaves nothing behind
    throw LinearError(why);
  };
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) fail("cannot write " + tmp);
    f << text;
    f.close();
    if (!f) fail("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, p, ec);
  if (ec) fail("cannot rename " + tmp + " to " + p.string() + ": " + ec.message());
}

std::string json_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      o += b;
    } else {
      o += c;
    }
  }
  return o;
}

std::string model_json(const LinearModel& m, const std::vector<Mode>& md) {
  std::ostringstream o;
  o << "{\n  \"t_s\": " << g17(m.t_s) << ",\n  \"kind\": \"" << (m.h_s > 0 ? "discrete" : "continuous")
    << "\",\n  \"h_s\": " << g17(m.h_s) << ",\n  \"states\": " << names_json(m.states)
    << ",\n  \"inputs\": " << names_json(m.inputs) << ",\n  \"outputs\": " << names_json(m.outputs)
    << ",\n  \"A\": " << matrix_json(m.A) << ",\n  \"B\": " << matrix_json(m.B) << ",\n  \"C\": " << matrix_json(m.C)
    << ",\n  \"D\": " << matrix_json(m.D) << ",\n  \"x0\": " << matrix_json(m.x0.transpose())
    << ",\n  \"u0\": " << matrix_json(m.u0.transpose()) << ",\n  \"y0\": " << matrix_json(m.y0.transpose())
    << ",\n  \"modes\": [";
  for (std::size_t k = 0; k < md.size(); ++k) {
    const Mode& e = md[k];
    o << (k ? ",\n    " : "\n    ") << "{\"re\": " << g17(e.eigenvalue.real()) << ", \"im\": " << g17(e.eigenvalue.imag())
      << ", \"s_re\": " << g17(e.s.real()) << ", \"s_im\": " << g17(e.s.imag()) << ", \"wn_rad_s\": " << g17(e.wn_rad_s)
      << ", \"zeta\": " << g17(e.zeta) << ", \"shape\": [";
    for (std::size_t i = 0; i < e.shape.size(); ++i)
      o << (i ? ", " : "") << "{\"state\": \"" << json_escape(m.states[e.shape[i].first]) << "\", \"rel\": " << g17(e.shape[i].second)
        << "}";
    o << "]}";
  }
  o << "],\n  \"warnings\": " << names_json(m.warnings) << ",\n  \"held\": " << names_json(m.held) << "\n}\n";
  return o.str();
}

std::string modes_text(const LinearModel& m, const std::vector<Mode>& md) {
  std::ostringstream o;
  char b[256];
  std::snprintf(b, sizeof b, "%-28s %-28s %12s %9s  %s\n", m.h_s > 0 ? "eigenvalue z" : "eigenvalue s",
                "s (1/s)", "wn (rad/s)", "zeta", "states it moves (relative size)");
  o << b;
  std::size_t fast = 0;
  for (const auto& e : md) {
    // Discrete roots within 1e-3 of z = 0 (deadbeat memories: stored inputs, past values;
    // a defective root at 0 splits into such a ring in floating point) on one line.
    if (m.h_s > 0 && std::abs(e.eigenvalue) < 1e-3) {
      ++fast;
      continue;
    }
    char ev[64], s[64];
    std::snprintf(ev, sizeof ev, "%.6g%+.6gi", e.eigenvalue.real(), e.eigenvalue.imag());
    std::snprintf(s, sizeof s, "%.6g%+.6gi", e.s.real(), e.s.imag());
    std::snprintf(b, sizeof b, "%-28s %-28s %12.6g %9.4f  ", ev, s, e.wn_rad_s, e.zeta);
    o << b;
    for (std::size_t i = 0; i < e.shape.size(); ++i) {
      std::snprintf(b, sizeof b, "%s%s (%.2g)", i ? ", " : "", m.states[e.shape[i].first].c_str(), e.shape[i].second);
      o << b;
    }
    o << "\n";
  }
  if (fast) o << fast << (fast == 1 ? " root" : " roots") << " with |z| < 1e-3 (deadbeat: stored inputs and past values)\n";
  return o.str();
}

std::string margins_csv(const std::vector<MarginRow>& rows) {
  std::string s =
      "t_s,mach,qbar_psf,loop,active,gain_margin_db,gm_w_rad_s,gain_reduction_margin_db,gmr_w_rad_s,phase_margin_deg,"
      "pm_w_rad_s,unstable_open,unstable_closed,nonlinear_warnings\n";
  for (const auto& r : rows)
    s += csvnum(r.t_s) + "," + csvnum(r.mach) + "," + csvnum(r.qbar_psf) + "," + r.loop + "," + (r.m.active ? "1" : "0") + "," +
         csvnum(r.m.gain_margin_db) + "," + csvnum(r.m.gm_w_rad_s) + "," + csvnum(r.m.gain_reduction_margin_db) + "," +
         csvnum(r.m.gmr_w_rad_s) + "," + csvnum(r.m.phase_margin_deg) + "," + csvnum(r.m.pm_w_rad_s) + "," +
         std::to_string(r.m.unstable_open) + "," + std::to_string(r.m.unstable_closed) + "," + std::to_string(r.warnings) + "\n";
  return s;
}

std::string margins_json(const std::vector<MarginRow>& rows) {
  std::ostringstream o;
  o << "{\"rows\": [";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& r = rows[k];
    o << (k ? ",\n  " : "\n  ") << "{\"t_s\": " << g17(r.t_s) << ", \"mach\": " << g17(r.mach) << ", \"qbar_psf\": " << g17(r.qbar_psf)
      << ", \"loop\": \"" << json_escape(r.loop) << "\", \"gain_margin_db\": " << g17(r.m.gain_margin_db)
      << ", \"gm_w_rad_s\": " << g17(r.m.gm_w_rad_s) << ", \"phase_margin_deg\": " << g17(r.m.phase_margin_deg)
      << ", \"gain_reduction_margin_db\": " << g17(r.m.gain_reduction_margin_db) << ", \"gmr_w_rad_s\": " << g17(r.m.gmr_w_rad_s)
      << ", \"pm_w_rad_s\": " << g17(r.m.pm_w_rad_s) << ", \"active\": " << (r.m.active ? "true" : "false")
      << ", \"unstable_open\": " << r.m.unstable_open << ", \"unstable_closed\": " << r.m.unstable_closed
      << ", \"nonlinear_warnings\": " << r.warnings << ", \"gain_crossovers\": [";
    for (std::size_t i = 0; i < r.m.gain_crossovers.size(); ++i)
      o << (i ? ", " : "") << "{\"w_rad_s\": " << g17(r.m.gain_crossovers[i].w_rad_s) << ", \"pm_deg\": " << g17(r.m.gain_crossovers[i].value) << "}";
    o << "], \"phase_crossovers\": [";
    for (std::size_t i = 0; i < r.m.phase_crossovers.size(); ++i)
      o << (i ? ", " : "") << "{\"w_rad_s\": " << g17(r.m.phase_crossovers[i].w_rad_s) << ", \"gm_db\": " << g17(r.m.phase_crossovers[i].value) << "}";
    o << "]}";
  }
  o << "\n]}\n";
  return o.str();
}

std::string margins_svg(const std::vector<MarginRow>& rows, const std::string& title) {
  const double W = 900, Hp = 260, left = 70, right = 160, top = 40, gap = 60;
  double t0 = 1e300, t1 = -1e300;
  for (const auto& r : rows) {
    t0 = std::min(t0, r.t_s);
    t1 = std::max(t1, r.t_s);
  }
  if (!(t1 > t0)) t1 = t0 + 1;
  std::map<std::string, std::vector<const MarginRow*>> by_loop;
  for (const auto& r : rows) by_loop[r.loop].push_back(&r);
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
  std::ostringstream o;
  const double Ht = top + 2 * Hp + gap + 50;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << Ht << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  o << "<!-- inactive loops (zero loop gain) and loops without a crossover have no point -->\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<text x=\"" << left << "\" y=\"22\" font-size=\"15\">" << json_escape(title) << "</text>\n";
  // Panel p: 0 gain margin (dB, clipped to [-20, 40]), 1 phase margin (deg, [-90, 180]).
  for (int p = 0; p < 2; ++p) {
    const double y0 = top + p * (Hp + gap), lo = p == 0 ? -20 : -90, hi = p == 0 ? 40 : 180;
    const double pw = W - left - right;
    auto X = [&](double t) { return left + (t - t0) / (t1 - t0) * pw; };
    auto Y = [&](double v) { return y0 + Hp - (std::min(std::max(v, lo), hi) - lo) / (hi - lo) * Hp; };
    o << "<rect x=\"" << left << "\" y=\"" << y0 << "\" width=\"" << pw << "\" height=\"" << Hp << "\" fill=\"none\" stroke=\"#444\"/>\n";
    const double step = p == 0 ? 10 : 30;
    for (double v = lo; v <= hi + 1e-9; v += step) {
      o << "<line x1=\"" << left << "\" x2=\"" << left + pw << "\" y1=\"" << Y(v) << "\" y2=\"" << Y(v) << "\" stroke=\""
        << (v == 0 ? "#000" : "#ddd") << "\"/>\n";
      o << "<text x=\"" << left - 6 << "\" y=\"" << Y(v) + 4 << "\" text-anchor=\"end\">" << v << "</text>\n";
    }
    for (int k = 0; k <= 10; ++k) {
      const double t = t0 + (t1 - t0) * k / 10;
      char b[32];
      std::snprintf(b, sizeof b, "%.0f", t);
      o << "<text x=\"" << X(t) << "\" y=\"" << y0 + Hp + 16 << "\" text-anchor=\"middle\">" << b << "</text>\n";
    }
    o << "<text x=\"30\" y=\"" << y0 + Hp / 2 << "\" transform=\"rotate(-90 30 " << y0 + Hp / 2 << ")\" text-anchor=\"middle\">"
      << (p == 0 ? "gain margin (dB)" : "phase margin (deg)") << "</text>\n";
    int c = 0;
    for (const auto& [loop, pts] : by_loop) {
      std::string path;
      bool pen = false;
      for (const MarginRow* r : pts) {
        const double v = p == 0 ? r->m.gain_margin_db : r->m.phase_margin_deg;
        if (!std::isfinite(v)) {
          pen = false;
          continue;
        }
        char b[64];
        std::snprintf(b, sizeof b, "%s%.2f,%.2f ", pen ? "L" : "M", X(r->t_s), Y(v));
        path += b;
        pen = true;
        o << "<circle cx=\"" << X(r->t_s) << "\" cy=\"" << Y(v) << "\" r=\"2.2\" fill=\"" << colours[c % 6] << "\"/>\n";
      }
      o << "<path d=\"" << path << "\" fill=\"none\" stroke=\"" << colours[c % 6] << "\" stroke-width=\"1.4\"/>\n";
      if (p == 0)
        o << "<text x=\"" << left + pw + 10 << "\" y=\"" << y0 + 16 + 16 * c << "\" fill=\"" << colours[c % 6] << "\">" << json_escape(loop)
          << "</text>\n";
      ++c;
    }
  }
  o << "<text x=\"" << left + (W - left - right) / 2 << "\" y=\"" << Ht - 10 << "\" text-anchor=\"middle\">time (s); "
    << "no point: loop inactive or no crossover (infinite margin)</text>\n</svg>\n";
  return o.str();
}

std::string bode_svg(const std::vector<double>& w, const std::vector<double>& mag, const std::vector<double>& ph,
                     const std::string& title) {
  std::ostringstream o;
  const double W = 1000, H = 360, left = 60, top = 40, pw = 400, ph_h = 120, gap = 40;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
    << "\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<text x=\"" << left << "\" y=\"20\" font-size=\"14\">" << json_escape(title) << "</text>\n";
  if (w.size() < 2) return o.str() + "</svg>\n";
  auto finite_range = [](const std::vector<double>& v, double& lo, double& hi) {
    lo = 1e300;
    hi = -1e300;
    for (double x : v)
      if (std::isfinite(x)) {
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    if (!(hi > lo)) {
      lo -= 1;
      hi += 1;
    }
  };
  double mlo, mhi, plo, phi;
  finite_range(mag, mlo, mhi);
  finite_range(ph, plo, phi);
  const double lw0 = std::log10(w.front()), lw1 = std::log10(w.back());
  // panel: x values, y values, ranges, box position
  auto panel = [&](const std::vector<double>& xs, bool logx, double x0, double x1, const std::vector<double>& ys, double y0,
                   double y1, double bx, double by, double bw, double bh, const char* xl, const char* yl, double yref) {
    auto X = [&](double x) { return bx + ((logx ? std::log10(x) : x) - x0) / (x1 - x0) * bw; };
    auto Y = [&](double y) { return by + bh - (y - y0) / (y1 - y0) * bh; };
    o << "<rect x=\"" << bx << "\" y=\"" << by << "\" width=\"" << bw << "\" height=\"" << bh << "\" fill=\"none\" stroke=\"#444\"/>\n";
    if (yref >= y0 && yref <= y1)
      o << "<line x1=\"" << bx << "\" x2=\"" << bx + bw << "\" y1=\"" << Y(yref) << "\" y2=\"" << Y(yref) << "\" stroke=\"#999\" stroke-dasharray=\"4 3\"/>\n";
    std::string path;
    bool pen = false;
    for (std::size_t i = 0; i < xs.size(); ++i) {
      if (!std::isfinite(xs[i]) || !std::isfinite(ys[i])) {
        pen = false;
        continue;
      }
      char b[64];
      std::snprintf(b, sizeof b, "%s%.2f,%.2f ", pen ? "L" : "M", X(xs[i]), Y(ys[i]));
      path += b;
      pen = true;
    }
    o << "<path d=\"" << path << "\" fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"1.5\"/>\n";
    char b[64];
    std::snprintf(b, sizeof b, "%.3g", logx ? std::pow(10, x0) : x0);
    o << "<text x=\"" << bx << "\" y=\"" << by + bh + 13 << "\">" << b << "</text>\n";
    std::snprintf(b, sizeof b, "%.3g", logx ? std::pow(10, x1) : x1);
    o << "<text x=\"" << bx + bw << "\" y=\"" << by + bh + 13 << "\" text-anchor=\"end\">" << b << "</text>\n";
    o << "<text x=\"" << bx + bw / 2 << "\" y=\"" << by + bh + 13 << "\" text-anchor=\"middle\">" << xl << "</text>\n";
    std::snprintf(b, sizeof b, "%.3g", y1);
    o << "<text x=\"" << bx - 4 << "\" y=\"" << by + 9 << "\" text-anchor=\"end\">" << b << "</text>\n";
    std::snprintf(b, sizeof b, "%.3g", y0);
    o << "<text x=\"" << bx - 4 << "\" y=\"" << by + bh << "\" text-anchor=\"end\">" << b << "</text>\n";
    o << "<text x=\"" << bx + 4 << "\" y=\"" << by + 12 << "\">" << yl << "</text>\n";
  };
  panel(w, true, lw0, lw1, mag, mlo, mhi, left, top, pw, ph_h, "w (rad/s)", "|L| (dB)", 0.0);
  panel(w, true, lw0, lw1, ph, plo, phi, left, top + ph_h + gap, pw, ph_h, "w (rad/s)", "phase (deg)", -180.0);
  panel(ph, false, plo, phi, mag, mlo, mhi, left + pw + 80, top, 440, 2 * ph_h + gap, "phase (deg): Nichols", "|L| (dB)", 0.0);
  o << "</svg>\n";
  return o.str();
}

void write_bode_files(const std::filesystem::path& dir, const LinearModel& m, const std::string& loop, double t_s) {
  if (m.h_s > 0 && !(std::numbers::pi / m.h_s > 1e-2)) {
    char b[160];
    std::snprintf(b, sizeof b, "Bode chart: the sample interval %.6g s is too long: its Nyquist frequency %.6g rad/s is "
                  "below the chart's lowest frequency, 0.01 rad/s", m.h_s, std::numbers::pi / m.h_s);
    throw LinearError(b);
  }
  const FrequencyEvaluator G(m, 0, 0);
  std::string s = "w_rad_s,mag_db,phase_deg\n";
  std::vector<double> ws, mags, phs;
  double unwrap = 0, prev = 0;
  for (int i = 0; i < 400; ++i) {
    const double w = 1e-2 * std::pow(std::min(1e3, std::numbers::pi / m.h_s) / 1e-2, i / 399.0);
    const cd L = -G(w);
    double ph = std::arg(L) * 180 / std::numbers::pi;
    if (i) {
      while (ph + unwrap - prev > 180) unwrap -= 360;
      while (ph + unwrap - prev < -180) unwrap += 360;
    }
    prev = ph + unwrap;
    char line[128];
    std::snprintf(line, sizeof line, "%.8g,%.8g,%.8g\n", w, 20 * std::log10(std::abs(L)), prev);
    s += line;
    ws.push_back(w);
    mags.push_back(20 * std::log10(std::abs(L)));
    phs.push_back(prev);
  }
  std::string name = loop;
  for (auto& ch : name)
    if (ch == '.' || ch == '/') ch = '_';
  char tb[32];
  std::snprintf(tb, sizeof tb, "%.2f", t_s);
  write_file_atomic(dir / ("bode_" + name + "_" + tb + ".csv"), s);
  write_file_atomic(dir / ("bode_" + name + "_" + tb + ".svg"),
                    bode_svg(ws, mags, phs, loop + " broken, t = " + std::string(tb) + " s: Bode and Nichols"));
}

}  // namespace arfds::linear

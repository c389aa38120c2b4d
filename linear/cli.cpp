#include "linear/cli.hpp"

#include <getopt.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <optional>
#include <iostream>
#include <string>
#include <vector>

#include "linear/analysis.hpp"
#include "linear/output.hpp"
#include "linear/trim.hpp"

namespace fs = std::filesystem;

namespace arfds::linear {

namespace {

constexpr int kOk = 0, kFailure = 1, kUsage = 2, kInput = 3;

const char* kCommon =
    "  -s, --set NAME=VALUE  a run parameter (repeatable)\n"
    "      --stop SIG<V|SIG>V the trajectory ends when every such condition holds; a time\n"
    "                        after that is refused (repeatable)\n"
    "      --hold SIG        force SIG to its value at the operating point (repeatable;\n"
    "                        e.g. guidance.alpha_cmd_deg, guidance.bank_cmd_deg)\n"
    "  -t, --at T            time on the trajectory, s (default t0)\n"
    "  -o, --out DIR         output folder (created; default: print only)\n";

const char* kLinearizeHelp =
    "usage: arfds linearize DIAGRAM.yaml [--at T] --input SIG... --output SIG... [--discrete]\n"
    "                       [--sample-steps K] [options]\n"
    "\n"
    "Fly the diagram from its initial conditions to t = T s (default t0) and linearise it\n"
    "there by central differences (docs/linear.md): the continuous model over the\n"
    "continuous states (every discrete memory held), or with --discrete the sampled system\n"
    "over the continuous states and the blocks' discrete states, one sample = K steps of\n"
    "the run (default 1). Inputs are forced signals, outputs the values their blocks compute.\n"
    "Prints the modes (eigenvalues, frequency, damping, the states each moves); writes\n"
    "DIR/linear.json (A, B, C, D, operating point, modes, warnings) and DIR/modes.txt.\n"
    "\n"
    "  -i, --input SIG       an input (repeatable)\n"
    "  -y, --output SIG      an output (repeatable)\n"
    "  -d, --discrete        the sampled system\n"
    "  -k, --sample-steps K  integration steps per sample (--discrete)\n";

const char* kMarginsHelp =
    "usage: arfds margins DIAGRAM.yaml --break SIG... [--at T | --from T0 --to T1 --every N]\n"
    "                     [--min-qbar Q] [--bode] [options]\n"
    "\n"
    "Break each loop in turn at signal SIG (the others stay closed), linearise the sampled\n"
    "system from SIG forced to SIG as computed, and find the open loop's gain and phase\n"
    "margins and crossovers (docs/linear.md). Along the trajectory every N s from T0 to T1,\n"
    "skipping points where the q-bar signal is below Q psf. Writes DIR/margins.csv,\n"
    "DIR/margins.json, DIR/margins.svg (margins against time) and with --bode\n"
    "DIR/bode_<loop>_<t>.csv (frequency, magnitude dB, phase deg) and .svg (Bode and\n"
    "Nichols charts) at each point. The\n"
    "sweep ends with the trajectory (--stop); a run failing on the way keeps the points\n"
    "before it in the files and exits 1.\n"
    "\n"
    "  -b, --break SIG       a loop's break signal (repeatable)\n"
    "      --from T0, --to T1, --every N   times along the trajectory, s\n"
    "      --min-qbar Q      skip points below Q psf (signal --qbar-signal, default qbar_psf)\n"
    "      --qbar-signal S, --mach-signal S  (defaults qbar_psf, mach)\n"
    "  -k, --sample-steps K  integration steps per control sample (default 1)\n"
    "      --bode            write the open-loop frequency response at each point\n";

bool parse_double(const char* s, double& v) {
  char* end = nullptr;
  v = std::strtod(s, &end);
  return *s && !*end && std::isfinite(v);
}

struct Common {
  OperatingPointSpec spec;
  std::string out;
};

int usage(const char* help, const std::string& msg);

// The options every linear command takes (--set, --stop, --hold, --out, --at, --help) added
// to a command's own: one getopt table per command, one place for the shared ones. `own`
// handles the command's options and returns "" or what is wrong with one. Returns -1 to go
// on (cm and file filled) or the exit code (help printed, or a usage error).
using OwnOption = std::function<std::string(int c, const char* arg)>;
int parse_command(int argc, char** argv, const char* name, const char* help, std::vector<option> longopts,
                  std::string shortopts, const OwnOption& own, Common& cm, std::string& file) {
  for (const option& o : std::initializer_list<option>{{"set", required_argument, nullptr, 's'},
                                                       {"stop", required_argument, nullptr, 'S'},
                                                       {"hold", required_argument, nullptr, 'H'},
                                                       {"out", required_argument, nullptr, 'o'},
                                                       {"at", required_argument, nullptr, 't'},
                                                       {"help", no_argument, nullptr, 'h'}})
    longopts.push_back(o);
  longopts.push_back({nullptr, 0, nullptr, 0});
  shortopts += "s:o:t:h";
  const std::string me = std::string(name) + ": ";
  optind = 0;
  opterr = 0;
  for (int c; (c = getopt_long(argc, argv, shortopts.c_str(), longopts.data(), nullptr)) != -1;) {
    switch (c) {
      case 's': {
        const std::string a = optarg;
        const auto k = a.find('=');
        double v;
        if (k == std::string::npos || k == 0 || !parse_double(a.c_str() + k + 1, v))
          return usage(help, me + "--set takes NAME=VALUE with a finite number, not '" + a + "'");
        cm.spec.params.emplace_back(a.substr(0, k), v);
        break;
      }
      case 'S': cm.spec.stop.emplace_back(optarg); break;
      case 'H': cm.spec.hold.emplace_back(optarg); break;
      case 'o': cm.out = optarg; break;
      case 't': {
        double v;
        if (!parse_double(optarg, v)) return usage(help, me + "--at takes a finite time in s");
        cm.spec.at_s = v;
        break;
      }
      case 'h': std::cout << help << kCommon; return kOk;
      case '?':
      case ':': return usage(help, me + "unknown option or missing value: " + argv[optind - 1]);
      default: {
        const std::string e = own(c, optarg);
        if (!e.empty()) return usage(help, me + e);
      }
    }
  }
  if (optind + 1 != argc) return usage(help, me + "give one DIAGRAM.yaml");
  file = argv[optind];
  return -1;
}

// --sample-steps K
std::string sample_steps(const char* arg, LinearizeOptions& lo) {
  double v;
  if (!parse_double(arg, v) || v < 1 || v > 100000 || v != std::floor(v)) return "--sample-steps takes a whole number 1..100000";
  lo.steps_per_sample = static_cast<int>(v);
  return "";
}

int usage(const char* help, const std::string& msg) {
  std::cerr << "arfds: " << msg << "\n\n" << help << kCommon;
  return kUsage;
}

std::shared_ptr<const Diagram> load(const std::string& file) { return Diagram::load(file); }

void make_dir(const std::string& d) {
  std::error_code ec;
  fs::create_directories(d, ec);
  if (ec) throw LinearError("cannot create " + d + ": " + ec.message());
}

}  // namespace

int cmd_linearize(int argc, char** argv) {
  Common cm;
  std::string file;
  std::vector<std::string> ins, outs;
  bool discrete = false;
  LinearizeOptions lo;
  const int rc = parse_command(argc, argv, "linearize", kLinearizeHelp,
                               {{"input", required_argument, nullptr, 'i'},
                                {"output", required_argument, nullptr, 'y'},
                                {"discrete", no_argument, nullptr, 'd'},
                                {"sample-steps", required_argument, nullptr, 'k'}},
                               "i:y:dk:",
                               [&](int c, const char* arg) -> std::string {
                                 switch (c) {
                                   case 'i': ins.emplace_back(arg); return "";
                                   case 'y': outs.emplace_back(arg); return "";
                                   case 'd': discrete = true; return "";
                                   case 'k': return sample_steps(arg, lo);
                                 }
                                 return "unknown option";
                               },
                               cm, file);
  if (rc >= 0) return rc;
  try {
    auto d = load(file);
    const auto t0 = std::chrono::steady_clock::now();
    OperatingPoint op(d, cm.spec);
    const auto t1 = std::chrono::steady_clock::now();
    const LinearModel m = discrete ? linearize_discrete(op, ins, outs, lo) : linearize_continuous(op, ins, outs, lo);
    const auto md = modes(m);
    const auto t2 = std::chrono::steady_clock::now();
    std::printf("%s at t = %.6g s: %zu states, %zu inputs, %zu outputs (%s%s); flown in %.1f ms, linearised in %.1f ms\n",
                d->name().c_str(), m.t_s, m.states.size(), m.inputs.size(), m.outputs.size(),
                discrete ? "discrete, h = " : "continuous", discrete ? (std::to_string(m.h_s) + " s").c_str() : "",
                std::chrono::duration<double, std::milli>(t1 - t0).count(),
                std::chrono::duration<double, std::milli>(t2 - t1).count());
    const std::string table = modes_text(m, md);
    std::fputs(table.c_str(), stdout);
    for (const auto& w : m.warnings) std::printf("warning: %s\n", w.c_str());
    for (const auto& hb : m.held) std::printf("held: %s\n", hb.c_str());
    if (!cm.out.empty()) {
      make_dir(cm.out);
      write_file_atomic(fs::path(cm.out) / "linear.json", model_json(m, md));
      write_file_atomic(fs::path(cm.out) / "modes.txt", table);
    }
    return kOk;
  } catch (const LoadError& e) {
    std::cerr << e.what() << "\n";
    return kInput;
  } catch (const LinearError& e) {
    std::cerr << "arfds linearize: " << e.what() << "\n";
    return kInput;
  } catch (const std::exception& e) {
    std::cerr << "arfds linearize: " << e.what() << "\n";
    return kFailure;
  }
}

int cmd_margins(int argc, char** argv) {
  Common cm;
  std::string file;
  std::vector<std::string> breaks;
  std::optional<double> from, to, every;
  double min_qbar = -1e300;
  std::string qsig = "qbar_psf", msig = "mach";
  bool bode = false;
  LinearizeOptions lo;
  const int rc = parse_command(argc, argv, "margins", kMarginsHelp,
                               {{"break", required_argument, nullptr, 'b'},
                                {"from", required_argument, nullptr, 'F'},
                                {"to", required_argument, nullptr, 'T'},
                                {"every", required_argument, nullptr, 'E'},
                                {"min-qbar", required_argument, nullptr, 'Q'},
                                {"qbar-signal", required_argument, nullptr, 'q'},
                                {"mach-signal", required_argument, nullptr, 'm'},
                                {"sample-steps", required_argument, nullptr, 'k'},
                                {"bode", no_argument, nullptr, 'B'}},
                               "b:k:",
                               [&](int c, const char* arg) -> std::string {
                                 double v;
                                 switch (c) {
                                   case 'b': breaks.emplace_back(arg); return "";
                                   case 'F':
                                   case 'T':
                                   case 'E':
                                   case 'Q':
                                     if (!parse_double(arg, v)) return "a time, interval or q-bar must be a finite number";
                                     if (c == 'Q')
                                       min_qbar = v;
                                     else
                                       (c == 'F' ? from : c == 'T' ? to : every) = v;
                                     return "";
                                   case 'q': qsig = arg; return "";
                                   case 'm': msig = arg; return "";
                                   case 'B': bode = true; return "";
                                   case 'k': return sample_steps(arg, lo);
                                 }
                                 return "unknown option";
                               },
                               cm, file);
  if (rc >= 0) return rc;
  if (breaks.empty()) return usage(kMarginsHelp, "margins: give at least one --break SIGNAL");
  const std::optional<double> at = cm.spec.at_s;
  std::vector<double> times;
  if (at) {
    times.push_back(*at);
  } else if (from && to && every) {
    try {
      times = sweep_times(*from, *to, *every, kMaxSweepPoints);
    } catch (const LinearError& e) {
      return usage(kMarginsHelp, std::string("margins: ") + e.what());
    }
  } else {
    return usage(kMarginsHelp, "margins: give --at T or --from, --to and --every");
  }
  try {
    auto d = load(file);
    for (const auto& b : breaks)
      if (d->signals()[real_signal(*d, b, "break")].producer < 0)
        throw LinearError("break signal '" + b + "' is a free input: no block computes it, so there is no loop to break there");
    const auto qid = real_signal(*d, qsig, "q-bar");
    const auto mid = real_signal(*d, msig, "Mach");
    if (!cm.out.empty()) make_dir(cm.out);
    const auto c0 = std::chrono::steady_clock::now();
    OperatingPointSpec first = cm.spec;
    first.at_s = times.front();
    OperatingPoint op(d, first);
    std::vector<MarginRow> rows;
    std::size_t points = 0;
    std::string ended;
    bool failed = false;
    bool analysis_failed = false;  // a point's linearisation, not the trajectory
    for (std::size_t k = 0; k < times.size(); ++k) {
      if (k) {
        try {
          op.advance_to(times[k]);
        } catch (const LinearError& e) {
          // The sweep ends with the trajectory; a run that fails on the way (a departure
          // ending in a numerical fault) keeps the points before it and exits 1.
          failed = std::string(e.what()).find("past the end of the trajectory") == std::string::npos;
          ended = e.what();
          break;
        }
      }
      const double qbar = op.sim().signal(qid);
      if (qbar < min_qbar) continue;
      const std::size_t rows_before = rows.size();
      for (const auto& b : breaks) {
        LinearModel m;
        MarginRow r;
        try {
          r = margin_row(op, b, lo, qbar, mid, &m);
        } catch (const LinearError& e) {
          if (rows.empty()) throw;  // nothing analysed yet: the input is wrong
          // A later point that cannot be analysed ends the sweep like a failed trajectory.
          failed = analysis_failed = true;
          ended = e.what();
          break;
        }
        if (!r.m.active)
          std::printf("t = %8.2f s  M %6.3f  qbar %8.2f psf  %-32s inactive (zero loop gain: a dead band or a regime off)\n", r.t_s,
                      r.mach, r.qbar_psf, b.c_str());
        else
          std::printf("t = %8.2f s  M %6.3f  qbar %8.2f psf  %-32s GM %+8.3f dB at %8.4g rad/s  (%+8.3f dB at %8.4g)  PM %8.3f deg at "
                      "%8.4g rad/s  unstable roots open %d closed %d%s\n",
                      r.t_s, r.mach, r.qbar_psf, b.c_str(), r.m.gain_margin_db, r.m.gm_w_rad_s, r.m.gain_reduction_margin_db,
                      r.m.gmr_w_rad_s, r.m.phase_margin_deg, r.m.pm_w_rad_s, r.m.unstable_open, r.m.unstable_closed,
                      r.warnings ? ("  (" + std::to_string(r.warnings) + " nonlinear warnings)").c_str() : "");
        if (bode && !cm.out.empty()) write_bode_files(cm.out, m, b, r.t_s);
        rows.push_back(std::move(r));
      }
      if (rows.size() > rows_before) ++points;
      if (failed) break;
    }
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
    if (!ended.empty())
      std::printf("the sweep stops%s: %s\n",
                  analysis_failed ? " (a point could not be analysed)" : failed ? " (the trajectory failed)" : "", ended.c_str());
    std::printf("%zu points, %zu loop analyses in %.2f s\n", points, rows.size(), secs);
    if (!cm.out.empty()) {
      write_file_atomic(fs::path(cm.out) / "margins.csv", margins_csv(rows));
      write_file_atomic(fs::path(cm.out) / "margins.json", margins_json(rows));
      write_file_atomic(fs::path(cm.out) / "margins.svg", margins_svg(rows, d->name() + ": loop margins along the trajectory"));
    }
    return failed ? kFailure : kOk;
  } catch (const LoadError& e) {
    std::cerr << e.what() << "\n";
    return kInput;
  } catch (const LinearError& e) {
    std::cerr << "arfds margins: " << e.what() << "\n";
    return kInput;
  } catch (const std::exception& e) {
    std::cerr << "arfds margins: " << e.what() << "\n";
    return kFailure;
  }
}

}  // namespace arfds::linear

namespace arfds::linear {

namespace {
const char* kTrimHelp =
    "usage: arfds trim DIAGRAM.yaml --free SIG:LO:HI[:X0]... --zero SIG[=TARGET]...\n"
    "                  [--force SIG=VALUE]... [--at T] [--tol E] [--max-iter N] [options]\n"
    "\n"
    "Find values of the free signals (forced, within [LO, HI]) that bring each equation's\n"
    "signal to its target (default 0) at the operating point (t = T s, default t0), by\n"
    "Levenberg-Marquardt on the diagram's own major-pass outputs (docs/linear.md). Prints\n"
    "the values, residuals, iterations and the Jacobian's condition number; writes\n"
    "DIR/trim.json. A trim not found says which equation missed and by how much (exit 1).\n"
    "\n"
    "  -f, --free SIG:LO:HI[:X0]  a control or a continuous state BLOCK.x[I] (repeatable)\n"
    "  -z, --zero SIG[=TARGET]    an equation (repeatable); SIG may be d/dt:BLOCK.x[I], the\n"
    "                             derivative of a continuous state\n"
    "  -F, --force SIG=VALUE      hold a signal or state at a value: the condition (repeatable)\n"
    "      --tol E                |residual| that counts as met (default 1e-9)\n"
    "      --max-iter N           iterations (default 50)\n";

bool split_assign(const std::string& a, std::string& name, double& v) {
  const auto k = a.rfind('=');
  if (k == std::string::npos || k == 0) return false;
  name = a.substr(0, k);
  return parse_double(a.c_str() + k + 1, v);
}
}  // namespace

int cmd_trim(int argc, char** argv) {
  Common cm;
  std::string file;
  TrimSpec ts;
  double tol = 1e-9;
  const int rc = parse_command(
      argc, argv, "trim", kTrimHelp,
      {{"free", required_argument, nullptr, 'f'},
       {"zero", required_argument, nullptr, 'z'},
       {"force", required_argument, nullptr, 'F'},
       {"tol", required_argument, nullptr, 'E'},
       {"max-iter", required_argument, nullptr, 'N'}},
      "f:z:F:",
      [&](int c, const char* arg) -> std::string {
        double v;
        const std::string a = arg ? arg : "";
        switch (c) {
          case 'f': {
            std::vector<std::string> parts;
            for (std::size_t p = 0;;) {
              const auto q = a.find(':', p);
              parts.push_back(a.substr(p, q == std::string::npos ? std::string::npos : q - p));
              if (q == std::string::npos) break;
              p = q + 1;
            }
            TrimFree f;
            if ((parts.size() != 3 && parts.size() != 4) || parts[0].empty() || !parse_double(parts[1].c_str(), f.lo) ||
                !parse_double(parts[2].c_str(), f.hi) || (parts.size() == 4 && !parse_double(parts[3].c_str(), f.initial)))
              return "--free takes SIG:LO:HI[:X0] with finite numbers, not '" + a + "'";
            f.signal = parts[0];
            if (parts.size() == 3) f.initial = 0.5 * (f.lo + f.hi);
            ts.free.push_back(f);
            return "";
          }
          case 'z': {
            TrimEquation e;
            if (a.find('=') != std::string::npos) {
              if (!split_assign(a, e.signal, e.target)) return "--zero takes SIG or SIG=TARGET, not '" + a + "'";
            } else {
              e.signal = a;
            }
            ts.equations.push_back(e);
            return "";
          }
          case 'F': {
            std::string name;
            if (!split_assign(a, name, v)) return "--force takes SIG=VALUE, not '" + a + "'";
            ts.force.emplace_back(name, v);
            return "";
          }
          case 'E':
            if (!parse_double(arg, v) || !(v > 0)) return "--tol takes a number > 0";
            tol = v;
            return "";
          case 'N':
            if (!parse_double(arg, v) || v < 1 || v > 1e6 || v != std::floor(v)) return "--max-iter takes a whole number 1..1e6";
            ts.max_iterations = static_cast<int>(v);
            return "";
        }
        return "unknown option";
      },
      cm, file);
  if (rc >= 0) return rc;
  for (auto& e : ts.equations) e.tolerance = tol;
  try {
    auto d = load(file);
    OperatingPoint op(d, cm.spec);
    const TrimResult r = trim(op, ts);
    std::printf("%s at t = %.6g s: %s in %d iterations, Jacobian condition %.4g\n", d->name().c_str(), op.time(),
                r.converged ? "trimmed" : "NOT trimmed", r.iterations, r.condition);
    std::string js = "{\n  \"t_s\": " + std::to_string(op.time()) + ",\n  \"converged\": " + (r.converged ? "true" : "false") +
                     ",\n  \"iterations\": " + std::to_string(r.iterations) + ",\n  \"free\": [";
    char b[512];
    for (std::size_t j = 0; j < ts.free.size(); ++j) {
      std::printf("  free %-40s = %.10g%s\n", ts.free[j].signal.c_str(), r.values[j], r.at_bound[j] ? "  (at its bound)" : "");
      std::snprintf(b, sizeof b, "%s{\"signal\": \"%s\", \"value\": %.17g, \"at_bound\": %s}", j ? ", " : "",
                    json_escape(ts.free[j].signal).c_str(), r.values[j], r.at_bound[j] ? "true" : "false");
      js += b;
    }
    js += "],\n  \"equations\": [";
    for (std::size_t i = 0; i < ts.equations.size(); ++i) {
      std::printf("  equation %-36s residual %.4g\n", ts.equations[i].signal.c_str(), r.residuals[i]);
      std::snprintf(b, sizeof b, "%s{\"signal\": \"%s\", \"target\": %.17g, \"residual\": %.17g}", i ? ", " : "",
                    json_escape(ts.equations[i].signal).c_str(), ts.equations[i].target, r.residuals[i]);
      js += b;
    }
    std::snprintf(b, sizeof b, "],\n  \"jacobian_condition\": %.17g,\n  \"message\": \"", std::isfinite(r.condition) ? r.condition : 1e308);
    js += b + json_escape(r.message) + "\"\n}\n";
    if (!r.converged) std::fprintf(stderr, "arfds trim: %s\n", r.message.c_str());
    if (!cm.out.empty()) {
      make_dir(cm.out);
      write_file_atomic(fs::path(cm.out) / "trim.json", js);
    }
    return r.converged ? kOk : kFailure;
  } catch (const LoadError& e) {
    std::cerr << e.what() << "\n";
    return kInput;
  } catch (const LinearError& e) {
    std::cerr << "arfds trim: " << e.what() << "\n";
    return kInput;
  } catch (const std::exception& e) {
    std::cerr << "arfds trim: " << e.what() << "\n";
    return kFailure;
  }
}

}  // namespace arfds::linear

// arfds: the command line. Subcommands run, check, diagram, blocks, params.
// Exit codes: 0 ok, 1 run failure, 2 usage, 3 input error.
#include <getopt.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>

#include "apps/heap_pages.hpp"
#include "apps/check_watch.hpp"
#include "apps/commands.hpp"
#include "engine/kernel/build_info.hpp"
#include "engine/kernel/diagram.hpp"
#include "engine/kernel/load_warnings.hpp"
#include "engine/kernel/registry.hpp"
#include "engine/host/scenario_dot.hpp"
#include "engine/host/scenario_host.hpp"
#include "engine/host/scenario_run.hpp"
#include "report/src/report.hpp"
#include "engine/kernel/units.hpp"

namespace fs = std::filesystem;
using namespace arfds;

namespace {

constexpr int kOk = 0, kRunFailure = 1, kUsage = 2, kInputError = 3;

const char* kMainHelp =
    "usage: arfds COMMAND [options]\n"
    "\n"
    "Automatic Reentry Flight Dynamics Simulator (NASA TM X-3496), version " ARFDS_VERSION "\n"
    "\n"
    "commands:\n"
    "  run SCENARIO.lua      run a Lua scenario, write CSV/event/manifest files\n"
    "  check FILE            validate a diagram (.yaml) or scenario (.lua); list every problem\n"
    "  diagram FILE.yaml     draw a diagram as Graphviz DOT or SVG\n"
    "  blocks                list every block type with its parameters and ports\n"
    "  params FILE           list every named parameter with value, unit and meaning\n"
    "\n"
    "`arfds COMMAND --help` describes a command. Exit codes: 0 ok, 1 run failure,\n"
    "2 usage error, 3 input error.\n";

const char* kRunHelp =
    "usage: arfds run SCENARIO.lua [--out DIR] [--quiet] [--realtime] [--single-step]\n"
    "                 [--time-limit S] [--instruction-limit N] [--memory-limit MB]\n"
    "                 [--output-limit MB]\n"
    "\n"
    "Run a scenario script (docs/scenarios.md). Output goes to DIR (default\n"
    "./out/<scenario name>): results.json and, per run, record.csv, events.jsonl\n"
    "and manifest.json. A failed script leaves no output, except one stopped by a\n"
    "run's NaN/Inf: its files up to the last finite state are kept (exit 1).\n"
    "\n"
    "  -o, --out DIR      output folder (replaced if it holds an earlier arfds output)\n"
    "  -q, --quiet        no progress line, no summary, script print() silenced\n"
    "  -r, --realtime     pace steps at the step rate; count overruns\n"
    "  -s, --single-step  function switch 3: before every step print the chosen\n"
    "                     signals and wait for Enter (c = continue, q = end the\n"
    "                     scenario: that run stops, the script goes no further and\n"
    "                     the output so far is kept, exit 0)\n"
    "  -P, --no-plot      no run report (report.html; `arfds plot`)\n"
    "  -G, --images       also draw the report's PNG/SVG images with gnuplot (plots/)\n"
    "  -S, --set NAME=VALUE[UNIT]\n"
    "                     set parameter NAME in every run (after the script's own values);\n"
    "                     a unit is converted to the parameter's (--set XOFF=12in), one of\n"
    "                     another kind is refused; recorded in the manifest (command_line_set)\n"
    "  -t, --time-limit S wall-clock limit for the whole script, in seconds\n"
    "                     (default 3600; 0 = none)\n"
    "  -I, --instruction-limit N\n"
    "                     Lua instructions the script may execute (default 1e9; 0 = none);\n"
    "                     integration inside run:go is not counted\n"
    "  -M, --memory-limit MB\n"
    "                     memory the script's Lua state and its runs may hold\n"
    "                     (default 1024; 0 = none)\n"
    "  -B, --output-limit MB\n"
    "                     bytes the script may write: records, event logs, io writes\n"
    "                     (default 2048; 0 = none)\n"
    "  -h, --help         this text\n";

const char* kCheckHelp =
    "usage: arfds check FILE.yaml|FILE.lua\n"
    "       arfds check --watch FILE...   check again on every save of a file or what it includes\n"
    "\n"
    "Validate a diagram (load it and resolve its rates at the default step) or a\n"
    "scenario (compile it and run it without integrating, collecting unknown\n"
    "parameters and signals). Prints every problem and the models' warnings (an\n"
    "unstable transfer function); exits as `arfds run` would for the same file: 3 for\n"
    "an input error (a diagram, table, name or value that is wrong), 1 for an error the\n"
    "script raises itself, 0 when there is no problem (warnings do not count).\n";

const char* kDiagramHelp =
    "usage: arfds diagram FILE.yaml [--format dot|svg] [--output FILE]\n"
    "\n"
    "Print the block diagram as Graphviz DOT (default) or SVG (through `dot -Tsvg`).\n"
    "Blocks are boxes (name and type), subsystems clusters, signals edges; a dashed\n"
    "edge feeds a block that does not pass it straight through (state).\n"
    "\n"
    "  -f, --format dot|svg\n"
    "  -o, --output FILE   write here instead of standard output\n";

const char* kBlocksHelp =
    "usage: arfds blocks [TYPE]\n"
    "\n"
    "List every registered block type (or one) with its summary, parameters\n"
    "(name, unit, meaning, default) and input and output ports.\n";

const char* kParamsHelp =
    "usage: arfds params FILE.yaml|FILE.lua\n"
    "\n"
    "List every named parameter of a diagram with its default value, unit and\n"
    "meaning; for a scenario, of every model it loads, and the values each run\n"
    "changes.\n";

bool wants_help(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) return true;
  return false;
}

int usage(const char* help, const std::string& msg) {
  std::cerr << "arfds: " << msg << "\n\n" << help;
  return kUsage;
}

bool ends_with(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

// ---- run ------------------------------------------------------------------------

struct Progress {
  std::chrono::steady_clock::time_point last{};
  bool shown = false;
  void operator()(const ScenarioRun& r) {
    const auto now = std::chrono::steady_clock::now();
    if (shown && now - last < std::chrono::milliseconds(200)) return;
    last = now;
    shown = true;
    const Diagram& d = r.diagram();
    std::string line = "\r" + r.name() + ": t = ";
    char b[64];
    std::snprintf(b, sizeof b, "%9.2f s", r.time());
    line += b;
    // Guidance phase, altitude and velocity when the model exports them.
    if (auto id = d.find_signal("phase")) {
      std::snprintf(b, sizeof b, "  phase %g", r.sim().signal(*id));
      line += b;
    }
    if (auto id = d.find_signal("h_ft")) {
      std::snprintf(b, sizeof b, "  h = %.0f ft", r.sim().signal(*id));
      line += b;
    }
    if (auto id = d.find_signal("V_fps")) {
      std::snprintf(b, sizeof b, "  V = %.0f ft/s", r.sim().signal(*id));
      line += b;
    }
    std::fputs((line + "   ").c_str(), stdout);
    std::fflush(stdout);
  }
  void clear() {
    if (shown) std::fputs("\r\033[K", stdout);
    shown = false;
  }
};

struct SingleStep {
  bool free_running = false;
  bool operator()(const ScenarioRun& r) {
    if (free_running) return true;
    // One signal a line, 10 significant digits (70 signals at 17 digits on one line could
    // not be read); the files keep every digit.
    std::printf("[%s] t = %.10g s\n", r.name().c_str(), r.time());
    for (auto id : r.chosen_signals())
      std::printf("  %s = %.10g\n", r.diagram().signals()[id].name.c_str(), r.sim().signal(id));
    std::printf("(Enter: step, c: continue, q: end the scenario) ");
    std::fflush(stdout);
    char buf[64];
    if (!std::fgets(buf, sizeof buf, stdin)) {
      free_running = true;  // no more input: run on
      std::printf("\n");
      return true;
    }
    if (buf[0] == 'q') return false;
    if (buf[0] == 'c') free_running = true;
    return true;
  }
};

int cmd_run(int argc, char** argv) {
  static const option longopts[] = {{"out", required_argument, nullptr, 'o'},
                                    {"quiet", no_argument, nullptr, 'q'},
                                    {"realtime", no_argument, nullptr, 'r'},
                                    {"single-step", no_argument, nullptr, 's'},
                                    {"no-plot", no_argument, nullptr, 'P'},
                                    {"images", no_argument, nullptr, 'G'},
                                    {"set", required_argument, nullptr, 'S'},
                                    {"time-limit", required_argument, nullptr, 't'},
                                    {"instruction-limit", required_argument, nullptr, 'I'},
                                    {"memory-limit", required_argument, nullptr, 'M'},
                                    {"output-limit", required_argument, nullptr, 'B'},
                                    {"help", no_argument, nullptr, 'h'},
                                    {nullptr, 0, nullptr, 0}};
  ScenarioOptions opts;
  bool no_plot = false, images = false;
  optind = 0;
  opterr = 0;
  // A non-negative number (integers for -I and -M), all of optarg.
  auto number = [](const char* s, double& v) {
    char* end = nullptr;
    v = std::strtod(s, &end);
    return *s && !*end && std::isfinite(v) && v >= 0.0;
  };
  double v = 0.0;
  for (int c; (c = getopt_long(argc, argv, "o:qrsPGS:t:I:M:B:h", longopts, nullptr)) != -1;) {
    switch (c) {
      case 't':
        if (!number(optarg, v)) return usage(kRunHelp, "run: --time-limit takes seconds >= 0 (0 = none)");
        opts.time_limit_s = v;
        break;
      case 'I':
        if (!number(optarg, v) || v != std::floor(v) || v > 1.8e19)
          return usage(kRunHelp, "run: --instruction-limit takes a whole number >= 0");
        opts.limits.instructions = static_cast<std::uint64_t>(v);
        break;
      case 'M':
        if (!number(optarg, v) || v != std::floor(v) || v > 1.6e13)
          return usage(kRunHelp, "run: --memory-limit takes a whole number of MB >= 0");
        opts.limits.memory_bytes = static_cast<std::size_t>(v) << 20;
        break;
      case 'B':
        if (!number(optarg, v) || v != std::floor(v) || v > 1.6e13)
          return usage(kRunHelp, "run: --output-limit takes a whole number of MB >= 0");
        opts.limits.output_bytes = static_cast<std::uint64_t>(v) << 20;
        break;
      case 'o': opts.out_dir = optarg; break;
      case 'q': opts.quiet = true; break;
      case 'r': opts.hooks.realtime = true; break;
      case 's': opts.hooks.single_step = true; break;
      case 'P': no_plot = true; break;
      case 'G': images = true; break;
      case 'S': {
        const std::string a = optarg;
        const auto eq = a.find('=');
        RunHooks::SetParam sp;
        if (eq == std::string::npos || eq == 0 || !parse_value_with_unit(a.substr(eq + 1), sp.value, sp.unit))
          return usage(kRunHelp, "run: --set takes NAME=VALUE[UNIT], e.g. --set XOFF=12in (got '" + a + "')");
        sp.name = a.substr(0, eq);
        sp.given = a.substr(eq + 1);
        opts.hooks.set_params.push_back(sp);
        break;
      }
      case 'h': std::cout << kRunHelp; return kOk;
      default: return usage(kRunHelp, std::string("run: unknown or incomplete option '") + argv[optind - 1] + "'");
    }
  }
  if (optind != argc - 1) return usage(kRunHelp, "run: give exactly one scenario file");
  Progress progress;
  SingleStep stepper;
  const bool tty = ::isatty(STDOUT_FILENO) != 0;
  if (tty && !opts.quiet && !opts.hooks.single_step) {
    opts.hooks.progress = [&progress](const ScenarioRun& r) { progress(r); };
    opts.before_print = [&progress] { progress.clear(); };
  }
  opts.hooks.prompt = [&stepper](const ScenarioRun& r) { return stepper(r); };
  opts.on_warning = [&progress](const std::string& w) {
    progress.clear();
    std::cerr << w << "\n";
  };
  const ScenarioOutcome o = run_scenario(argv[optind], opts);
  progress.clear();
  if (o.exit_code != 0) {
    std::cerr << o.error << "\n";
    if (o.partial_output)
      std::cerr << "output (incomplete: a run stopped on a numerical fault; its files end at the last finite "
                   "state): "
                << o.out_dir.string() << "\n";
    return o.exit_code;
  }
  if (o.quit) std::cerr << kUserQuitMessage << " (the output so far is kept)\n";
  if (!opts.quiet) {
    for (const auto& r : o.runs) {
      std::printf("%s: %s at t = %.17g s%s, %lld steps", r.name.c_str(), r.result.stop_reason.c_str(),
                  r.result.t_s, r.result.interpolated ? " (interpolated crossing)" : "",
                  static_cast<long long>(r.result.steps));
      if (opts.hooks.realtime) std::printf(", %lld real-time overruns", static_cast<long long>(r.result.overruns));
      std::printf("\n");
      for (const auto& f : r.result.table_clamps) std::printf("%s: table clamped: %s\n", r.name.c_str(), describe_finding(f).c_str());
    }
    std::printf("output: %s\n", o.out_dir.c_str());
  }
  // The run report (docs/report.md): report.html per run (its own charts), and with
  // --images the gnuplot images too. A report that cannot be written (a full disk) fails
  // the command.
  int rc = kOk;
  if (!no_plot)
    for (const auto& r : o.runs)
      if (report::write_run_report(o.out_dir / r.name, opts.quiet, images) != 0) rc = kRunFailure;
  return rc;
}

// ---- check ----------------------------------------------------------------------

int check_diagram(const std::string& file) {
  std::shared_ptr<const Diagram> d;
  try {
    d = Diagram::check(file);  // every block-level problem, not just the first
  } catch (const LoadErrors& e) {
    const std::size_t n = e.all().size();
    std::cerr << e.what() << "\n" << file << ": " << n << (n == 1 ? " problem\n" : " problems\n");
    return kInputError;
  } catch (const LoadError& e) {
    std::cerr << e.what() << "\n";
    return kInputError;
  }
  int problems = 0;
  try {
    ScenarioRun run(d, "check");
    run.reset();  // resolves sampling periods against the step, calls every block's init
    run.hold();
  } catch (const std::exception& e) {
    std::cerr << file << ": error: at run start with default parameters: " << e.what() << "\n";
    ++problems;
  }
  for (const auto& p : d->params().all())
    if (p.unit.empty()) {
      std::cerr << p.where.str() << ": error: parameter '" << p.name << "' has no unit\n";
      ++problems;
    }
  for (const auto& w : load_warnings(d)) std::cerr << w << "\n";
  if (problems) return kInputError;
  std::printf("%s: ok: %zu blocks, %zu signals, %zu parameters, %zu free inputs\n", file.c_str(),
              d->blocks().size(), d->signals().size(), d->params().size(), d->free_inputs().size());
  return kOk;
}

int check_file(const std::string& file);

int cmd_check(int argc, char** argv) {
  if (wants_help(argc, argv)) {
    std::cout << kCheckHelp;
    return kOk;
  }
  std::vector<std::string> files;
  bool watch = false;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--watch") watch = true;
    else files.push_back(argv[i]);
  }
  if (watch) {
    if (files.empty()) return usage(kCheckHelp, "check --watch: give the files to watch");
    return app::watch_checks(files, check_file);
  }
  if (files.size() != 1) return usage(kCheckHelp, "check: give exactly one file");
  return check_file(files[0]);
}

int check_file(const std::string& file) {
  if (!ends_with(file, ".lua")) return check_diagram(file);
  ScenarioOptions opts;
  opts.check_only = true;
  opts.quiet = true;
  const ScenarioOutcome o = run_scenario(file, opts);
  for (const auto& p : o.problems) std::cerr << p << "\n";
  if (o.exit_code != 0 && o.problems.empty()) std::cerr << o.error << "\n";
  for (const auto& w : o.warnings) std::cerr << w << "\n";
  if (o.exit_code == 0) std::printf("%s: ok: %zu models, %zu runs\n", file.c_str(), o.models.size(), o.runs.size());
  return o.exit_code;  // as `arfds run` would exit: 3 input error, 1 an error the script raised
}

// ---- diagram --------------------------------------------------------------------

int cmd_diagram(int argc, char** argv) {
  static const option longopts[] = {{"format", required_argument, nullptr, 'f'},
                                    {"output", required_argument, nullptr, 'o'},
                                    {"help", no_argument, nullptr, 'h'},
                                    {nullptr, 0, nullptr, 0}};
  std::string format = "dot", output;
  optind = 0;
  opterr = 0;
  for (int c; (c = getopt_long(argc, argv, "f:o:h", longopts, nullptr)) != -1;) {
    switch (c) {
      case 'f': format = optarg; break;
      case 'o': output = optarg; break;
      case 'h': std::cout << kDiagramHelp; return kOk;
      default: return usage(kDiagramHelp, std::string("diagram: unknown or incomplete option '") + argv[optind - 1] + "'");
    }
  }
  if (format != "dot" && format != "svg") return usage(kDiagramHelp, "diagram: --format is dot or svg");
  if (optind != argc - 1) return usage(kDiagramHelp, "diagram: give exactly one diagram file");
  if (!output.empty() && app::replaces_input(output, argv[optind]))
    return usage(kDiagramHelp, "diagram: --output " + output + " is the diagram itself");
  std::string dot;
  try {
    dot = diagram_to_dot(*Diagram::load(argv[optind]));
  } catch (const LoadError& e) {
    std::cerr << e.what() << "\n";
    return kInputError;
  }
  std::string text = dot;
  if (format == "svg") {
    // Graphviz renders; the DOT goes through a temporary file to keep the pipe one-way.
    const fs::path tmp = fs::temp_directory_path() / ("arfds-diagram-" + std::to_string(::getpid()) + ".dot");
    if (FILE* f = std::fopen(tmp.c_str(), "wb")) {
      std::fwrite(dot.data(), 1, dot.size(), f);
      std::fclose(f);
    }
    const std::string cmd = "dot -Tsvg '" + tmp.string() + "'";
    FILE* p = ::popen(cmd.c_str(), "r");
    text.clear();
    if (p) {
      char buf[4096];
      for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) text.append(buf, n);
    }
    const int rc = p ? ::pclose(p) : -1;
    std::error_code ec;
    fs::remove(tmp, ec);
    if (rc != 0 || text.empty()) {
      std::cerr << "arfds: diagram: Graphviz `dot -Tsvg` failed (is Graphviz installed?)\n";
      return kRunFailure;
    }
  }
  if (output.empty()) {
    std::fwrite(text.data(), 1, text.size(), stdout);
    return kOk;
  }
  AtomicFile f(output);
  f.write(text);
  f.commit();
  return kOk;
}

// ---- blocks / params ------------------------------------------------------------

int cmd_blocks(int argc, char** argv) {
  if (wants_help(argc, argv)) {
    std::cout << kBlocksHelp;
    return kOk;
  }
  if (argc > 2) return usage(kBlocksHelp, "blocks: at most one block type");
  const auto& all = BlockRegistry::instance().all();
  if (argc == 2 && !all.count(argv[1])) {
    std::cerr << "arfds: blocks: no block type '" << argv[1] << "'\n";
    return kInputError;
  }
  for (const auto& [type, info] : all) {
    if (argc == 2 && type != argv[1]) continue;
    std::printf("%s\n  %s\n", type.c_str(), info.summary.c_str());
    if (!info.params.empty()) std::printf("  parameters:\n");
    for (const auto& p : info.params) {
      std::string choices;
      for (const auto& c : p.choices) choices += (choices.empty() ? "; one of " : ", ") + c;
      std::printf("    %-16s [%s]  %s  (%s%s; %s%s)\n", p.name.c_str(), p.unit.c_str(), p.meaning.c_str(),
                  p.type_text().c_str(), choices.c_str(), p.required() ? "" : "default: ", p.default_text().c_str());
    }
    std::string ins, outs;
    for (const auto& s : info.inputs) ins += " " + s;
    for (const auto& s : info.outputs) outs += " " + s;
    std::printf("  inputs: %s\n  outputs:%s\n\n", ins.empty() ? " (none)" : ins.c_str(), outs.empty() ? " (none)" : outs.c_str());
  }
  return kOk;
}

void print_params(const Diagram& d) {
  std::printf("%s (%s): %zu parameters\n", d.name().c_str(), d.file().c_str(), d.params().size());
  for (const auto& p : d.params().all())
    std::printf("  %-32s = %-24.17g [%s]  %s\n", p.name.c_str(), p.default_value, p.unit.c_str(), p.meaning.c_str());
}

int cmd_params(int argc, char** argv) {
  if (wants_help(argc, argv)) {
    std::cout << kParamsHelp;
    return kOk;
  }
  if (argc != 2) return usage(kParamsHelp, "params: give exactly one file");
  const std::string file = argv[1];
  if (!ends_with(file, ".lua")) {
    try {
      print_params(*Diagram::load(file));
    } catch (const LoadError& e) {
      std::cerr << e.what() << "\n";
      return kInputError;
    }
    return kOk;
  }
  ScenarioOptions opts;
  opts.check_only = true;
  opts.quiet = true;
  const ScenarioOutcome o = run_scenario(file, opts);
  if (o.exit_code != 0) {
    for (const auto& p : o.problems) std::cerr << p << "\n";
    return kInputError;
  }
  for (const auto& [f, d] : o.models) print_params(*d);
  for (const auto& [run, changed] : o.run_params) {
    std::printf("run %s changes %zu parameters\n", run.c_str(), changed.size());
    for (const auto& [n, v] : changed) std::printf("  %-32s = %.17g\n", n.c_str(), v);
  }
  return kOk;
}

}  // namespace

// The top-level help and every registered command (`arfds` alone, `arfds help`).
void print_main_help(std::ostream& o) {
  o << kMainHelp;
  if (!app::commands().empty()) {
    o << "\nmore commands:\n";
    for (const auto& [name, c] : app::commands()) {
      char b[256];
      std::snprintf(b, sizeof b, "  %-20s  %s\n", name.c_str(), c.summary.c_str());
      o << b;
    }
  }
}

namespace {
int dispatch(int argc, char** argv);
}  // namespace

// A command's output that could not be written (a full disk, `> /dev/full`, a closed
// stdout) is a failure: it exited 0 with nothing said.
int main(int argc, char** argv) {
  const int rc = dispatch(argc, argv);
  std::cout.flush();
  errno = 0;
  if (std::fflush(stdout) != 0 || std::ferror(stdout) || std::cout.bad()) {
    std::fprintf(stderr, "arfds: cannot write the standard output: %s\n",
                 errno ? std::strerror(errno) : "a write failed (a full disk, or a closed output?)");
    return rc == kOk ? kRunFailure : rc;
  }
  return rc;
}

namespace {
int dispatch(int argc, char** argv) {
  arfds::use_large_heap_pages();
  if (argc < 2) {
    std::cerr << "arfds: no command\n\n";
    print_main_help(std::cerr);
    return kUsage;
  }
  std::string cmd = argv[1];
  // `arfds help COMMAND` is `arfds COMMAND --help`.
  static char help_flag[] = "--help";
  if (cmd == "help" && argc >= 3) {
    cmd = argv[2];
    argv[1] = argv[2];
    argv[2] = help_flag;
  }
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    print_main_help(std::cout);
    return kOk;
  }
  if (cmd == "--version") {
    std::cout << "arfds " ARFDS_VERSION " (" << build_kind() << " build)\n";
    return kOk;
  }
  try {
    if (cmd == "run") return cmd_run(argc - 1, argv + 1);
    if (cmd == "check") return cmd_check(argc - 1, argv + 1);
    if (cmd == "diagram") return cmd_diagram(argc - 1, argv + 1);
    if (cmd == "blocks") return cmd_blocks(argc - 1, argv + 1);
    if (cmd == "params") return cmd_params(argc - 1, argv + 1);
    if (auto it = app::commands().find(cmd); it != app::commands().end()) return it->second.fn(argc - 1, argv + 1);
  } catch (const LoadError& e) {
    std::cerr << e.what() << "\n";
    return kInputError;
  } catch (const std::exception& e) {
    std::cerr << "arfds: " << e.what() << "\n";
    return kRunFailure;
  }
  return usage(kMainHelp, "unknown command '" + cmd + "'");
}
}  // namespace

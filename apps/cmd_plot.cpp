// `arfds plot RUN_DIR [RUN_DIR...]`: the run report (docs/report.md).
#include <getopt.h>

#include <cstring>
#include <iostream>

#include "apps/commands.hpp"
#include "report/src/report.hpp"

namespace {

const char* kPlotHelp =
    "usage: arfds plot RUN_DIR [--no-images] [--gnuplot PROGRAM] [--quiet]\n"
    "       arfds plot RUN_DIR RUN_DIR... --out DIR [...]\n"
    "\n"
    "Write the run report into RUN_DIR (a run's folder: record.csv, steps.f64,\n"
    "events.jsonl, manifest.json, as `arfds run` writes them under --out DIR):\n"
    "  report.html      one self-contained page: the strip chart and cross-plots the\n"
    "                   scenario chose (run:report{}), peaks, events; zoom with the mouse\n"
    "  plots/*.png,svg  the same charts drawn by gnuplot, for documents\n"
    "Several RUN_DIRs are overlaid in one report in the folder --out DIR (never in a\n"
    "run's own folder), each run named by its run name and what differs between the\n"
    "runs. A channel a run did not record is shown as \"not recorded\".\n"
    "\n"
    "  -o, --out DIR       the report's folder (required for several runs)\n"
    "  --no-images         only report.html\n"
    "  --gnuplot PROGRAM   gnuplot program (default: gnuplot on PATH)\n"
    "  -q, --quiet         no summary lines\n"
    "  -h, --help          this text\n";

int cmd_plot(int argc, char** argv) {
  static const option longopts[] = {{"no-images", no_argument, nullptr, 'n'},
                                    {"out", required_argument, nullptr, 'o'},
                                    {"gnuplot", required_argument, nullptr, 'g'},
                                    {"quiet", no_argument, nullptr, 'q'},
                                    {"help", no_argument, nullptr, 'h'},
                                    {nullptr, 0, nullptr, 0}};
  arfds::report::ReportOptions opt;
  optind = 0;
  opterr = 0;
  for (int c; (c = getopt_long(argc, argv, "o:qh", longopts, nullptr)) != -1;) {
    switch (c) {
      case 'n': opt.images = false; break;
      case 'g': opt.gnuplot = optarg; break;
      case 'o': opt.out_dir = optarg; break;
      case 'q': opt.quiet = true; break;
      case 'h': std::cout << kPlotHelp; return 0;
      default:
        std::cerr << "arfds: plot: unknown or incomplete option '" << argv[optind - 1] << "'\n\n" << kPlotHelp;
        return 2;
    }
  }
  if (optind >= argc) {
    std::cerr << "arfds: plot: give at least one run folder\n\n" << kPlotHelp;
    return 2;
  }
  std::vector<std::filesystem::path> dirs(argv + optind, argv + argc);
  try {
    arfds::report::write_report(dirs, opt);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 3;
  }
  return 0;
}

const arfds::app::CommandRegistrar reg{"plot", "write a run's report: strip charts, cross-plots (HTML, PNG, SVG)",
                                       &cmd_plot};

}  // namespace

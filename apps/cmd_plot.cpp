// `arfds plot RUN_DIR [RUN_DIR...]`: the run report (docs/report.md).
#include <getopt.h>

#include <cstring>
#include <iostream>

#include "apps/commands.hpp"
#include "report/src/report.hpp"

namespace {

const char* kPlotHelp =
    "usage: arfds plot RUN_DIR [RUN_DIR...] [--no-images] [--gnuplot PROGRAM] [--quiet]\n"
    "\n"
    "Write the run report into the first RUN_DIR (a run's folder: record.csv,\n"
    "events.jsonl, manifest.json, as `arfds run` writes them under --out DIR):\n"
    "  report.html      one self-contained page: the 16 strip-chart channels against\n"
    "                   time with event markers, altitude and drag against velocity,\n"
    "                   the ground track, RCS jets and fuel; zoom with the mouse\n"
    "  plots/*.png,svg  the same charts drawn by gnuplot, for documents\n"
    "Several RUN_DIRs are overlaid in one report, each named by its run name and\n"
    "what differs between the runs. A channel a run did not record is shown as\n"
    "\"not recorded\".\n"
    "\n"
    "  --no-images         only report.html\n"
    "  --gnuplot PROGRAM   gnuplot program (default: gnuplot on PATH)\n"
    "  -q, --quiet         no summary lines\n"
    "  -h, --help          this text\n";

int cmd_plot(int argc, char** argv) {
  static const option longopts[] = {{"no-images", no_argument, nullptr, 'n'},
                                    {"gnuplot", required_argument, nullptr, 'g'},
                                    {"quiet", no_argument, nullptr, 'q'},
                                    {"help", no_argument, nullptr, 'h'},
                                    {nullptr, 0, nullptr, 0}};
  arfds::report::ReportOptions opt;
  optind = 0;
  opterr = 0;
  for (int c; (c = getopt_long(argc, argv, "qh", longopts, nullptr)) != -1;) {
    switch (c) {
      case 'n': opt.images = false; break;
      case 'g': opt.gnuplot = optarg; break;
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

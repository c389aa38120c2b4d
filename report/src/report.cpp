#include "report/src/report.hpp"

#include <cstdio>
#include <iostream>

#include "engine/host/recorder.hpp"
#include "report/src/html_util.hpp"
#include "report/src/images.hpp"

namespace fs = std::filesystem;

namespace arfds::report {

ReportFiles write_report(const std::vector<fs::path>& run_dirs, const ReportOptions& opt) {
  if (run_dirs.empty()) throw ReportError("arfds plot: error: no run folder given");
  if (run_dirs.size() > 1 && opt.out_dir.empty())
    throw ReportError("arfds plot: error: an overlay of several runs needs its own folder (--out DIR): "
                      "it never replaces a run's own report");
  const fs::path out = opt.out_dir.empty() ? run_dirs.front() : opt.out_dir;
  for (const auto& d : run_dirs) {
    std::error_code ec;
    if (run_dirs.size() > 1 && fs::equivalent(d, out, ec))
      throw ReportError("arfds plot: error: --out " + out.string() + " is one of the runs' folders: an overlay "
                        "never replaces a run's own report");
  }
  std::vector<RunData> runs;
  for (const auto& d : run_dirs) runs.push_back(load_run(d));
  const Layout layout = layout_for(runs);
  ReportFiles files;
  // Render everything before writing anything: a bad run leaves no report.
  const std::string html = render_html(runs, layout);
  if (opt.images) {
    bool missing = false;
    fs::create_directories(out);
    files.images = write_images(runs, layout, out / "plots", opt.gnuplot, missing);
    if (missing)
      files.warnings.push_back("arfds plot: warning: " + opt.gnuplot +
                               " not found (Debian package gnuplot-nox): PNG/SVG images not written");
  }
  fs::create_directories(out);
  files.html = out / "report.html";
  write_page(files.html, html);
  for (const auto& w : files.warnings) std::cerr << w << "\n";
  if (!opt.quiet) {
    std::printf("report: %s\n", files.html.c_str());
    if (!files.images.empty())
      std::printf("images: %s/{strip,...}.png and .svg (%zu files)\n", (out / "plots").c_str(),
                  files.images.size());
  }
  return files;
}

int write_run_report(const fs::path& run_dir, bool quiet, bool images) {
  try {
    ReportOptions o;
    o.quiet = quiet;
    o.images = images;
    write_report({run_dir}, o);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 3;
  }
}

}  // namespace arfds::report

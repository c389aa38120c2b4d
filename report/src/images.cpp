// gnuplot draws the document images: two scripts (the strip chart, the cross-plots)
// run at once, one whitespace-separated data file per run (the layout's signals in a
// fixed column order, NaN where a channel was not recorded, which gnuplot skips) and
// one of RCS jet steps.
#include "report/src/images.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

extern char** environ;

namespace fs = std::filesystem;

namespace arfds::report {

namespace {

const char* kJets[] = {"rolp", "roln", "pitp", "pitn", "yawp", "yawn"};
const char* kColors[] = {"#1f4e9c", "#c0392b", "#2e8b57", "#8e44ad", "#d35400", "#16a085"};
// Event markers, apart from every run colour and from each other (report.js uses the same).
const char* kPhaseColor = "#00a0b0";
const char* kInterfaceColor = "#d62728";
const char* kRcsColor = "#ff9900";

std::string num(double v) { return gnuplot_number(v); }
std::string gq(const std::string& s) { return gnuplot_quote(s); }

// A gnuplot string with escapes (double quotes), for two-line labels.
std::string gdq(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    if (c == '\n') {
      o += "\\n";
      continue;
    }
    o += c;
  }
  return o + "\"";
}

std::string unit_of(const std::vector<RunData>& runs, const std::string& sig) {
  for (const auto& r : runs)
    if (const Channel* c = r.channel(sig)) return c->unit;
  return "";
}

std::string with_unit(const std::string& label, const std::string& unit) {
  return unit.empty() ? label : label + " [" + unit + "]";
}

bool recorded(const std::vector<RunData>& runs, const std::string& sig) {
  for (const auto& r : runs)
    if (r.channel(sig)) return true;
  return false;
}

// The run's rows on its finest time column (every step when it recorded any); a
// print-list channel has its values at the rows of its own times, NaN between.
void write_data(const RunData& r, const Layout& layout, const fs::path& file) {
  std::ofstream o(file, std::ios::binary);
  const auto sigs = layout.signals();
  const std::vector<double>& grid = r.step_t_s.empty() ? r.t_s : r.step_t_s;
  std::vector<const Channel*> cols;
  std::vector<std::size_t> next;  // a print channel's next row on its own time column
  for (const auto& s : sigs) cols.push_back(r.channel(s));
  next.assign(cols.size(), 0);
  // Every-step data is thinned for gnuplot: every k-th row (about 2,000) and, for each
  // strip channel, the rows of the minimum and maximum of each of 400 bins, so that the
  // images keep every peak while drawing a few thousand points rather than every step.
  std::vector<char> keep(grid.size(), grid.size() <= 4000 ? 1 : 0);
  if (grid.size() > 4000) {
    const std::size_t n = grid.size(), k = (n + 1999) / 2000, bin = (n + 399) / 400;
    for (std::size_t i = 0; i < n; i += k) keep[i] = 1;
    keep[n - 1] = 1;
    for (const auto& ch : layout.strip) {
      const Channel* c = r.channel(ch.signal);
      if (!r.every_step(c)) continue;
      for (std::size_t a = 0; a < n; a += bin) {
        std::size_t lo = a, hi = a;
        for (std::size_t i = a; i < std::min(n, a + bin); ++i) {
          if (c->s[i] < c->s[lo]) lo = i;
          if (c->s[i] > c->s[hi]) hi = i;
        }
        keep[lo] = keep[hi] = 1;
      }
    }
  }
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (!keep[i] && &grid == &r.step_t_s) {
      // a print-list sample at this time is still written
      bool print = false;
      for (std::size_t k = 0; k < cols.size() && !print; ++k)
        if (cols[k] && &r.time_of(cols[k]) != &grid) {
          const auto& tc = r.time_of(cols[k]);
          std::size_t& j = next[k];
          while (j < tc.size() && tc[j] < grid[i]) ++j;
          print = j < tc.size() && tc[j] == grid[i];
        }
      if (!print) continue;
    }
    o << num(grid[i]);
    for (std::size_t k = 0; k < cols.size(); ++k) {
      const Channel* c = cols[k];
      const auto& tc = r.time_of(c);
      if (!c) {
        o << " NaN";
      } else if (&tc == &grid) {
        o << ' ' << num(c->s[i]);
      } else {
        std::size_t& j = next[k];
        while (j < tc.size() && tc[j] < grid[i]) ++j;
        o << ' ' << (j < tc.size() && tc[j] == grid[i] ? num(c->s[j]) : "NaN");
      }
    }
    o << '\n';
  }
  o.flush();  // a full disk shows here, not when the stream closes unchecked
  if (!o) throw ReportError(file.string() + ": error: cannot write plot data");
}

// Jet counts after each RCS event (steps), from t0 to the run's end.
bool write_jets(const RunData& r, const fs::path& file) {
  std::map<std::string, int> n;
  std::ofstream o(file, std::ios::binary);
  auto row = [&](double t) {
    o << num(t);
    for (const char* j : kJets) o << ' ' << n[j];
    o << '\n';
  };
  const std::vector<double>& grid = r.step_t_s.empty() ? r.t_s : r.step_t_s;
  if (grid.empty()) return false;
  row(grid.front());
  bool any = false;
  for (const auto& e : r.events) {
    if (e.cls != EventClass::Rcs) continue;
    std::istringstream ss(e.text);
    std::string rcs, jet;
    int k = 0;
    if (!(ss >> rcs >> jet >> k)) continue;
    n[jet] = k;
    row(e.t_s);
    any = true;
  }
  row(grid.back());
  return any;
}

}  // namespace

bool panel_drawn(const std::vector<RunData>& runs, const Panel& p) {
  for (const auto& r : runs)
    for (const auto& y : p.ys)
      if (r.channel(y) && (p.x == "t" || r.channel(p.x))) return true;
  return false;
}

bool strip_drawn(const std::vector<RunData>& runs, const Layout& layout) {
  for (const auto& c : layout.strip)
    if (recorded(runs, c.signal)) return true;
  return false;
}

std::array<std::string, 2> gnuplot_scripts(const std::vector<RunData>& runs, const Layout& layout,
                                           const std::vector<fs::path>& data_files, const fs::path& out_dir) {
  const auto sigs = layout.signals();
  auto col = [&](const std::string& s) {
    for (std::size_t i = 0; i < sigs.size(); ++i)
      if (sigs[i] == s) return std::to_string(i + 2);
    return std::string("1");
  };
  auto color = [](std::size_t i) { return std::string(kColors[i % 6]); };
  auto dash = [](std::size_t i) { return i == 0 ? std::string("1") : std::string("2"); };
  const auto labels = run_labels(runs);
  // Two scripts, each complete (gnuplot state does not cross between them): the strip
  // chart, and the cross-plots. The cross-plots start from the strip chart's reset lines
  // below. Drawn by one script, they had also inherited the strip chart's y-label font
  // (8 pt); now their y labels are in the 9 pt of every other label.
  std::ostringstream strip, cross;
  for (std::ostringstream* o : {&strip, &cross})
    *o << "# arfds plot: gnuplot script for the report images\n"
          "set encoding utf8\nset datafile missing 'NaN'\nset grid lc rgb '#dddddd'\n"
          "set key top right font ',9' opaque\n";
  const char* after_strip =
      "unset multiplot\nunset arrow\nset format x '%g'\nset tmargin\nset bmargin\nset lmargin\nset rmargin\n"
      "set key top right font ',9'\nset xrange [*:*]\nset autoscale xfix\n";
  cross << after_strip;
  // Event markers: phase changes (teal, kEventColors) and the interface (red) full
  // height, RCS jet changes as orange ticks at the bottom; first run solid.
  std::string arrows;
  for (std::size_t i = 0; i < runs.size(); ++i)
    for (const auto& e : runs[i].events) {
      if (e.cls == EventClass::Rcs) {
        arrows += "set arrow from " + num(e.t_s) + ", graph 0 to " + num(e.t_s) + ", graph 0.12 nohead lc rgb '" +
                  kRcsColor + "' dt " + dash(i) + " lw 0.8\n";
        continue;
      }
      if (e.cls != EventClass::Phase && e.cls != EventClass::Interface) continue;
      arrows += "set arrow from " + num(e.t_s) + ", graph 0 to " + num(e.t_s) + ", graph 1 nohead lc rgb '" +
                (e.cls == EventClass::Phase ? kPhaseColor : kInterfaceColor) + "' dt " + dash(i) + " lw 1\n";
    }
  auto term = [&](std::ostringstream& g, int k, int w, int h, const std::string& stem) {
    g << gnuplot_terminal(k, w, h, out_dir / (stem + "." + gnuplot_extension(k)));
  };
  for (int k = 0; k < 2 && strip_drawn(runs, layout); ++k) {
    // The strip chart: the channels stacked on one time axis.
    std::ostringstream& g = strip;
    const int n = static_cast<int>(layout.strip.size());
    term(g, k, 1000, 110 * n + 80, "strip");
    g << "set multiplot layout " << n << ",1 title " << gq("arfds strip chart: " + labels[0] + (runs.size() > 1 ? " and others" : "")) << "\n";
    double t0 = 1e300, t1 = -1e300;  // one time axis for every row, recorded or not
    for (const auto& r : runs)
      for (const auto* t : {&r.t_s, &r.step_t_s})
        if (!t->empty()) {
          t0 = std::min(t0, t->front());
          t1 = std::max(t1, t->back());
        }
    if (!(t1 > t0)) t1 = t0 + 1.0;
    g << "set lmargin 14\nset rmargin 3\nunset key\nset xrange [" << num(t0) << ":" << num(t1) << "]\n" << arrows;
    for (int c = 0; c < n; ++c) {
      const auto& ch = layout.strip[c];
      const bool last = c == n - 1;
      g << "set tmargin " << (c == 0 ? "1.5" : "0.3") << "\nset bmargin " << (last ? "2.5" : "0.3") << "\n";
      g << (last ? "set format x '%g'\nset xlabel 'time [s]'\n" : "set format x ''\nunset xlabel\n");
      g << "set ylabel " << gdq(ch.label + "\n[" + unit_of(runs, ch.signal) + "]") << " font ',8'\n";
      if (c == 0 && runs.size() > 1) g << "set key top right font ',8'\n";
      if (!recorded(runs, ch.signal)) {
        g << "set label 99 'not recorded' at graph 0.5, graph 0.5 center\nset yrange [0:1]\n"
             "plot NaN notitle\nunset label 99\nset autoscale y\n";
      } else {
        g << "plot ";
        for (std::size_t i = 0; i < runs.size(); ++i)
          g << (i ? ", " : "") << gq(data_files[i].string()) << " using 1:" << col(ch.signal) << " with lines lw 1.2 lc rgb '"
            << color(i) << "' dt " << dash(i) << " title " << gq(labels[i]);
        g << "\n";
      }
      if (c == 0) g << "unset key\n";
    }
    g << after_strip;
  }
  for (int k = 0; k < 2; ++k) {
    // The cross-plots, one image each.
    std::ostringstream& g = cross;
    for (const auto& p : layout.panels) {
      if (!panel_drawn(runs, p)) continue;  // no empty images
      term(g, k, 900, 560, p.id);
      const bool time_x = p.x == "t";
      g << "set title " << gq(p.title) << "\nset xlabel " << gq(with_unit(p.x_label, time_x ? "s" : unit_of(runs, p.x)))
        << "\nset ylabel " << gq(with_unit(p.y_label, unit_of(runs, p.ys[0]))) << "\n";
      if (time_x) g << arrows;
      std::vector<std::string> plots;
      for (std::size_t i = 0; i < runs.size(); ++i) {
        for (std::size_t y = 0; y < p.ys.size(); ++y) {
          const std::string& s = p.ys[y];
          const std::string short_name = s.substr(s.rfind('.') == std::string::npos ? 0 : s.rfind('.') + 1);
          std::string title = (runs.size() > 1 ? runs[i].name + ": " : "") + (p.ys.size() > 1 ? short_name : p.y_label);
          const std::string lc = p.ys.size() > 1 ? color(y + i * p.ys.size()) : color(i);
          const fs::path jets = data_files[i].string() + ".jets";
          if (p.id == "jets" && fs::exists(jets)) {
            plots.push_back(gq(jets.string()) + " using 1:" + std::to_string(y + 2) + " with steps lw 1.2 lc rgb '" + lc +
                            "' dt " + dash(i) + " title " + gq(title));
          } else if (runs[i].channel(s) && (time_x || runs[i].channel(p.x))) {
            plots.push_back(gq(data_files[i].string()) + " using " + (time_x ? std::string("1") : col(p.x)) + ":" + col(s) +
                            " with lines lw 1.4 lc rgb '" + lc + "' dt " + dash(i) + " title " + gq(title));
          }
        }
      }
      if (p.has_point)
        g << "set label 98 " << gq(p.point_label) << " at " << num(p.point_x) << "," << num(p.point_y)
          << " point pt 7 ps 1.5 lc rgb 'black' offset 1,0.5\n";
      if (plots.empty()) {
        g << "set label 99 'not recorded' at graph 0.5, graph 0.5 center\nplot [0:1][0:1] NaN notitle\nunset label 99\n";
      } else {
        g << "plot ";
        for (std::size_t i = 0; i < plots.size(); ++i) g << (i ? ", " : "") << plots[i];
        g << "\n";
      }
      g << "unset label 98\nunset arrow\nunset title\n";
    }
  }
  strip << "unset output\n";
  cross << "unset output\n";
  return {strip.str(), cross.str()};
}

namespace {

// posix_spawnp of `gnuplot script`, stdin /dev/null, stdout and stderr into `log`.
// Returns 0 and sets `missing` when the program is not found.
pid_t start_gnuplot(const std::string& gnuplot, const fs::path& script, const fs::path& log, bool& missing) {
  missing = false;
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  std::string prog = gnuplot, arg = script.string();
  char* argv[] = {prog.data(), arg.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, prog.c_str(), &fa, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc == ENOENT) {
    missing = true;
    return 0;
  }
  if (rc != 0) throw ReportError("arfds plot: error: cannot start " + gnuplot + ": " + std::strerror(rc));
  return pid;
}

// Waits for a started gnuplot; "" when it succeeded, else what went wrong (its output).
// Sets `missing` when the shell could not find the program (exit 127).
std::string finish_gnuplot(pid_t pid, const fs::path& log, bool& missing) {
  int st = 0;
  while (waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(st) && WEXITSTATUS(st) == 0) return "";
  if (WIFEXITED(st) && WEXITSTATUS(st) == 127) {
    missing = true;
    return "";
  }
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  return "arfds plot: error: gnuplot failed on the report images:\n" + ss.str();
}

}  // namespace

void run_gnuplot(const std::string& gnuplot, const fs::path& script, const fs::path& log, bool& missing) {
  const pid_t pid = start_gnuplot(gnuplot, script, log, missing);
  if (missing) return;
  const std::string err = finish_gnuplot(pid, log, missing);
  if (!err.empty()) throw ReportError(err);
}

// A PNG ends with its IEND chunk (length 0, "IEND", CRC AE 42 60 82); an SVG with </svg>.
static bool image_complete(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (p.extension() == ".png")
    return s.size() >= 12 && s.compare(s.size() - 12, 12, std::string("\0\0\0\0IEND\xae\x42\x60\x82", 12)) == 0;
  std::size_t n = s.size();
  while (n > 0 && std::isspace(static_cast<unsigned char>(s[n - 1]))) --n;
  return n >= 6 && s.compare(n - 6, 6, "</svg>") == 0;
}

std::vector<fs::path> write_images(const std::vector<RunData>& runs, const Layout& layout, const fs::path& out_dir,
                                   const std::string& gnuplot, bool& missing) {
  missing = false;
  const ImageStaging staging(out_dir);
  const fs::path& tmp = staging.path();
  std::vector<fs::path> data;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    data.push_back(tmp / ("run" + std::to_string(i) + ".dat"));
    write_data(runs[i], layout, data.back());
    if (!write_jets(runs[i], data.back().string() + ".jets")) fs::remove(data.back().string() + ".jets");
  }
  // The strip chart and the cross-plots take about as long as each other: two gnuplot
  // processes at once, on two cores, take half the time of one.
  const auto scripts = gnuplot_scripts(runs, layout, data, tmp);
  std::array<fs::path, 2> script, log;
  for (std::size_t i = 0; i < 2; ++i) {
    script[i] = tmp / ("report" + std::to_string(i) + ".gp");
    log[i] = tmp / ("gnuplot" + std::to_string(i) + ".log");
    std::ofstream o(script[i], std::ios::binary);
    o << scripts[i];
    o.flush();
    if (!o) throw ReportError(script[i].string() + ": error: cannot write the gnuplot script");
  }
  // Start both (the second only if the first started), then wait for every one started,
  // whatever happened to the other: no process is left behind.
  std::array<pid_t, 2> pid{};
  std::string err;
  bool gone = false;
  for (std::size_t i = 0; i < 2 && err.empty() && !gone; ++i) {
    try {
      pid[i] = start_gnuplot(gnuplot, script[i], log[i], gone);
    } catch (const ReportError& e) {
      err = e.what();
    }
  }
  for (std::size_t i = 0; i < 2; ++i) {
    if (pid[i] == 0) continue;
    bool g = false;
    const std::string e = finish_gnuplot(pid[i], log[i], g);
    gone = gone || g;
    if (err.empty()) err = e;
  }
  if (!err.empty()) throw ReportError(err);
  if (gone) {
    missing = true;
    return {};
  }
  std::vector<fs::path> out;
  std::vector<std::string> stems;
  if (strip_drawn(runs, layout)) stems.push_back("strip");
  for (const auto& p : layout.panels)
    if (panel_drawn(runs, p)) stems.push_back(p.id);
  if (stems.empty()) return {};
  // Every image checked before any is moved: gnuplot exits 0 when a write fails (a full
  // disk), and a truncated image must not reach the output folder.
  for (const auto& s : stems)
    for (const char* ext : {".png", ".svg"}) {
      const fs::path from = tmp / (s + ext);
      if (!fs::exists(from)) throw ReportError("arfds plot: error: gnuplot did not write " + from.filename().string());
      if (!image_complete(from))
        throw ReportError("arfds plot: error: gnuplot wrote an incomplete " + from.filename().string() +
                          " (a full disk?); no images were kept");
    }
  fs::create_directories(out_dir);
  for (const auto& s : stems)
    for (const char* ext : {".png", ".svg"}) {
      const fs::path to = out_dir / (s + ext);
      fs::rename(tmp / (s + ext), to);
      out.push_back(to);
    }
  return out;
}

std::string gnuplot_number(double v) {
  if (!std::isfinite(v)) return "NaN";
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

const char* gnuplot_extension(int kind) { return kind == 0 ? "png" : "svg"; }

std::string gnuplot_terminal(int kind, int w, int h, const fs::path& file) {
  const std::string size = " size " + std::to_string(w) + "," + std::to_string(h) + " font 'DejaVu Sans,9'";
  return "set terminal " + std::string(kind == 0 ? "pngcairo" + size + " noenhanced" : "svg" + size + " dynamic noenhanced") +
         "\nset output " + gnuplot_quote(file.string()) + "\n";
}

std::string gnuplot_quote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += (c == '\'') ? std::string("''") : std::string(1, c);
  return o + "'";
}

ImageStaging::ImageStaging(const fs::path& out_dir) : path_(out_dir.string() + ".partial") {
  std::error_code ec;
  fs::remove_all(path_, ec);
  fs::create_directories(path_);
}

ImageStaging::~ImageStaging() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

}  // namespace arfds::report

// PNG and SVG images of the report for documents, drawn by gnuplot (Debian
// gnuplot-nox): the strip chart, and one image per cross-plot.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "report/src/layout.hpp"
#include "report/src/run_data.hpp"

namespace arfds::report {

// The gnuplot scripts that draw every image into `out_dir` from the data files they
// name (written by write_images): the strip chart's, and the cross-plots', each
// complete, so that two gnuplot processes draw them at once.
std::array<std::string, 2> gnuplot_scripts(const std::vector<RunData>& runs, const Layout& layout,
                                           const std::vector<std::filesystem::path>& data_files,
                                           const std::filesystem::path& out_dir);

// Whether an image has anything to draw (no empty images are written): the strip
// chart when a run recorded one of its channels; a panel when a run recorded one of
// its ys (and its x).
bool strip_drawn(const std::vector<RunData>& runs, const Layout& layout);
bool panel_drawn(const std::vector<RunData>& runs, const Panel& p);

// Draws the images into out_dir (files renamed into place only when gnuplot
// succeeded). Returns the files written; throws ReportError when gnuplot fails
// and sets `missing` (no throw) when the program is not found.
std::vector<std::filesystem::path> write_images(const std::vector<RunData>& runs, const Layout& layout,
                                                const std::filesystem::path& out_dir,
                                                const std::string& gnuplot, bool& missing);

// Runs `gnuplot script` (stdin /dev/null, stdout and stderr into `log`). Sets
// `missing` when the program is not found; throws ReportError with gnuplot's
// output when it fails.
void run_gnuplot(const std::string& gnuplot, const std::filesystem::path& script, const std::filesystem::path& log,
                 bool& missing);

// Text for gnuplot scripts and data files, shared by the run and study images: the
// shortest round-trip form of a number ("NaN" for a non-finite one), and a string
// literal (single quotes: no escapes but '' for ').
std::string gnuplot_number(double v);
std::string gnuplot_quote(const std::string& s);
// The report images' two gnuplot outputs: kind 0 PNG, 1 SVG, w x h pixels. The
// extension ("png"/"svg"), and the `set terminal` + `set output` lines for `file`.
const char* gnuplot_extension(int kind);
std::string gnuplot_terminal(int kind, int w, int h, const std::filesystem::path& file);

// A staging folder `<out_dir>.partial` for images, emptied when made and removed when
// the guard ends (whatever was not renamed into place goes with it).
class ImageStaging {
 public:
  explicit ImageStaging(const std::filesystem::path& out_dir);
  ~ImageStaging();
  ImageStaging(const ImageStaging&) = delete;
  ImageStaging& operator=(const ImageStaging&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace arfds::report

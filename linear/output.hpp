// Files the linear commands write: JSON of a linear model and its modes, CSV and JSON of
// margins along a trajectory, and an SVG plot of margins against time. Each file is
// written to a temporary name and renamed, so a failure leaves no half-written file.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "linear/analysis.hpp"
#include "linear/linearize.hpp"

namespace arfds::linear {

void write_file_atomic(const std::filesystem::path& p, const std::string& text);
std::string json_escape(const std::string& s);
std::string model_json(const LinearModel& m, const std::vector<Mode>& md);
std::string modes_text(const LinearModel& m, const std::vector<Mode>& md);

struct MarginRow {
  double t_s = 0, mach = 0, qbar_psf = 0;
  std::string loop;
  Margins m;
  std::size_t warnings = 0;
};
// One loop's margins at the operating point's current time: the loop broken at `loop`,
// linearised as sampled (`lo`), its margins over 1e-3..1e3 rad/s (`arfds margins` and
// run:report{margins}). `model`, when given, receives the loop's linear model (for Bode charts).
MarginRow margin_row(OperatingPoint& op, const std::string& loop, const LinearizeOptions& lo, double qbar_psf,
                     std::uint32_t mach_signal, LinearModel* model = nullptr);
std::string margins_csv(const std::vector<MarginRow>& rows);
std::string margins_json(const std::vector<MarginRow>& rows);
// Gain margin (dB) and phase margin (deg) against time, one line per loop.
std::string margins_svg(const std::vector<MarginRow>& rows, const std::string& title);

// The open loop at one point: Bode (|L| dB and phase against log w) and Nichols (|L| dB
// against phase) charts. w in rad/s, phase unwrapped in deg.
std::string bode_svg(const std::vector<double>& w, const std::vector<double>& mag_db, const std::vector<double>& phase_deg,
                     const std::string& title);

// The open loop L = -G of a model broken at `loop` (input 0 to output 0) on 400 log-spaced
// frequencies from 0.01 rad/s to min(1e3, Nyquist): DIR/bode_<loop>_<t>.csv and .svg.
void write_bode_files(const std::filesystem::path& dir, const LinearModel& m, const std::string& loop, double t_s);

}  // namespace arfds::linear

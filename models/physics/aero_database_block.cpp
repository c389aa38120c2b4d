// Block `aero_database`: the DATAFUN lookups (listing 001725) as a block. Inputs
// are the DRIVER-common variables, outputs one signal per coefficient, named as
// the listing names it (CL, CD, ..., CHER, CHEL; see aero_coefficients.hpp).
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>
#include <memory>

#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
#include "models/physics/aero_block_util.hpp"
#include "models/physics/aero_database.hpp"

namespace arfds {

namespace {

// Units of a coefficient as the data base defines them (README of the aero folder).
const char* coef_unit(AeroCoef c) {
  switch (c) {
    case AeroCoef::CYB: case AeroCoef::CNB: case AeroCoef::CLB:
    case AeroCoef::CYBSB: case AeroCoef::CNBSB: case AeroCoef::CLBSB: return "1/deg beta";
    case AeroCoef::CYDR: case AeroCoef::CLDR: case AeroCoef::CNDR: case AeroCoef::CHR: return "1/deg rudder";
    case AeroCoef::CYDA: case AeroCoef::CLDA: case AeroCoef::CNDA: return "1/deg aileron";
    case AeroCoef::CHB: return "1/deg beta";
    case AeroCoef::CLP: case AeroCoef::CNP: return "1/rad (pb/2V)";
    case AeroCoef::CLR: case AeroCoef::CNR: return "1/rad (rb/2V)";
    case AeroCoef::CMQ: case AeroCoef::CHQ: return "1/rad (qc/2V)";
    default: return "-";
  }
}

std::vector<std::string> output_names() {
  std::vector<std::string> v;
  for (auto n : kAeroCoefNames) v.emplace_back(n);
  return v;
}
std::vector<std::string> input_names() {
  std::vector<std::string> v;
  for (auto n : kFlightVarNames) v.emplace_back(n);
  return v;
}

}  // namespace

class AeroDatabaseBlock final : public Block {
 public:
  explicit AeroDatabaseBlock(BlockSetup& s) {
    const std::string file = aero_vehicle_path(s);
    // One load per diagram (BlockSetup::shared): the CSVs are most of the load time.
    db_ = aero_load_for_block(s, [&] {
      return s.shared<AeroDatabase>(file, [&] { return AeroDatabase::from_document(s.yaml_file(file), file); });
    });
    for (std::size_t v = 0; v < kFlightVarCount; ++v) in_[v] = s.input(std::string(kFlightVarNames[v]));
    for (std::size_t c = 0; c < kAeroCoefCount; ++c)
      out_[c] = s.output(std::string(kAeroCoefNames[c]), SigType::Real,
                         coef_unit(static_cast<AeroCoef>(c)));
    // The data base computes in its lane order and writes each lane's signal directly.
    for (std::size_t i = 0; i < db_->lane_count(); ++i)
      lane_out_[i] = out_[static_cast<std::size_t>(db_->lane_coef(i))];
    s.work<Work>();
  }

  void init(Context& ctx, double) const override { work<Work>(ctx) = Work{}; }

  void output(Context& ctx) const override {
    FlightCondition fc;
    for (std::size_t v = 0; v < kFlightVarCount; ++v) fc.v[v] = in(ctx, in_[v]);
    Work& w = work<Work>(ctx);
    double* sig = ctx.sig.data();
    if (!ctx.major()) {
      db_->evaluate(fc, w.located, sig, lane_out_.data(), nullptr);
    } else {
      // Clamped lookups are counted on the major pass only, as the lookup block does.
      bool clamped[AeroDatabase::kMaxSharedAxes];
      if (db_->evaluate(fc, w.located, sig, lane_out_.data(), clamped))
        record_clamps(ctx, fc, clamped);
    }
  }

  // One finding per table that was clamped: how often, from when, how far per axis.
  void summarize(const Context& ctx, std::vector<Finding>& found) const override {
    const Clamps& st = work<Work>(ctx).clamps;
    for (std::size_t k = 0; k < kAeroCoefCount; ++k) {
      if (st.count[k] == 0) continue;
      const auto id = static_cast<AeroCoef>(k);
      const TableND& t = db_->table(id);
      Finding f;
      f.block = path();
      f.what = "table '" + std::string(kAeroCoefNames[k]) + "' (" + t.source_file() + ")";
      f.count = st.count[k];
      f.first_t_s = st.first_t[k];
      for (std::size_t a = 0; a < t.dims(); ++a) {
        Finding::Axis ax;
        ax.name = t.axis_names()[a];
        ax.signal = in_[static_cast<std::size_t>(db_->axis_var(id, a))];
        ax.min = t.breakpoints(a).front();
        ax.max = t.breakpoints(a).back();
        ax.below = st.below[k][a];
        ax.above = st.above[k][a];
        f.axes.push_back(std::move(ax));
      }
      found.push_back(std::move(f));
    }
  }

 private:
  // Per run: clamped major-pass lookups of each table (no allocation per step).
  struct Clamps {
    std::int64_t count[kAeroCoefCount];
    double first_t[kAeroCoefCount];
    double below[kAeroCoefCount][TableND::kMaxDims], above[kAeroCoefCount][TableND::kMaxDims];
  };
  struct Work {
    Clamps clamps;
    AeroDatabase::Located located;  // each shared axis's last segment: the next search's hint
  };
  void record_clamps(Context& ctx, const FlightCondition& fc, const bool* clamped) const {
    Clamps& st = work<Work>(ctx).clamps;
    for (std::size_t k = 0; k < kAeroCoefCount; ++k) {
      const auto id = static_cast<AeroCoef>(k);
      const TableND& t = db_->table(id);
      bool hit = false;
      for (std::size_t a = 0; a < t.dims(); ++a) {
        if (!clamped[db_->shared_axis(id, a)]) continue;
        hit = true;
        const double x = fc.v[static_cast<std::size_t>(db_->axis_var(id, a))];
        const auto& b = t.breakpoints(a);
        if (x < b.front()) st.below[k][a] = std::max(st.below[k][a], b.front() - x);
        if (x > b.back()) st.above[k][a] = std::max(st.above[k][a], x - b.back());
      }
      if (!hit) continue;
      if (st.count[k] == 0) st.first_t[k] = ctx.t;
      ++st.count[k];
    }
  }

  std::shared_ptr<const AeroDatabase> db_;
  std::array<std::uint32_t, kFlightVarCount> in_{};
  std::array<std::uint32_t, kAeroCoefCount> out_{};
  std::array<std::uint32_t, AeroDatabase::kMaxLanes> lane_out_{};  // out_ in the data base's lane order
};

ARFDS_REGISTER_BLOCK(AeroDatabaseBlock, "aero_database",
    "orbiter aerodynamic data base (DATAFUN): every coefficient of the vehicle file's aero: "
    "section at (mach, alpha_deg, de_deg, dsb_deg, dbf_deg, del_deg, der_deg); clamped "
    "multilinear tables; CHER reads der_deg, CHEL del_deg",
    (std::vector<ParamDoc>{pd::path("vehicle", "vehicle YAML file (relative to the diagram)")}),
    input_names(), output_names())

}  // namespace arfds

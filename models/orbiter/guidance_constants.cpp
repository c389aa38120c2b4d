#include "models/orbiter/guidance_constants.hpp"

#include "engine/kernel/yaml_tree.hpp"

#include <cmath>

#include "engine/kernel/error.hpp"
#include "engine/kernel/yaml_cache.hpp"
#include "engine/kernel/yaml_util.hpp"

namespace arfds::guidance {
namespace {

[[noreturn]] void fail(const YamlNode& where, const std::string& file, const std::string& msg) {
  SourceLocation loc{file, 0, 0};
  if (where.IsDefined() && where.Mark().line >= 0) {
    loc.line = where.Mark().line + 1;
    loc.column = where.Mark().column + 1;
  }
  throw LoadError(loc, "", msg);
}

class Reader {
 public:
  Reader(YamlNode root, std::string file) : root_(std::move(root)), file_(std::move(file)) {}

  YamlNode entry(const std::string& section, const std::string& key, const std::string& unit,
                   const char* value_key) const {
    const YamlNode sec = root_[section];
    if (!sec || !sec.IsMap()) fail(root_, file_, "missing section '" + section + "'");
    const YamlNode n = sec[key];
    const std::string name = section + "." + key;
    if (!n) fail(sec, file_, "missing constant '" + name + "' [" + unit + "]");
    if (!n.IsMap() || !n[value_key] || !n["unit"])
      fail(n, file_, "'" + name + "' must be written {" + value_key + ": ..., unit: " + unit + "}");
    const std::string u = n["unit"].Scalar();
    if (u != unit) fail(n["unit"], file_, "'" + name + "' has unit '" + u + "', expected '" + unit + "'");
    return n[value_key];
  }

  double get(const std::string& section, const std::string& key, const std::string& unit) const {
    const YamlNode v = entry(section, key, unit, "value");
    const auto num = scalar_number(v);
    if (!num) fail(v, file_, "'" + section + "." + key + "' value is not a number");
    return *num;
  }

  void get_list(const std::string& section, const std::string& key, const std::string& unit,
                double* out, int count) const {
    const YamlNode v = entry(section, key, unit, "values");
    if (!v.IsSequence() || static_cast<int>(v.size()) != count)
      fail(v, file_, "'" + section + "." + key + "' must be a list of " + std::to_string(count) +
                         " numbers");
    for (int i = 0; i < count; ++i) {
      const auto num = scalar_number(v[i]);
      if (!num) fail(v[i], file_, "'" + section + "." + key + "' has an entry that is not a number");
      out[i] = *num;
    }
  }

 private:
  YamlNode root_;
  std::string file_;
};

}  // namespace

void derive(Constants& k) {
  // 000241-000267
  k.dtr = k.pi / 180.0;
  k.rtd = 180.0 / k.pi;
  k.hpi = 0.5 * k.pi;
  k.tpi = 2.0 * k.pi;
  k.vsats = k.vsat * k.vsat;  // 000007 VSATS=VSAT*VSAT
  k.rlont = k.dtr * k.rlont_deg;
  k.gclatt = k.dtr * k.gclatt_deg;
  const double sinraz = std::sin(k.raz), cosraz = std::cos(k.raz);
  const double coslont = std::cos(k.rlont), sinlont = std::sin(k.rlont);
  const double cosgclt = std::cos(k.gclatt), singclt = std::sin(k.gclatt);
  // 000271-000314. Rows: runway direction (cos RAZ*north + sin RAZ*east), its right
  // (-sin RAZ*north + cos RAZ*east), and down at the target.
  auto& r = k.rec;
  r[0][0] = -cosraz * singclt * coslont - sinraz * sinlont;
  r[0][1] = -cosraz * singclt * sinlont + sinraz * coslont;
  r[0][2] = cosraz * cosgclt;
  r[1][0] = sinraz * singclt * coslont - cosraz * sinlont;
  r[1][1] = sinraz * singclt * sinlont + cosraz * coslont;
  r[1][2] = -sinraz * cosgclt;
  // Scan fix: 000310/000312 print REC(3,1)=COSGCLT*COSLONT, REC(3,2)=COSGCLT*SINLONT
  // with no minus sign. With REC(3,3)=-SINGCLT as printed, row 3 is only a unit vector
  // (and RG(3)+RTE = 0 at the runway, 002162) if all three are negative: down =
  // -(cos lat cos lon, cos lat sin lon, sin lat), the same row CIGAR(3,*) has at 002313.
  r[2][0] = -cosgclt * coslont;
  r[2][1] = -cosgclt * sinlont;
  r[2][2] = -singclt;
  // 000315-000405: general inverse by cofactors, as the listing does.
  const double determ = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) -
                        r[1][0] * (r[0][1] * r[2][2] - r[0][2] * r[2][1]) +
                        r[2][0] * (r[0][1] * r[1][2] - r[0][2] * r[1][1]);
  auto& q = k.rec1;
  q[0][0] = r[1][1] * r[2][2] - r[1][2] * r[2][1];
  q[0][1] = r[0][2] * r[2][1] - r[0][1] * r[2][2];
  q[0][2] = r[0][1] * r[1][2] - r[0][2] * r[1][1];
  q[1][0] = r[1][2] * r[2][0] - r[1][0] * r[2][2];
  q[1][1] = r[0][0] * r[2][2] - r[0][2] * r[2][0];
  q[1][2] = r[0][2] * r[1][0] - r[0][0] * r[1][2];
  q[2][0] = r[1][0] * r[2][1] - r[1][1] * r[2][0];
  q[2][1] = r[0][1] * r[2][0] - r[0][0] * r[2][1];
  q[2][2] = r[0][0] * r[1][1] - r[0][1] * r[1][0];
  for (auto& row : q)
    for (double& e : row) e /= determ;
}

Constants load_constants(const std::string& file) {
  YamlNode root;
  try {
    root = load_yaml_file_cached(file);
  } catch (const YAML::BadFile&) {
    throw LoadError(SourceLocation{file, 0, 0}, "", "cannot open guidance constants file");
  } catch (const YAML::ParserException& e) {
    throw LoadError(SourceLocation{file, e.mark.line + 1, e.mark.column + 1}, "", e.msg);
  }
  if (!root.IsMap()) fail(root, file, "guidance constants file must be a map of sections");
  const Reader rd(root, file);
  Constants k{};
  const std::string fps = "ft/s", fps2 = "ft/s^2", ft = "ft", rad = "rad", deg = "deg", one = "-";
  auto T = [&](const char* key, const std::string& unit) { return rd.get("table_ai", key, unit); };
  k.gs = T("GS", fps2);
  k.cnmfs = T("CNMFS", "nmi/ft");
  k.atk = T("ATK", "nmi");
  k.gstart = T("GSTART", "g");
  k.rpt = T("RPT", "nmi");
  k.vsat = T("VSAT", fps);
  k.vq = T("VQ", fps);
  k.almn1 = T("ALMN1", one);
  k.alfm = T("ALFM", fps2);
  k.rpt1 = T("RPT1", "nmi");
  k.raz = T("RAZ", rad);
  k.rte = T("RTE", ft);
  k.dbar = T("DBAR", ft);
  k.rturn = T("RTURN", ft);
  k.almn2 = T("ALMN2", one);
  k.eef4 = T("EEF4", "ft^2/s^2");
  k.df = T("DF", fps2);
  k.gclatt_deg = T("GCLATT", deg);
  k.rlont_deg = T("RLONT", deg);
  k.pi = T("PI", one);

  k.vbb_reset = rd.get("reset", "VBB", fps);
  k.yb_reset = rd.get("reset", "YB", rad);
  k.ba1_reset = rd.get("reset", "BA1", deg);
  k.sample_offset_s = rd.get("sampling", "offset", "s");
  k.sample_window_s = rd.get("sampling", "window", "s");
  k.xlod_min = rd.get("aero", "XLOD_MIN", one);

  auto H = [&](const char* key, const std::string& unit) { return rd.get("scale_height", key, unit); };
  k.hs_v_low = H("V_LOW", fps);
  k.hs_v_high = H("V_HIGH", fps);
  k.hs_low_a = H("LOW_A", ft);
  k.hs_low_b = H("LOW_B", "s");
  k.hs_high_a = H("HIGH_A", ft);
  k.hs_high_b = H("HIGH_B", "s");
  k.hs_min = H("HS_MIN", ft);
  k.hs_mid = H("HS_MID", ft);
  k.tap_min = rd.get("targeting", "TAP_MIN", ft);

  auto L = [&](const char* key, const std::string& unit) { return rd.get("lateral", key, unit); };
  k.yb_freeze = L("YB_FREEZE", rad);
  k.yb_a = L("YB_A", rad);
  k.yb_b = L("YB_B", "rad/(ft/s)");
  k.yb_max = L("YB_MAX", rad);
  k.yb_min = L("YB_MIN", rad);
  k.lmn_margin = L("LMN_MARGIN", rad);
  k.v_lmn_low = L("V_LMN_LOW", fps);
  k.almn_low = L("ALMN_LOW", one);

  auto G = [&](const char* key, const std::string& unit) { return rd.get("gains", key, unit); };
  k.c17_a = G("C17_A", "s/ft");
  k.c17_b = G("C17_B", "s^3/ft^2");
  k.drag_high = G("DRAG_HIGH", fps2);
  k.c16_high = G("C16_HIGH", "s^2/ft");
  k.drag_mid = G("DRAG_MID", fps2);
  k.c16_mid_a = G("C16_MID_A", "s^2/ft");
  k.c16_mid_b = G("C16_MID_B", "s^4/ft^2");
  k.drag_low = G("DRAG_LOW", fps2);
  k.c16_low_a = G("C16_LOW_A", "s^2/ft");
  k.c16_low_b = G("C16_LOW_B", "s^4/ft^2");
  k.c16_min_a = G("C16_MIN_A", "s^2/ft");
  k.c16_min_b = G("C16_MIN_B", "s^4/ft^2");
  k.c17_min_a = G("C17_MIN_A", "s/ft");
  k.c17_min_b = G("C17_MIN_B", "s^3/ft^2");
  k.c17_floor = G("C17_FLOOR", "s/ft");

  rd.get_list("rdot_bias", "V_BREAK", fps, k.rdot_v_break, Constants::kRdotSegments - 1);
  rd.get_list("rdot_bias", "C4", fps, k.c4, Constants::kRdotSegments);
  rd.get_list("rdot_bias", "C5", one, k.c5, Constants::kRdotSegments);
  for (int i = 1; i < Constants::kRdotSegments - 1; ++i)
    if (!(k.rdot_v_break[i] < k.rdot_v_break[i - 1]))
      fail(root["rdot_bias"]["V_BREAK"], file, "rdot_bias.V_BREAK must be strictly descending");

  k.v_eq_glide = rd.get("phases", "V_EQ_GLIDE", fps);
  k.v_transition = rd.get("phases", "V_TRANSITION", fps);
  k.drag_margin = rd.get("phases", "DRAG_MARGIN", fps2);

  auto E = [&](const char* key, const std::string& unit) {
    return rd.get("equilibrium_glide", key, unit);
  };
  k.lod_eq = E("LOD_EQ", one);
  k.ba_start = E("BA_START", deg);
  k.dbb = E("DBB", deg);
  k.ba_dbb_switch = E("BA_DBB_SWITCH", deg);
  k.bad_min = E("BAD_MIN", deg);
  k.bad_max = E("BAD_MAX", deg);

  k.ak_factor = rd.get("heat_rate", "AK_FACTOR", one);
  k.c23_scale = rd.get("heat_rate", "C23_SCALE", fps);
  k.c22_factor = rd.get("heat_rate", "C22_FACTOR", fps);
  k.blend_dv = rd.get("blend", "DV", fps);
  k.blend_rate = rd.get("blend", "RATE", "s/ft");

  auto X = [&](const char* key, const std::string& unit) { return rd.get("transition", key, unit); };
  k.drefp_band = X("DREFP_BAND", fps2);
  k.drefp_floor = X("DREFP_FLOOR", fps2);
  k.secant_step = X("SECANT_STEP", fps2);
  k.dlim_g = X("DLIM_G", one);
  k.v_gain = X("V_GAIN", fps);
  k.c16_factor = X("C16_FACTOR", one);
  k.c17_factor = X("C17_FACTOR", one);
  k.oblate_k = rd.get("controller", "OBLATE_K", "1/ft^2");

  auto C = [&](const char* key, const std::string& unit) { return rd.get("commands", key, unit); };
  k.v_alpha_high = C("V_ALPHA_HIGH", fps);
  k.alpha_high = C("ALPHA_HIGH", deg);
  k.v_alpha_mid = C("V_ALPHA_MID", fps);
  k.alpha_mid_a = C("ALPHA_MID_A", deg);
  k.alpha_mid_b = C("ALPHA_MID_B", "deg/(ft/s)");
  k.v_roll_limit = C("V_ROLL_LIMIT", fps);
  k.roll_limit = C("ROLL_LIMIT", rad);
  k.v_alpha_low = C("V_ALPHA_LOW", fps);
  k.alpha_quad_a = C("ALPHA_QUAD_A", deg);
  k.alpha_quad_b = C("ALPHA_QUAD_B", "deg/(ft/s)");
  k.alpha_quad_c = C("ALPHA_QUAD_C", "deg/(ft/s)^2");
  k.alpha_low_a = C("ALPHA_LOW_A", deg);
  k.alpha_low_b = C("ALPHA_LOW_B", "deg/(ft/s)");

  if (!(k.vsat > 0.0) || !(k.gs > 0.0) || !(k.rturn > 0.0) || !(k.pi > 3.0))
    fail(root["table_ai"], file, "table_ai: VSAT, GS, RTURN must be positive and PI about 3.14159");
  derive(k);
  return k;
}

}  // namespace arfds::guidance

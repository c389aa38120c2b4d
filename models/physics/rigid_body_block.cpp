// Block `rigid_body_6dof`: the appendix C equations of motion (models/physics/eom.hpp)
// with the listing's initial conditions as run parameters, or (`initial_conditions:
// geodetic_ned`) the NESC check-case convention of NASA/TM-2015-218675 (CASES.md 2.3).
// Docs: `arfds blocks rigid_body_6dof`, docs/blocks.md; units are in each port name.
#include "engine/kernel/yaml_tree.hpp"

#include <array>
#include <cstddef>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/error.hpp"
#include "engine/kernel/registry.hpp"
#include "models/physics/eom.hpp"
#include "models/physics/initial_conditions.hpp"
#include "models/physics/mass_params.hpp"

namespace arfds {
namespace {

constexpr double kRtd = 180.0 / std::numbers::pi;

// Output ports, in the order output() fills them. {port, unit}.
constexpr std::array<std::pair<const char*, const char*>, 82> kOutputs{{
    {"p_rad_s", "rad/s"}, {"q_rad_s", "rad/s"}, {"r_rad_s", "rad/s"},
    {"phi_rad", "rad"}, {"theta_rad", "rad"}, {"psi_rad", "rad"},
    {"vx_ft_s", "ft/s"}, {"vy_ft_s", "ft/s"}, {"vz_ft_s", "ft/s"},
    {"x_ft", "ft"}, {"y_ft", "ft"}, {"z_ft", "ft"},
    {"p_deg_s", "deg/s"}, {"q_deg_s", "deg/s"}, {"r_deg_s", "deg/s"},
    {"phi_deg", "deg"}, {"theta_deg", "deg"}, {"psi_deg", "deg"},
    {"alpha_rad", "rad"}, {"beta_rad", "rad"}, {"gamma_rad", "rad"}, {"psie_rad", "rad"},
    {"alpha_deg", "deg"}, {"beta_deg", "deg"}, {"gamma_deg", "deg"}, {"psie_deg", "deg"},
    {"V_ft_s", "ft/s"}, {"VR_ft_s", "ft/s"}, {"VINERT_ft_s", "ft/s"},
    {"altitude_ft", "ft"}, {"altitude_rate_ft_s", "ft/s"}, {"radius_ft", "ft"},
    {"lat_gc_rad", "rad"}, {"lat_gc_deg", "deg"}, {"lon_rad", "rad"}, {"lon_deg", "deg"},
    {"lon_inertial_rad", "rad"},
    {"ub_ft_s", "ft/s"}, {"vb_ft_s", "ft/s"}, {"wb_ft_s", "ft/s"},
    {"vxrg_ft_s", "ft/s"}, {"vyrg_ft_s", "ft/s"}, {"vzrg_ft_s", "ft/s"},
    {"wind_x_ft_s", "ft/s"}, {"wind_y_ft_s", "ft/s"}, {"wind_z_ft_s", "ft/s"},
    {"gx_ft_s2", "ft/s^2"}, {"gy_ft_s2", "ft/s^2"}, {"gz_ft_s2", "ft/s^2"},
    {"p_rel_rad_s", "rad/s"}, {"q_rel_rad_s", "rad/s"}, {"r_rel_rad_s", "rad/s"},
    {"phi_dot_rad_s", "rad/s"}, {"theta_dot_rad_s", "rad/s"}, {"psi_dot_rad_s", "rad/s"},
    {"l1", "-"}, {"l2", "-"}, {"l3", "-"}, {"m1", "-"}, {"m2", "-"}, {"m3", "-"},
    {"n1", "-"}, {"n2", "-"}, {"n3", "-"},
    {"lat_gd_deg", "deg"}, {"height_gd_ft", "ft"},
    {"vn_ft_s", "ft/s"}, {"ve_ft_s", "ft/s"}, {"vd_ft_s", "ft/s"},
    {"roll_ned_deg", "deg"}, {"pitch_ned_deg", "deg"}, {"yaw_ned_deg", "deg"},
    {"gravity_ft_s2", "ft/s^2"},
    {"ecef_x_ft", "ft"}, {"ecef_y_ft", "ft"}, {"ecef_z_ft", "ft"},
    {"lat_rate_rad_s", "rad/s"}, {"lon_rate_inertial_rad_s", "rad/s"},
    // SINPHI, COSTHE (001322, 001331): the autopilot's FGV (004002) uses these. SINGCL,
    // COSGCL (001412-001414), for the guidance's targeting (002151), are Z/REH and
    // sqrt(X^2+Y^2)/REH: the sine and cosine of GCLAT = ASIN(Z/REH) but for rounding.
    {"sin_phi", "-"}, {"cos_theta", "-"}, {"sin_lat_gc", "-"}, {"cos_lat_gc", "-"},
}};

std::vector<std::string> output_names() {
  std::vector<std::string> v;
  for (const auto& o : kOutputs) v.emplace_back(o.first);
  return v;
}

// The geodetic set: lat_gd_deg .. ecef_z_ft (optional, `geodetic_outputs`).
constexpr std::size_t kGeodeticFirst = 64, kGeodeticLast = 75;
static_assert(std::string_view(kOutputs[kGeodeticFirst].first) == "lat_gd_deg");
static_assert(std::string_view(kOutputs[kGeodeticLast].first) == "ecef_z_ft");
constexpr bool is_geodetic_output(std::size_t i) { return i >= kGeodeticFirst && i <= kGeodeticLast; }

// Listing run parameters (TABLE entries) for the initial state; defaults are the
// listing's run (000443-000462). Mass and inertia have no defaults: the vehicle supplies them.
struct IcParam {
  const char* name;
  const char* unit;
  const char* meaning;
  double default_value;
};
constexpr std::array<IcParam, 16> kIcParams{{
    {"TIC", "s", "initial time", 0.0},
    {"HAIC", "ft", "initial altitude above the ellipsoid along the geocentric radius", 400000.0},
    {"GCLDGIC", "deg", "initial geocentric latitude", 47.84},
    {"RLONDIC", "deg", "initial longitude (Earth-relative)", 17.2},
    {"VIC", "ft/s", "initial Earth-relative speed VR", 26046.0},
    {"GAMDGIC", "deg", "initial Earth-relative flight-path angle", -0.84},
    {"PSIEDIC", "deg", "initial Earth-relative heading", 336.72},
    {"ALPDGIC", "deg", "initial angle of attack", 34.25},
    {"BETDGIC", "deg", "initial sideslip angle", 0.0},
    {"PHIDGIC", "deg", "initial Euler roll angle", -15.0},
    {"PDGIC", "deg/s", "initial inertial roll rate", 0.0},
    {"QDGIC", "deg/s", "initial inertial pitch rate", 0.0},
    {"RDGIC", "deg/s", "initial inertial yaw rate", 0.0},
    {"WXRG", "ft/s", "constant wind, north component (relative geocentric)", 0.0},
    {"WYRG", "ft/s", "constant wind, east component", 0.0},
    {"WZRG", "ft/s", "constant wind, down component", 0.0},
}};

// The NESC convention (/work/shared/reference/nesc/CASES.md 2.3): geodetic latitude,
// longitude and height above the ellipsoid (or sphere), Earth-relative velocity in geodetic
// NED axes, 3-2-1 Euler angles from geodetic NED, inertial body rates. Declared instead of
// the listing's entries 1-12 of kIcParams when `initial_conditions: geodetic_ned`; TIC and
// the wind entries are kept.
constexpr std::array<IcParam, 12> kGeodeticIcParams{{
    {"ic_lat_gd_deg", "deg", "initial geodetic latitude", 0.0},
    {"ic_lon_deg", "deg", "initial longitude (Earth-relative, east)", 0.0},
    {"ic_height_ft", "ft", "initial height above the ellipsoid, along its normal", 0.0},
    {"ic_vn_ft_s", "ft/s", "initial Earth-relative velocity, geodetic north", 0.0},
    {"ic_ve_ft_s", "ft/s", "initial Earth-relative velocity, east", 0.0},
    {"ic_vd_ft_s", "ft/s", "initial Earth-relative velocity, geodetic down", 0.0},
    {"ic_roll_deg", "deg", "initial 3-2-1 roll angle from geodetic NED", 0.0},
    {"ic_pitch_deg", "deg", "initial 3-2-1 pitch angle from geodetic NED", 0.0},
    {"ic_yaw_deg", "deg", "initial 3-2-1 yaw angle from geodetic NED", 0.0},
    {"ic_p_deg_s", "deg/s", "initial inertial roll rate (body axes)", 0.0},
    {"ic_q_deg_s", "deg/s", "initial inertial pitch rate (body axes)", 0.0},
    {"ic_r_deg_s", "deg/s", "initial inertial yaw rate (body axes)", 0.0},
}};
// Indices into kIcParams that both conventions keep.
constexpr std::size_t kTic = 0, kWindX = 13;

class RigidBody6Dof final : public Block {
 public:
  explicit RigidBody6Dof(BlockSetup& s)
      : fx_(s.input("Fx_lbf", SigType::Real, false)),
        fy_(s.input("Fy_lbf", SigType::Real, false)),
        fz_(s.input("Fz_lbf", SigType::Real, false)),
        l_(s.input("L_ftlbf", SigType::Real, false)),
        m_(s.input("M_ftlbf", SigType::Real, false)),
        n_(s.input("N_ftlbf", SigType::Real, false)),
        mass_(declare_mass_params(s, connects(s, kMassInputs[0]), true)),
        spherical_(s.param("LOGIC2")) {
    // Mass properties from signals (a vehicle whose mass changes: daveml inertia models,
    // propellant tables). mass_slug needs the three moments of inertia with it; products
    // of inertia not connected come from EXY, EXZ, EYZ.
    for (std::size_t i = 0; i < kMassInputs.size(); ++i)
      if (auto id = s.optional_input(kMassInputs[i], SigType::Real, false)) {
        mass_in_[i] = *id;
        mass_in_set_[i] = true;
      }
    has_mass_inputs_ = mass_in_set_[0];
    for (std::size_t i = 1; i < 4; ++i)
      if (mass_in_set_[i] != has_mass_inputs_)
        s.fail("connect mass_slug, Ixx_slugft2, Iyy_slugft2 and Izz_slugft2 together (or none, for WEIGHT, EX, EY, EZ)");
    for (std::size_t i = 4; i < kMassInputs.size(); ++i)
      if (mass_in_set_[i] && !has_mass_inputs_) s.fail(std::string(kMassInputs[i]) + " needs mass_slug and the moments of inertia connected");
    const std::string convention = s.text("initial_conditions");
    if (convention == "geodetic_ned") geodetic_ = true;
    else if (convention != "listing")
      s.fail("initial_conditions must be 'listing' (000775-001255) or 'geodetic_ned' "
             "(NESC check cases), got '" + convention + "'");
    // Declaration order of the listing convention as before (TIC, the 12 listing entries,
    // the wind); the geodetic one puts its 12 entries in place of the listing's.
    for (std::size_t i = 0; i < kIcParams.size(); ++i) {
      const IcParam& p =
          (geodetic_ && i > kTic && i < kWindX) ? kGeodeticIcParams[i - 1] : kIcParams[i];
      ic_[i] = s.param(p.name);
    }
    // The geodetic set costs a fifth of the block (an iterative geodetic latitude, two
    // frame rotations, an Euler extraction); a model that does not use it can leave it out.
    geodetic_outputs_ = s.flag("geodetic_outputs");
    for (std::size_t i = 0; i < kOutputs.size(); ++i)
      if (geodetic_outputs_ || !is_geodetic_output(i))
        y_[i] = s.output(kOutputs[i].first, SigType::Real, kOutputs[i].second);
    try {
      if (s.has("earth_file")) {
        const auto path = s.resolve_path(s.text("earth_file"));
        earth_ = physics::earth_from_yaml(s.yaml_file(path), path.string());
      } else {
        earth_ = physics::earth_preset(s.text("earth"));
      }
      earth_spherical_ = physics::earth_preset("arfds_spherical");
      const auto h = s.reals("wind_altitude_ft");
      if (!h.empty())
        profile_ = physics::WindProfile(h, s.reals("wind_x_ft_s"), s.reals("wind_y_ft_s"),
                                        s.reals("wind_z_ft_s"));
    } catch (const std::invalid_argument& e) {
      s.fail(e.what());
    } catch (const LoadError& e) {  // the earth file's own file:line (BlockSetup::yaml_file)
      s.fail(std::string("earth_file: ") + e.what());
    } catch (const YAML::Exception& e) {
      s.fail(std::string("earth_file: ") + e.what());
    }
    s.continuous_states(physics::kRigidBodyStates);
    s.work<Work>();
    s.uses_update();
  }

  void init(Context& c, double) const override {
    Work& w = work<Work>(c);
    w.spherical = param(c, spherical_) != 0.0;
    w.cached = false;  // a restarted run may have new parameters (winds) at the same (t, state)
    try {
      if (!has_mass_inputs_) w.mass = mass_properties(c, mass_);
      if (geodetic_) {
        physics::GeodeticInitialConditions g;
        g.t_s = param(c, ic_[kTic]);
        g.lat_gd_deg = param(c, ic_[1]);
        g.lon_deg = param(c, ic_[2]);
        g.height_ft = param(c, ic_[3]);
        g.v_ned_ft_s = {param(c, ic_[4]), param(c, ic_[5]), param(c, ic_[6])};
        g.roll_deg = param(c, ic_[7]);
        g.pitch_deg = param(c, ic_[8]);
        g.yaw_deg = param(c, ic_[9]);
        g.p_deg_s = param(c, ic_[10]);
        g.q_deg_s = param(c, ic_[11]);
        g.r_deg_s = param(c, ic_[12]);
        set_state(c, physics::state_from_geodetic_ic(earth(c), g));
        return;
      }
      physics::ListingInitialConditions ic;
      ic.t_s = param(c, ic_[0]);
      ic.altitude_ft = param(c, ic_[1]);
      ic.lat_gc_deg = param(c, ic_[2]);
      ic.lon_deg = param(c, ic_[3]);
      ic.v_relative_ft_s = param(c, ic_[4]);
      ic.gamma_deg = param(c, ic_[5]);
      ic.psi_e_deg = param(c, ic_[6]);
      ic.alpha_deg = param(c, ic_[7]);
      ic.beta_deg = param(c, ic_[8]);
      ic.phi_deg = param(c, ic_[9]);
      ic.p_deg_s = param(c, ic_[10]);
      ic.q_deg_s = param(c, ic_[11]);
      ic.r_deg_s = param(c, ic_[12]);
      ic.wind_rg_ft_s = {param(c, ic_[13]), param(c, ic_[14]), param(c, ic_[15])};
      set_state(c, physics::state_from_listing_ic(earth(c), ic));
    } catch (const std::invalid_argument& e) {
      throw RunError("block '" + path() + "': " + e.what());
    }
  }

  void output(Context& c) const override {
    const physics::RigidBodyState s = state(c);
    const physics::Kinematics& k = kinematics(c, s);
    const physics::GeodeticOutputs g =
        geodetic_outputs_ ? physics::compute_geodetic(earth(c), s, c.t, k) : physics::GeodeticOutputs{};
    const auto& d = k.dcm;
    const std::array<double, kOutputs.size()> v{
        s[0], s[1], s[2], s[3], s[4], s[5], s[6], s[7], s[8], s[9], s[10], s[11],
        s[0] * kRtd, s[1] * kRtd, s[2] * kRtd, s[3] * kRtd, s[4] * kRtd, s[5] * kRtd,
        k.alpha_rad, k.beta_rad, k.gamma_rad, k.psi_e_rad,
        k.alpha_rad * kRtd, k.beta_rad * kRtd, k.gamma_rad * kRtd, k.psi_e_rad * kRtd,
        k.airspeed_ft_s, k.v_relative_ft_s, k.v_inertial_ft_s,
        k.altitude_ft, k.altitude_rate_ft_s, k.radius_ft,
        k.lat_gc_rad, k.lat_gc_rad * kRtd, k.lon_rad, k.lon_rad * kRtd, k.lon_inertial_rad,
        k.v_air_body_ft_s.x, k.v_air_body_ft_s.y, k.v_air_body_ft_s.z,
        k.v_rg_ft_s.x, k.v_rg_ft_s.y, k.v_rg_ft_s.z,
        k.wind_rg_ft_s.x, k.wind_rg_ft_s.y, k.wind_rg_ft_s.z,
        k.gravity.gx_ft_s2, k.gravity.gy_ft_s2, k.gravity.gz_ft_s2,
        k.p_rel, k.q_rel, k.r_rel, k.phi_dot, k.theta_dot, k.psi_dot,
        d.l1, d.l2, d.l3, d.m1, d.m2, d.m3, d.n1, d.n2, d.n3,
        g.lat_gd_rad * kRtd, g.height_ft, g.v_ned_ft_s.x, g.v_ned_ft_s.y, g.v_ned_ft_s.z,
        g.roll_rad * kRtd, g.pitch_rad * kRtd, g.yaw_rad * kRtd, g.gravity_magnitude_ft_s2,
        g.ecef_ft.x, g.ecef_ft.y, g.ecef_ft.z,
        k.lat_rate_rad_s, k.lon_rate_inertial_rad_s,
        k.sin_phi, k.cos_theta, k.lat_lon_trig.sin_lat, k.lat_lon_trig.cos_lat};
    if (geodetic_outputs_) {
      for (std::size_t i = 0; i < v.size(); ++i) out(c, y_[i], v[i]);
    } else {
      for (std::size_t i = 0; i < kGeodeticFirst; ++i) out(c, y_[i], v[i]);
      for (std::size_t i = kGeodeticLast + 1; i < v.size(); ++i) out(c, y_[i], v[i]);
    }
  }

  void derivatives(Context& c) const override {
    const physics::RigidBodyState s = state(c);
    const physics::Kinematics& k = kinematics(c, s);
    const physics::BodyLoads loads{in(c, fx_), in(c, fy_), in(c, fz_),
                                   in(c, l_),  in(c, m_),  in(c, n_)};
    physics::RigidBodyState xd;
    if (has_mass_inputs_) {
      // Mass properties of this pass. The equations stay those of a rigid body of the
      // pass's mass and inertia: F = m dv/dt with the thrust (momentum flux included) among
      // the forces, and I dw/dt + w x (I w) = M without the dI/dt w and jet-damping terms,
      // which largely cancel for a rocket (docs/vehicles.md, "Changing mass").
      const auto in_or = [&](std::size_t i, double p) { return mass_in_set_[i] ? in(c, mass_in_[i]) : p; };
      physics::MassProperties mp;
      try {
        mp = physics::MassProperties::from(in(c, mass_in_[0]), in(c, mass_in_[1]), in(c, mass_in_[2]), in(c, mass_in_[3]),
                                           in_or(4, param(c, mass_[4])), in_or(5, param(c, mass_[5])),
                                           in_or(6, param(c, mass_[6])));
      } catch (const std::invalid_argument& e) {
        throw RunError("block '" + path() + "': t = " + std::to_string(c.t) + " s: mass inputs: " + e.what());
      }
      physics::compute_derivatives(mp, s, k, loads, xd);
    } else {
      physics::compute_derivatives(work<Work>(c).mass, s, k, loads, xd);
    }
    double* out = xdot(c);
    for (std::size_t i = 0; i < xd.size(); ++i) out[i] = xd[i];
  }

  // 001265-001315: the listing wraps the integrated angles in place at every pass; here
  // once per completed step (trigonometry is periodic, so the passes between see the same
  // motion).
  void update(Context& c) const override {
    physics::RigidBodyState s = state(c);
    physics::wrap_angles(s);
    double* x = this->x(c);
    x[physics::kPhi] = s[physics::kPhi];
    x[physics::kTheta] = s[physics::kTheta];
    x[physics::kPsi] = s[physics::kPsi];
  }

 private:
  struct Work {
    physics::MassProperties mass;
    bool spherical;  // LOGIC(2) for this run
    // The kinematics of the last (t, state) evaluated: output() and derivatives() of one
    // pass see the same state, so the second reuses the first's (half the block's cost).
    bool cached = false;
    double cached_t = 0.0;
    physics::RigidBodyState cached_state{};
    physics::Kinematics cached_kinematics{};
  };
  const physics::Kinematics& kinematics(Context& c, const physics::RigidBodyState& s) const {
    Work& w = work<Work>(c);
    if (!(w.cached && w.cached_t == c.t && w.cached_state == s)) {
      physics::compute_kinematics(earth(c), s, c.t, wind(c), profile_ptr(), w.cached_kinematics);
      w.cached = true;
      w.cached_t = c.t;
      w.cached_state = s;
    }
    return w.cached_kinematics;
  }
  // The run's Earth: the diagram's, or the listing's sphere with LOGIC2 = 1 (000750-000756:
  // RE = RP = 20,902,910 ft, mu = 1.407662686e16, J = 0).
  const physics::EarthModel& earth(const Context& c) const {
    return work<Work>(c).spherical ? earth_spherical_ : earth_;
  }
  void set_state(Context& c, const physics::RigidBodyState& x0) const {
    double* x = this->x(c);
    for (std::size_t i = 0; i < x0.size(); ++i) x[i] = x0[i];
  }
  physics::RigidBodyState state(Context& c) const {
    physics::RigidBodyState s;
    const double* x = this->x(c);
    for (std::size_t i = 0; i < s.size(); ++i) s[i] = x[i];
    return s;
  }
  physics::Vec3 wind(const Context& c) const {
    return {param(c, ic_[kWindX]), param(c, ic_[kWindX + 1]), param(c, ic_[kWindX + 2])};
  }
  const physics::WindProfile* profile_ptr() const { return profile_.empty() ? nullptr : &profile_; }

  static bool connects(const BlockSetup& s, const char* port) {
    const YamlNode ins = s.node()["inputs"];
    return ins && ins.IsMap() && ins[port];
  }
  static constexpr std::array<const char*, 7> kMassInputs{"mass_slug",   "Ixx_slugft2", "Iyy_slugft2", "Izz_slugft2",
                                                          "Ixy_slugft2", "Ixz_slugft2", "Iyz_slugft2"};
  std::uint32_t fx_, fy_, fz_, l_, m_, n_;
  MassParamIds mass_;
  std::array<std::uint32_t, 7> mass_in_{};
  std::array<bool, 7> mass_in_set_{};
  bool has_mass_inputs_ = false;
  std::uint32_t spherical_;
  std::array<std::uint32_t, kIcParams.size()> ic_{};
  std::array<std::uint32_t, kOutputs.size()> y_{};
  physics::EarthModel earth_, earth_spherical_;
  physics::WindProfile profile_;
  bool geodetic_ = false;  // initial_conditions: geodetic_ned
  bool geodetic_outputs_ = true;
};

std::vector<ParamDoc> param_docs() {
  std::vector<ParamDoc> v = mass_param_docs(true);
  for (const auto& p : kIcParams) v.push_back(pd::run(p.name, p.unit, p.meaning, p.default_value));
  v.push_back(pd::text("initial_conditions",
                       "listing (TIC..RDGIC above, 000775-001255) or geodetic_ned (NESC, CASES.md 2.3: "
                       "the ic_* entries below replace HAIC..RDGIC; TIC and WXRG..WZRG stay)",
                       "listing")
                  .one_of({"listing", "geodetic_ned"}));
  for (const auto& p : kGeodeticIcParams)
    v.push_back(pd::run(p.name, p.unit, p.meaning + std::string(" (geodetic_ned only)"), p.default_value));
  v.push_back(pd::boolean("geodetic_outputs", "declare the geodetic set (lat_gd_deg .. ecef_z_ft); false saves a fifth of the block's time", true));
  v.push_back(pd::text("earth", "Earth preset: arfds_oblate, arfds_spherical, wgs84, nesc_round_nonrotating, nesc_round_rotating", "arfds_oblate"));
  v.push_back(pd::run("LOGIC2", "bool", "1: the listing's spherical Earth for this run, whatever `earth` says (LOGIC(2), 000750)", 0.0));
  v.push_back(pd::path("earth_file", "YAML file with an Earth mapping (preset + overrides), instead of earth")
                  .computed_default("none: earth"));
  v.push_back(pd::reals("wind_altitude_ft", "ft", "wind profile altitudes (listing altitude); empty: no profile", {}));
  v.push_back(pd::reals("wind_x_ft_s", "ft/s", "wind profile, north component, added to WXRG (with wind_altitude_ft)", {}));
  v.push_back(pd::reals("wind_y_ft_s", "ft/s", "wind profile, east component, added to WYRG", {}));
  v.push_back(pd::reals("wind_z_ft_s", "ft/s", "wind profile, down component, added to WZRG", {}));
  return v;
}

}  // namespace

ARFDS_REGISTER_BLOCK(RigidBody6Dof, "rigid_body_6dof",
    "Appendix C 6-DOF rigid body over a rotating oblate Earth: 12 states (p,q,r inertial "
    "body rates; phi,theta,psi relative to local geocentric north-east-down; inertial "
    "velocity and position). Inputs: total non-gravitational body-axis force at the CG "
    "(lbf) and moment about the CG (ft-lbf); these do not feed through to the outputs.",
    param_docs(),
    (std::vector<std::string>{"Fx_lbf", "Fy_lbf", "Fz_lbf", "L_ftlbf", "M_ftlbf", "N_ftlbf",
                              // Mass properties per pass, optional: the first four together replace
                              // WEIGHT, EX, EY, EZ; the products replace EXY, EXZ, EYZ.
                              "mass_slug (optional)", "Ixx_slugft2 (optional)", "Iyy_slugft2 (optional)",
                              "Izz_slugft2 (optional)", "Ixy_slugft2 (optional)", "Ixz_slugft2 (optional)",
                              "Iyz_slugft2 (optional)"}),
    output_names())

}  // namespace arfds

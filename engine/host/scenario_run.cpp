#include "engine/host/scenario_run.hpp"

#include "engine/kernel/units.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <thread>

#include "engine/kernel/did_you_mean.hpp"

namespace arfds {

namespace {
const char* scheme_name(Scheme s) {
  switch (s) {
    case Scheme::RK2: return "RK2";
    case Scheme::RK4: return "RK4";
    case Scheme::AM2: return "AM2";
    case Scheme::AM4: return "AM4";
  }
  return "?";
}
}  // namespace

std::string RunResult::to_json() const {
  std::string s = "{\"stop_reason\": " + json::quote(stop_reason) + ", \"t\": " + json::number(t_s) +
                  ", \"interpolated\": " + (interpolated ? "true" : "false") +
                  ", \"steps\": " + std::to_string(steps) + ", \"overruns\": " + std::to_string(overruns) +
                  ", \"values\": {";
  for (std::size_t i = 0; i < values.size(); ++i)
    s += std::string(i ? ", " : "") + json::quote(values[i].first) + ": " + json::number(values[i].second);
  return s + "}}";
}

std::string describe_finding(const Finding& f) {
  std::string s = "block '" + f.block + "': " + f.what + ": " + std::to_string(f.count) + " lookup" +
                  (f.count == 1 ? "" : "s") + " clamped, first at t = " + format_double(f.first_t_s) + " s";
  char b[160];
  for (const auto& a : f.axes) {
    const std::string u = a.unit.empty() ? "" : " " + a.unit;
    if (a.below > 0.0) {
      std::snprintf(b, sizeof b, "; %s below %.6g by up to %.6g%s", a.name.c_str(), a.min, a.below, u.c_str());
      s += b;
    }
    if (a.above > 0.0) {
      std::snprintf(b, sizeof b, "; %s above %.6g by up to %.6g%s", a.name.c_str(), a.max, a.above, u.c_str());
      s += b;
    }
  }
  return s;
}

std::string findings_json(const std::vector<Finding>& fs) {
  std::string s = "[";
  for (std::size_t i = 0; i < fs.size(); ++i) {
    const Finding& f = fs[i];
    s += std::string(i ? ",\n    " : "\n    ") + "{\"block\": " + json::quote(f.block) + ", \"what\": " +
         json::quote(f.what) + ", \"count\": " + std::to_string(f.count) +
         ", \"first_t\": " + json::number(f.first_t_s) + ", \"axes\": [";
    for (std::size_t k = 0; k < f.axes.size(); ++k) {
      const auto& a = f.axes[k];
      s += std::string(k ? ", " : "") + "{\"name\": " + json::quote(a.name) + ", \"unit\": " + json::quote(a.unit) +
           ", \"min\": " + json::number(a.min) + ", \"max\": " + json::number(a.max) +
           ", \"below\": " + json::number(a.below) + ", \"above\": " + json::number(a.above) + "}";
    }
    s += "]}";
  }
  return s + (fs.empty() ? "]" : "\n  ]");
}

ScenarioRun::ScenarioRun(std::shared_ptr<const Diagram> diagram, std::string name)
    : name_(std::move(name)), sim_(std::move(diagram)) {}

ScenarioRun::~ScenarioRun() { abandon_files(); }

// ---- configuration ------------------------------------------------------------

void ScenarioRun::set_steps_per_second(double v) {
  if (sim_.started()) throw RunError("steps_per_second is set before the run starts");
  if (!(v > 0.0) || !std::isfinite(v)) throw RunError("steps_per_second must be > 0");
  if (v > kMaxStepsPerSecond)
    throw RunError("steps_per_second = " + format_double(v) + " is above the limit of 1e6 (a step shorter than 1 us)");
  steps_per_second_ = v;
}
void ScenarioRun::set_scheme(Scheme s) {
  if (sim_.started()) throw RunError("the integration scheme is set before the run starts");
  scheme_ = s;
}
void ScenarioRun::set_predictor_only(bool v) {
  if (sim_.started()) throw RunError("predictor_only is set before the run starts");
  predictor_only_ = v;
}
void ScenarioRun::set_t0(double t0) {
  if (sim_.started()) throw RunError("t0 is set before the run starts");
  if (!std::isfinite(t0)) throw RunError("t0 must be finite");
  t0_ = t0;
}

void ScenarioRun::set(const std::string& name, double value) {
  if (auto p = diagram().find_param(name)) {
    if (!std::isfinite(value)) throw RunError("parameter '" + name + "' must be finite");
    if (sim_.started()) {  // between steps: a live change (engine/kernel/live_param.cpp), logged
      const double old = sim_.param(*p);
      sim_.set_param_live(*p, value);
      log("param", name, {{"old", old}, {"new", value}});
      return;
    }
    sim_.set_param(*p, value);
    return;
  }
  if (auto s = diagram().find_signal(name)) {
    if (diagram().signals()[*s].producer >= 0)
      throw RunError("'" + name + "' is a signal computed by a block; use override to force it");
    sim_.set_input(*s, value);
    if (sim_.started()) log("set", name, {{name, value}});
    return;
  }
  throw RunError("unknown parameter or input '" + name + "' in model '" + diagram().name() + "'" +
                 name_suggestions(diagram(), name));
}

std::string name_suggestions(const Diagram& d, const std::string& name) {
  std::vector<std::string> names;
  for (const auto& s : d.signals()) names.push_back(s.name);
  for (const auto& p : d.params().all()) names.push_back(p.name);
  return did_you_mean(name, names);
}

double ScenarioRun::get(const std::string& name) const {
  if (auto s = diagram().find_signal(name)) {
    // reset() computes the initial state, not the block outputs (hold() and go() do):
    // reading one before would give 0, silently.
    if (!evaluated_ && diagram().signals()[*s].producer >= 0)
      throw RunError("get('" + name + "'): block outputs are computed by run:hold() or run:go(), not by reset(); "
                     "call run:hold() first");
    return sim_.signal(*s);
  }
  if (auto p = diagram().find_param(name)) return sim_.param(*p);
  throw RunError("unknown signal or parameter '" + name + "' in model '" + diagram().name() + "'" +
                 name_suggestions(diagram(), name));
}

std::uint32_t ScenarioRun::signal_id(const std::string& name) const {
  auto s = diagram().find_signal(name);
  if (!s)
    throw RunError("unknown signal '" + name + "' in model '" + diagram().name() + "'" + name_suggestions(diagram(), name));
  return *s;
}

void ScenarioRun::set_output(std::filesystem::path dir, std::string scenario_file) {
  out_dir_ = std::move(dir);
  scenario_file_ = std::move(scenario_file);
}

void ScenarioRun::record(const std::vector<std::string>& signals, std::optional<double> every_s,
                         const std::vector<std::string>& columns, const std::string& time_column) {
  if (sim_.started()) throw RunError("record{} is declared before the run starts");
  if (every_s && (!(*every_s >= 0.0) || !std::isfinite(*every_s)))
    throw RunError("record every must be >= 0 s");
  if (!columns.empty() && columns.size() != signals.size())
    throw RunError("record columns: " + std::to_string(columns.size()) + " names for " +
                   std::to_string(signals.size()) + " signals (one per signal)");
  for (const auto& h : columns)
    if (h.empty() || h.find_first_of(",\"\r\n") != std::string::npos)
      throw RunError("record column name '" + h + "' must be non-empty, without commas, quotes or line breaks");
  if (time_column.find_first_of(",\"\r\n") != std::string::npos)
    throw RunError("record time_column '" + time_column + "' must not contain commas, quotes or line breaks");
  record_columns_ = columns;
  record_time_column_ = time_column;
  recorded_.clear();
  recorded_names_.clear();
  for (const auto& s : signals) {
    recorded_.push_back(signal_id(s));
    recorded_names_.push_back(s);
  }
  every_s_ = every_s;
}

void ScenarioRun::report(const std::vector<std::string>& signals) {
  if (sim_.started()) throw RunError("report{} is declared before the run starts");
  for (const auto& s : signals) {
    reported_.push_back(signal_id(s));
    reported_names_.push_back(s);
  }
}

void ScenarioRun::record_every_step(const std::vector<std::string>& signals) {
  if (sim_.started()) throw RunError("every-step recording is declared before the run starts");
  for (const auto& s : signals) {
    if (std::find(step_names_.begin(), step_names_.end(), s) != step_names_.end()) continue;
    step_ids_.push_back(signal_id(s));
    step_names_.push_back(s);
  }
}

void ScenarioRun::set_report_layout(const ReportLayout& l) {
  if (sim_.started()) throw RunError("report{} is declared before the run starts");
  std::vector<std::string> sigs;
  for (const auto& c : l.strip) sigs.push_back(c.signal);
  for (const auto& p : l.xy) {
    if (p.x != "t") sigs.push_back(p.x);
    for (const auto& y : p.ys) sigs.push_back(y);
  }
  for (const auto& s : sigs) signal_id(s);  // unknown names: an error now, before anything runs
  record_every_step(sigs);
  using json::quote;
  std::string o = "{\"strip\": [";
  for (std::size_t i = 0; i < l.strip.size(); ++i)
    o += std::string(i ? ", " : "") + "{\"signal\": " + quote(l.strip[i].signal) +
         ", \"label\": " + quote(l.strip[i].label) + "}";
  o += "], \"xy\": [";
  for (std::size_t i = 0; i < l.xy.size(); ++i) {
    const auto& p = l.xy[i];
    o += std::string(i ? ", " : "") + "{\"id\": " + quote(p.id) + ", \"title\": " + quote(p.title) +
         ", \"x\": " + quote(p.x) + ", \"ys\": [";
    for (std::size_t k = 0; k < p.ys.size(); ++k) o += std::string(k ? ", " : "") + quote(p.ys[k]);
    o += "]";
    if (p.has_point)
      o += ", \"point\": {\"x\": " + json::number(p.point_x) + ", \"y\": " + json::number(p.point_y) +
           ", \"label\": " + quote(p.point_label) + "}";
    o += "}";
  }
  o += "]}";
  report_json_ = o;
}

void ScenarioRun::gather_steps(std::vector<double>& into) const {
  for (std::size_t i = 0; i < step_ids_.size(); ++i) into[i] = sim_.signal(step_ids_[i]);
}

// Rows gather in step_row_ (about 256 KiB) and go to the file a buffer at a time: one
// write call per ~1,000 steps rather than one per step.
void ScenarioRun::step_row(double t, const double* v) {
  if (!steps_file_.is_open() || (step_rows_ > 0 && !(step_last_t_ < t)) || gated(t)) return;
  const std::size_t w = step_ids_.size() + 1;
  if (step_fill_ + w > step_row_.size()) flush_steps();
  double* row = step_row_.data() + step_fill_;
  row[0] = t;
  std::copy(v, v + step_ids_.size(), row + 1);
  step_fill_ += w;
  ++step_rows_;
  step_last_t_ = t;
}

void ScenarioRun::flush_steps() {
  if (step_fill_ && steps_file_.is_open())
    steps_file_.write(reinterpret_cast<const char*>(step_row_.data()), step_fill_ * sizeof(double));
  step_fill_ = 0;
}

// ---- commands -------------------------------------------------------------------

void ScenarioRun::at(double t, Command f) {
  if (!std::isfinite(t)) throw RunError("at(t): t must be finite");
  timed_.push_back(Timed{t, 0.0, 0, t, std::move(f)});
}

void ScenarioRun::every(double dt, Command f) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw RunError("every(dt): dt must be > 0 s");
  const double t = sim_.started() ? sim_.time() : t0_.value_or(0.0);
  timed_.push_back(Timed{t, dt, 0, t, std::move(f)});
}

void ScenarioRun::when(std::function<bool()> cond, Command f) {
  Conditional c;
  c.cond = std::move(cond);
  c.f = std::move(f);
  conds_.push_back(std::move(c));
}

void ScenarioRun::override_signal(const std::string& name, double value) {
  if (!std::isfinite(value)) throw RunError("override '" + name + "': value must be finite");
  sim_.override_signal(signal_id(name), value);
  log("override", name, {{name, value}});
}

void ScenarioRun::release_signal(const std::string& name) {
  sim_.release_signal(signal_id(name));
  log("release", name);
}

void ScenarioRun::stop_when(const std::string& name, std::function<double()> distance) {
  Stop s;
  s.name = name;
  s.distance = std::move(distance);
  stops_.push_back(std::move(s));
}

void ScenarioRun::stop_when_signal(const std::string& name, const std::string& signal,
                                   Crossing dir, double threshold) {
  stop_when_all(name, {StopTerm{signal, dir, threshold, 1.0}});
}

std::vector<ScenarioRun::Stop::Term> ScenarioRun::resolve_terms(
    const std::string& what, const std::vector<StopTerm>& terms) const {
  if (terms.empty()) throw RunError(what + ": no signal thresholds");
  std::vector<Stop::Term> v;
  for (const auto& t : terms) {
    if (!std::isfinite(t.threshold)) throw RunError(what + ": threshold must be finite");
    if (!(t.scale > 0.0) || !std::isfinite(t.scale))
      throw RunError(what + ": scale must be a positive number");
    v.push_back(Stop::Term{signal_id(t.signal), t.signal, t.dir, t.threshold, t.scale});
  }
  return v;
}

void ScenarioRun::stop_when_all(const std::string& name, const std::vector<StopTerm>& terms) {
  Stop s;
  s.name = name;
  s.terms = resolve_terms("stop_when '" + name + "'", terms);
  stops_.push_back(std::move(s));
}

void ScenarioRun::when_signals(const std::vector<StopTerm>& terms, Command f) {
  const std::string what = "when (condition " + std::to_string(conds_.size() + 1) + ")";
  for (const auto& t : terms)
    if (t.scale != 1.0) throw RunError(what + ": scale has no meaning here (nothing is interpolated)");
  Conditional c;
  c.terms = resolve_terms(what, terms);
  c.f = std::move(f);
  conds_.push_back(std::move(c));
}

void ScenarioRun::on_change(const std::string& signal, ChangeCommand f) {
  Watch w;
  w.signal = signal_id(signal);
  w.f = std::move(f);
  watches_.push_back(std::move(w));
}

void ScenarioRun::stop(const std::string& reason) {
  stop_requested_ = true;
  stop_reason_ = reason.empty() ? "stop" : reason;
}

void ScenarioRun::log(const std::string& kind, const std::string& text,
                      const std::vector<std::pair<std::string, double>>& values) {
  log_at(sim_.started() ? sim_.time() : t0_.value_or(0.0), kind, text, values);
}

void ScenarioRun::log_at(double t, const std::string& kind, const std::string& text,
                         const std::vector<std::pair<std::string, double>>& values) {
  if (hooks_ && hooks_->event) hooks_->event(*this, t, kind, text, values);
  if (gated(t)) return;
  if (events_.is_open())
    events_.add(t, kind, text, values);
  else
    pending_.push_back(PendingEvent{t, kind, text, values});
}

std::vector<std::pair<std::string, double>> ScenarioRun::changed_params() const {
  std::vector<std::pair<std::string, double>> v;
  const auto& ps = diagram().params().all();
  for (std::uint32_t i = 0; i < ps.size(); ++i)
    if (sim_.param(i) != ps[i].default_value) v.emplace_back(ps[i].name, sim_.param(i));
  return v;
}

// ---- modes ----------------------------------------------------------------------

// Run options from the run parameters the diagram's `run_options:` section names
// (Diagram::run_option_params). An option given explicitly to the run wins and is copied
// into the parameter, so the manifest's parameter list and options agree.
void ScenarioRun::apply_switch_parameters() {
  RunOptions& o = sim_.options();
  const RunOptionParams& m = diagram().run_option_params();
  // A --set of a run option's parameter that the script's own option then overrides was
  // dropped silently (and listed as applied in the manifest): say which wins.
  auto overrides_set = [&](std::uint32_t id, bool given, const char* option) {
    if (!given || !hooks_) return;
    for (const auto& sp : hooks_->set_params)
      if (diagram().find_param(sp.name) == std::optional<std::uint32_t>(id))
        throw RunError("--set " + sp.name + "=" + sp.given + ": run '" + name_ + "' sets " + option +
                       " itself, which would override it; change it in the script, or drop the --set");
  };
  if (auto id = m.steps_per_second) overrides_set(*id, steps_per_second_.has_value(), "steps_per_second");
  if (auto id = m.scheme) overrides_set(*id, scheme_.has_value(), "scheme");
  if (auto id = m.predictor_only) overrides_set(*id, predictor_only_.has_value(), "predictor_only");
  if (auto id = m.t0) overrides_set(*id, t0_.has_value(), "t0");
  if (auto id = m.steps_per_second) {
    if (steps_per_second_) sim_.set_param(*id, *steps_per_second_);
    o.steps_per_second = sim_.param(*id);
  } else if (steps_per_second_) {
    o.steps_per_second = *steps_per_second_;
  }
  if (auto id = m.scheme) {
    if (scheme_) sim_.set_param(*id, static_cast<double>(static_cast<int>(*scheme_)));
    const double k = sim_.param(*id);
    if (k != 1.0 && k != 2.0 && k != 3.0 && k != 4.0)
      throw RunError(diagram().params().all()[*id].name + " must be 1 (RK2), 2 (RK4), 3 (AM2) or 4 (AM4), not " +
                     format_double(k) + " (it is the model's run option 'scheme')");
    o.scheme = static_cast<Scheme>(static_cast<int>(k));
  } else if (scheme_) {
    o.scheme = *scheme_;
  }
  if (auto id = m.predictor_only) {
    if (predictor_only_) sim_.set_param(*id, *predictor_only_ ? 1.0 : 0.0);
    o.predictor_only = sim_.param(*id) != 0.0;
  } else if (predictor_only_) {
    o.predictor_only = *predictor_only_;
  }
  if (auto id = m.t0) {
    if (t0_) sim_.set_param(*id, *t0_);
    o.t0_s = sim_.param(*id);
  } else if (t0_) {
    o.t0_s = *t0_;
  }
  if (hooks_ && hooks_->single_step)
    if (auto id = m.single_step) sim_.set_param(*id, 1.0);
}

void ScenarioRun::open_outputs() {
  if (every_s_) {
    const double h = sim_.context().h;
    const double k = *every_s_ / h;
    if (*every_s_ > 0.0 && (k < 1.0 - 1e-9 || std::abs(k - std::round(k)) > 1e-6 * k))
      throw RunError("record every " + format_double(*every_s_) + " s is not a whole number of steps (h = " +
                     format_double(h) + " s)");
    schedule_ = RecordSchedule{-std::numeric_limits<double>::infinity(), *every_s_};
  } else {
    auto c = diagram().run_option_params().record_every_step_until;
    auto o = diagram().run_option_params().record_every;
    schedule_ = (c && o) ? RecordSchedule{sim_.param(*c), sim_.param(*o)} : RecordSchedule{0.0, 0.0};
  }
  if (out_dir_.empty() || (hooks_ && hooks_->check_only)) return;
  out_claim_.release();  // this run's own earlier claim, if it opens its files again
  out_claim_ = OutputDirClaim(out_dir_, name_);
  std::filesystem::create_directories(out_dir_);
  events_.open(out_dir_ / "events.jsonl");
  for (const auto& e : pending_) events_.add(e.t, e.kind, e.text, e.values);
  pending_.clear();
  if (!recorded_.empty()) {
    std::vector<CsvRecorder::Column> cols;
    for (std::size_t i = 0; i < recorded_.size(); ++i)
      cols.push_back({recorded_names_[i], diagram().signals()[recorded_[i]].unit,
                      record_columns_.empty() ? std::string() : record_columns_[i]});
    csv_.open(out_dir_ / "record.csv", std::move(cols),
              record_time_column_.empty() ? "t [s]" : record_time_column_);
  }
  if (!step_ids_.empty()) {
    static_assert(sizeof(double) == 8 && std::numeric_limits<double>::is_iec559);
    steps_file_ = AtomicFile(out_dir_ / "steps.f64");
    step_rows_ = 0;
    const std::size_t w = step_ids_.size() + 1;
    step_row_.assign(w * std::max<std::size_t>(1, 32768 / w), 0.0);
    step_fill_ = 0;
  }
}

void ScenarioRun::apply_command_line_sets() {
  if (!hooks_ || hooks_->set_params.empty()) return;
  std::string j;
  for (const auto& sp : hooks_->set_params) {
    const auto id = diagram().find_param(sp.name);
    if (!id) throw RunError("--set " + sp.name + "=" + sp.given + ": no parameter '" + sp.name + "' in model '" +
                            diagram().name() + "'");
    const std::string& unit = diagram().params().all()[*id].unit;
    const auto v = convert_unit(sp.value, sp.unit, unit);
    if (!v)
      throw RunError("--set " + sp.name + "=" + sp.given + ": '" + sp.unit + "' cannot be converted to " + sp.name +
                     "'s unit '" + unit + "'");
    sim_.set_param(*id, *v);
    j += std::string(j.empty() ? "" : ", ") + "{\"name\": " + json::quote(sp.name) + ", \"given\": " +
         json::quote(sp.given) + ", \"value\": " + json::number(*v) + ", \"unit\": " + json::quote(unit) + "}";
  }
  set_json_ = "[" + j + "]";
}

void ScenarioRun::reset() {
  if (sim_.started()) throw RunError("run '" + name_ + "' was already reset (started)");
  apply_command_line_sets();
  if (hooks_ && hooks_->before_reset) hooks_->before_reset(*this);
  apply_switch_parameters();
  sim_.start();
  open_outputs();
  log("reset", "initial conditions computed");
}

void ScenarioRun::hold() {
  if (!sim_.started()) reset();
  sim_.evaluate();
  evaluated_ = true;
}

void ScenarioRun::gather(std::vector<double>& into) const {
  for (std::size_t i = 0; i < chosen_.size(); ++i) into[i] = sim_.signal(chosen_[i]);
}

double ScenarioRun::distance(Stop& s) const {
  if (s.terms.empty()) return s.distance();
  double g = -std::numeric_limits<double>::infinity();
  for (const auto& t : s.terms) {
    const double v = sim_.signal(t.signal);
    const double d = t.scale * (t.dir == Crossing::Below ? v - t.threshold : t.threshold - v);
    if (std::isnan(d)) return d;  // never a crossing
    g = std::max(g, d);
  }
  return g;
}

// A native when(): every term crossed (a NaN never crosses).
bool ScenarioRun::holds(const Conditional& c) const {
  for (const auto& t : c.terms) {
    const double v = sim_.signal(t.signal);
    if (!(t.dir == Crossing::Below ? v <= t.threshold : v >= t.threshold)) return false;
  }
  return true;
}

// Stop conditions at t_n. The earliest crossing wins; ties go to the first declared.
bool ScenarioRun::check_stops(RunResult& r) {
  const double t = sim_.time();
  const double h = sim_.context().h;
  int best = -1;
  double best_t = 0.0, best_f = 1.0;
  bool best_interp = false;
  for (std::size_t k = 0; k < stops_.size(); ++k) {
    Stop& s = stops_[k];
    const double g = distance(s);
    if (std::isnan(g)) throw RunError("stop condition '" + s.name + "' gave NaN at t = " + format_double(t) + " s");
    if (g <= 0.0) {
      double f = 1.0;
      bool interp = false;
      if (s.has_prev && s.prev > 0.0) {
        f = s.prev / (s.prev - g);
        interp = f < 1.0;
      }
      const double tc = interp ? (t - h) + f * h : t;
      if (best < 0 || tc < best_t) {
        best = static_cast<int>(k);
        best_t = tc;
        best_f = f;
        best_interp = interp;
      }
    }
    s.prev = g;
    s.has_prev = true;
  }
  if (best < 0) return false;
  r.stop_reason = stops_[best].name;
  r.t_s = best_t;
  r.interpolated = best_interp;
  // Linear interpolation of the chosen signals between t_{n-1} and t_n.
  for (std::size_t i = 0; i < chosen_.size(); ++i)
    tmp_[i] = best_interp ? prev_[i] + best_f * (cur_[i] - prev_[i]) : cur_[i];
  if (row_pending(best_t)) write_row(best_t, tmp_.data());
  if (steps_file_.is_open()) {
    for (std::size_t i = 0; i < step_ids_.size(); ++i)
      step_prev_[i] = best_interp ? step_prev_[i] + best_f * (step_cur_[i] - step_prev_[i]) : step_cur_[i];
    step_row(best_t, step_prev_.data());
  }
  for (std::size_t i = 0; i < chosen_.size(); ++i)
    r.values.emplace_back(chosen_names_[i], tmp_[i]);
  return true;
}

RunResult ScenarioRun::go(double t_max) { return operate(t_max, -1, false); }

RunResult ScenarioRun::advance(double t_max, std::int64_t max_steps) { return operate(t_max, max_steps, true); }

RunResult ScenarioRun::operate(double t_max, std::int64_t max_steps, bool pause_at_limit) {
  if (finished_) throw RunError("run '" + name_ + "' has finished; make a new run with model:run{}");
  if (in_go_) throw RunError("run:go() called from inside one of its own commands");
  if (std::isnan(t_max)) throw RunError("go(t_max): t_max must be a number");
  in_go_ = true;
  t_max_s_ = t_max;
  // Chosen signals: recorded first (the CSV columns), then reported, then stop signals.
  chosen_ = recorded_;
  chosen_names_ = recorded_names_;
  auto add = [&](std::uint32_t id, const std::string& nm) {
    if (std::find(chosen_names_.begin(), chosen_names_.end(), nm) != chosen_names_.end()) return;
    chosen_.push_back(id);
    chosen_names_.push_back(nm);
  };
  for (std::size_t i = 0; i < reported_.size(); ++i) add(reported_[i], reported_names_[i]);
  for (const auto& s : stops_)
    for (const auto& t : s.terms) add(t.signal, t.signal_name);
  // Resuming a paused run: cur_ holds the chosen signals at this check (taken before its
  // commands, as the next crossing's interpolation needs); again if a stop added signals.
  bool resume = paused_;
  paused_ = false;
  if (!resume || cur_.size() != chosen_.size()) {
    cur_.assign(chosen_.size(), 0.0);
    prev_.assign(chosen_.size(), 0.0);
    tmp_.assign(chosen_.size(), 0.0);
    step_cur_.assign(step_ids_.size(), 0.0);
    step_prev_.assign(step_ids_.size(), 0.0);
    if (resume) gather(cur_);
  }

  RunResult r;
  bool have_good = false;  // prev_ holds the chosen signals at t_good (a finite state)
  double t_good = 0.0;
  try {
    if (!sim_.started()) reset();
    if (!resume) sim_.evaluate();  // paused: the outputs are the current state's already
    evaluated_ = true;
    const double h = sim_.context().h;
    const auto fs3 = diagram().run_option_params().single_step;
    const bool single = hooks_ && hooks_->prompt &&
                        (hooks_->single_step || (fs3 && sim_.param(*fs3) != 0.0));
    log("operate", "t_max = " + format_double(t_max) + " s");
    const auto wall0 = std::chrono::steady_clock::now();
    const std::int64_t n0 = sim_.steps_taken();
    const double tol = 1e-6 * h;
    for (;;) {
      const double t = sim_.time();
      // A paused run's check at t is done (advance()): carry on after its commands.
      if (resume) {
        resume = false;
        goto resumed;
      }
      gather(cur_);
      if (!step_ids_.empty()) gather_steps(step_cur_);
      if (check_stops(r)) break;
      if (recording() && schedule_.due(t, h)) write_row(t, cur_.data());
      step_row(t, step_cur_.data());
      // Commands, by index: a command may add commands.
      for (std::size_t i = 0; i < timed_.size() && !stop_requested_; ++i) {
        if (timed_[i].t_next > t + tol) continue;
        Command f = timed_[i].f;
        if (timed_[i].dt > 0.0) {
          Timed& e = timed_[i];
          // The next period after t, counted in O(1): a loop of one period at a time spun
          // for ever on every(1e-300). A count past 2^53 periods is not a time any more.
          const double due = std::floor((t + tol - e.t_first) / e.dt) + 1.0;
          if (!(due < 9007199254740992.0))
            throw RunError("every(dt): dt = " + format_double(e.dt) + " s is too short: more than 2^53 periods by t = " +
                           format_double(t) + " s");
          // Jump to just below the answer (rounding may be off by one); the loop finishes exactly.
          e.count = std::max(e.count, static_cast<std::int64_t>(due) - 2);
          while (e.t_next <= t + tol) e.t_next = e.t_first + static_cast<double>(++e.count) * e.dt;
        } else {
          timed_[i].t_next = std::numeric_limits<double>::infinity();
        }
        f();
      }
      // Changes, by index (a command may add watches). The value is noted before the
      // command runs, so a command that stops the run or fails leaves it consistent.
      for (std::size_t i = 0; i < watches_.size() && !stop_requested_; ++i) {
        Watch& w = watches_[i];
        const double v = sim_.signal(w.signal);
        if (w.has_last && v == w.last) continue;
        const std::optional<double> old = w.has_last ? std::optional<double>(w.last) : std::nullopt;
        w.last = v;
        w.has_last = true;
        ChangeCommand f = w.f;
        f(v, old);
      }
      for (std::size_t i = 0; i < conds_.size() && !stop_requested_; ++i) {
        bool now;
        if (conds_[i].terms.empty()) {
          auto cond = conds_[i].cond;  // a copy: the script's condition may add conditions
          now = cond();
        } else {
          now = holds(conds_[i]);
        }
        const bool fire = now && !conds_[i].was_true;
        conds_[i].was_true = now;
        if (fire) {
          Command f = conds_[i].f;
          log("when", "condition " + std::to_string(i + 1) + " became true");
          f();
        }
      }
      if (hooks_ && hooks_->between_steps && !stop_requested_) hooks_->between_steps(*this);
    resumed:
      const bool user_quit = !stop_requested_ && t + h <= t_max + tol && single && !hooks_->prompt(*this);
      if (user_quit) stop("user");
      if (pause_at_limit && !stop_requested_ && !(hooks_ && hooks_->check_only)) {
        const bool by_steps = max_steps >= 0 && sim_.steps_taken() - n0 >= max_steps;
        if (by_steps || t + h > t_max + tol) {
          r.stop_reason = by_steps ? "steps" : "t_max";
          r.t_s = t;
          for (std::size_t i = 0; i < chosen_.size(); ++i) r.values.emplace_back(chosen_names_[i], cur_[i]);
          r.steps = sim_.steps_taken();
          r.paused = true;
          paused_ = true;
          in_go_ = false;
          return r;
        }
      }
      // The run ends at the last step not after t_max.
      if (stop_requested_ || t + h > t_max + tol || (hooks_ && hooks_->check_only)) {
        r.stop_reason = stop_requested_ ? stop_reason_ : (hooks_ && hooks_->check_only) ? "check" : "t_max";
        r.t_s = t;
        for (std::size_t i = 0; i < chosen_.size(); ++i)
          r.values.emplace_back(chosen_names_[i], cur_[i]);
        if (row_pending(t)) write_row(t, cur_.data());
        break;
      }
      if (hooks_ && hooks_->progress) hooks_->progress(*this);
      std::swap(prev_, cur_);
      std::swap(step_prev_, step_cur_);
      have_good = true;
      t_good = t;
      sim_.step();
      sim_.evaluate();
      if (hooks_ && hooks_->deadline && (sim_.steps_taken() - n0) % 1024 == 0 &&
          std::chrono::steady_clock::now() > *hooks_->deadline)
        throw TimeLimitError(time_limit_message(hooks_->time_limit_s));
      if (hooks_ && hooks_->realtime) {
        const auto deadline = wall0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                          std::chrono::duration<double>(h * static_cast<double>(sim_.steps_taken() - n0)));
        if (std::chrono::steady_clock::now() > deadline)
          ++r.overruns;
        else
          std::this_thread::sleep_until(deadline);
      }
    }
    r.steps = sim_.steps_taken();
    if (hooks_ && hooks_->after_stop) hooks_->after_stop(*this);
    std::vector<std::pair<std::string, double>> vals = r.values;
    log_at(r.t_s, "stop", r.stop_reason, vals);
    r.table_clamps = collect_findings();
    finish_files(r);
  } catch (const NumericalFault& e) {
    // Every row written so far is finite (the check runs before each row):
    // keep them, add the last finite state, and say what happened.
    in_go_ = false;
    finished_ = true;
    try {
      RunResult f;
      f.stop_reason = "fault";
      f.t_s = have_good ? t_good : sim_.time();
      f.steps = sim_.steps_taken();
      if (have_good) {
        for (std::size_t i = 0; i < chosen_.size(); ++i) f.values.emplace_back(chosen_names_[i], prev_[i]);
        if (row_pending(t_good)) write_row(t_good, prev_.data());
        step_row(t_good, step_prev_.data());
      }
      log_at(sim_.time(), "fault", e.what(), f.values);
      f.table_clamps = collect_findings();
      finish_files(f, e.what());
    } catch (...) {
      abandon_files();
    }
    throw;
  } catch (...) {
    in_go_ = false;
    finished_ = true;
    abandon_files();
    throw;
  }
  in_go_ = false;
  finished_ = true;
  return r;
}

std::vector<Finding> ScenarioRun::collect_findings() const {
  std::vector<Finding> f;
  if (!sim_.started()) return f;
  for (const auto& b : diagram().blocks()) b->summarize(sim_.context(), f);
  const auto& sigs = diagram().signals();
  for (auto& x : f)
    for (auto& a : x.axes)
      if (a.unit.empty() && a.signal >= 0 && static_cast<std::size_t>(a.signal) < sigs.size())
        a.unit = sigs[static_cast<std::size_t>(a.signal)].unit;
  return f;
}

void ScenarioRun::finish_files(const RunResult& r, const std::string& fault) {
  if (out_dir_.empty() || (hooks_ && hooks_->check_only)) return;
  // One `table_clamped` event per table, at the end of the run (a summary).
  for (const Finding& f : r.table_clamps) {
    std::vector<std::pair<std::string, double>> v{{"count", static_cast<double>(f.count)}, {"first_t", f.first_t_s}};
    for (const auto& a : f.axes) {
      if (a.below > 0.0) v.emplace_back(a.name + ".below", a.below);
      if (a.above > 0.0) v.emplace_back(a.name + ".above", a.above);
    }
    log_at(r.t_s, "table_clamped", describe_finding(f), v);
  }
  csv_.commit();
  flush_steps();
  steps_file_.commit();
  events_.commit();
  Manifest m;
  m.scenario_file = scenario_file_;
  if (!scenario_file_.empty()) m.scenario_fnv1a = fnv1a_file(scenario_file_);
  m.diagram_file = diagram().file();
  m.diagram_name = diagram().name();
  m.run_name = name_;
  const auto& ps = diagram().params().all();
  for (std::uint32_t i = 0; i < ps.size(); ++i)
    m.params.push_back({ps[i].name, sim_.param(i), ps[i].unit, ps[i].meaning, sim_.param(i) != ps[i].default_value});
  const RunOptions& o = sim_.options();
  m.options = {{"steps_per_second", json::number(o.steps_per_second)},
               {"scheme", json::quote(scheme_name(o.scheme))},
               {"predictor_only", o.predictor_only ? "true" : "false"},
               {"t0_s", json::number(o.t0_s)},
               {"t_max_s", json::number(t_max_s_)},
               {"record_cngrate_s", json::number(schedule_.cngrate_s)},
               {"record_often_s", json::number(schedule_.often_s)},
               {"realtime", hooks_ && hooks_->realtime ? "true" : "false"},
               {"single_step", hooks_ && hooks_->single_step ? "true" : "false"},
               {"check_finite", o.check_finite ? "true" : "false"}};
  // The plan at the end of the run, and whether its tapes ran the program's compiled code: a
  // dispersed or overridden plan may interpret some (docs/architecture.md, "Compiled pass plans").
  const Simulation::PlanStats plan = sim_.plan_stats();
  auto count = [](std::size_t n) { return std::to_string(n); };
  m.plan = {{"fixed", count(plan.fixed)},          {"copies", count(plan.copies)},
            {"major", count(plan.major)},          {"minor", count(plan.minor)},
            {"tapes", count(plan.tapes)},          {"tape_ops", count(plan.tape_ops)},
            {"compiled_tapes", count(plan.compiled_tapes)}};
  m.recorded_signals = recorded_names_;
  m.recorded_columns = record_columns_;
  m.recorded_time_column = record_time_column_;
  if (!step_ids_.empty()) {
    std::string sr = "{\"file\": \"steps.f64\", \"format\": \"little-endian IEEE 754 doubles, rows of t [s] then one per signal\", \"rows\": " +
                     std::to_string(step_rows_) + ", \"signals\": [";
    for (std::size_t i = 0; i < step_names_.size(); ++i) sr += std::string(i ? ", " : "") + json::quote(step_names_[i]);
    sr += "], \"units\": [";
    for (std::size_t i = 0; i < step_ids_.size(); ++i)
      sr += std::string(i ? ", " : "") + json::quote(diagram().signals()[step_ids_[i]].unit);
    m.extra.emplace_back("step_record", sr + "]}");
  }
  if (!report_json_.empty()) m.extra.emplace_back("report", report_json_);
  if (!set_json_.empty()) m.extra.emplace_back("command_line_set", set_json_);
  m.result_json = r.to_json();
  m.fault = fault;
  if (!r.table_clamps.empty()) m.table_clamps_json = findings_json(r.table_clamps);
  write_manifest(out_dir_ / "manifest.json", m);
  out_claim_.release();
}

void ScenarioRun::write_row(double t, const double* values) {
  if (gated(t)) return;
  if (csv_.is_open()) csv_.row(t, values);
  if (hooks_ && hooks_->row && !recorded_.empty()) hooks_->row(*this, t, values);
  ++rows_;
  last_row_t_ = t;
}

void ScenarioRun::abandon_files() {
  csv_.abandon();
  steps_file_.abandon();
  events_.abandon();
  out_claim_.release();
}

}  // namespace arfds

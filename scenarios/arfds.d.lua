---@meta arfds
-- LuaLS / EmmyLua annotations of the scenario API (docs/scenarios.md) for editors: completion,
-- hover documentation and type checks of scenario scripts. Not run: the API is registered in
-- C++ (engine/host/lua_scenario.cpp, open_arfds_api); tests/editing/test_lua_annotations.cpp fails
-- when a function registered there has no annotation here, or this file annotates one that
-- does not exist. Editor set-up: docs/scenarios.md, "Editor support".

---A run parameter as `arfds.params` lists it.
---@class arfds.ParamEntry
---@field name string
---@field value number a model's default, or a run's current value
---@field unit string
---@field meaning string

---A signal as `arfds.signals` lists it.
---@class arfds.SignalEntry
---@field name string
---@field unit string
---@field type "real"|"integer"|"boolean"
---@field free_input boolean an input of the top-level diagram that a run sets

---Options of `model:run{...}`; any other key is an error.
---@class arfds.RunOptions
---@field name? string run name, also its output folder (default run1, run2, ...)
---@field params? table<string, number|boolean> run parameters (booleans are 1/0), or free inputs
---@field steps_per_second? number integration steps per second (listing IDELT)
---@field scheme? "RK2"|"RK4"|"AM2"|"AM4" integration scheme (listing ISKEM 1-4)
---@field predictor_only? boolean Adams-Moulton predictor only (function switch 2)
---@field t0? number start time, s (listing TIC)

---A threshold on a signal, checked in C++ with no script call per step.
---@class arfds.Threshold
---@field signal? string
---@field below? number true at or below this value
---@field above? number true at or above this value
---@field scale? number weight of the term in the crossing interpolation (stop_when; default 1, > 0)
---@field all? arfds.Threshold[] true when every one is

---Options of `run:record{...}`.
---@class arfds.RecordOptions
---@field signals string[] the signals written to record.csv
---@field every? number s between rows (default: every step)
---@field columns? string[] each signal's CSV header, in place of `name [unit]`
---@field time_column? string header of the time column (default `t [s]`)

---What `run:go` returns; the values are also at the top level (`result.h_ft`).
---@class arfds.Result
---@field name string
---@field stop_reason string "interface" (a stop_when name), "t_max", "user" or a run:stop reason
---@field t number s, the stop time (interpolated to the crossing)
---@field interpolated boolean
---@field steps integer
---@field overruns integer
---@field values table<string, number>
---@field [string] number

---A loaded diagram (`arfds.load`).
---@class arfds.Model
local Model = {}

---Make a run of this model.
---@param options? arfds.RunOptions
---@return arfds.Run
function Model:run(options) end

---Every named parameter with its default.
---@return arfds.ParamEntry[]
function Model:params() end

---Every signal.
---@return arfds.SignalEntry[]
function Model:signals() end

---The diagram's name.
---@return string
function Model:name() end

---Options of `model:trim{...}` and `model:linearize{...}`: the operating point (docs/linear.md).
---@class arfds.OperatingPointOptions
---@field at? number time on the trajectory, s (default t0)
---@field params? table<string, number|boolean> run parameters
---@field stop? string[] "SIG<V" / "SIG>V": the trajectory ends when all hold
---@field hold? string[] signals forced to their value at the operating point

---Options of `model:trim{...}`; any other key is an error.
---@class arfds.TrimOptions: arfds.OperatingPointOptions
---@field free {[1]: string, [2]: number, [3]: number, [4]: number?}[] {signal or state BLOCK.x[I], lower, upper, initial (default the middle)}
---@field equations (string|{[1]: string, [2]: number?, [3]: number?})[] a signal or "d/dt:BLOCK.x[I]", or {name, target (0), tolerance (1e-9)}
---@field force? table<string, number> signals or states held at values: the condition
---@field max_iterations? integer default 50

---What `model:trim` returns.
---@class arfds.TrimResult
---@field converged boolean
---@field iterations integer
---@field condition number the Jacobian's condition number at the result
---@field t number s, the operating point
---@field message string when not converged: the equation that missed and by how much
---@field values table<string, number> per free signal
---@field at_bound table<string, boolean> per free signal
---@field residuals table<string, number> per equation: value - target

---Trim: the free signals and states (within bounds) that bring the equations to their
---targets, by Levenberg-Marquardt on the diagram's own evaluation. Flies its own run.
---@param options arfds.TrimOptions
---@return arfds.TrimResult
function Model:trim(options) end

---Options of `model:linearize{...}`; any other key is an error.
---@class arfds.LinearizeOptions: arfds.OperatingPointOptions
---@field inputs? string[] signals forced as inputs
---@field outputs? string[] signals read as outputs
---@field discrete? boolean the sampled system (default: continuous)
---@field sample_steps? integer integration steps per sample (discrete)

---A mode of a linear model.
---@class arfds.Mode
---@field re number eigenvalue (s, or z for a sampled model)
---@field im number
---@field s_re number the equivalent continuous root
---@field s_im number
---@field wn number natural frequency, rad/s
---@field zeta number damping ratio
---@field deadbeat boolean z = 0

---What `model:linearize` returns: x' (or z(k+1)) = A x + B u, y = C x + D u.
---@class arfds.LinearModel
---@field A number[][]
---@field B number[][]
---@field C number[][]
---@field D number[][]
---@field states string[]
---@field inputs string[]
---@field outputs string[]
---@field x0 number[]
---@field u0 number[]
---@field y0 number[]
---@field h number s, the sample interval (0: continuous)
---@field t number s, the operating point
---@field warnings string[] entries not in the linear range
---@field held string[] blocks whose memory is held, with why
---@field modes arfds.Mode[]

---Linearise about a point of the model's run (central differences). Flies its own run.
---@param options arfds.LinearizeOptions
---@return arfds.LinearModel
function Model:linearize(options) end

---One run of a model.
---@class arfds.Run
local Run = {}

---Set a parameter (before the run starts) or a free input signal (any time).
---@param name string
---@param value number|boolean
function Run:set(name, value) end

---A signal's current value (else a parameter's).
---@param name string
---@return number
function Run:get(name) end

---Call `fn(run)` once at the first step check with time >= t.
---@param t number s
---@param fn fun(run: arfds.Run)
function Run:at(t, fn) end

---Call `fn(run)` at t_start, t_start + dt, ... (t_start: the run start, or now).
---@param dt number s
---@param fn fun(run: arfds.Run)
function Run:every(dt, fn) end

---Edge-triggered: call `fn(run)` each time the condition goes from false to true.
---@param cond arfds.Threshold|fun(run: arfds.Run): boolean
---@param fn fun(run: arfds.Run)
function Run:when(cond, fn) end

---Call `fn(run, new, old)` at each check where the signal's value changed (old = nil at the first).
---@param signal string
---@param fn fun(run: arfds.Run, new: number, old: number|nil)
function Run:on_change(signal, fn) end

---Force a computed signal to `value` from now on.
---@param signal string
---@param value number|boolean
function Run:override(signal, value) end

---Stop forcing a signal.
---@param signal string
function Run:release(signal) end

---A stop condition: a threshold, or a function returning a distance (stop at <= 0) or a boolean.
---@param name string the result's stop_reason when it fires
---@param cond arfds.Threshold|fun(run: arfds.Run): number|boolean
function Run:stop_when(name, cond) end

---From a command: end the run at this check.
---@param reason? string
function Run:stop(reason) end

---Write these signals to record.csv.
---@param options arfds.RecordOptions
function Run:record(options) end

---Write record.csv rows, steps.f64 rows and events only at times after t (s): a recording
---begun during the run (the console's replay of a take recorded from HOLD or OPERATE).
---@param t number
function Run:record_after(t) end

---Options of `run:report{margins = {...}}` (docs/linear.md): loop margins along this run's
---trajectory, written to its folder and shown in its report.html. Call after `run:go`.
---@class arfds.MarginsOptions
---@field breaks string[] break signals, one loop each
---@field from number s
---@field to number s
---@field every number s between points
---@field min_qbar? number psf: skip points below
---@field hold? string[] signals held at each point (the guidance commands)
---@field stop? string[] "SIG<V" / "SIG>V": where the trajectory ends
---@field sample_steps? integer integration steps per control sample
---@field qbar_signal? string default qbar_psf
---@field mach_signal? string default mach
---@field bode_at? number[] s: Bode and Nichols charts at the sweep points nearest these times

---Add signals to the result besides the recorded ones: `report{"a", "b"}` or `report{signals = {...}}`;
---or `report{margins = {...}}`: loop margins in the run report.
---@param signals string[]|{signals: string[]}|{margins: arfds.MarginsOptions}
function Run:report(signals) end

---Add a `script` event to the event log.
---@param text string
---@param values? table<string, number>
function Run:log(text, values) end

---Reset mode: parameters final, initial conditions computed; nothing evaluated or integrated.
function Run:reset() end

---Hold mode: evaluate the outputs at the current state; time does not advance.
function Run:hold() end

---Operate until a stop condition, `run:stop`, or the last step not after t_max. A run goes once.
---@param t_max number s
---@return arfds.Result
function Run:go(t_max) end

---The run's current time, s.
---@return number
function Run:time() end

---The run's name.
---@return string
function Run:name() end

---Every named parameter with the run's current value.
---@return arfds.ParamEntry[]
function Run:params() end

---The scenario API (a global in every scenario script).
---@class arfds
---@field version string engine version
arfds = {}

---Load a diagram, relative to the script's folder; the same file is loaded once per script.
---@param path string
---@return arfds.Model
function arfds.load(path) end

---Every named parameter of a model (its defaults) or a run (its current values).
---@param model_or_run arfds.Model|arfds.Run
---@return arfds.ParamEntry[]
function arfds.params(model_or_run) end

---Every signal of a model.
---@param model arfds.Model
---@return arfds.SignalEntry[]
function arfds.signals(model) end

-- Compare a case's metrics with its checked-in expected values (expected/<case>.lua).
--
--   local check = require "lib.check"
--   return check.run("nominal", metrics, tolerances)
--
-- Returns the table the scenario returns (results.json): {case, status, metrics, checks,
-- failures}. status is "PASS", "FAIL" or "NO_BASELINE"; every failure is also printed as
--   REGRESSION FAIL <case>: <metric> expected <e> actual <a> tolerance <tol>
-- The CTest driver (cmake/regression_case.cmake) fails the test unless status is PASS; the
-- run still writes results.json so that tools/rebaseline can rewrite the expected file.
local M = {}

-- Expected values: a Lua file returning {metric = value}; loaded as data (empty environment).
function M.load_expected(case)
  local path = "expected/" .. case .. ".lua"
  local f = io.open(path, "r")
  if not f then return nil, path end
  local text = f:read("a")
  f:close()
  local chunk, err = load(text, "=" .. path, "t", {})
  if not chunk then error(path .. ": " .. err, 0) end
  local ok, v = pcall(chunk)
  if not ok or type(v) ~= "table" then error(path .. ": must return a table of metric = value", 0) end
  return v, path
end

-- Tolerance for metric `key` ("run/metric" or "metric"): tolerances[metric], else the longest
-- "prefix.*" entry that matches, else tolerances["*"]. A tolerance is {abs = a, rel = r}:
-- |actual - expected| <= a + r*|expected|. Strings and booleans compare exactly.
local function tolerance_for(tols, key)
  local metric = key:match("[^/]+$")
  if tols[metric] then return tols[metric] end
  local best, best_len = nil, -1
  for pat, tol in pairs(tols) do
    local prefix = pat:match("^(.*)%*$")
    if prefix and #prefix > best_len and metric:sub(1, #prefix) == prefix then
      best, best_len = tol, #prefix
    end
  end
  return best
end
M.tolerance_for = tolerance_for

local function fmt(v)
  if type(v) == "number" then return string.format("%.10g", v) end
  return tostring(v)
end

local function describe(tol)
  if not tol then return "exact" end
  local a, r = tol.abs or 0, tol.rel or 0
  if r == 0 then return string.format("+-%.4g", a) end
  if a == 0 then return string.format("+-%.4g%%", 100 * r) end
  return string.format("+-(%.4g + %.4g%%)", a, 100 * r)
end

-- One comparison; returns ok, allowed (the numeric half-width, or nil).
local function compare(expected, actual, tol)
  if type(expected) ~= "number" or type(actual) ~= "number" then
    return expected == actual, nil
  end
  if actual ~= actual then return false, nil end   -- NaN
  local allowed = (tol and (tol.abs or 0) or 0) + (tol and (tol.rel or 0) or 0) * math.abs(expected)
  return math.abs(actual - expected) <= allowed, allowed
end

-- Check `metrics` against `expected` (a table) under `tols`; append to checks/failures.
function M.compare_all(case, label, metrics, expected, tols, checks, failures)
  local keys = {}
  for k in pairs(expected) do keys[#keys + 1] = k end
  for k in pairs(metrics) do if expected[k] == nil then keys[#keys + 1] = k end end
  table.sort(keys)
  for _, k in ipairs(keys) do
    local e, a = expected[k], metrics[k]
    local tol = tolerance_for(tols, k)
    local ok, allowed
    if e == nil then ok = false
    elseif a == nil then ok = false
    else ok, allowed = compare(e, a, (type(e) == "number") and tol or nil) end
    local entry = {metric = k, against = label, expected = e, actual = a,
                   tolerance = (type(e) == "number") and describe(tol) or "exact", ok = ok}
    checks[#checks + 1] = entry
    if not ok then
      local why = (e == nil) and " (not in the expected file: re-baseline)" or
                  (a == nil) and " (not produced by this run)" or ""
      local msg = string.format("REGRESSION FAIL %s: %s expected %s actual %s tolerance %s%s%s",
                                case, k, fmt(e), fmt(a), entry.tolerance,
                                label ~= case and (" [against " .. label .. "]") or "", why)
      failures[#failures + 1] = msg
      print(msg)
    end
  end
end

-- Check a case against its own expected file, and optionally against other cases' expected
-- values (`against = {{case = "nominal", tolerances = {...}, metrics = {...}}}`: the listed
-- metrics of this run compared with that case's baseline, e.g. the step-size study).
-- `asserts`: physical checks independent of any baseline, {{metric, ok, detail}}.
function M.run(case, metrics, tols, against, asserts)
  local checks, failures = {}, {}
  for _, a in ipairs(asserts or {}) do
    checks[#checks + 1] = {metric = a[1], against = "physics", ok = a[2], detail = a[3]}
    if not a[2] then
      local msg = string.format("REGRESSION FAIL %s: %s: %s", case, a[1], a[3])
      failures[#failures + 1] = msg
      print(msg)
    end
  end
  local expected, path = M.load_expected(case)
  local status
  if not expected then
    local msg = string.format("REGRESSION FAIL %s: no expected file %s (run tools/rebaseline %s)",
                              case, path, case)
    print(msg)
    failures[1] = msg
    status = "NO_BASELINE"
  else
    M.compare_all(case, case, metrics, expected, tols, checks, failures)
  end
  for _, ref in ipairs(against or {}) do
    local ref_expected, ref_path = M.load_expected(ref.case)
    if not ref_expected then error("no expected file " .. ref_path .. " for the comparison", 0) end
    local sub_e, sub_m = {}, {}
    for _, k in ipairs(ref.metrics) do
      sub_e[k] = ref_expected[ref.key_in_reference and ref.key_in_reference(k) or k]
      sub_m[k] = metrics[(ref.prefix or "") .. k]
    end
    M.compare_all(case, ref.case, sub_m, sub_e, ref.tolerances, checks, failures)
  end
  status = status or ((#failures == 0) and "PASS" or "FAIL")
  print(string.format("REGRESSION %s %s: %d checks, %d failed", status, case, #checks, #failures))
  return {case = case, status = status, metrics = metrics, checks = checks, failures = failures}
end

return M

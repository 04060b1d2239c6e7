--[[
railvib.design -- the Lua face of the design studies (the searches are the
C side's: src/lua/rvl_optimize.c, rvl_sensitivity.c, rvl_montecarlo.c):
how their results print, the Monte Carlo samples as CSV, and the help
topics optimize, sensitivity, montecarlo and vehiclefile.

  M.install(rv)   the result types (rv.types.optimum, .sensitivity,
                  .montecarlo), vehicle files (railvib.vehfile) and the
                  help topics
  M.bars(rows, key, width) -> text: signed bars of rows[i][key] about an axis
]]

local core = require "railvib.core"
local pretty = require "railvib.pretty"
local errors = require "railvib.errors"
local vehfile = require "railvib.vehfile"

local fmt, concat, rep = string.format, table.concat, string.rep
local raise = errors.raise

local M = {}

local function checkself(fn, self, kind)
  local mt = getmetatable(self)
  if type(self) ~= "table" or type(mt) ~= "table" or rawget(mt, "__name") ~= "railvib." .. kind then
    raise(fmt("%s: expected a %s result as self (call it as t:%s(...), with a colon), got %s",
              fn, kind, fn, core._describe(self)))
  end
end

local function safe(kind, f)
  return function(t)
    local ok, s = pcall(f, t)
    return ok and s or ("<" .. kind .. ": " .. tostring(s) .. ">")
  end
end

---------------------------------------------------------------- optimum

local function atbound(t, name)
  local x, lo, hi = t.x[name], t.lower[name], t.upper[name]
  local tol = 1e-6 * (hi - lo)
  return x - lo <= tol and "lower" or hi - x <= tol and "upper" or nil
end

local optimum = {__name = "railvib.optimum"}
optimum.__tostring = safe("optimum", function(t)
  local rows = {}
  for i, name in ipairs(t.vary) do
    local b = atbound(t, name)
    rows[i] = {name = name, value = t.x[name], lower = t.lower[name], upper = t.upper[name],
               note = b and ("at the " .. b .. " bound") or ""}
  end
  local text = pretty.columns(rows, {
    {key = "name", title = "name"}, {key = "value", title = "value", fmt = "%.6g"},
    {key = "lower", title = "lower", fmt = "%g"}, {key = "upper", title = "upper", fmt = "%g"},
    {key = "note", title = ""},
  }, {head = "optimize: minimize " .. t.objective_text})
  local state = t.interrupted and "interrupted: the best point so far" or
                (t.converged and "converged" or "not converged (more maxevals, or another start)")
  return text .. fmt("\nobjective %.6g, %d evaluations, %s", t.objective, t.evals, state)
end)
optimum.__index = {}

---------------------------------------------------------------- sensitivity

-- Bars of rows[i][key] about a centre axis: negative to the left.
function M.bars(rows, key, width)
  width = width or 24
  local big = 0
  for _, r in ipairs(rows) do big = math.max(big, math.abs(r[key])) end
  local out = {}
  for i, r in ipairs(rows) do
    local n = big > 0 and math.floor(width * math.abs(r[key]) / big + 0.5) or 0
    if r[key] < 0 then out[i] = rep(" ", width - n) .. rep("#", n) .. "|" .. rep(" ", width)
    else out[i] = rep(" ", width) .. "|" .. rep("#", n) .. rep(" ", width - n) end
    out[i] = out[i]:gsub("%s+$", "")
  end
  return out
end

local sensitivity = {__name = "railvib.sensitivity"}
sensitivity.__tostring = safe("sensitivity", function(t)
  local bars = M.bars(t, "elasticity")
  local rows = {}
  for i, r in ipairs(t) do
    rows[i] = {param = r.param, e = r.elasticity, bar = bars[i],
               note = r.stable and "" or fmt("steps disagree: %.4g at twice the step", r.elasticity_h)}
  end
  return pretty.columns(rows, {
    {key = "param", title = "param"}, {key = "e", title = "d ln y/d ln p", fmt = "%.4f"},
    {key = "bar", title = "", align = "l"}, {key = "note", title = ""},
  }, {head = fmt("sensitivity of %s = %.6g\n(step %g, %d evaluations)%s", t.objective_text, t.y,
                 t.step, t.evals, rawget(t, "partial")
                   and "\npartial: the parameters done before Ctrl-C (interrupted)" or "")})
end)
sensitivity.__index = {}

---------------------------------------------------------------- montecarlo

local montecarlo = {__name = "railvib.montecarlo"}
local mcmethods = {}
montecarlo.__index = mcmethods

local function distext(d)
  return fmt("%s(%g, %g)", d[1], d[2], d[3])
end

montecarlo.__tostring = safe("montecarlo", function(t)
  local out = {fmt("montecarlo: %s, %d samples (seed %d) of", t.objective_text, t.n, t.seed)}
  for _, name in ipairs(t.params) do out[#out + 1] = "  " .. name .. " " .. distext(t.dists[name]) end
  local sh = rawget(t, "shard")
  if sh then     -- a shard's statistics are of its share only
    out[#out + 1] = fmt("shard %d/%d (job %s): statistics of its share, samples %d-%d of %d",
                        sh.index, sh.count, sh.job, sh.first, sh.last, sh.total)
  end
  local rr = rawget(t, "partial") and rawget(t, "rows")
  if rr then
    out[#out + 1] = fmt("partial: samples %d-%d of %d (interrupted): statistics of those",
                        rr.first, rr.last, rr.total)
  end
  out[#out + 1] = fmt("mean %.6g  sd %.4g  min %.6g  max %.6g", t.mean, t.sd, t.min, t.max)
  local qs = {}
  for i, q in ipairs(t.quantiles) do qs[i] = fmt("%g%% %.6g", 100 * q.p, q.value) end
  out[#out + 1] = "quantiles: " .. concat(qs, "  ")
  local big = 0
  for _, c in ipairs(t.hist.counts) do big = math.max(big, c) end
  for i, c in ipairs(t.hist.counts) do
    out[#out + 1] = fmt("  %-10.6g %-10.6g %6d %s", t.hist.edges[i], t.hist.edges[i + 1], c,
                        rep("#", big > 0 and math.floor(30 * c / big + 0.5) or 0))
  end
  return concat(out, "\n")
end)

-- t:csv(path): one row a sample: its number, its parameters, the value; a
-- shard's rows are its share's, its header has the shard's lines.
function mcmethods.csv(self, path)
  checkself("csv", self, "montecarlo")
  if type(path) ~= "string" then
    raise(fmt("csv: expected a file name, e.g. t:csv(\"mc.csv\"), got %s", core._describe(path)))
  end
  local header, rows = {"sample"}, {}
  for _, name in ipairs(self.params) do header[#header + 1] = name end
  header[#header + 1] = self.of
  local rr = rawget(self, "rows")
  for i = rr and rr.first or 1, rr and rr.last or self.n do
    local row = {i}
    for _, name in ipairs(self.params) do row[#row + 1] = self.samples[name][i] end
    row[#row + 1] = self.values[i]
    rows[#rows + 1] = row
  end
  local ds = {}
  for i, name in ipairs(self.params) do ds[i] = name .. " " .. distext(self.dists[name]) end
  local meta = {{"result", "Monte Carlo samples (v:montecarlo)"}, {"vehicle", self.vehicle},
                {"of", self.objective_text}, {"seed", self.seed}, {"distributions", concat(ds, ", ")}}
  -- a shard's lines (lua/railvib/parallel.lua)
  for _, m in ipairs(require("railvib.parallel").csvmeta(self)) do meta[#meta + 1] = m end
  local ok, msg = pcall(core._csvfile, "csv", path, header, rows, meta)
  if not ok then raise((tostring(msg):gsub("^[^\n]-railvib/[%w_]+%.lua:%d+: ", ""))) end
  return self
end

---------------------------------------------------------------- help

M.topics = {
  {"optimize", [[the parameters, within bounds, that minimise a measure
v:optimize{vary = {name = {lower, upper}, ...}, minimize = measure, at = point,
           speed = axis, reduce = "mean" | "max", starts = n, xtol =, maxevals =,
           track =, band =, threads =}  ->  a result table
minimize: "nmv" (default: the session's NMV, nmv_paper unless railvib.defaults
says otherwise), "nmv_paper", "nmv_en12299", "rms", "aw", "wz" (as v:sweep's
what, at one point, over the speed axis: a number, {from, to, step} or {values = {...}},
reduced by its mean or maximum), or a function(v) returning a number (then
at, speed, reduce, track and band are the function's own business).
One parameter: GSL's Brent method from the lowest minima of a scan of
2 starts + 1 points (starts default 2); a minimum at a bound is narrowed
towards it.  Several: the Nelder-Mead simplex on x = lower + (upper - lower)
(1 + sin u) / 2 (every point within the bounds), from the centre and from
Sobol points (starts default 3).  xtol (default 1e-4) is relative to each
range; maxevals (default 100 (n + 1)) bounds each start.  The starts are the
same on every run.  Ctrl-C returns the best point so far, marked.
A long search, a sensitivity or a Monte Carlo run shows the progress bar
and time left of v:sweep on a terminal (the optimiser's is against its
budget of starts x maxevals: it may end early).
threads (default RAILVIB_THREADS, else every core): the scan's, sensitivity's and montecarlo's
evaluations of a named measure run on that many threads, each value the same
as on one (a function or a track function runs in this thread).
Result: t.x[name], t.objective, t.evals, t.converged, t.interrupted,
t.vehicle (a vehicle with t.x), t.starts[k] = {x =, objective =, evals =,
converged =}, t.lower, t.upper, t.vary (the names), t.minimize, t.at, t.speed,
t.reduce.

Example:
  v = vehicle{ktr = 20e6}
  r = v:optimize{vary = {ctr = {0, 2e6}}, speed = {120, 200, 20}}
  print(r)
  print(r.x.ctr, r.objective, r.converged)
  w = r.vehicle]]},
  {"sensitivity", [[elasticities d ln y / d ln p of a measure, sorted, with bars
v:sensitivity{of = measure, params = {"kss", ...}, step = 0.01, hold = "cmc",
              at =, speed =, reduce =, track =, band =, threads =}  ->  a sorted list
of as minimize of help "optimize"; params: settable parameters (default every
stored parameter that is not 0).  Each elasticity holds every other stored
parameter fixed: that of fc holds cmc, not the damping ratio zeta_c (which
moves with fc, as with mc, lc, EI); hold = "zeta_c" (railvib.enums.hold) sets
zeta_c back after each step instead (cmc then follows, and is not stepped
itself).  t.hold says which.  Each is a central difference of ln y in
ln p at steps h = step and h/2 (p (1 -+ h)); when they agree (within 2 %) the
h/2 one is given and stable is true, else both are, and stable is false.
Rows, largest |elasticity| first: {param =, meaning =, value =, elasticity =,
elasticity_h =, stable =}; t.y (the measure), t.evals (1 + 4 per parameter).
Ctrl-C at the prompt keeps the parameters done (t.partial = true, and a
line at the prompt says how many); in a script it raises "interrupted!".
Printing draws a bar per parameter about a centre line (negative left).

Example:
  v = vehicle()
  s = v:sensitivity{of = "nmv", speed = 200, params = {"kss", "css", "ctr", "fc"}}
  print(s)
  print(s[1].param, s[1].elasticity)
  z = v:sensitivity{speed = 200, params = {"fc"}, hold = "zeta_c"}]]},
  {"montecarlo", [[a measure under random parameters: mean, sd, quantiles, histogram
v:montecarlo{n = 1000, seed = 1, params = {name = distribution, ...}, of =,
             at =, speed =, reduce =, track =, band =, bins = 20, threads =, job =}
distribution: {"normal", mean, sd}, {"uniform", a, b} or {"lognormal", zeta,
sigma} (ln of the value normal with mean zeta, sd sigma).  Every sample's
parameters are drawn in order (sample by sample, the parameters in the
table's order), by GSL's mt19937 seeded with seed: the same seed, the same
samples and values.  A sample outside a parameter's range is an error that
names it.  of as minimize of help "optimize".
Result: t.values[i], t.samples[name][i], t.mean, t.sd, t.min, t.max,
t.quantiles[k] = {p =, value =} (p 0.05, 0.25, 0.5, 0.75, 0.95, from the
sorted values), t.hist = {edges =, counts =}, t.n, t.seed, t.params, t.dists;
t:csv(path) writes the samples (sample, the parameters, the value).
The samples are drawn and evaluated in blocks; the result holds n x
(parameters + 1) numbers, 16 bytes each: 1e6 samples of 4 parameters take
about 80 MB (a shard, its share only).  Ctrl-C at the prompt keeps the
samples done, in order (t.partial = true, t.rows = {first =, last =,
total =}, statistics of those; "interrupted: 4123 of 100000 samples kept
(partial)" at the prompt, also after m = v:montecarlo{...}); in a script it
raises "interrupted!".
In shards (help "shards": RAILVIB_SHARD=k/n, Slurm) every sample is drawn
and only the share's evaluated: t.values[i], t.samples[name][i] for i in
t.rows.first..t.rows.last (as in the whole), statistics of the share; with
of or track a Lua function, a shard needs job = "label" (help "shards").

Example:
  v = vehicle()
  m = v:montecarlo{n = 50, seed = 1, speed = 200,
                   params = {kss = {"normal", 1.0e6, 0.1e6}, mc = {"uniform", 32000, 36000}}}
  print(m)
  print(m.mean, m.sd, m.quantiles[5].value)]]},
  {"vehiclefile", ([[vehicles as files: v:save(path), vehicle.load(path)
v:save(path)          writes the case and every stored parameter as Lua text,
                      one `name = value` a line with its meaning, symbol and
                      unit, and a finite-element carbody's modes as carbody =
                      {modes = {...}}; values read back exactly.  Written
                      whole or not at all (help "files").
vehicle.load(path)    the vehicle of such a file (or one written by hand: any
                      of the settable parameters and case, in any order;
                      absent ones are the paper's; numbers, but case, and
                      carbody: its modes, or a carbody file's name, found
                      beside this file or below it, no / first, no ..:
                      help "carbody").  The file is data: it
                      runs with only math to read (its own), no string
                      methods, and within limits (refused past one):
                      %s.
                      An unknown name, a bad value or an error names the
                      file, the line and the parameter.
vehicle.reference     the file of the paper's vehicle (lua/railvib/vehicles/).
vehicle.beam_bending  its beam's first bending mode as a carbody file.

Example:
  v = vehicle{ktr = 20e6, case = "undamped"}
  path = os.tmpname()
  v:save(path)
  w = vehicle.load(path)
  print(w.ktr == v.ktr, w.case)
  print(vehicle.load(vehicle.reference))
  os.remove(path)]]):format(vehfile.limits_text())},
}

function M.install(rv)
  local types = rv.types
  types.optimum, types.sensitivity, types.montecarlo = optimum, sensitivity, montecarlo
  core._settypes(types)
  vehfile.install(rv)
  local help = require "railvib.help"
  local vm = core.vehicle_methods
  local values = {optimize = vm.optimize, sensitivity = vm.sensitivity, montecarlo = vm.montecarlo,
                  vehiclefile = vm.save}
  for _, t in ipairs(M.topics) do help.add(t[1], t[2], values[t[1]]) end
  help.add("vehiclefile", M.topics[4][2], rv.vehicle.load)    -- a second value, one topic
end

return M

--[[
railvib.timedomain -- the Lua face of the time domain: profiles, signals,
and their spectra (the objects, the simulation and Welch's method are the
C side's: src/lua/rvl_profile.c, rvl_signal.c, rvl_sim.c).

  M.call(f, ...)       f(...), its error raised at the user's line
  M.defaultsegment(n)  p:psd's default segment for n samples
  M.install(railvib)   sets railvib.profile (callable: {x =, z =}; .load,
                       .event), railvib.signal (callable: {fs =, values =};
                       .load), t:realise{} on track objects, p:psd{} on
                       profiles and sig:psd{} on signals (a spectrum
                       object, railvib.spectrum, as v:psd's)
]]

local core = require "railvib.core"
local errors = require "railvib.errors"
local records = require "railvib.records"

local fmt, raise = string.format, errors.raise
local describe = core._describe

local M = {}

-- f(...), its error raised at the user's line: a C function called from
-- here names this file's line, which says nothing to the user.
function M.call(f, ...)
  local res = table.pack(pcall(f, ...))
  if res[1] then return table.unpack(res, 2, res.n) end
  local msg = res[2]
  if type(msg) == "string" then msg = msg:gsub("^[^\n]-railvib/[%w_]+%.lua:%d+: ", "") end
  if errors.interrupt(msg) then msg = "interrupted!" end
  raise(msg)
end
local call = M.call

-- The binding's option checker (rvl_checkopts): opts, or {} when absent.
local function checkopts(fn, opts, allowed, example)
  return call(core._checkopts, fn, opts, allowed, example) and opts or {}
end

-- A power of two >= x, at least 8.
local function pow2(x)
  local n = 8
  while n < x and n < 1 << 52 do n = n * 2 end      -- bounded: x may be huge
  return n
end

---------------------------------------------------------------- sig:psd{}

-- Degrees of freedom of a Welch estimate of k Hann segments of nseg samples
-- overlapping by half (Welch 1967; the window's overlap correlation from
-- the core, as p:psd's: core._welchdof).
local function welchdof(nseg, k)
  return core._welchdof(require("railvib.recording").WINDOWS.hann, nseg, k)
end

-- The self of a method written here, or a refusal worded as the binding's
-- (rvl_selferror), with the call to write.
local function checkself(fn, x, mt, what, example)
  if getmetatable(x) ~= mt then
    raise(fmt("%s: expected %s as self (call it as %s, with a colon), got %s", fn, what,
              example, describe(x)))
  end
end

local function sigpsd(sig, opts)
  checkself("psd", sig, "railvib.signal", "a signal", "sig:psd{...}")
  opts = checkopts("psd", opts, {"df", "band"}, "sig:psd{df = 0.1}")
  local fs, df = sig.fs, opts.df or 0.1
  if type(df) ~= "number" or not (df > 0 and df <= fs / 8) then
    raise(fmt("psd: option 'df': expected a resolution in (0, %g] Hz (fs/8), got %s", fs / 8,
              describe(df)))
  end
  local nseg = pow2(fs / df)
  if fs / df > #sig or nseg > #sig then
    raise(fmt("psd: the signal has %d samples (%g s), too few for df = %g Hz (a segment of "
              .. "%d); give a coarser df", #sig, #sig / fs, df, nseg))
  end
  local f, p, k = call(sig._welch, sig, nseg)
  local band = opts.band
  if band ~= nil then
    if type(band) ~= "table" or type(band[1]) ~= "number" or type(band[2]) ~= "number"
       or not (band[1] >= 0 and band[2] > band[1]) then
      raise(fmt("psd: option 'band': expected {fmin, fmax} in Hz with 0 <= fmin < fmax, got %s",
                describe(band)))
    end
    local ff, pp = {}, {}
    for i = 1, #f do
      if f[i] >= band[1] and f[i] <= band[2] then ff[#ff + 1], pp[#pp + 1] = f[i], p[i] end
    end
    f, p = ff, pp
    if #f < 3 then
      raise(fmt("psd: option 'band': {%g, %g} Hz holds %d of the estimate's bins (df %g Hz); "
                .. "give a wider band (3 bins at least)", band[1], band[2], #f, fs / nseg))
    end
  end
  -- a spectrum object as v:psd's (src/lua/rvl_spectrum.c), of the samples alone
  -- (the signal too: one of v:simulate's names its peaks' modes as v:psd's do)
  return call(core._spectrum, f, p, {df = fs / nseg, fs = fs, segments = k, dof = welchdof(nseg, k),
                                     what = sig.what, unit = sig.unit,
                                     label = "Welch, " .. sig.what, signal = sig})
end

---------------------------------------------------------------- profiles

local MAXSEG = 131072   -- default segment cap: 65536 wavenumbers, within a track's samples

local units = {m = 1, mm = 1e-3, um = 1e-6, km = 1e3}

local function unitopt(fn, opts, key, deflt, allowed)
  local u = opts[key] or deflt
  for _, a in ipairs(allowed) do
    if u == a then return units[u] end
  end
  raise(fmt("%s: option '%s': expected %s, got %s", fn, key,
            "\"" .. table.concat(allowed, "\", \"") .. "\"", describe(opts[key])))
end

-- the options of a loader: its own and the reader's
local function loadopts(own)
  local all = {table.unpack(own)}
  for _, k in ipairs(records.OPTIONS) do all[#all + 1] = k end
  return all
end

local function profile_load(path, opts)
  local fn = "profile.load"
  opts = checkopts(fn, opts, loadopts{"units", "xunits", "x", "z", "step", "gap"},
                   "railvib.profile.load(\"p.csv\", {units = \"mm\"})")
  local zs = unitopt(fn, opts, "units", "m", {"m", "mm", "um"})
  local xs = unitopt(fn, opts, "xunits", "m", {"m", "km"})
  if opts.x ~= nil or opts.z ~= nil or opts.step ~= nil or opts.gap ~= nil then
    return require("railvib.recording").load(fn, path, opts, xs, zs)
  end
  local r = call(records.read, fn, path, opts)
  local nrows, ncols = r:size()
  if nrows < 2 then
    raise(fmt("%s: '%s': expected at least 2 rows of distance and height, got %d", fn, path,
              nrows))
  end
  if ncols ~= 2 then
    raise(fmt("%s: '%s' line %d: expected 2 columns (distance, height), got %d", fn, path,
              r:line(1), ncols))
  end
  local i = r:ascending(1)
  if i then
    raise(fmt("%s: '%s' line %d, column 1: expected distances strictly ascending, got %s "
              .. "after %s on line %d", fn, path, r:line(i), r:get(i, 1), r:get(i - 1, 1),
              r:line(i - 1)))
  end
  return call(r.profile, r, fn, xs, zs)
end

local function profile_new(_, spec)
  if type(spec) ~= "table" or spec.x == nil or spec.z == nil then
    raise(fmt("profile: expected {x = {...}, z = {...}} (distances and heights in m), got %s",
              describe(spec)))
  end
  checkopts("profile", spec, {"x", "z"}, "railvib.profile{x = {0, 10}, z = {0, 0.001}}")
  return call(core._profile, spec.x, spec.z)
end

-- The segment p:psd takes by default for n samples: about n/8, at most MAXSEG.
function M.defaultsegment(n)
  return math.min(MAXSEG, math.max(8, pow2(n / 8 + 1) // 2))
end

-- p:psd{dx =, segment =}: Welch in space, as a track object (samples)
local function profpsd(p, opts)
  checkself("psd", p, "railvib.profile", "a profile", "p:psd{...}")
  opts = checkopts("psd", opts, {"dx", "segment"}, "p:psd{dx = 0.25}")
  local span = p.to - p.from
  local dx = opts.dx or span / math.max(1, #p - 1)
  if type(dx) ~= "number" or not (dx > 0 and dx <= span / 8) then
    raise(fmt("psd: option 'dx': expected a spacing in (0, %g] m (an eighth of the profile), "
              .. "got %s", span / 8, describe(dx)))
  end
  local n = math.floor(span / dx) + 1
  local seg = opts.segment or M.defaultsegment(n)
  if math.type(seg) ~= "integer" or seg < 8 or seg & (seg - 1) ~= 0 or seg > n then
    raise(fmt("psd: option 'segment': expected a power of two in [8, %d] (samples), got %s",
              n, describe(seg)))
  end
  local Om, S = call(p._welch, p, dx, seg)
  local O2, S2 = {}, {}
  for i = 1, #Om do
    if S[i] > 0 then O2[#O2 + 1], S2[#S2 + 1] = Om[i], S[i] end
  end
  if #O2 < 2 then raise("psd: the profile is flat: its spectrum is zero") end
  return call(M.rv.track, {Omega = O2, S = S2})
end

-- t:realise{length =, dx =, seed =, realisation =}
local function realise(t, opts)
  opts = checkopts("realise", opts, {"length", "dx", "seed", "realisation"},
                   "t:realise{length = 1000, dx = 0.25, seed = 1}")
  if opts.length == nil then
    raise("realise: option 'length' is required (m), e.g. t:realise{length = 1000}")
  end
  for _, k in ipairs({"length", "dx"}) do
    if opts[k] ~= nil and type(opts[k]) ~= "number" then
      raise(fmt("realise: option '%s': expected a number (m), got %s", k, describe(opts[k])))
    end
  end
  local seed = opts.seed or core._simlimits.seed
  if math.type(seed) ~= "integer" then
    raise(fmt("realise: option 'seed': expected %s, got %s", core._simlimits.seed_text,
              describe(seed)))
  end
  return call(core._realise, t, opts.length, opts.dx or 0.25, seed,
              {realisation = opts.realisation})
end

---------------------------------------------------------------- signals

local function signal_new(_, spec)
  if type(spec) ~= "table" then
    raise(fmt("signal: expected {fs = Hz, values = {...}}, got %s", describe(spec)))
  end
  checkopts("signal", spec, {"fs", "values", "t0"}, "railvib.signal{fs = 200, values = {...}}")
  if type(spec.fs) ~= "number" then
    raise(fmt("signal: option 'fs' is required: the sample rate in Hz, got %s", describe(spec.fs)))
  end
  return call(core._signal, spec.fs, spec.values, spec.t0)
end

-- railvib.signal.load(path, {fs =, column =, decimal =, header =}): with fs,
-- the column's samples; without, column 1 is the time in s (evenly spaced)
-- and column 2 (or 'column', a number or a name in the header) the values.
local function signal_load(path, opts)
  local fn = "signal.load"
  opts = checkopts(fn, opts, loadopts{"fs", "column"},
                   "railvib.signal.load(\"acc.csv\", {fs = 200})")
  local r = call(records.read, fn, path, opts)
  local nrows, ncols = r:size()
  if nrows < 2 then
    raise(fmt("%s: '%s': expected at least 2 rows of samples, got %d", fn, path, nrows))
  end
  if opts.fs ~= nil then
    local c = call(records.column, fn, path, r, opts.column or (ncols == 1 and 1 or 2), "column")
    if type(opts.fs) ~= "number" then
      raise(fmt("%s: option 'fs': expected a sample rate in Hz, got %s", fn, describe(opts.fs)))
    end
    return call(r.signal, r, fn, c, opts.fs, 0)
  end
  if ncols < 2 then
    raise(fmt("%s: '%s' has one column: give fs, e.g. railvib.signal.load(\"%s\", {fs = 200}), "
              .. "or a time column first", fn, path, path))
  end
  local c = call(records.column, fn, path, r, opts.column or 2, "column")
  local step, i = r:even(1, 1e-3)
  if not (step > 0) then
    raise(fmt("%s: '%s' line %d, column 1: expected times ascending, got %s after %s", fn, path,
              r:line(2), r:get(2, 1), r:get(1, 1)))
  end
  if i then
    raise(fmt("%s: '%s' line %d, column 1: expected evenly spaced times (%g s apart), got %s "
              .. "after %s; give fs to ignore the time column", fn, path, r:line(i), step,
              r:get(i, 1), r:get(i - 1, 1)))
  end
  return call(r.signal, r, fn, c, 1 / step, r:get(1, 1))
end

---------------------------------------------------------------- the check

-- v:fdsimulate{speed =, track = profile, at =, fs =, ...}: the run
-- v:simulate would make (same samples, one point, acceleration), computed
-- in the frequency domain instead: the FFT of the input at the carbody
-- middle times v:frf, transformed back (railvib-model(7), RESPONSES).
-- The window holds the run and 15 s more (twice the run-in), so the
-- response dies out before the transform's period wraps it onto its start.
-- Above the FRFs' limit (railvib.limits.fmax_limit, 500 Hz) the response
-- is taken as zero: past the model's range (its fastest mode, the stiffest
-- rod's bogie pitch, is near 125 Hz), and there it adds at most 5e-5 of
-- the peak to a dip's run (measured at ktr = 1e10, fs = 2000-8000 Hz
-- against v:simulate at 16 kHz).
local TAIL = 15                                   -- s after the run
local function fdsimulate(v, opts)
  checkself("fdsimulate", v, M.vehiclemt, "a vehicle", "v:fdsimulate{...}")
  opts = checkopts("fdsimulate", opts, {"speed", "track", "at", "fs", "duration", "length",
                                         "runout"}, "v:fdsimulate{speed = 160, track = p}")
  local p = opts.track
  if getmetatable(p) ~= "railvib.profile" then
    raise(fmt("fdsimulate: option 'track': expected a profile (a deterministic input), got %s",
              describe(p)))
  end
  if type(opts.at) == "table" then
    raise("fdsimulate: option 'at': expected one point")
  end
  if type(opts.speed) ~= "number" then   -- before any run: simulate would run a list
    raise(fmt("fdsimulate: option 'speed': expected one speed in km/h, got %s (v:simulate "
              .. "runs several)", describe(opts.speed)))
  end
  local sig = call(v.simulate, v, opts)
  local fs, n, V = sig.fs, #sig, opts.speed / 3.6
  local N = 8
  while N < n + TAIL * fs do N = N * 2 end
  local lim = core.limits
  local fmax = math.min(fs / 2, lim.fmax_limit)
  local bins = math.floor(fmax * N / fs + 1e-9) + 1
  if bins > lim.max_samples then
    raise(fmt("fdsimulate: the run and %d s after it need %d samples at fs = %g Hz, %d FRF "
              .. "bins up to %g Hz, more than v:frf's %d: give a shorter run or a lower fs",
              TAIL, N, fs, bins, fmax, lim.max_samples))
  end
  local h = call(v.frf, v, {speed = opts.speed, at = opts.at, band = {0, fmax}, df = fs / N})
  local s0 = p.from - (v.ac1 + v.ab1)           -- the leading wheelset at the start
  local re, im = {}, {}
  for k = 1, N do re[k], im[k] = p:at(s0 + V * (k - 1) / fs), 0.0 end
  core._fft(re, im, -1)
  local hre, him, nh = h.re, h.im, #h
  re[1], im[1], re[N // 2 + 1], im[N // 2 + 1] = 0.0, 0.0, 0.0, 0.0
  for k = 2, N // 2 do
    local a, b = 0.0, 0.0                     -- past the FRFs' limit: zero
    if k <= nh then a, b = re[k] * hre[k] - im[k] * him[k], re[k] * him[k] + im[k] * hre[k] end
    re[k], im[k], re[N + 2 - k], im[N + 2 - k] = a, b, a, -b
  end
  core._fft(re, im, 1)
  local out = {}
  for k = 1, n do out[k] = re[k] / N end
  return call(core._signal, fs, out, sig.t0, sig.what, sig.unit)   -- labelled as simulate's
end

---------------------------------------------------------------- help

local L = core._simlimits

M.topics = {
  {"simulate", fmt([[the vehicle in the time domain: over a profile or a random track
v:simulate{speed = km/h, track = profile | spectrum, at = point | {points},
           fs = Hz, duration = s | length = m, runout = s, seed = n,
           realisation = "gaussian" | "fixed",
           what = "acceleration" | "displacement", threads = n,
           from = m, to = m (a stretch of a profile: help "ride")}
  -> a signal (one point), or a table of signals keyed by point (help "signal")
The model's equations in state-space form, discretised exactly for inputs
straight between samples (the matrix exponential, made once per vehicle and
fs and reused).  fs: %g Hz by default, %g to %g Hz; the wheelsets read the
profile every V/fs m, so fs must resolve its shortest feature (a 3 m dip at
160 km/h agrees with the frequency domain to 6.2e-3 at 200 Hz, 2.5e-4 at 1000)
and the vehicle's fastest mode: straight between samples, the input at f Hz
passes with the gain sinc^2(f/fs), 0.95 at the 125 Hz bogie pitch of a stiff
rod (ktr = 1e10) at 1000 Hz, where the dip needs fs = 2000 for 1e-3.
On a profile (help "profile") the run starts at rest with the leading
wheelset on the profile's first point (the others on the flat before it) and
ends runout s (default %g) after the last wheelset leaves its end, unless
duration or length says otherwise; an event alone is a profile from 0 m.
On a spectrum (any track option, help "track") a duration or length is
needed: the track is a realisation (seed, default %d) at spacing V/fs, the
run starts at rest and its run-in (5/(zeta omega) of the slowest mode) is
dropped: sig.t0 says when the signal starts.  realisation: "gaussian" (the
default: random amplitudes and phases, a Gaussian track: seeds scatter as
real track does, a 300-s RMS at 200 km/h by about 1.3 %%) or "fixed" (each
amplitude its RMS, random phases: seeds scatter far less, 0.35 %% there, for
smooth comparisons; help "profile"); v:psd{...}:scatter(T) predicts the
Gaussian spread of a T-s run's RMS (help "spectrum").  A run whose samples
would need more than %g GiB is refused.  Long runs show a progress bar on a
terminal; Ctrl-C stops them.
Several runs: a list of speeds and/or seeds, as v:sweep's axes ({from, to,
step} or {values = {...}}), gives a list r of the one-run results, speed
outer and seed inner: r[i], r.speed[i], r.seed[i]
(no seeds on a profile), r.at (the points of a list), r.total; it prints a
row per run (RMS and max at each point); r:map(f) is {f(r[i], r.speed[i],
r.seed[i]), ...}.  Each run equals its one-run call bit for bit; the runs
share threads (default RAILVIB_THREADS, else every core; help "threads"),
one for a Lua function spectrum, which calls Lua.  At most %d runs, and
%g GiB for all their signals.  Ctrl-C at the prompt keeps the runs done
before the first not done (r.partial; a line at the prompt says how many);
in a script it raises.
v:fdsimulate{...} is the same run on a profile by the frequency domain
(help "fdsimulate").

Example:
  v = vehicle()
  dip = railvib.profile.event{shape = "cosine", length = 3, depth = 0.01}
  a = v:simulate{speed = 160, track = dip, fs = 1000}
  print(a:max(), v:fdsimulate{speed = 160, track = dip, fs = 1000}:max())
  r = v:simulate{speed = 200, track = "good", duration = 60,
                 at = {"middle", "bogie1"}}
  print(r.bogie1:rms(), v:rms{speed = 200, at = "bogie1"})
  n = v:simulate{speed = {values = {160, 200}}, seed = {1, 2, 1},
                 track = "good", duration = 300, fs = 700}
  print(n)                                  -- 4 runs, a row each
  print(table.concat(n:map(function(a) return a:nmv() end), " "))]], L.fs, L.fs_min,
    L.fs_max, L.runout, L.seed, L.max_gib, L.max_runs, L.max_gib)},
  {"fdsimulate", fmt([[v:simulate's run on a profile, by the frequency domain (a check)
v:fdsimulate{speed = km/h, track = profile, at = point, fs = Hz,
             duration = s | length = m, runout = s}  -> a signal
The same samples as v:simulate with those options (one point, acceleration),
computed as the FFT of the heights under the leading wheelset times v:frf
(which holds the four wheelsets' delays), transformed back; the window holds
the run and 15 s more, for the response to die out.  The FRFs reach %g Hz
(railvib.limits.fmax_limit): for fs above twice that, the response above
it is taken as zero, past the model's range (its fastest mode, a stiff
rod's bogie pitch, is near 125 Hz; what that leaves out of a dip's run is
below 1e-4 of the peak).  A run whose transform needs more than %d FRF
bins up to there is refused.
Where the two differ, a run at a higher fs says which is right: the
simulation's inputs are straight between samples (help "simulate").

Example:
  v = vehicle()
  dip = railvib.profile.event{shape = "cosine", length = 3, depth = 0.01}
  a = v:simulate{speed = 160, track = dip, fs = 1000, at = "bogie1"}
  b = v:fdsimulate{speed = 160, track = dip, fs = 1000, at = "bogie1"}
  worst = 0
  for i = 1, #a do worst = math.max(worst, math.abs(a[i] - b[i])) end
  print(b:max(), worst / b:max())      -- below 1e-3 of the peak]],
    core.limits.fmax_limit, core.limits.max_samples)},
  {"profile", [[track profiles z(s): measured, realised, events
railvib.profile{x = {...}, z = {...}}   distances (ascending) and heights, m
railvib.profile.load(path [, {units = "mm", xunits = "km", decimal =,
    header =}])   a file of two columns, distance and height (help
    "records": separators, header, decimal commas, the size limit); errors
    name the line and the column: a missing file, a cell that is not a
    number, distances that do not increase, fewer than 2 rows
railvib.profile.event{shape = "cosine" | "step", length = m, depth = m, at = m}
    cosine: z = -(depth/2)(1 - cos(2 pi (s - at)/length)) on [at, at + length];
    step: down by depth over length (a ramp), and flat after; depth > 0 is a
    dip, < 0 a bump, |depth| <= 1 m; shape "cosine" and at 0 by default
t:realise{length = m, dx = m, seed = n, realisation = "gaussian" | "fixed"}
    a realisation of a track spectrum (railvib.track(spec)) from 0 to length
    at spacing dx (default 0.25 m): a sum of cosines, one per wavenumber
    step, with phases from GSL's mt19937 (the same seed gives the same
    profile on every platform).  "gaussian" (the default) draws each
    amplitude too (Rayleigh: a Gaussian process), so a statistic of one
    realisation scatters between seeds as it would between real tracks
    (railvib-model(7), TRACK SPECTRA, Random profiles); "fixed" gives each
    amplitude its RMS, sqrt(2 S1 dOmega): the mean square over the
    realisation's period is then the spectrum's for every seed, and the
    seeds' phases are the same as "gaussian"'s
p + e     the events on the profile (one of the two may have samples)
p.x, p.z, #p   the samples (with events: the whole on a fine even grid);
p.from, p.to; p:at(s) the height at s (flat outside, at the end heights);
p:csv(path); plot(p); p:psd{dx =, segment =} Welch's estimate in space as a
track object, which drives every response (v:rms{track = p:psd()}).

Example:
  p = railvib.profile{x = {0, 50, 100}, z = {0, 0.002, 0}}
  p = p + railvib.profile.event{length = 2, depth = 0.005, at = 40}
  print(p:at(41), #p)
  r = railvib.track("german-low"):realise{length = 2000, seed = 7}
  print(vehicle():rms{speed = 160, track = r:psd()})]]},
  {"signal", [[sampled signals: what v:simulate returns, measured records
railvib.signal{fs = Hz, values = {...} [, t0 = s]}
railvib.signal.load(path [, {fs = Hz, column = n | "name", decimal =,
    header =}])   without fs, column 1 is the time in s (evenly spaced) and
    column 2 (or column) the values; with fs, the column (default: the only
    one, or the second); a name picks the column of that name in the header
    line; the file as help "records" says; errors name the line and column
sig.fs, sig.t0, #sig, sig[i], sig.values, sig.t, sig.what, sig.unit; and
    on v:simulate's signals its run: sig.point, sig.speed (km/h), sig.track
    (its name; "profile" on a profile), sig.seed (nil on a profile)
sig:rms(), sig:max() (the largest |value|), sig:window{from = s, to = s},
sig:csv(path), plot(sig), plot({sig1, sig2}), plot(r) of v:simulate's
    several points or runs (the legend names point, speed, track or seed
    where they differ, the title what they share)
sig:nmv(), sig:cc(), sig:aw(), sig:vdv(), sig:mtvv(), sig:crest(), sig:wz(),
    sig:weighted(w): comfort by EN 12299, ISO 2631-1 and Sperling, each
    weighting the raw acceleration itself (help "sigcomfort"); refused on a
    displacement (v:simulate{what = "displacement"})
sig:psd{df = Hz, band = {fmin, fmax}}   Welch's estimate (Hann segments of
    2^k samples, fs/df rounded up, overlapping by half) in railvib's
    convention: a spectrum object as v:psd's (help "spectrum") of the samples
    alone: #s, s.f, s.psd, s:at(f) between the bins, s:rms(), s:peaks{min =}
    refined on the bins (each named by its mode as v:psd's are when the
    signal came from v:simulate: its vehicle as it ran is kept with it),
    s:csv(path), plot(s), no s:nmv(); and
    s.fs, s.segments, s.dof, s:confidence(p) -> lo, hi: the true PSD lies
    within lo..hi times the estimate with probability p

Example:
  sig = railvib.signal{fs = 100, values = {0, 1, 0, -1, 0, 1, 0, -1}}
  print(sig:rms(), sig:max(), #sig:window{from = 0.02, to = 0.05})
  a = vehicle():simulate{speed = 200, track = "good", duration = 120}
  s = a:psd{df = 0.2}
  print(s:rms(), a:rms(), s:confidence(0.95))]]},
  {"records", fmt([[the files signal.load and profile.load read
Numbers in columns, one row a line.  Cells are separated by commas or
semicolons (a line holding either), else by tabs and spaces; blank lines
and lines starting with # are skipped.
decimal = ","  the comma is the decimal mark (0;0,12 is 0 and 0.12): then
    semicolons, tabs or spaces separate, and a cell holding '.' is refused.
decimal = "."  the point is the decimal mark and commas separate.  With
    neither, a line holding both ';' and ',', a cell such as 05 after a
    comma, or a file without a header whose numbers are all integers
    between commas (1,25: 1.25, or 1 and 25?) is refused as ambiguous; a
    header line, or one number with '.' or an exponent, settles it.
Hexadecimal numbers (0x1p-7) are refused; a UTF-8 byte order mark is
skipped; lines ended by '\r' alone (a '\r' inside a line) are refused.
header = true  the first line names the columns; false: it is data; by
    default it is a header when every cell is a name (starting with a
    letter, _ or a quote), data when every cell is a number, and refused
    when it mixes them.  A name given twice is refused.
Every row has as many cells as the first, each a finite number.  A file is
at most %d MiB (railvib.limits.record_bytes), a line %d MiB with %d cells
(record_line, record_cells); the time to read one is in proportion to its
size, and Ctrl-C stops it.

Example:
  s = railvib.signal{fs = 10, values = {1, 2, 3}}
  s:csv("s.csv")
  print(#railvib.signal.load("s.csv", {header = true}))   --> 3]],
  core.limits.record_bytes // 1048576, core.limits.record_line // 1048576,
  core.limits.record_cells)},
}

---------------------------------------------------------------- install

local function callable(fn, fields)
  return setmetatable(fields, {__call = fn})
end

function M.install(rv)
  M.rv = rv
  M.vehiclemt = getmetatable(rv.vehicle())
  rv.profile = callable(profile_new, {load = profile_load, event = core._event})
  rv.signal = callable(signal_new, {load = signal_load})
  core._profile_methods.psd = profpsd
  core._signal_methods.psd = sigpsd
  core.vehicle_methods.fdsimulate = fdsimulate
  require("railvib.simruns").install(rv)      -- several runs' lists
  local help = require "railvib.help"
  local values = {simulate = core.vehicle_methods.simulate, profile = rv.profile,
                  signal = rv.signal, fdsimulate = fdsimulate}
  for _, t in ipairs(M.topics) do help.add(t[1], t[2], values[t[1]]) end
  local tmt = getmetatable(rv.track("good"))
  if type(tmt) == "table" and type(tmt.methods) == "table" then tmt.methods.realise = realise end
end

return M

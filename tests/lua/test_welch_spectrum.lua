-- sig:psd{} gives the spectrum object of v:psd{} (issue 10): one type,
-- railvib.spectrum, with every method and field working on both kinds, a
-- Welch estimate's peaks refined on its samples, its confidence band.
local T = dofile("tests/lua/tap.lua")
local core = require "railvib.core"

local v = vehicle()
local ref = v:psd{speed = 200}

-- a sine of 7.3 Hz, amplitude 1, at 100 Hz for 200 s
local fs, f0, vals = 100, 7.3, {}
for i = 1, 20000 do vals[i] = math.sin(2 * math.pi * f0 * (i - 1) / fs) end
local sig = railvib.signal{fs = fs, values = vals}
local w = sig:psd{df = 0.1}

T.is(getmetatable(w), getmetatable(ref), "getmetatable(sig:psd{}) == getmetatable(v:psd{})")
T.is(getmetatable(w), "railvib.spectrum", "the type is railvib.spectrum")
T.is(#w, 513, "#s: the bins 0..fs/2 of a segment of 1024")
T.is(#w.f, #w, "s.f has #s values")
T.is(#w.psd, #w, "s.psd has #s values")
T.is(w.f[1], 0, "s.f starts at 0 Hz")
T.is(w.f[#w], 50, "s.f ends at fs/2")
T.is(w.df, 100 / 1024, "s.df: fs over the segment")
T.is(w.n, 513, "s.n")
T.ok(w.band[1] == 0 and w.band[2] == 50, "s.band")
T.is(w.fs, 100, "s.fs: the signal's sample rate")
T.is(w.segments, 38, "s.segments: 20000 samples, halves of 1024 overlapping")
-- neighbours overlap by half: rho = (sum over the overlap of w(i) w(i + N/2) /
-- sum w^2)^2 = (1/6)^2 for Hann (Percival and Walden 1993)
T.close(w.dof, 2 * 38 / (1 + 2 * 37 / (36 * 38)), 1e-12, "s.dof: Welch's for Hann segments")
T.is(w.what, "value", "s.what: the signal's quantity")
T.is(w.label, "Welch, value", "s.label")
T.ok(w.speed == nil and w.point == nil and w.vehicle == nil and w.track == nil
     and w.case == nil and w.x == nil, "a Welch estimate has no vehicle's fields")
T.is(w.nosuch, nil, "an unknown key: nil, as for v:psd")
T.is(ref.dof, nil, "v:psd has no Welch fields")
T.err(function() w.f = 1 end, "read-only", "a Welch spectrum is read-only")

-- the peak of the sine at its frequency, refined between the bins
local pk = w:peaks{min = 0.01}
T.is(#pk, 1, "one peak above 1 % of the highest")
T.near(pk[1].f, f0, 0.01, "the peak at the sine's 7.3 Hz (bins of 0.098 Hz)")
T.is(pk[1].mode, nil, "no mode column without a vehicle")
T.is(getmetatable(pk), getmetatable(ref:peaks()), "the peaks' type is v:psd's")
T.close(w:rms(), sig:rms(), 1e-3, "s:rms(): the estimate integrates to the sine's RMS")
T.close(w:rms(), math.sqrt(0.5), 1e-3, "the sine's RMS is 1/sqrt(2)")
local i0 = math.floor(f0 / w.df) + 1
T.close(w:at(w.f[i0]), w.psd[i0], 1e-15, "s:at at a bin: the bin")
T.close(w:at((w.f[i0] + w.f[i0 + 1]) / 2), (w.psd[i0] + w.psd[i0 + 1]) / 2, 1e-12,
        "s:at between bins: straight between them")
T.err(function() w:at(60) end, "[0, 50] Hz", "s:at outside the estimate's band")
T.err(function() w:at("a") end, "expected a frequency", "s:at of a string")
T.err(function() w:nmv() end, "no nmv; ask the signal (sig:nmv{}",
      "s:nmv refused on a Welch estimate, naming what gives it")
T.ok(tostring(w):find("^spectrum: Welch estimate of value, 513 samples 0%-50 Hz") ~= nil,
     "tostring names the estimate", tostring(w))

-- the confidence band (GSL's chi-square quantiles; p:psd's, the same code):
-- the tables' chi2 quantiles at 10 degrees of freedom are 3.24697 (0.025)
-- and 20.4832 (0.975)
local l10, h10 = core._chi2band(10, 0.95)
T.close(l10, 10 / 20.48317735, 1e-8, "chi2 band at 10 dof: nu / chi2(0.975)")
T.close(h10, 10 / 3.246972780, 1e-8, "chi2 band at 10 dof: nu / chi2(0.025)")
local lo, hi = w:confidence(0.95)
local wl, wh = core._chi2band(w.dof, 0.95)
T.ok(lo == wl and hi == wh, "s:confidence(0.95) is the chi-square band of s.dof",
     string.format("%g %g", lo, hi))
T.ok(lo < 1 and hi > 1 and lo > 0.6 and hi < 1.6, "s:confidence(0.95) brackets 1",
     string.format("%g %g", lo, hi))
local lo9, hi9 = w:confidence()
T.ok(lo9 == lo and hi9 == hi, "s:confidence() is at 0.95")
local lo99, hi99 = w:confidence(0.99)
T.ok(lo99 < lo and hi99 > hi, "a wider band at 0.99")
T.err(function() w:confidence(1) end, "probability in (0, 1)", "confidence(1) refused")
T.err(function() ref:confidence() end, "only a Welch estimate", "v:psd has no confidence band")

-- the CSV form is v:psd's
local pw, pr = T.tmp .. "/welch_w.csv", T.tmp .. "/welch_r.csv"
w:csv(pw)
ref:csv(pr)
local tw, tr = T.csvbody(T.readfile(pw)), T.csvbody(T.readfile(pr))
T.is(tw:match("^[^\n]*"), tr:match("^[^\n]*"), "the same names as v:psd's CSV")
local n = 0
for _ in tw:gmatch("\n") do n = n + 1 end
T.is(n, #w + 1, "a row per bin and the header")
local function row(t, k)
  local i = 0
  for l in t:gmatch("[^\n]+") do
    i = i + 1
    if i == k then return l end
  end
end
local a, b = row(tw, i0 + 1):match("^([^,]+),([^,]+)$")
T.ok(tonumber(a) == w.f[i0] and math.abs(tonumber(b) - w.psd[i0]) <= 1e-14 * w.psd[i0],
     "a row is f, psd as v:psd's (15 digits)",
     row(tw, i0 + 1))
os.remove(pw)
os.remove(pr)

-- plot: the terminal picture, peaks marked
local pic = plot(w, {print = false})
T.ok(type(pic) == "string" and pic:find("peaks [Hz]", 1, true) ~= nil and pic:find("7.3", 1, true),
     "plot(sig:psd{}) draws the estimate with its peak", pic)
T.ok(#plot({w, w}, {print = false}) > 0, "plot({s, s}): a family")

-- the methods check their self, for both kinds
for _, name in ipairs({"at", "peaks", "csv", "rms", "nmv", "confidence"}) do
  T.err(function() core._spectrum_methods[name]({}, 1) end, " as self",
        "s:" .. name .. " with a foreign self")
end

-- the constructor's own checks (reachable through railvib.core)
T.err(function() core._spectrum({0, 1}, {1, 1}, {}) end, "at least 3", "too few samples")
T.err(function() core._spectrum({0, 2, 1}, {1, 1, 1}, {df = 1, fs = 1, dof = 1, segments = 1}) end,
      "sample 3", "f must rise")
T.err(function() core._spectrum({0, 1, 2}, {1, -1, 1}, {df = 1, fs = 1, dof = 1, segments = 1}) end,
      "sample 2", "psd must be >= 0")
T.err(function() core._spectrum({0, 1, 2}, {1, 1, 1}, {df = 0, fs = 1, dof = 1, segments = 1}) end,
      "'df'", "df > 0")
T.err(function() sig:psd{df = 0.1, band = {7, 7.1}} end, "3 bins at least", "a band of one bin")


-- help names the Welch kind from the spectrum's topic, and help(s.confidence)
local help = require "railvib.help"
local ok, text = pcall(help.text, "spectrum")
T.ok(ok and text:find("sig:psd{} gives this object too", 1, true) ~= nil,
     "help \"spectrum\" says sig:psd{} gives it", text)
local ctext = help.text(w.confidence)
T.ok(type(ctext) == "string" and ctext:find("s:confidence(p)", 1, true) ~= nil,
     "help(s.confidence): the signal topic, which says what it gives", ctext)
T.ok(help.text(w) == help.text(ref), "help(s): the same topic for both kinds")

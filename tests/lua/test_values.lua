-- The numbers of MODEL.md (sections 2 and 9) through the Lua API.
local T = dofile("tests/lua/tap.lua")

local v = vehicle()

-- section 2: derived quantities of the reference vehicle
T.close(v.gamma, 1.0178094, 1e-6, "gamma")
T.close(v.eps, -0.7240228, 1e-6, "eps = X(lc1)")
T.close(v.lambda, 0.3435072, 1e-6, "lambda = X'(lc1)")
T.close(v.mmc, 35221.82, 1e-6, "mmc")
T.close(v.kmc, 88.9921e6, 1e-6, "kmc")
T.near(v.zeta_c, 0.01500, 5e-5, "zeta_c")
T.close(railvib.shape(v, 0), -2.0356, 1e-4, "X(0)")
T.close(railvib.shape(v, 26.4), -2.0356, 1e-4, "X(lc)")
T.close(railvib.shape(v, 13.2), 1.2373, 1e-4, "X(lc/2)")
do
  local w = v:copy{EI = 3.158e9}
  T.near(w.fc, 8.0004, 1e-4, "EI = 3.158e9 N m^2 gives fc = 8.0004 Hz")
  T.close(w.EI, 3.158e9, 1e-12, "EI reads back")
  local z = v:copy{zeta_c = 0.03}
  T.close(z.cmc, v.cmc * 0.03 / v.zeta_c, 1e-9, "zeta_c = 0.03 doubles cmc")
end

-- section 9: damped natural frequencies, Hz (to 1e-3 Hz)
local freqs = {
  {"none", 10e6, {1.175, 1.475, 6.689, 6.705, 8.010, 9.443, 9.443}},
  {"damped", 10e6, {1.176, 1.717, 6.690, 6.702, 8.324, 9.956, 9.958}},
  {"damped", 20e6, {1.176, 1.892, 6.691, 6.700, 8.568, 10.449, 10.452}},
}
for _, row in ipairs(freqs) do
  local m = vehicle{case = row[1], ktr = row[2]}:modes()
  T.is(#m, 7, string.format("%s ktr=%g: 7 modes", row[1], row[2]))
  for i, f in ipairs(row[3]) do
    T.near(m[i] and m[i].f, f, 1e-3, string.format("%s ktr=%g: mode %d at %.3f Hz", row[1], row[2], i, f))
  end
end

-- section 9: RMS (m/s^2) and NMV at ktr = 10 MN/m, to 1e-5 relative
local tab = {
  {"none", 100, 0.0620123, 0.293346, 0.0807453, 0.344857},
  {"none", 200, 0.0583617, 0.418197, 0.137224, 0.620609},
  {"damped", 160, 0.0942428, 0.921458, 0.127118, 0.742424},
  {"damped", 200, 0.0767157, 0.667068, 0.146527, 0.751058},
  {"undamped", 160, 0.102028, 1.00757, 0.130636, 0.786101},
}
for _, r in ipairs(tab) do
  local w = vehicle{case = r[1]}
  local tag = string.format("%s %d km/h", r[1], r[2])
  T.close(w:rms{speed = r[2], at = "middle"}, r[3], 1e-5, tag .. ": RMS middle")
  T.close(w:nmv{speed = r[2], at = "middle"}, r[4], 1e-5, tag .. ": NMV middle")
  T.close(w:rms{speed = r[2], at = "bogie1"}, r[5], 1e-5, tag .. ": RMS bogie 1")
  T.close(w:nmv{speed = r[2], at = "bogie1"}, r[6], 1e-5, tag .. ": NMV bogie 1")
  local a, b = w:rms{speed = r[2], at = {"middle", "bogie1"}}
  T.close(a, r[3], 1e-5, tag .. ": RMS at a list, first")
  T.close(b, r[5], 1e-5, tag .. ": RMS at a list, second")
end

-- the same points by position
T.close(v:rms{speed = 200, at = 13.2}, v:rms{speed = 200, at = "middle"}, 1e-12, "at = lc/2 is middle")
T.close(v:nmv{speed = 200, at = 3.7}, v:nmv{speed = 200, at = "bogie1"}, 1e-12,
        "at = lc/2 - ac is bogie1")
T.close(v:rms{speed = 200, at = "bogie2"}, v:rms{speed = 200, at = 13.2 + 9.5}, 1e-12,
        "at = lc/2 + ac is bogie2")

-- physical sanity through the API: RMS scales with sqrt(A)
T.close(v:rms{speed = 200, track = "poor"} / v:rms{speed = 200, track = "good"},
        math.sqrt(6.124e-7 / 2.119e-7), 1e-9, "RMS scales with sqrt(A)")
T.close(v:rms{speed = 200, track = 4 * 2.119e-7}, 2 * v:rms{speed = 200}, 1e-9, "track = A")
T.close(v:rms{speed = 200, track = {A = 2.119e-7}}, v:rms{speed = 200}, 1e-12, "track = {A =}")
T.ok(v:rms{speed = 200, track = {Oc = 1.0}} ~= v:rms{speed = 200}, "track.Oc changes the result")
T.ok(math.abs(v:rms{speed = 200, band = {0, 100}} / v:rms{speed = 200} - 1) < 5e-4,
     "band 0-100 Hz changes RMS by under 0.05 %")

-- the filters and the comfort scale
do
  local m, ph = railvib.hab(5)
  local ma = railvib.ha(5)
  local mb = railvib.hb(5)
  T.close(m, ma * mb, 1e-12, "|Hab| = |Ha| |Hb|")
  T.ok(type(ph) == "number" and ph >= -math.pi and ph <= math.pi, "filter phase in [-pi, pi]")
  T.ok(railvib.ha(0) == 0, "Ha(0) = 0")
  T.is(railvib.comfort(0.5), "very comfortable", "comfort(0.5)")
  T.is(railvib.comfort(4.5), "uncomfortable", "comfort(4.5)")
  local G = railvib.track_psd(8, {speed = 200})
  local V, w = 200 / 3.6, 2 * math.pi * 8
  local Oc, Or = 0.8246, 0.0206
  T.close(G, 2.119e-7 * Oc ^ 2 * V ^ 3 / ((w ^ 2 + V ^ 2 * Oc ^ 2) * (w ^ 2 + V ^ 2 * Or ^ 2)), 1e-12,
          "track_psd is MODEL.md's G(omega)")
end

-- tests/bench/design.lua -- the design studies' costs (make bench, after
-- build/bench): an optimisation of one parameter over 5 speeds, and a Monte
-- Carlo of 10 000 vehicles x 5 speeds, on one thread, in processor seconds
-- (os.clock), the median of several runs for the short one.
local timing = dofile("tests/bench/timing.lua")
local function clock(f, reps) return timing.timed(f, reps, os.clock) end

local speeds = {120, 200, 20}
local v = vehicle{ktr = 20e6}
local r
local t = clock(function() r = v:optimize{vary = {ctr = {0, 2e6}}, speed = speeds, threads = 1} end, 7)
print(string.format("optimize ctr, mean NMV over 5 speeds (%d evaluations):  %8.1f ms",
                    r.evals, t * 1e3))
local n = tonumber(os.getenv("RAILVIB_BENCH_MC") or "") or 10000
t = clock(function()
  v:montecarlo{n = n, seed = 1, speed = speeds, threads = 1, params = {
    kss = {"normal", v.kss, 0.1 * v.kss}, css = {"normal", v.css, 0.1 * v.css},
    mc = {"uniform", 0.95 * v.mc, 1.05 * v.mc}}}
end, 1)
print(string.format("montecarlo, %d vehicles x 5 speeds, mean NMV:          %8.2f s (%.2f ms a vehicle)",
                    n, t, t / n * 1e3))

-- A response from a changed parameter (a new grid each time) from Lua, the
-- paper's vehicle beside a general one (bogies that differ, two items,
-- bushed rods: railvib-model(7), GENERAL VEHICLE).
local function fresh(w)
  return clock(function()
    for i = 1, 200 do
      w.kss = 0.6e6 * (1 + 1e-4 * i)
      w:nmv{speed = 200, at = "middle"}
    end
  end, 5) / 200
end
local g = vehicle{mb = {3200, 3650}, ac = {9.5, 8.7}, ab = {1.25, 1.4}, kps = {1.2e6, 1.3e6},
                  ktr = {20e6, 15e6}, kbush = {2e7, 5e7},
                  equipment = {{x = 13.2, m = 2500, f = 8, zeta = 0.1}, {x = 5, m = 800, k = 2e6, c = 1e4}}}
local tp, tg = fresh(vehicle{ktr = 20e6}), fresh(g)
print(string.format("NMV from a changed parameter: paper's %6.1f us, general %6.1f us (%.2fx)",
                    tp * 1e6, tg * 1e6, tg / tp))

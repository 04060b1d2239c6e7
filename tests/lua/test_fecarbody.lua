-- A carbody from a finite-element model (railvib-model(7), GENERAL VEHICLE):
-- vehicle{carbody = {modes = {...}}} in place of the beam's modes; the
-- beam's own first mode given so is the paper's vehicle to 1e-6.
local T = dofile("tests/lua/tap.lua")
local vehicle = railvib.vehicle

local ref = vehicle()
local x, X = {}, {}
for i = 0, 63 do x[i + 1] = 26.4 * i / 63; X[i + 1] = railvib.shape(ref, x[i + 1]) end
local mode = {f = ref.fc, zeta = ref.zeta_c, mass = ref.mmc, shape = {x = x, X = X}}
local v = vehicle{carbody = {modes = {mode}}}
T.is(#v.carbody.modes, 1, "v.carbody.modes")
T.is(v.carbody.modes[1].shape.X[10], X[10], "the samples read back")
for _, at in ipairs{"middle", "bogie1", "bogie2"} do
  T.close(v:nmv{speed = 200, at = at}, ref:nmv{speed = 200, at = at}, 1e-6, "the beam's mode as FE: nmv at " .. at)
  T.close(v:rms{speed = 160, at = at}, ref:rms{speed = 160, at = at}, 1e-6, "the beam's mode as FE: rms at " .. at)
end
T.close(v:modes()[5].f, ref:modes()[5].f, 1e-6, "the bending mode's frequency")
T.is(v:modes()[5].name, "carbody bending", "and its name")
T.close(railvib.shape(v, 7.3), railvib.shape(ref, 7.3), 1e-6, "railvib.shape reads the spline")
T.is(tostring(vehicle(load("return " .. tostring(v):match("^vehicle(.*)$"))())), tostring(v),
     "tostring is exact: it builds the same vehicle")
T.is(tostring(v:copy{carbody = {}}), 'vehicle{case = "damped"}', "carbody = {} is the beam again")
-- two modes: a second shape of its own (here the beam's second, at its frequency)
do
  local X2 = {}
  for i = 1, 64 do X2[i] = railvib.shape(ref, x[i], 2) end
  local w = vehicle{carbody = {modes = {mode, {f = 22.05, zeta = 0.015, mass = 35000, shape = {x = x, X = X2}}}}}
  T.is(#w:modes(), 8, "two FE modes: eight modes")
end
do   -- a vehicle file holds the modes, exact (tests/lua/test_fefile.lua: the rest)
  local path = T.tmp .. "/railvib_fe.vehicle.lua"
  v:save(path)
  T.is(tostring(vehicle.load(path)), tostring(v), "v:save writes the modes and vehicle.load reads them back")
  os.remove(path)
end
local function bad(m) return function() vehicle{carbody = {modes = {m}}} end end
local function with(k, val) local m = {} for a, b in pairs(mode) do m[a] = b end m[k] = val return m end
T.err(bad(with("f", 0 / 0)), "carbody.modes[1].f", "NaN f")
T.err(bad(with("mass", -1)), "carbody: modes[1].mass", "negative mass")
T.err(bad(with("shape", {x = {0, 1, 2}, X = {1, 2, 3}})), "carbody.modes[1].shape", "too few samples")
T.err(bad(with("shape", {x = {0, 1, 2, 3}, X = {1, 2, 3, 4}})), {"modes[1].shape.x[4]", "lc = 26.4"}, "short of the carbody")
T.err(function() vehicle{carbody = 5} end, {"parameter 'carbody'", "or a carbody file's name"}, "not a table")
T.err(bad(with("Zeta", 0.02)), {"carbody.modes[1]: unknown field \"Zeta\"; allowed: f, zeta, mass, shape"}, "a key it does not know")
T.err(function() vehicle{carbody = {modes = {mode}, mode = 1}} end, "carbody: unknown field \"mode\"; allowed: modes", "and at the top")
T.err(function() vehicle{carbody = {modes = {mode, [3] = mode}}} end, "carbody.modes: expected a list (keys 1 to", "a list with a hole")

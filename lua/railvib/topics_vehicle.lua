-- railvib.topics_vehicle: the help topics of the vehicle object (its fields,
-- methods and modes: src/lua/rvl_vehicle.c, rvl_modes.c) and of the bending
-- shape.  help() lists them in the groups of railvib.help's contents.

local help = require "railvib.help"
local limits = require("railvib.core").limits     -- in the texts, never retyped
local cases = require("railvib.core").enums.case   -- the one list (rv_params.c)
local choices = require("railvib.pretty").choices

help.add("vehicle", "make a vehicle (the paper's reference, or with changes)" .. "\n" .. [[
vehicle()            the paper's reference vehicle (Table 1), case "damped"
vehicle{...}         the same with changes: any parameter, and case
vehicle{bending = N} N = 0 ... 4 carbody bending modes (default 1, the paper's;
                     0 a rigid carbody): help "bending"
vehicle{mb = {3200, 3650}}  a value per bogie {front, rear}: help "bogies"
vehicle{equipment = {{x = 8, m = 2500, k = 3e6, c = 2e4}}}  help "equipment"
vehicle{kbush = 2e7}  the rod in a bush of that stiffness, in series: help "kbush"
vehicle{carbody = {modes = {...}}}  modes from a finite-element model: help "carbody"
vehicle{carbody = "body.csv"}       the same from an FE program's CSV file

A vehicle is an object: read and set parameters as fields, validated at once.
  v.ktr, v.EI, v.mmc      read (derived ones too)
  v.ktr = 20e6            set (EI and zeta_c are settable: they set fc and cmc)
  v.case = "none"         ]] .. choices(cases) .. [[

Methods: v:params() v:copy{} v:set{} v:modes() v:rms{} v:nmv{} v:psd{} v:frf{}
v:sweep{} v:aw{} v:wz{}.  help "params" lists the parameters; help "ktr" explains one.
A changed parameter rebuilds the model on the next use; repeated calls with the
same parameters and band reuse the prepared model and are fast (a prepared
grid over railvib.limits.cache_max, ]] .. (limits.cache_max >> 20) .. [[ MB -- a very lightly damped
vehicle over a wide band -- is not kept but made again for each call).

Example:
  v = vehicle{ktr = 15e6, case = "undamped"}
  v.ktr = 20e6
  print(v)                --> vehicle{case = "undamped", ktr = 20000000}]])

help.add("bogies", "bogies that differ: a value per bogie" .. "\n" .. [[
The per-bogie parameters ac, mb, Jb, ab, kps, cps, kss, css, ktr, ctr and hb
take a number (both bogies) or a pair {front, rear}: bogie 1 leads, bogie 2
trails.  ac is each pivot's distance from the carbody middle: bogie 1 is
under x = lc/2 - ac1, bogie 2 under x = lc/2 + ac2, and at = "bogie2" is
above it wherever it is.  Each bogie's own name sets or sweeps that bogie
alone: mb1, mb2, ktr2 ...  A pair whose values agree reads as a number; once
they differ v.mb is the pair (v.mb2 still one number).  Equal values are
the paper's symmetric vehicle, its numbers bit for bit (railvib-model(7),
GENERAL VEHICLE).  Giving mb and mb2 together is an error (mb sets both).

Example:
  v = vehicle{mb = {3200, 3650}, ac = {9.5, 8.7}}
  v.mb2, v.ac1            --> 3650.0   9.5
  print(v)                --> vehicle{case = "damped", ac = {9.5, 8.7}, mb = {3200, 3650}}
  v:nmv{speed = 200, at = "bogie2"}   --> 0.662315
  s = v:sweep{ktr2 = {10e6, 20e6, 5e6}, speed = 200, at = "bogie2"}]])

help.add("equipment", "equipment and vibration absorbers hung from the carbody" .. "\n" .. [[
vehicle{equipment = {{x = m, m = kg, k = N/m, c = N s/m}, ...}}  (up to 4)
Each item is a mass m at x from the front end (0 <= x <= lc) on a spring k
and a damper c, or on f (Hz) and zeta for them: k = m (2 pi f)^2,
c = 2 zeta sqrt(k m).  Each adds a coordinate (ze1 ...) and a mode,
"equipment 1 bounce"; at = "equipment1" is its own acceleration, in every
response, sweep and simulation.  A vibration absorber is such an item tuned,
e.g. to the bending mode at the middle.  The items are the parameters eq1_x,
eq1_m, eq1_k, eq1_c, eq2_x ... (eq1_m = 0: no item 1), which sweeps, the
optimiser and vehicle files use; v.equipment lists them, each with its f and
zeta.  equipment = {} removes them (railvib-model(7), GENERAL VEHICLE).

Example:
  v = vehicle{equipment = {{x = 13.2, m = 2500, f = 8, zeta = 0.1}}}
  v.eq1_k                 --> 6316546.8166972
  v:nmv{speed = 200}      --> 0.608494
  v:rms{speed = 200, at = "equipment1"}   --> 0.158186
  v:modes()[5].name       --> equipment 1 bounce
  o = v:optimize{vary = {eq1_k = {3e6, 12e6}, eq1_c = {5e3, 1e5}}, speed = 200}]])

help.add("carbody", "a carbody's flexible modes from a finite-element model" .. "\n" .. ([[
vehicle{carbody = {modes = {{f = Hz, zeta =, mass = kg, shape = {x = {...}, X = {...}}}, ...}}}
vehicle{carbody = "body.csv"}       the same from a carbody file (below)
Up to %d modes replace the beam's (fc, cmc and bending are then not used):
each its frequency, damping ratio, modal mass (for the shape's scale) and
shape sampled at x from 0 to lc (4 to %d samples, ascending).  X and X'
between the samples come from a natural cubic spline (zero curvature at the
free ends).  v.carbody gives them back; carbody = {} is the beam again.  Such
a vehicle prints exactly (print(v)), and v:save writes its modes into the
vehicle file as carbody = {modes = {...}}, exact (help "vehiclefile")
(railvib-model(7), GENERAL VEHICLE).

A carbody file is what an FE program exports: text, cells separated by ',',
a column a mode after the first, the rows labelled in it, in this order:
  f,8.9,22.1           each mode's frequency, Hz
  zeta,0.02,0.015      its damping ratio
  mass,17000,35000     its modal mass, kg
  x,bending,second     the modes' names (any text; not kept)
  0,1,1                then the samples: x in m from 0 to lc, ascending,
  ...                  and each mode's X(x) there
Lines starting with # are comments; numbers are decimal (no hexadecimal,
nan or inf).  It is read once and checked against lc: the vehicle keeps the
modes, not the path (one a vehicle file names is found beside that file or
below it, never with a leading / or a ..).  A file is
refused past %d MiB, a line past %d bytes, with a control byte, and a
device or pipe (railvib.limits.fefile_bytes, fefile_line, fe_modes,
fe_samples); errors name the file, the line, the column and mode.  vehicle.beam_bending is a
template: the beam's own first mode sampled at 64 points, 7e-7 of the
beam's NMV from it (the spline's slope at the pivots).

Example:
  ref = vehicle()
  v = vehicle{carbody = vehicle.beam_bending}
  v.carbody.modes[1].f    --> 8
  v:nmv{speed = 200}      --> 0.667067
  ref:nmv{speed = 200}    --> 0.667068
  x, X = {}, {}
  for i = 0, 63 do x[i + 1] = 26.4 * i / 63; X[i + 1] = railvib.shape(ref, x[i + 1]) end
  w = vehicle{carbody = {modes = {{f = 8, zeta = ref.zeta_c, mass = ref.mmc,
                                   shape = {x = x, X = X}}}}}
  w:nmv{speed = 200}      --> 0.667067]]):format(limits.fe_modes, limits.fe_samples,
  limits.fefile_bytes >> 20, limits.fefile_line))

help.add("params", "the parameter table of a vehicle" .. "\n" .. [[
v:params()  ->  a list of {name, symbol, value, unit, meaning, kind, derived,
range, default}; also p[name] = value and p.case.  It prints as a table, the
derived ones marked (EI and zeta_c are derived but settable).

Each parameter has a stated physical range (help "kss" shows one): generous,
many times what a railway vehicle has, and bounded where double-precision
arithmetic would otherwise give zeros or noise.  A value outside it is refused
with the range, and so is a set whose derived quantities (EI, zeta_c, mmc,
kmc, eps, lambda) are not finite:
  vehicle{kss = 1e22}     error: parameter 'kss': expected a finite number
                          0 < kss <= 1e10 (N/m), got 1e+22
Within the ranges the fast solver checks its own precision at each frequency
and falls back to a general LU solve; an RMS or NMV of exactly 0 (underflow)
is an error, never an answer.

Example:
  p = v:params()
  p.ktr                   --> 10000000.0
  p[1].meaning            --> carbody mass]])

help.add("copy", "an independent copy of a vehicle, with changes" .. "\n" .. [[
v:copy{changes}  ->  a new vehicle; v is not changed.  The changes are checked
together, so {lc = 20, ac = 7} works whatever the order.

Example:
  w = v:copy{ctr = 0}
  w.ctr, v.ctr            --> 0.0   25000.0]])

help.add("set", "change several parameters at once" .. "\n" .. [[
v:set{changes}  ->  v, with all the changes applied together (or none, if any
is invalid).

Example:
  v:set{lc = 20, ac = 7, ab = 1.2}]])

help.add("case", "the traction-rod case" .. "\n" .. [[
v.case = ]] .. choices(cases, " | ", " | ") .. [[

  none      no traction rod (ktr = ctr = 0 in the matrices)
  damped    the rod with stiffness ktr and damping ctr (the default)
  undamped  the rod as a spring: ktr, and ctr = 0

Example:
  v = vehicle{case = "none"}
  v:copy{case = "damped"}:rms{speed = 200}]])

help.add("modes", "natural frequencies, damping ratios, mode shapes" .. "\n" .. [[
v:modes()  ->  a list, ascending in frequency, of
  {f =, fd =, zeta =, f_undamped =, name = "carbody bounce" ...,
   shape = {zc=, thc=, Tc=, zb1=, thb1=, zb2=, thb2=}, shape_im = {...},
   energy = {...} (share of kinetic energy per coordinate), index =}
  f           |s|/2pi, Hz, from the eigenvalue s of the damped system
  fd          f sqrt(1 - zeta^2) = Im(s)/2pi, Hz: the damped oscillation's
  zeta        -Re(s)/|s|
  f_undamped  Hz, of the mode of K and M alone (column "f no damping": none
              anywhere; not the rod case "undamped") it resembles most
  shape       real parts (shape_im the imaginary ones), scaled so that the
              largest vertical displacement among the carbody's ends and
              middle (x = 0, lc/2, lc) and the bogies' ends (above each
              wheelset, zb +- ab thb) is 1: displacements in m per m there,
              pitch angles in rad per m.  With v.bending = N the modal
              coordinates are Tc, Tc2 ... TcN; names "carbody bending",
              "carbody bending 2, antisymmetric", "carbody bending 3" ...
It prints as a table; m:csv(path) writes it.  Each mode's vehicle = is the
vehicle it belongs to: plot(m) draws the mode on it (help "plot").

Example:
  m = v:modes()
  m[1].f, m[1].name       --> 1.176   carbody bounce]])

help.add("shape", "the carbody's bending shape X(x)" .. "\n" .. [[
railvib.shape(v, x)  ->  X(x), the first free-free bending shape of v's
carbody at x m from the front end (x in [0, lc]), normalised as
railvib-model(7), BENDING MODE, says (X at the bogie pivots is v.eps).
The mode's deflection along the carbody is X(x) times the modal coordinate.

Example:
  v = vehicle()
  railvib.shape(v, v.lc / 2)   -- the middle
  railvib.shape(v, v.lc / 2 - v.ac), v.eps]])

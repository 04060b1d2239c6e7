-- scripts/paper.lua -- every number the paper states about its results (MODEL.md
-- section 9, then the rest of its text), beside railvib's value and the difference.  Marks
-- (study.compare): '*' a difference of more than a few percent (study.tolerance): for
-- frequencies railvib/paper - 1, for increases (1 + railvib)/(1 + paper) - 1, i.e. how far
-- the two underlying quantities disagree; '+' an increase that itself differs by more than
-- 10 % relative and 1 point (a small increase read wrongly hides behind '*').
-- Nothing here is tuned to the paper.
--
--   railvib scripts/paper.lua [--csv DIR] [--quick]
local study = require("railvib.study")
local o = study.args(arg, "paper", "the paper's numbers beside railvib's", {plot = false})

local rows, csv, count = {}, {}, {star = 0, plus = 0, any = 0}
local function report(id, what, paper, ours, kind, note, extra)
  local diff, rel, far, mark = study.compare(paper, ours, kind)
  if mark:find("*", 1, true) then count.star = count.star + 1 end
  if mark:find("+", 1, true) then count.plus = count.plus + 1 end
  if far then count.any = count.any + 1 end
  local unit = kind == "pct" and "%" or "Hz"
  local r = {what, string.format("%.2f %s", paper, unit), string.format("%.2f %s", ours, unit),
    kind == "pct" and string.format("%+.2f pt", diff) or string.format("%+.1f %%", rel),
    mark}
  for _, x in ipairs(extra or {}) do r[#r + 1] = x end
  r[#r + 1] = note or ""
  rows[#rows + 1] = r
  csv[#csv + 1] = {id, what, paper, ours, diff, rel, far and 1 or 0, note or "", mark}
end
local function flush(title, head, note)
  study.section(title)
  head = head or {"quantity", "paper", "railvib", "diff", "", "note"}
  local notes = false                   -- no note in this section: no empty column
  for _, r in ipairs(rows) do notes = notes or r[#head] ~= "" end
  if not notes then head = table.move(head, 1, #head - 1, 1, {}) end
  study.table{head = head, rows = rows,
              note = note}
  rows = {}
end

local speed = 200
local none, rod = vehicle{case = "none"}, {}
for _, k in ipairs({10, 15, 20}) do rod[k] = vehicle{ktr = k * 1e6} end
local undamped20 = vehicle{ktr = 20e6, case = "undamped"}

-- 1. The frequencies the text names (Figure 6).  The paper reads them off its
--    PSD curves and calls them natural frequencies; railvib's PSD peak is what
--    is compared (and marked), its natural frequency f0 of that mode is shown
--    beside it: a peak lies off f0 where the track input, shaped by the
--    wheelbases, falls steeply.
local worst = nil       -- the row whose peak lies farthest from the paper
local function peakrow(id, what, v, at, mode, paper)
  local p = study.peak(v:psd{speed = speed, at = at}, mode, paper)
  local f, f0 = p and p.f or 0 / 0, p and p.mode_f
  report(id, what, paper, f, "hz", p and "" or "no peak of this mode found",
    {f0 and study.f(f0, 3) or "", f0 and string.format("%+.1f %%", 100 * (f0 / paper - 1)) or ""})
  csv[#csv][10] = f0
  if p and f0 and (not worst or math.abs(f / paper - 1) > math.abs(worst.f / worst.paper - 1)) then
    worst = {what = mode, paper = paper, f = f, f0 = f0}
  end
end
peakrow("peak_bounce", "carbody bounce, middle, no rod", none, "middle", "carbody bounce", 1.17)
peakrow("peak_bogie_bounce", "bogie bounce, middle, no rod", none, "middle", "bogie bounce", 6.65)
peakrow("peak_bending", "bending, middle, no rod", none, "middle", "bending", 8)
peakrow("peak_bogie_pitch", "bogie pitch, middle, ktr 10", rod[10], "middle", "bogie pitch", 9.63)
peakrow("peak_pitch_none", "carbody pitch, bogie 1, no rod", none, "bogie1", "carbody pitch", 1.46)
for _, k in ipairs({10, 15, 20}) do
  peakrow("peak_pitch_ktr" .. k, "carbody pitch, bogie 1, ktr " .. k, rod[k], "bogie1",
    "carbody pitch", ({[10] = 1.72, [15] = 1.81, [20] = 1.89})[k])
end
local note1 = "paper: the frequency the paper names; railvib: railvib's PSD peak (compared,\n"
  .. "marked); f0: railvib's natural frequency of that mode, f0 diff: f0 vs the paper."
if worst then
  -- (the f0 difference rounded up to one decimal, so that "within" holds)
  note1 = note1 .. string.format("\nThe paper's %.2f Hz \"%s\" is compared with a PSD peak, at"
    .. " %.2f Hz\n(%+.1f %%); railvib's natural frequency %.3f Hz agrees with it within %.1f %%.",
    worst.paper, worst.what, worst.f, 100 * (worst.f / worst.paper - 1), worst.f0,
    math.ceil(math.abs(1000 * (worst.f0 / worst.paper - 1))) / 10)
end
flush("1. PSD peaks at 200 km/h (Figure 6) and natural frequencies f0 [Hz]",
  {"quantity", "paper", "railvib", "diff", "", "f0", "f0 diff", "note"}, note1)

-- 2. Increases of the PSD at fixed frequencies (Figures 6 and 7).
local function gc(v, at, f) return study.gc(v, speed, at, f) end
for i, k in ipairs({10, 15, 20}) do
  report("psd8_ktr" .. k, "8 Hz, middle, ktr " .. k .. " vs no rod", ({43.34, 115.29, 154.95})[i],
    study.pct(gc(rod[k], "middle", 8), gc(none, "middle", 8)), "pct")
end
report("psd963_ktr20_10", "9.63 Hz, middle, ktr 20 vs 10", 400,
  study.pct(gc(rod[20], "middle", 9.63), gc(rod[10], "middle", 9.63)), "pct", "paper: about")
report("psd8_undamped", "8 Hz, middle, no damping, ktr 20", 3.3,
  study.pct(gc(undamped20, "middle", 8), gc(rod[20], "middle", 8)), "pct")
report("psd963_undamped", "9.63 Hz, middle, no damping", 11.8,
  study.pct(gc(undamped20, "middle", 9.63), gc(rod[20], "middle", 9.63)), "pct", "ktr 20")
report("psd189_undamped", "1.89 Hz, bogie 1, no damping", 4.7,
  study.pct(gc(undamped20, "bogie1", 1.89), gc(rod[20], "bogie1", 1.89)), "pct", "ktr 20")
flush("2. Increase of the PSD at 200 km/h (Figures 6 and 7)")

-- 3, 4. Tables 2 and 3: the increase of RMS and NMV due to the rod (damped vs none).
local points = {"middle", "bogie1"}
local t = vehicle():sweep{speed = {values = study.paper.speeds},
  case = {values = {"none", "damped"}}, ktr = {values = study.paper.ktr},
  at = points, what = {"rms", "nmv"}}
local values = {}
for _, tab in ipairs({{"table2", "rms", "RMS"}, {"table3", "nmv", "NMV"}}) do
  for _, at in ipairs(points) do
    for j, sp in ipairs(study.paper.speeds) do
      local base = study.row(t, tab[2], at, {case = "none"})[j]
      values[#values + 1] = {tab[2], at, sp, "none", 0, base}
      for i, ktr in ipairs(study.paper.ktr) do
        local val = study.row(t, tab[2], at, {case = "damped", ktr = ktr})[j]
        values[#values + 1] = {tab[2], at, sp, "damped", ktr, val}
        report(string.format("%s_%s_%d_ktr%d", tab[1], at, sp, ktr / 1e6),
          string.format("%s %s, %d km/h, ktr %d", tab[3], at, sp, ktr / 1e6),
          study.paper[tab[1]][at][sp][i], study.pct(val, base), "pct")
      end
    end
  end
  flush(string.format("%s. %s of the paper -- increase of %s due to the rod",
    tab[1] == "table2" and "3" or "4", tab[1] == "table2" and "Table 2" or "Table 3", tab[3]))
end

-- 5-7. The other numbers of the paper's text (Figures 8-18; not in MODEL.md's list).
local ktrs = study.values({10e6, 20e6, 1e6})
local function maximum(f)          -- the largest f(ktr) over ktr and where
  local best, at = -math.huge, nil
  for _, k in ipairs(ktrs) do
    local val = f(k)
    if val > best then best, at = val, k end
  end
  return best, string.format("at ktr %g", at / 1e6)
end
local function undamped_vs(ctr, at, f)
  return function(k)
    return study.pct(gc(vehicle{ktr = k, case = "undamped"}, at, f), gc(vehicle{ktr = k, ctr = ctr}, at, f))
  end
end
local function pitch_peak(v)
  return study.peak(v:psd{speed = speed, at = "bogie1", band = {1, 3}, df = 0.005}, "carbody pitch", 1.8).psd
end
for _, q in ipairs({{"fig08a_25", "(a) 8 Hz, ctr 25", 10.2, 25e3, "middle", 8, 10},
                    {"fig08a_50", "(a) 8 Hz, ctr 50", 13.2, 50e3, "middle", 8, 11},
                    {"fig08b_25", "(b) 9.63 Hz, ctr 25", 12, 25e3, "middle", 9.63, 19},
                    {"fig08b_50", "(b) 9.63 Hz, ctr 50", 21.8, 50e3, "middle", 9.63, 20}}) do
  local val, where = maximum(undamped_vs(q[4], q[5], q[6]))
  report(q[1], q[2], q[3], val, "pct", where .. " (paper " .. q[7] .. ")")
end
do
  local val, where = maximum(function(k)
    return study.pct(pitch_peak(vehicle{ktr = k, case = "undamped"}), pitch_peak(vehicle{ktr = k, ctr = 50e3}))
  end)
  report("fig08c_50", "(c) pitch peak, ctr 50", 12.36, val, "pct", where .. " (paper 10)")
end
flush("5. Figure 8 -- largest PSD increase without rod damping, 200 km/h\n"
  .. "   (a), (b) middle of the carbody, (c) above bogie 1")
for _, q in ipairs({{8, 121, 19}, {8, 158, 28.8}, {9.63, 147, 432.8}, {9.63, 190, 422.7}}) do
  local f, sp = q[1], q[2]
  report(string.format("fig%02d_%d", f == 8 and 9 or 10, sp),
    string.format("Figure %d: %g Hz, %d km/h", f == 8 and 9 or 10, f, sp), q[3],
    study.pct(study.gc(rod[20], sp, "middle", f), study.gc(rod[10], sp, "middle", f)), "pct")
end
flush("6. Figures 9 and 10 -- PSD increase from ktr 10 to 20 MN/m, middle")
local sgrid = study.grid(o)
local coarse = o.quick and string.format("\n   --quick: the largest increases on a coarse grid, every %g km/h", sgrid[3]) or ""
local damping = vehicle{ktr = 20e6}:sweep{speed = sgrid, case = {values = {"damped", "undamped"}},
                                          at = points, what = {"rms", "nmv"}}
local three = vehicle{ktr = 20e6}:sweep{speed = {values = study.paper.speeds},
  case = {values = {"damped", "undamped"}}, at = points, what = {"rms", "nmv"}}
local function increase(t, what, at, j)
  return study.pct(study.row(t, what, at, {case = "undamped"})[j], study.row(t, what, at, {case = "damped"})[j])
end
report("fig13_middle_180", "Fig. 13: RMS middle, 180 km/h", 6.9, increase(three, "rms", "middle", 2), "pct")
report("fig13_bogie1_180", "Fig. 13: RMS bogie 1, 180 km/h", 2.81, increase(three, "rms", "bogie1", 2), "pct")
for j, sp in ipairs(study.paper.speeds) do
  report("fig17_middle_" .. sp, string.format("Fig. 17: NMV middle, %d km/h", sp), ({5.6, 3.3, 3.1})[j],
    increase(three, "nmv", "middle", j), "pct")
end
for j, sp in ipairs(study.paper.speeds) do
  report("fig17_bogie1_" .. sp, string.format("Fig. 17: NMV bogie 1, %d km/h", sp), ({4.2, 5.3, 1.95})[j],
    increase(three, "nmv", "bogie1", j), "pct")
end
for _, q in ipairs({{"fig14_middle", "Fig. 14: RMS middle, largest", 8.9, "rms", "middle"},
                    {"fig14_bogie1", "Fig. 14: RMS bogie 1, largest", 2.9, "rms", "bogie1"},
                    {"fig18_middle", "Fig. 18: NMV middle, largest", 10, "nmv", "middle"},
                    {"fig18_bogie1", "Fig. 18: NMV bogie 1, largest", 6, "nmv", "bogie1"}}) do
  local best, at = -math.huge, nil
  for j, sp in ipairs(damping.speed) do
    local inc = increase(damping, q[4], q[5], j)
    if inc > best then best, at = inc, sp end
  end
  report(q[1], q[2], q[3], best, "pct", string.format("at %d km/h", at))
end
flush("7. Figures 13, 14, 17, 18 -- increase without rod damping, ktr 20 MN/m\n"
  .. "   (Figure 18: the paper says \"almost\" 10 and 6 %)" .. coarse)

study.csv(o, "paper", {"id", "quantity", "paper", "railvib", "diff", "rel_pct", "marked", "note", "mark",
  "f0_Hz"}, csv)
study.csv(o, "paper_values", {"what", "point", "speed_kmh", "case", "ktr", "value"}, values)

print()
print(study.legend())
print(string.format("%d of %d numbers differ from the paper by more than %d %% (marked *);",
  count.star, #csv, study.tolerance))
print(string.format("%d increases differ by more than %g %% and %g point (marked +);",
  count.plus, study.inc_tolerance, study.inc_points))
print(string.format("%d of %d are marked in all (some carry both marks).", count.any, #csv))
print("railvib implements MODEL.md, which restates the paper's model with its signs")
print("re-derived from the mechanics; where the two part, the paper's own numerics")
print("cannot be checked from its text.  Nothing here is tuned to the paper.")

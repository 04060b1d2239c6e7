--[[
railvib.responses -- the RMS and NMV studies of the paper's Figures 11-18, one
routine for both measures (scripts/fig11_14.lua and fig15_18.lua call it):

  responses.run(o, {what = "rms", figures = {11, 12, 13, 14}, table = 2,
                    quoted = {middle = {[180] = 6.9}}, paper_max = {middle = 8.9}})

  figures[1]: the measure over 10..200 km/h and ktr = 10..20 MN/m (damped rod);
  figures[2] and the table: 160, 180, 200 km/h, no rod vs ktr = 10, 15, 20 MN/m;
  figures[3]: ktr = 20 MN/m, rod with and without damping (quoted: the paper's
              percentages from its text); figures[4]: that increase over speed
              (paper_max: the largest increase the text gives).
]]
local study = require("railvib.study")

local responses = {}

function responses.run(o, spec)
  local what, F = spec.what, spec.figures
  local W = what:upper()
  local unit = what == "rms" and "RMS [m/s²]" or "NMV"
  local function show(x) return study.f(x, what == "rms" and 5 or 4) end
  local sgrid, kgrid = study.grid(o)
  local points = {"middle", "bogie1"}

  -- Figure 11/15: one sweep for the rod, one without it.
  local rod = vehicle():sweep{speed = sgrid, ktr = kgrid, at = points, what = {what}}
  local none = vehicle{case = "none"}:sweep{speed = sgrid, at = points, what = {what}}
  local speeds = rod.speed
  if o.csv then
    rod:csv(o.csv .. "/fig" .. F[1] .. "_damped.csv")
    none:csv(o.csv .. "/fig" .. F[1] .. "_none.csv")
  end
  for i, at in ipairs(points) do
    local rows = {}
    for j, speed in ipairs(speeds) do
      if speed % 20 == 0 then
        rows[#rows + 1] = {speed, show(study.row(none, what, at)[j]),
          show(study.row(rod, what, at, {ktr = 10e6})[j]), show(study.row(rod, what, at, {ktr = 15e6})[j]),
          show(study.row(rod, what, at, {ktr = 20e6})[j])}
      end
    end
    study.section(string.format("Figure %d%s -- %s, %s", F[1], ("ab"):sub(i, i), unit, study.points[at]))
    study.table{head = {"km/h", "no rod", "ktr = 10", "ktr = 15", "ktr = 20 MN/m"}, rows = rows}
    -- the figure: no rod and every stiffness (in the terminal: 10, 15, 20 MN/m)
    local all, few = {{x = speeds, y = study.row(none, what, at), label = "no rod", color = "black"}}, {}
    few[1] = all[1]
    for k, combo in ipairs(rod.combos) do
      all[#all + 1] = {x = speeds, y = rod[what][at][k],
                       label = string.format("ktr = %g MN/m", combo.ktr / 1e6)}
      if combo.ktr % 5e6 == 0 then few[#few + 1] = all[#all] end
    end
    study.figure(o, "fig" .. F[1] .. ("ab"):sub(i, i), all, {title = string.format("%s, %s",
      what == "rms" and "RMS of acceleration" or "Ride comfort index NMV", study.points[at]),
      xlabel = "velocity [km/h]", ylabel = what == "rms" and "RMS acceleration [m/s²]" or "NMV"}, few)
  end

  -- Figure 12/16 and Table 2/3: the three speeds of the paper.
  local three = study.paper.speeds
  local t = vehicle():sweep{speed = {values = three}, case = {values = {"none", "damped"}},
                            ktr = {values = study.paper.ktr}, at = points, what = {what}}
  local rows, csv = {}, {}
  for _, at in ipairs(points) do
    for j, speed in ipairs(three) do
      local base = study.row(t, what, at, {case = "none"})[j]
      local r = {at, speed, show(base)}
      for i, ktr in ipairs(study.paper.ktr) do
        local ours = study.pct(study.row(t, what, at, {case = "damped", ktr = ktr})[j], base)
        local paper = study.paper["table" .. spec.table][at][speed][i]
        local diff, rel, far = study.compare(paper, ours, "pct")
        r[#r + 1] = string.format("%6.2f/%6.2f%s", paper, ours, far and " *" or "  ")
        csv[#csv + 1] = {at, speed, ktr, base, study.row(t, what, at, {case = "damped", ktr = ktr})[j],
                         paper, ours, diff}
      end
      rows[#rows + 1] = r
    end
  end
  study.section(string.format("Figure %d and Table %d -- increase of the %s due to the rod [%%], paper / railvib",
    F[2], spec.table, W))
  study.table{head = {"point", "km/h", "no rod" .. (what == "rms" and " [m/s²]" or ""), "ktr = 10 MN/m",
    "ktr = 15", "ktr = 20"}, rows = rows,
    note = string.format("* the %s values differ by more than %d %% from the paper's", W, study.tolerance)}
  study.csv(o, "table" .. spec.table, {"point", "speed_kmh", "ktr", what .. "_none", what .. "_damped", "paper_pct",
    "railvib_pct", "diff_points"}, csv)

  -- Figure 13/17: ktr = 20 MN/m with and without damping at the three speeds.
  local t13 = vehicle{ktr = 20e6}:sweep{speed = {values = three},
    case = {values = {"none", "damped", "undamped"}}, at = points, what = {what}}
  local quoted = spec.quoted
  rows = {}
  for _, at in ipairs(points) do
    for j, speed in ipairs(three) do
      local d = study.row(t13, what, at, {case = "damped"})[j]
      local u = study.row(t13, what, at, {case = "undamped"})[j]
      rows[#rows + 1] = {at, speed, show(study.row(t13, what, at, {case = "none"})[j]), show(d), show(u),
        study.f(study.pct(u, d), 2), quoted[at][speed] or ""}
    end
  end
  study.section(string.format("Figure %d -- %s, ktr = 20 MN/m, with and without rod damping", F[3], unit))
  study.table{head = {"point", "km/h", "no rod", "damped", "undamped", "increase [%]", "paper [%]"},
              rows = rows}
  study.csv(o, "fig" .. F[3], {"point", "speed_kmh", "none", "damped", "undamped", "increase_pct",
    "paper_pct"}, rows)

  -- Figure 14/18: that increase over the whole speed range.
  local t14 = vehicle{ktr = 20e6}:sweep{speed = sgrid, case = {values = {"damped", "undamped"}},
                                        at = points, what = {what}}
  local curves, paper_max = {}, spec.paper_max
  rows = {}
  for _, at in ipairs(points) do
    local d, u = study.row(t14, what, at, {case = "damped"}), study.row(t14, what, at, {case = "undamped"})
    local inc, best = {}, 1
    for j = 1, #speeds do
      inc[j] = study.pct(u[j], d[j])
      if inc[j] > inc[best] then best = j end
    end
    curves[#curves + 1] = {x = speeds, y = inc, label = study.points[at]}
    rows[#rows + 1] = {at, paper_max[at], study.f(inc[best], 2), speeds[best]}
  end
  study.section(string.format("Figure %d -- largest %s increase without damping (ktr = 20 MN/m), 10-200 km/h",
    F[4], W))
  study.table{head = {"point", "paper [%]", "railvib [%]", "at km/h"}, rows = rows}
  study.csv(o, "fig" .. F[4] .. "_max", {"point", "paper_pct", "railvib_pct", "speed_kmh"}, rows)
  study.figure(o, "fig" .. F[4], curves, {title = string.format(
    "Increase of the %s without rod damping, ktr = 20 MN/m", W),
    xlabel = "velocity [km/h]", ylabel = string.format("increase of %s [%%]", W)})
end

return responses

--[[
railvib.study -- what the study scripts in scripts/ share, so that each of them
reads as the study itself: the command line, tables, CSV files, figures,
percentages, the paper's published numbers and a progress line.

  local study = require("railvib.study")
  local o = study.args(arg, "fig06_07", "Figures 6 and 7: PSD at 200 km/h")
      -- o.csv, o.plot (folders or nil), o.fmt, o.quick, o.term; a 4th argument
      -- {plot = false} refuses --plot and the formats (a script without figures)
  study.section("Figure 6")                         -- a heading
  study.table{head = {"case", "f [Hz]"}, rows = {{"none", 1.175}}, note = "..."}
  study.csv(o, "fig06a", {"f_Hz", "psd"}, rows)     -- only with --csv DIR
  study.figure(o, "fig06a", spectra, {xlim = {0, 20}}) -- terminal and/or --plot DIR
  study.f(x, 3), study.e(x)  -- 3 decimals; scientific
  study.pct(a, b)            -- 100 (a/b - 1), the paper's "increase"
  study.compare(paper, ours, "pct") -> difference, relative %, far, mark
      -- mark "*": the quantities differ by > study.tolerance %; "+": an
      -- increase differs by > study.inc_tolerance % and > study.inc_points
  study.legend("RMS values") -- the two lines explaining those marks
  study.gc(v, speed, at, f)  -- the PSD of acceleration at one frequency
  study.peak(s, "bending", 8) -- the highest peak of s that belongs to that mode
  study.row(t, "rms", "middle", {ktr = 20e6}) -- one curve of a sweep result
  study.grid(o), study.values{10, 200, 1}    -- the paper's speed and ktr grids
  study.progress(i, n, what) -- a progress line, on a terminal, after 0.5 s
  study.paper                -- Tables 2 and 3 as the paper prints them
]]

local study = {}

local plotmod = require("railvib.plot")

---------------------------------------------------------------- command line

local usage = [[
usage: railvib %s [options]
  %s
options:
  --csv DIR     write the data as CSV files into DIR
  --plot DIR    write the figures into DIR (PNG; with --svg or --pdf those formats)
  --png, --svg, --pdf   the figures' format (into the current folder without --plot)
  --term        draw the figures in the terminal even when not on one
  --no-term     never draw them in the terminal
  --quick       small grids (also RAILVIB_QUICK=1)
  --help        this text]]

local function isatty(fd)
  return (os.getenv("TERM") or "dumb") ~= "dumb" and os.execute("test -t " .. fd) == true
end
study.isatty = isatty

-- Parse the script's arguments; exits with status 2 on a usage error.
-- allow.plot = false: the script draws no figures, so --plot, --png, --svg
-- and --pdf are usage errors rather than options that silently do nothing.
function study.args(argv, name, what, allow)
  argv = argv or {}
  allow = allow or {}
  local o = {quick = os.getenv("RAILVIB_QUICK") == "1", fmt = nil, name = name}
  local i = 1
  local function fail(msg)
    io.stderr:write(name, ": ", msg, "\n", string.format(usage, "scripts/" .. name .. ".lua",
      what or ""), "\n")
    os.exit(2)
  end
  while i <= #argv do
    local a = argv[i]
    if allow.plot == false and (a == "--plot" or a == "--png" or a == "--svg" or a == "--pdf") then
      fail(a .. ": this script draws no figures (only --csv DIR writes files)")
    elseif a == "--csv" or a == "--plot" then
      local d = argv[i + 1]
      if not d or d:sub(1, 2) == "--" then fail(a .. " needs a folder") end
      o[a:sub(3)] = d
      i = i + 1
    elseif a == "--png" or a == "--svg" or a == "--pdf" then
      o.fmt = a:sub(3)
    elseif a == "--term" then o.term = true
    elseif a == "--no-term" then o.term = false
    elseif a == "--quick" then o.quick = true
    elseif a == "--help" or a == "-h" then
      print(string.format(usage, "scripts/" .. name .. ".lua", what or ""))
      os.exit(0)
    else
      fail("unknown argument '" .. a .. "'")
    end
    i = i + 1
  end
  if o.fmt and not o.plot then o.plot = "." end
  o.fmt = o.fmt or "png"
  if o.term == nil then o.term = isatty(1) end
  for _, d in pairs({csv = o.csv, plot = o.plot}) do
    if not study.mkdir(d) then fail("cannot create folder " .. d) end
  end
  return o
end

local function shq(s) return "'" .. s:gsub("'", "'\\''") .. "'" end

function study.mkdir(dir)
  return os.execute("mkdir -p " .. shq(dir)) == true
end

---------------------------------------------------------------- numbers

-- The paper's "increase" of a over b, in percent.
function study.pct(a, b) return 100 * (a / b - 1) end

-- Plain number formatting: d decimals.
function study.f(x, d)
  if type(x) ~= "number" then return tostring(x) end
  return string.format("%." .. (d or 4) .. "f", x)
end

-- Scientific notation, e.g. "2.705e-04".
function study.e(x, d)
  return string.format("%." .. (d or 3) .. "e", x)
end

-- How far railvib's value lies from the paper's, and whether that is more
-- than a few percent.  For increases (kind "pct"), compare the quantities
-- themselves: (1 + ours) / (1 + paper) - 1; for the rest ours / paper - 1.
-- That alone hides a small increase read wrongly (6.59 % vs 4.57 % is 2 %
-- apart in the quantity), so an increase is also marked when it differs by
-- more than study.inc_tolerance % relative and more than study.inc_points.
-- Returns diff, rel, far (either criterion), mark ("*", "+", "*+" or "").
study.tolerance, study.inc_tolerance, study.inc_points = 3, 10, 1
function study.compare(paper, ours, kind)
  local rel
  if kind == "pct" then rel = 100 * ((100 + ours) / (100 + paper) - 1)
  else rel = 100 * (ours / paper - 1) end
  local diff = kind == "pct" and (ours - paper) or rel
  local star = math.abs(rel) > study.tolerance
  local plus = kind == "pct" and math.abs(ours - paper) > study.inc_points
    and math.abs(ours - paper) > study.inc_tolerance / 100 * math.abs(paper)
  if not (ours == ours) then star = true end          -- nothing found: always marked
  local mark = (star and "*" or "") .. (plus and "+" or "")
  return diff, rel, mark ~= "", mark
end

-- The legend of the marks study.compare gives (what the quantities are:
-- "RMS values", or nil for "quantities").
function study.legend(what)
  return string.format("* the %s differ by > %g %%\n"
    .. "+ the increase differs by > %g %% and > %g point", what or "quantities",
    study.tolerance, study.inc_tolerance, study.inc_points)
end

---------------------------------------------------------------- output

function study.section(title)
  print()
  print(title)
  local w = 0
  for line in title:gmatch("[^\n]+") do w = math.max(w, plotmod.width(line)) end
  print(string.rep("─", math.min(w, 78)))
end

local function cell(v)
  if type(v) == "number" then
    if v ~= v then return "nan" end
    if v == math.floor(v) and math.abs(v) < 1e6 then return string.format("%d", v) end
    if math.abs(v) >= 1e6 or (v ~= 0 and math.abs(v) < 1e-3) then
      return string.format("%.4e", v)
    end
    return string.format("%.6g", v)
  end
  return tostring(v == nil and "" or v)
end

-- Print an aligned table: t.head = {...}, t.rows = {{...}, ...};
-- numbers align right, text left.  t.note is printed underneath.
function study.table(t)
  local head, rows = t.head, t.rows
  local w, right = {}, {}
  local cells = {}
  for j, h in ipairs(head) do w[j] = plotmod.width(h) end
  for i, r in ipairs(rows) do
    cells[i] = {}
    for j = 1, #head do
      local c = cell(r[j])
      cells[i][j] = c
      if type(r[j]) == "number" or tonumber(c) or c:match("^[-+~]?[%d.]+ ?[%%a/]*$")
         or c:match("^ *[-+]?[%d.]+ / ") then
        right[j] = true
      end
      w[j] = math.max(w[j], plotmod.width(c))
    end
  end
  local function line(r)
    local out = {}
    for j = 1, #head do
      local c, n = r[j], plotmod.width(r[j])
      if right[j] then out[j] = string.rep(" ", w[j] - n) .. c
      else out[j] = c .. string.rep(" ", w[j] - n) end
    end
    return (table.concat(out, "  "):gsub("%s+$", ""))
  end
  local hcells = {}
  for j, h in ipairs(head) do hcells[j] = h end
  local lines = {line(hcells)}
  local rule = {}
  for j = 1, #head do rule[j] = string.rep("─", w[j]) end
  lines[2] = table.concat(rule, "  ")
  for i = 1, #rows do lines[#lines + 1] = line(cells[i]) end
  if t.note then lines[#lines + 1] = t.note end
  local s = table.concat(lines, "\n")
  print(s)
  return s
end

-- Write rows as CSV into the --csv folder (atomically: temp file, rename).
function study.csv(o, name, head, rows)
  if not o.csv then return nil end
  local path = o.csv .. "/" .. name .. ".csv"
  local tmp = path .. ".tmp"
  local f = assert(io.open(tmp, "w"))
  local function field(v)
    if type(v) == "number" then return string.format("%.15g", v) end
    v = tostring(v == nil and "" or v)
    if v:find('[,"\n]') then v = '"' .. v:gsub('"', '""') .. '"' end
    return v
  end
  local function row(r)
    local out = {}
    for j = 1, #head do out[j] = field(r[j]) end
    f:write(table.concat(out, ","), "\n")
  end
  row(head)
  for _, r in ipairs(rows) do row(r) end
  f:close()
  assert(os.rename(tmp, path))
  return path
end

local warned_gnuplot = false

-- Show a figure: in the terminal (o.term), to o.plot/NAME.FMT (--plot).
-- termobj, when given, is what the terminal shows instead (fewer curves).
function study.figure(o, name, obj, popts, termobj)
  popts = popts or {}
  if o.term then
    local t = {}
    for k, v in pairs(popts) do t[k] = v end
    plotmod.plot(termobj or obj, t)
    print()
  end
  if o.plot then
    local t = {}
    for k, v in pairs(popts) do t[k] = v end
    t.out = o.plot .. "/" .. name .. "." .. o.fmt
    local ok, err = pcall(plotmod.plot, obj, t)
    if ok then
      print("wrote " .. t.out)
    elseif err == plotmod.missing_gnuplot then
      if not warned_gnuplot then io.stderr:write(err, "\n") end
      warned_gnuplot = true
    else
      error(err, 0)
    end
  end
end

-- A progress line on stderr: only on a terminal, and only once the loop has
-- run for half a second (quick loops show nothing).  Call with i = 1 .. n.
-- The bar fits the terminal (at most width - 1 columns: a wrapped line
-- leaves junk); the sweep's own bar (src/lua/rvl_sweep.c) looks the same.
local progress_tty, progress_start, progress_cols
function study.progress(i, n, what)
  if progress_tty == nil then progress_tty = isatty(2) end
  if not progress_tty then return end
  if i <= 1 or not progress_start then
    progress_start = os.clock()
    progress_cols = (plotmod.term_size())
  end
  if os.clock() - progress_start < 0.5 and i < n then return end
  if i >= n and os.clock() - progress_start < 0.5 then return end
  local label = what and what ~= "" and (what .. " ") or ""
  local room = (progress_cols or 80) - 1 - plotmod.width(label) - #"[] 100%"
  local w = math.min(30, room)
  local pct = math.floor(100 * i / n + 0.5)
  if w < 4 then
    io.stderr:write(string.format("\r%3d%%", pct))
  else
    local k = math.floor(w * i / n + 0.5)
    io.stderr:write(string.format("\r%s[%s%s] %3d%%", label, string.rep("█", k),
      string.rep("·", w - k), pct))
  end
  if i >= n then io.stderr:write("\r\27[K") end
  io.stderr:flush()
end

---------------------------------------------------------------- the model

-- The names the paper uses for the carbody points.
study.points = {middle = "middle of the carbody", bogie1 = "above bogie 1"}

-- Speeds and stiffnesses of the paper's sweeps (smaller with --quick).
function study.grid(o)
  if o.quick then
    return {10, 200, 10}, {10e6, 20e6, 5e6}
  end
  return {10, 200, 1}, {10e6, 20e6, 1e6}
end

-- A list {from, to, step} -> the values, as the sweep makes them.
function study.values(r)
  local out, n = {}, math.floor((r[2] - r[1]) / r[3] + 1e-9)
  for i = 0, n do out[#out + 1] = r[1] + i * r[3] end
  return out
end

-- The PSD of acceleration Gc at frequency f Hz exactly (a one-line spectrum
-- whose first sample is f).
function study.gc(v, speed, at, f)
  local s = v:psd{speed = speed, at = at, band = {f, f + 0.02}, df = 0.01}
  return s.psd[1]
end

-- Does the mode name contain every word of what ("carbody pitch")?
local function named(name, what)
  if type(name) ~= "string" then return false end
  for word in what:gmatch("%S+") do
    if not name:lower():find(word, 1, true) then return false end
  end
  return true
end
study.named = named

-- The highest peak of spectrum s belonging to the mode named what; if no
-- peak carries that name, the highest peak within 0.5 Hz of near.
function study.peak(s, what, near)
  local best
  local list = s:peaks()
  for i = 1, #list do
    local p = list[i]
    if named(p.mode, what) and (not best or p.psd > best.psd) then best = p end
  end
  if not best and near then
    for i = 1, #list do
      local p = list[i]
      if math.abs(p.f - near) < 0.5 and (not best or p.psd > best.psd) then best = p end
    end
  end
  return best
end

-- The row of sweep result t for quantity what at point at whose combination
-- has the values in match (e.g. {ktr = 20e6, case = "damped"}): a list over t.speed.
function study.row(t, what, at, match)
  for k, combo in ipairs(t.combos) do
    local ok = true
    for name, value in pairs(match or {}) do
      if combo[name] ~= value then ok = false break end
    end
    if ok then return t[what][at][k] end
  end
  error("study.row: no combination of the sweep matches", 2)
end

---------------------------------------------------------------- the paper

-- What the paper publishes (Dumitriu & Apostol 2023; MODEL.md section 9).
study.paper = {
  speeds = {160, 180, 200},
  ktr = {10e6, 15e6, 20e6},
  -- Table 2: increase of RMS, damped vs none, percent [point][speed][ktr]
  table2 = {
    middle = {[160] = {125.06, 172.38, 195.77}, [180] = {73.17, 129.45, 176.06},
              [200] = {28.64, 53.06, 75.11}},
    bogie1 = {[160] = {4.95, 7.84, 9.08}, [180] = {6.59, 11.29, 15.86},
              [200] = {8.66, 12.05, 14.07}},
  },
  -- Table 3: increase of NMV, damped vs none, percent
  table3 = {
    middle = {[160] = {241.76, 322.69, 361.84}, [180] = {138.75, 212.68, 282.29},
              [200] = {55.81, 97.83, 133.93}},
    bogie1 = {[160] = {42.21, 62.13, 72.94}, [180] = {28.90, 51.78, 72.26},
              [200] = {21.90, 34.66, 45.54}},
  },
}

return study

--[[
railvib.study -- what the study scripts in scripts/ share, so that each of them
reads as the study itself: the command line, tables, CSV files, figures,
percentages, the paper's published numbers and a progress line.

  local study = require("railvib.study")
  local o, status = study.args(arg, "fig06_07", "Figures 6 and 7: PSD at 200 km/h")
  if not o then return study.finish(status) end  -- a usage error (2) or --help (0)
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
  study.pause()              -- wait for Enter between steps (false: q typed)
  study.finish(status)       -- end the script (at the prompt: the script alone)
  study.say(text)            -- print a step's text; on a terminal a screen at
                             -- a time (study.interactive), figures fitted below
  study.paper                -- every number the paper publishes (Figures 6-18,
                             -- Tables 2 and 3), as it prints them
  study.pitch_peak(v, speed) -- the carbody-pitch peak above bogie 1: psd, f
  study.paper_tables(what)   -- Tables 2 and 3 beside railvib's (one sweep)
]]

local study = {}

-- The library (a stock lua5.4 running a study loads it here); no global.
local vehicle = require("railvib").vehicle
local plotmod = require("railvib.plot")
local core = require("railvib.core")
local errors = require("railvib.errors")
local progress = require("railvib.progress")
local tty = require("railvib.plot.tty")

---------------------------------------------------------------- command line

-- The options every study takes; those of figures only where it draws
-- some, so that --help lists what works.
local common = {
  {"--csv DIR", "write the data as CSV files into DIR"},
  {"--plot DIR", "write the figures into DIR (PNG; with --svg or --pdf those formats)", figures = true},
  {"--png, --svg, --pdf", "the figures' format (into the current folder without --plot)", figures = true},
  {"--term", "draw the figures in the terminal even when not on one", figures = true},
  {"--no-term", "never draw them in the terminal", figures = true},
  {"--quick", "small grids (also RAILVIB_QUICK=1)"},
}

local function usage(name, what, allow)
  local rows = {}
  for _, c in ipairs(common) do
    if not (c.figures and allow.plot == false) then rows[#rows + 1] = c end
  end
  for _, c in ipairs(allow.options or {}) do
    rows[#rows + 1] = {c[1] .. (c.arg and " " .. c.arg or ""), c[2]}
  end
  rows[#rows + 1] = {"--help", "this text"}
  local out = {string.format("usage: railvib scripts/%s.lua [options]", name), "  " .. (what or ""),
               "options:"}
  for _, r in ipairs(rows) do
    out[#out + 1] = #r[1] <= 12 and string.format("  %-12s  %s", r[1], r[2])
      or string.format("  %s   %s", r[1], r[2])
  end
  return table.concat(out, "\n")
end

local isatty = plotmod.isatty
study.isatty = isatty

-- Parse the script's arguments: the options, or nil and the exit status
-- the script should end with (2: a usage error, told on stderr; 0: --help,
-- the usage printed).  The library never exits; the script ends itself:
--   local o, status = study.args(arg, ...)  if not o then return study.finish(status) end
-- allow.plot = false: the script draws no figures, so --plot, --png, --svg
-- and --pdf are usage errors rather than options that silently do nothing
-- (and --help does not list them).  allow.options: the script's own, each
-- {"--step", "start at step N", arg = "N", check = function(s) -> value or
-- nil, what is allowed}; o[name without "--"] is the value (true without arg).
function study.args(argv, name, what, allow)
  argv = argv or {}
  allow = allow or {}
  local o = {quick = os.getenv("RAILVIB_QUICK") == "1", fmt = nil, name = name}
  local text = usage(name, what, allow)
  local function fail(msg)
    io.stderr:write(name, ": ", msg, "\n", text, "\n")
    return nil, 2
  end
  local own = {}
  for _, c in ipairs(allow.options or {}) do own[c[1]] = c end
  local i = 1
  while i <= #argv do
    local a = argv[i]
    if allow.plot == false and (a == "--plot" or a == "--png" or a == "--svg" or a == "--pdf"
                                or a == "--term" or a == "--no-term") then
      return fail(a .. ": this script draws no figures (only --csv DIR writes files)")
    elseif own[a] then
      local c, value = own[a], true
      if c.arg then
        local why
        value, why = c.check(argv[i + 1])
        if value == nil then return fail(a .. ": " .. why) end
        i = i + 1
      end
      o[a:sub(3)] = value
    elseif a == "--csv" or a == "--plot" then
      local d = argv[i + 1]
      if not d or d:sub(1, 2) == "--" then return fail(a .. " needs a folder") end
      o[a:sub(3)] = d
      i = i + 1
    elseif a == "--png" or a == "--svg" or a == "--pdf" then
      o.fmt = a:sub(3)
    elseif a == "--term" then o.term = true
    elseif a == "--no-term" then o.term = false
    elseif a == "--quick" then o.quick = true
    elseif a == "--help" or a == "-h" then
      print(text)
      return nil, 0
    else
      return fail("unknown argument '" .. a .. "'")
    end
    i = i + 1
  end
  if o.fmt and not o.plot then o.plot = "." end
  o.fmt = o.fmt or "png"
  if o.term == nil then o.term = isatty(1) end
  for _, d in pairs({csv = o.csv, plot = o.plot}) do
    if not study.mkdir(d) then return fail("cannot create folder " .. d) end
  end
  return o
end

-- Whether the script ending is the one a stock lua5.4 was started on
-- (lua5.4 file.lua): the outermost Lua frame is the main chunk of arg[0],
-- or none is left when the chunk tail-called study.finish (return
-- study.finish(status), as scripts end).  Under dofile, pcall,
-- railvib.run, lua5.4 -i or in a coroutine something of Lua's is below it
-- that may catch.
local function outermost_script()
  local _, main = coroutine.running()
  local a, top = rawget(_G, "arg"), nil
  if not main or type(a) ~= "table" or type(a[0]) ~= "string" then return false end
  for level = 3, math.huge do
    local info = debug.getinfo(level, "S")
    if not info then break end
    if info.what ~= "C" then top = info end
  end
  if top == nil then return debug.getinfo(2, "t").istailcall end
  return top.what == "main" and top.source == "@" .. a[0]
end

-- End the script with status (q at a pause: 0; study.args' status) by
-- raising errors.QUIT: the program ends with that status; at the prompt,
-- under dofile or railvib.run, the script alone ends (the session and its
-- variables stay).  A stock lua5.4 started on the script knows nothing of
-- errors.QUIT, so there the process ends with the status, as the program
-- would: the library's one os.exit.
function study.finish(status)
  errors.QUIT.status = status or 0
  if errors.quit_catchers == 0 and outermost_script() then os.exit(errors.QUIT.status, true) end
  error(errors.QUIT, 0)
end

---------------------------------------------------------------- the screen

-- On a terminal a class reads a screen at a time: study.say, study.table
-- and study.figure count the lines shown since the last pause, and one
-- that would push unread lines off the top waits for Enter first; a
-- figure takes the rows left (study.minfig at least, else a screen of its
-- own after a pause).  study.interactive: set by the script (stdin and
-- stdout on a terminal); elsewhere nothing waits.
study.interactive = false
study.minfig = 12
local used = 0           -- lines on the screen since the last pause

local function screen_rows() return (select(2, tty.size())) end

-- Between the steps of a class on a terminal: wait for Enter; false when
-- the reader typed q or ended the input (the script then calls
-- study.finish).  what: the words for Enter ("next step").
function study.pause(what)
  io.write("\n[Enter: ", what or "next step", ", q: quit] ")
  io.flush()
  local answer = io.read("l")
  used = 0
  return not (answer == nil or answer:match("^%s*q"))
end

-- The lines s takes on a terminal cols wide.
local function height(s)
  local cols, n = (tty.size()), 0
  for line in (s .. "\n"):gmatch("([^\n]*)\n") do
    n = n + math.max(1, math.ceil(plotmod.width(line) / cols))
  end
  return n
end

-- Room for n more lines on this screen, or a pause first (q ends the script).
local function room(n)
  if study.interactive and used > 0 and used + n > screen_rows() - 2 then
    if not study.pause("more") then study.finish(0) end
  end
  used = used + n
end

-- Print text (a step's explanation) where it stays on the screen.
function study.say(text)
  room(height(text))
  print(text)
end

function study.mkdir(dir)
  return os.execute("mkdir -p -- " .. plotmod.shq(dir)) == true   -- "--": a dir "-v" is no option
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
  local w = 0
  for line in title:gmatch("[^\n]+") do w = math.max(w, plotmod.width(line)) end
  study.say("\n" .. title .. "\n" .. string.rep("─", math.min(w, 78)))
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
  study.say(s)
  return s
end

-- Write rows as CSV into the --csv folder, as t:csv writes (atomically);
-- an error names the file.
function study.csv(o, name, head, rows)
  if not o.csv then return nil end
  local path = o.csv .. "/" .. name .. ".csv"
  core._writecsv("study.csv", path, head, rows, 2, {{"result", "study table (railvib.study)"}})
  return path
end

local warned_gnuplot = false

-- Show a figure: in the terminal (o.term), to o.plot/NAME.FMT (--plot).
-- termobj, when given, is what the terminal shows instead (fewer curves).
-- On an interactive terminal the figure takes the rows the text above
-- left (below the pause's line), or after a pause a screen of its own.
function study.figure(o, name, obj, popts, termobj)
  popts = popts or {}
  if o.term then
    local t = popts
    if study.interactive and popts.height == nil then
      local left = screen_rows() - used - 3
      if left < study.minfig then
        if not study.pause("the figure") then study.finish(0) end
        left = screen_rows() - 3
      end
      t = {height = math.max(8, left)}
      for k, v in pairs(popts) do t[k] = v end
    end
    plotmod.plot(termobj or obj, t)
    print()
    used = used + (t.height or screen_rows() - 1) + 1
  end
  if o.plot and not plotmod.have_gnuplot() then    -- said once; the rest of the study runs
    if not warned_gnuplot then io.stderr:write(plotmod.missing_gnuplot, "\n") end
    warned_gnuplot = true
  elseif o.plot then
    local t = {}      -- popts with out: the caller's table is left as it was
    for k, v in pairs(popts) do t[k] = v end
    t.out = o.plot .. "/" .. name .. "." .. o.fmt
    plotmod.plot(obj, t)
    print("wrote " .. t.out)
  end
end

-- A progress line on stderr: only on a terminal, and only once the loop has
-- run for half a second (quick loops show nothing).  Call with i = 1 .. n.
-- The bar is railvib.progress's, the one the sweep draws too.
local progress_tty, progress_bar
function study.progress(i, n, what)
  if progress_tty == nil then progress_tty = isatty(2) end
  if not progress_tty then return end
  if i <= 1 or not progress_bar then progress_bar = progress.new(what) end
  if not progress_bar then return end
  progress_bar:update(i / n)
  if i >= n then progress_bar:done() progress_bar = nil end
end

---------------------------------------------------------------- the model

-- The names the paper uses for the carbody points.
study.points = plotmod.point_names

-- Speeds and stiffnesses of the paper's sweeps (smaller with --quick).
function study.grid(o)
  if o.quick then
    return {10, 200, 10}, {10e6, 20e6, 5e6}
  end
  return {10, 200, 1}, {10e6, 20e6, 1e6}
end

-- A list {from, to, step} -> the values, as the sweep makes them: the
-- binding's own grid (core._grid: rvl_nsamples and rvl_fillgrid).
function study.values(r)
  return core._grid(r[1], r[2], r[3])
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
  errors.raise("study.row: no combination of the sweep matches")
end

---------------------------------------------------------------- the paper

-- What the paper publishes (Dumitriu & Apostol 2023; railvib-model(7),
-- VALIDATION, and the rest of its text).  Lists over ktr follow study.paper.ktr (10, 15, 20 MN/m).
study.paper = {
  speeds = {160, 180, 200},
  ktr = {10e6, 15e6, 20e6},
  -- Figure 6, 200 km/h: the PSD peaks the text names [Hz]; in the middle of the
  -- carbody without a rod (bogie pitch: ktr 10), above bogie 1 without a rod and
  -- with ktr = 10, 15, 20
  fig6_peaks = {bounce = 1.17, bogie_bounce = 6.65, bending = 8, bogie_pitch = 9.63,
                pitch_none = 1.46, pitch = {1.72, 1.81, 1.89}},
  -- Figure 6, middle, 200 km/h: increase of the PSD [%] at 8 Hz, damped rod vs
  -- none, for each ktr; at 9.63 Hz, ktr 20 vs 10 ("approximately")
  fig6_8hz = {43.34, 115.29, 154.95},
  fig6_963 = 400,
  -- Figure 7, ktr 20, 200 km/h: increase of the PSD without rod damping [%]
  fig7 = {{at = "middle", f = 8, pct = 3.3}, {at = "middle", f = 9.63, pct = 11.8},
          {at = "bogie1", f = 1.89, pct = 4.7}},
  -- Figure 8, 200 km/h: the largest increase of the PSD without rod damping
  -- over ktr [%] and the ktr where it lies; (a) middle, 8 Hz, (b) middle,
  -- 9.63 Hz, (c) above bogie 1, the carbody-pitch peak
  fig8 = {{diagram = "a", ctr = 25e3, pct = 10.2, ktr = 10e6},
          {diagram = "a", ctr = 50e3, pct = 13.2, ktr = 11e6},
          {diagram = "b", ctr = 25e3, pct = 12, ktr = 19e6},
          {diagram = "b", ctr = 50e3, pct = 21.8, ktr = 20e6},
          {diagram = "c", ctr = 50e3, pct = 12.36, ktr = 10e6}},
  -- Figures 9 and 10, middle: increase of the PSD from ktr 10 to 20 [%]
  fig9_10 = {{f = 8, speed = 121, pct = 19}, {f = 8, speed = 158, pct = 28.8},
             {f = 9.63, speed = 147, pct = 432.8}, {f = 9.63, speed = 190, pct = 422.7}},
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
  -- Figures 13 and 17, ktr 20: increase of RMS and NMV without rod damping
  -- [%] [point][speed]; Figures 14 and 18: its largest value over speed
  -- (Figure 18: "almost")
  fig13 = {middle = {[180] = 6.9}, bogie1 = {[180] = 2.81}},
  fig14 = {middle = {value = 8.9}, bogie1 = {value = 2.9}},
  fig17 = {middle = {[160] = 5.6, [180] = 3.3, [200] = 3.1},
           bogie1 = {[160] = 4.2, [180] = 5.3, [200] = 1.95}},
  fig18 = {middle = {value = 10, note = "approximately"},
           bogie1 = {value = 6, note = "approximately"}},
}

-- The highest point of the carbody-pitch peak above bogie 1 (Figure 8 (c)):
-- its PSD and frequency.
function study.pitch_peak(v, speed)
  local s = v:psd{speed = speed, at = "bogie1", band = {1, 3}, df = 0.005}
  local p = study.peak(s, "carbody pitch", 1.8)
  return p.psd, p.f
end

-- Tables 2 and 3 beside railvib's: the increase of RMS (Table 2) and NMV
-- (Table 3) due to the rod, damped vs none, from one sweep at the paper's
-- speeds and stiffnesses.  what: "rms", "nmv_paper" or a list of them.
-- Returns {table2 = entries, table3 = ...} (those asked for) and the sweep
-- result; the entries in the paper's order (point, speed, ktr), each
-- {what, at, speed, ktr, i (its index), none, damped (the measure), paper,
-- ours (the increase in %)} and study.compare's diff, rel, far, mark.
function study.paper_tables(what)
  local whats = type(what) == "table" and what or {what}
  local P, points = study.paper, {"middle", "bogie1"}
  local t = vehicle():sweep{speed = {values = P.speeds}, case = {values = {"none", "damped"}},
                            ktr = {values = P.ktr}, at = points, what = whats}
  local out = {}
  for _, w in ipairs(whats) do
    local name = w == "rms" and "table2" or "table3"
    local list = {}
    for _, at in ipairs(points) do
      local none, damped = study.row(t, w, at, {case = "none"}), {}
      for i, ktr in ipairs(P.ktr) do damped[i] = study.row(t, w, at, {case = "damped", ktr = ktr}) end
      for j, speed in ipairs(P.speeds) do
        for i, ktr in ipairs(P.ktr) do
          local e = {what = w, at = at, speed = speed, ktr = ktr, i = i, none = none[j],
                     damped = damped[i][j], paper = P[name][at][speed][i],
                     ours = study.pct(damped[i][j], none[j])}
          e.diff, e.rel, e.far, e.mark = study.compare(e.paper, e.ours, "pct")
          list[#list + 1] = e
        end
      end
    end
    out[name] = list
  end
  return out, t
end

return study

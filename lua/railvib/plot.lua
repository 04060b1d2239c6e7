--[[
railvib.plot -- curves in the terminal (Unicode braille) and to files (gnuplot).

  plot(obj [, opts]) -> string      draws in the terminal, returns the drawing
  plot(obj, {out = "f.png"}) -> path  writes PNG, SVG or PDF through gnuplot

obj is one of
  a spectrum (v:psd{...}), or a list of spectra (a curve family with a legend);
  an frf (v:frf{...}: its magnitude) or a list of them;
  a sweep result (v:sweep{...}): one curve per combination over speed
    (opts.at and opts.what choose the point and the quantity, default the first);
  a row of numbers (t.rms.middle[1]) or several (t.rms.middle), x from opts.x
    (e.g. t.speed), labels from opts.labels; the axes read "x" (or "index")
    and "value" unless opts.xlabel, opts.ylabel name them;
  plain data {x = {...}, y = {...}, label = "...", color = "black"} or a list of such
    (color: a gnuplot colour name or "#rrggbb", for files).
opts (all optional)
  width, height    size in characters (default: the terminal, else 80x24)
  log              true or "y": logarithmic y (default for spectra); false: linear
  xlim, ylim       {lo, hi}
  title, xlabel, ylabel, legend (false: none), peaks (false: no peak markers)
  color            ANSI colours (default: when printing to a terminal)
  print            false: only return the drawing
  out              file name ending in .png, .svg or .pdf (needs gnuplot)
  x, label, labels for rows of numbers: their x values and legend texts
  size             {w, h} of the file in pixels (default 1000x600)
  points           true: mark the data points in files (few, measured values)

Also used by railvib.animate and railvib.study: M.width(s) (display columns),
M.term_size(), M.isatty(fd), M.shq(s) (a shell word), M.point_names,
M.figure(obj, opts) (the curves a plot would draw), M.format,
M.missing_gnuplot (the message), M._canvas (the braille canvas).
]]

local M = {}

local floor, ceil, abs, log10 = math.floor, math.ceil, math.abs,
  function(x) return math.log(x, 10) end

---------------------------------------------------------------- inputs

-- Indexing that never raises: userdata objects may error on unknown keys.
local function field(o, k)
  local ok, v = pcall(function() return o[k] end)
  if ok then return v end
  return nil
end

local function length(o)
  local ok, n = pcall(function() return #o end)
  if ok and type(n) == "number" then return n end
  return 0
end

local function indexable(o)
  local t = type(o)
  return t == "table" or t == "userdata"
end

local function is_spectrum(o)
  return indexable(o) and field(o, "psd") ~= nil and field(o, "f") ~= nil
end

local function is_frf(o)
  return indexable(o) and field(o, "mag") ~= nil and field(o, "f") ~= nil
    and field(o, "psd") == nil
end

local function is_data(o)
  return type(o) == "table" and type(o.y) == "table"
end

local function is_sweep(o)
  return indexable(o) and type(field(o, "speed")) == "table"
    and field(o, "combos") ~= nil and field(o, "what") ~= nil
end

-- The carbody points as the paper names them.
local point_names = {
  middle = "middle of the carbody",
  bogie1 = "above bogie 1",
  bogie2 = "above bogie 2",
}
M.point_names = point_names

local function point_text(at, x)
  if type(at) == "string" then return point_names[at] or at end
  if type(at) == "number" then return string.format("x = %g m", at) end
  if type(x) == "number" then return string.format("x = %g m", x) end
  return nil
end

-- Readable value of a swept parameter, in the unit people use for it.
local units = {
  ktr = {1e6, "MN/m"}, kps = {1e6, "MN/m"}, kss = {1e6, "MN/m"}, kmc = {1e6, "MN/m"},
  ctr = {1e3, "kN·s/m"}, cps = {1e3, "kN·s/m"}, css = {1e3, "kN·s/m"}, cmc = {1e3, "kN·s/m"},
  mc = {1e3, "t"}, mb = {1e3, "t"}, fc = {1, "Hz"}, lc = {1, "m"}, ac = {1, "m"},
  ab = {1, "m"}, hc = {1, "m"}, hb = {1, "m"}, speed = {1, "km/h"},
}

function M.param_text(name, value)
  if type(value) ~= "number" then return string.format("%s", value) end
  local u = units[name]
  if u then return string.format("%s=%g %s", name, value / u[1], u[2]) end
  return string.format("%s=%g", name, value)
end

local function spectrum_label(s)
  local l = field(s, "label")
  if type(l) == "string" then return l end
  local c = field(s, "case")
  return c and tostring(c) or "spectrum"
end

-- The list of the peaks of spectrum s as plain tables, or {}.
local function spectrum_peaks(s)
  local pk = field(s, "peaks")
  if type(pk) ~= "function" and not (indexable(pk) and getmetatable(pk)) then
    return {}
  end
  local ok, list = pcall(pk, s)
  if not ok or not indexable(list) then return {} end
  local out = {}
  for i = 1, length(list) do
    local p = list[i]
    local f, h = field(p, "f"), field(p, "psd")
    if type(f) == "number" and type(h) == "number" then
      out[#out + 1] = {f = f, psd = h, mode = field(p, "mode")}
    end
  end
  return out
end

-- The point of a spectrum or FRF in words: s.point is the point as given.
local function spectrum_point(s)
  return point_text(field(s, "point"), field(s, "x"))
end

local function from_spectrum(s)
  local f, p, n = field(s, "f"), field(s, "psd"), length(s)
  if n == 0 then n = length(f) end
  local x, y = {}, {}
  for i = 1, n do x[i], y[i] = f[i], p[i] end
  return {x = x, y = y, label = spectrum_label(s), peaks = spectrum_peaks(s)}
end

local function numbers(t, what)
  if type(t) ~= "table" then
    error(string.format("plot: %s: expected a list of numbers, got %s", what, type(t)), 0)
  end
  local out = {}
  for i = 1, #t do
    local v = t[i]
    if type(v) ~= "number" then
      error(string.format("plot: %s[%d]: expected a number, got %s", what, i, type(v)), 0)
    end
    out[i] = v
  end
  return out
end

local function from_data(d, i)
  local y = numbers(d.y, i and ("data " .. i .. ".y") or "y")
  local x
  if d.x ~= nil then x = numbers(d.x, i and ("data " .. i .. ".x") or "x")
  else x = {} for j = 1, #y do x[j] = j end end
  if #x ~= #y then
    error(string.format("plot: x and y differ in length (%d and %d)", #x, #y), 0)
  end
  local color = type(d.color) == "string" and d.color:match("^[#%w]+$") and d.color or nil
  return {x = x, y = y, label = d.label and tostring(d.label) or nil, color = color}
end

local what_labels = {
  rms = "RMS acceleration [m/s²]",
  nmv = "comfort index NMV",
}

local function from_sweep(t, opts)
  local ats, whats = field(t, "at") or {}, field(t, "what") or {}
  local at = opts.at
  if at == nil then at = ats[1] end
  local what = opts.what or whats[1] or "rms"
  local res = field(t, what)
  if type(res) ~= "table" or res[at] == nil then
    error(string.format("plot: sweep has no %s at %s", tostring(what), tostring(at)), 0)
  end
  local speed, combos = field(t, "speed"), field(t, "combos") or {}
  local params = field(t, "params") or {}
  local fig = {series = {}, xlabel = "velocity [km/h]",
               ylabel = what_labels[what] or what, log = false}
  fig.title = string.format("%s, %s", what == "nmv" and "Ride comfort index"
    or what == "rms" and "RMS of acceleration" or what, point_text(at) or "")
  local rows, x = res[at], numbers(speed, "speed")
  for k = 1, #rows do
    local parts = {}
    for _, name in ipairs(params) do
      if combos[k] and combos[k][name] ~= nil then
        parts[#parts + 1] = M.param_text(name, combos[k][name])
      end
    end
    local label = #parts > 0 and table.concat(parts, ", ") or nil
    fig.series[k] = {x = x, y = numbers(rows[k], what), label = label}
  end
  return fig
end

-- "PSD of carbody acceleration, 200 km/h, middle of the carbody": what, and
-- the speed sp and point at (words) when known.
local function sampled_title(what, sp, at)
  return what .. " of carbody acceleration"
    .. (type(sp) == "number" and string.format(", %g km/h", sp) or "")
    .. (at and (", " .. at) or "")
end

-- Turn whatever was given into {series = {{x, y, label, peaks}}, labels}.
function M.figure(obj, opts)
  opts = opts or {}
  local fig
  if is_spectrum(obj) then
    fig = {series = {from_spectrum(obj)}, log = true,
           title = sampled_title("PSD", field(obj, "speed"), spectrum_point(obj))}
  elseif is_frf(obj) or (type(obj) == "table" and #obj > 0 and is_frf(obj[1])) then
    local list = is_frf(obj) and {obj} or obj
    fig = {series = {}, log = true, xlabel = "frequency [Hz]",
           ylabel = "|H| of acceleration [(m/s²)/m]"}
    for i, h in ipairs(list) do
      if not is_frf(h) then
        error(string.format("plot: item %d: expected an frf, got %s", i, type(h)), 0)
      end
      local f, m, n = field(h, "f"), field(h, "mag"), length(h)
      local x, y = {}, {}
      for j = 1, n do x[j], y[j] = f[j], m[j] end
      fig.series[i] = {x = x, y = y, label = spectrum_label(h)}
    end
    fig.title = sampled_title("FRF", field(list[1], "speed"), spectrum_point(list[1]))
  elseif is_sweep(obj) then
    fig = from_sweep(obj, opts)
  elseif is_data(obj) then
    fig = {series = {from_data(obj)}, log = false, title = nil}
  elseif type(obj) == "table" and #obj > 0 and is_spectrum(obj[1]) then
    fig = {series = {}, log = true}
    local sp, at = field(obj[1], "speed"), spectrum_point(obj[1])
    for i = 1, #obj do
      if not is_spectrum(obj[i]) then
        error(string.format("plot: item %d: expected a spectrum, got %s", i, type(obj[i])), 0)
      end
      fig.series[i] = from_spectrum(obj[i])
      if field(obj[i], "speed") ~= sp then sp = nil end
      if spectrum_point(obj[i]) ~= at then at = nil end
    end
    fig.title = sampled_title("PSD", sp, at)
  elseif type(obj) == "table" and #obj > 0 and type(obj[1]) == "number" then
    -- a row of numbers, e.g. t.rms.middle[1] of a sweep (x: opts.x, e.g. t.speed)
    if type(opts.x) ~= "table" and opts.x ~= nil then
      error("plot: option 'x': expected a list of numbers, got " .. type(opts.x), 0)
    end
    fig = {series = {from_data({y = obj, x = opts.x, label = opts.label})}, log = false,
           xlabel = opts.x and "x" or "index", ylabel = "value"}   -- options xlabel, ylabel name them
  elseif type(obj) == "table" and #obj > 0 and type(obj[1]) == "table"
         and type(obj[1][1]) == "number" and obj[1].y == nil then
    fig = {series = {}, log = false,                 -- several rows: t.rms.middle
           xlabel = type(opts.x) == "table" and "x" or "index", ylabel = "value"}
    for i = 1, #obj do
      fig.series[i] = from_data({y = obj[i], x = opts.x,
        label = type(opts.labels) == "table" and opts.labels[i] ~= nil
          and tostring(opts.labels[i]) or ("row " .. i)}, i)
    end
  elseif type(obj) == "table" and #obj > 0 and is_data(obj[1]) then
    fig = {series = {}, log = false}
    for i = 1, #obj do
      if not is_data(obj[i]) then
        error(string.format("plot: item %d: expected {x=, y=}, got %s", i, type(obj[i])), 0)
      end
      fig.series[i] = from_data(obj[i], i)
    end
  else
    error("plot: expected a spectrum, a list of spectra, a sweep result, "
      .. "or data {x = {...}, y = {...}}, got " .. type(obj), 0)
  end
  if fig.log == true and fig.xlabel == nil then   -- spectra
    fig.xlabel = "frequency [Hz]"
    fig.ylabel = "PSD of acceleration [(m/s²)²·s/rad]"
  end
  for _, k in ipairs({"title", "xlabel", "ylabel"}) do
    local v = opts[k]
    if v ~= nil and v ~= false and type(v) ~= "string" then
      error(string.format("plot: option '%s': expected a string (or false: none), got %s",
        k, type(v)), 0)
    end
    if v ~= nil then fig[k] = v or nil end
  end
  if opts.log ~= nil then
    if opts.log ~= true and opts.log ~= false and opts.log ~= "y" then
      error(string.format("plot: option 'log': expected true, \"y\" or false, got %s",
        tostring(opts.log)), 0)
    end
    fig.log = opts.log and true or false
  end
  if opts.peaks == false then
    for _, s in ipairs(fig.series) do s.peaks = nil end
  end
  return fig
end

---------------------------------------------------------------- numbers

local function nicenum(x, round)
  local e = floor(log10(x))
  local f = x / 10 ^ e
  local nf
  if round then
    nf = f < 1.5 and 1 or f < 3 and 2 or f < 7 and 5 or 10
  else
    nf = f <= 1 and 1 or f <= 2 and 2 or f <= 5 and 5 or 10
  end
  return nf * 10 ^ e
end

-- About n nice ticks covering [lo, hi]; loose = widen the range to ticks.
local function linticks(lo, hi, n, loose)
  if hi <= lo then hi = lo + (lo ~= 0 and abs(lo) * 0.1 or 1) lo = lo - (hi - lo) end
  local step = nicenum(nicenum(hi - lo, false) / math.max(n - 1, 1), true)
  if loose then
    lo, hi = floor(lo / step + 1e-9) * step, ceil(hi / step - 1e-9) * step
  end
  local t, v = {}, ceil(lo / step - 1e-9)
  while v * step <= hi + step * 1e-9 do
    local x = v * step
    if abs(x) < step * 1e-9 then x = 0 end
    t[#t + 1] = x
    v = v + 1
  end
  return lo, hi, t, step
end

local function fmt_num(v, step)
  if v == 0 then return "0" end
  local s
  if abs(v) >= 1e5 or (step and step < 1e-4) or (not step and abs(v) < 1e-3) then
    s = string.format("%.3g", v):gsub("e([-+])0*(%d)", function(sg, d)
      return "e" .. (sg == "-" and "-" or "") .. d end)
  else
    local d = step and math.max(0, -floor(log10(step) + 1e-9)) or 3
    s = string.format("%." .. d .. "f", v)
    if not step then s = s:gsub("%.?0+$", "") end
  end
  if s == "-0" then s = "0" end
  return s
end
M.format = fmt_num

local function fmt_pow(k)
  if k >= 0 and k <= 3 then return fmt_num(10 ^ k, 1) end
  return "1e" .. k
end

-- The peaks worth marking: within the x range, at least 1 % of the highest,
-- one label where several curves peak at about the same place.
local function select_peaks(fig, xlo, xhi, ylog)
  local list = {}
  for i, s in ipairs(fig.series) do
    if s.peaks and #s.peaks > 0 and (i == 1 or #fig.series <= 4) then
      local top = 0
      for _, p in ipairs(s.peaks) do
        if p.f >= xlo and p.f <= xhi and p.psd > top then top = p.psd end
      end
      for _, p in ipairs(s.peaks) do
        if p.f >= xlo and p.f <= xhi and p.psd >= top * 1e-2 and p.psd > 0 then
          list[#list + 1] = {f = p.f, psd = p.psd, mode = p.mode, series = i}
        end
      end
    end
  end
  table.sort(list, function(a, b) return a.psd > b.psd end)
  local kept = {}
  for _, p in ipairs(list) do
    local near = false
    for _, q in ipairs(kept) do
      local dy = ylog and abs(log10(p.psd / q.psd)) or abs(p.psd - q.psd) / math.max(q.psd, 1e-300)
      if abs(p.f - q.f) < 0.03 * (xhi - xlo) and dy < 0.5 then near = true break end
    end
    if not near then kept[#kept + 1] = p end
  end
  return kept
end

---------------------------------------------------------------- terminal size

local function tonum(s)
  local n = tonumber(s)
  if n and n >= 1 and n == floor(n) then return n end
  return nil
end

function M.term_size()
  local cols, lines = tonum(os.getenv("COLUMNS")), tonum(os.getenv("LINES"))
  if not (cols and lines) then
    local ok, out = pcall(function()
      local p = io.popen("stty size 2>/dev/null </dev/tty", "r")
      if not p then return nil end
      local s = p:read("a")
      p:close()
      return s
    end)
    if ok and out then
      local l, c = out:match("^(%d+)%s+(%d+)")
      lines, cols = lines or tonum(l), cols or tonum(c)
    end
  end
  return cols or 80, lines or 24
end

-- Display width of a string: code points, escape sequences not counted.
-- (Everything plot draws is one column per code point.)
function M.width(s)
  s = s:gsub("\27%[[%d;?]*[A-Za-z]", "")
  return utf8.len(s) or #s
end

local function pad(s, w)
  local n = M.width(s)
  if n >= w then return s end
  return s .. string.rep(" ", w - n)
end

-- Cut s to at most w columns.
local function cut(s, w)
  if M.width(s) <= w then return s end
  local out, n = {}, 0
  for _, c in utf8.codes(s) do
    if n >= w then break end
    out[#out + 1] = utf8.char(c)
    n = n + 1
  end
  return table.concat(out)
end

-- Is file descriptor fd a terminal that can show more than plain text?
function M.isatty(fd)
  return (os.getenv("TERM") or "dumb") ~= "dumb" and os.execute("test -t " .. fd) == true
end

---------------------------------------------------------------- canvas

-- Braille cell: 2 dots wide, 4 high; bit of the dot at (col, row).
local dotbit = {[0] = {[0] = 0x01, 0x02, 0x04, 0x40}, [1] = {[0] = 0x08, 0x10, 0x20, 0x80}}

local palette = {34, 31, 32, 35, 36, 33, 94, 91, 92, 95, 96, 93}

local markers = "123456789abcdefghijklmnopqrstuvwxyz"

local function canvas(cols, rows)
  local c = {cols = cols, rows = rows, dw = 2 * cols, dh = 4 * rows,
             bits = {}, color = {}, text = {}, textcolor = {}}
  for r = 1, rows do c.bits[r], c.color[r], c.text[r], c.textcolor[r] = {}, {}, {}, {} end
  return c
end

local function setdot(c, x, y, color)
  if x < 0 or y < 0 or x >= c.dw or y >= c.dh then return end
  local col, row = floor(x / 2) + 1, floor(y / 4) + 1
  c.bits[row][col] = (c.bits[row][col] or 0) | dotbit[x % 2][y % 4]
  c.color[row][col] = color
end

-- Clip the segment to the dot rectangle (Liang-Barsky), then plot it.
local function segment(c, x0, y0, x1, y1, color)
  local t0, t1, dx, dy = 0, 1, x1 - x0, y1 - y0
  local xmax, ymax = c.dw - 1 + 0.49, c.dh - 1 + 0.49
  for _, pq in ipairs({{-dx, x0 + 0.49}, {dx, xmax - x0}, {-dy, y0 + 0.49}, {dy, ymax - y0}}) do
    local p, q = pq[1], pq[2]
    if p == 0 then
      if q < 0 then return end
    else
      local r = q / p
      if p < 0 then if r > t1 then return elseif r > t0 then t0 = r end
      else if r < t0 then return elseif r < t1 then t1 = r end end
    end
  end
  local ax, ay = x0 + t0 * dx, y0 + t0 * dy
  local bx, by = x0 + t1 * dx, y0 + t1 * dy
  local n = math.max(abs(floor(bx + 0.5) - floor(ax + 0.5)), abs(floor(by + 0.5) - floor(ay + 0.5)), 1)
  for i = 0, n do
    local t = i / n
    setdot(c, floor(ax + t * (bx - ax) + 0.5), floor(ay + t * (by - ay) + 0.5), color)
  end
end

local function puttext(c, row, col, s, color, force)
  if not (row >= 1 and row <= c.rows) then return false end    -- NaN too
  local chars = {}
  for _, cp in utf8.codes(s) do chars[#chars + 1] = utf8.char(cp) end
  if not (col >= 1 and col + #chars - 1 <= c.cols) then return false end
  if not force then
    for i = 0, #chars - 1 do
      if c.text[row][col + i] or c.bits[row][col + i] then return false end
    end
  end
  for i, ch in ipairs(chars) do
    c.text[row][col + i - 1], c.textcolor[row][col + i - 1] = ch, color
  end
  return true
end

local function esc(code, s, on)
  if not on or not code then return s end
  return "\27[" .. code .. "m" .. s .. "\27[0m"
end

local function canvas_row(c, r, colored)
  local out, run, runcolor = {}, {}, nil
  local function flush()
    if #run > 0 then out[#out + 1] = esc(runcolor, table.concat(run), colored) end
    run = {}
  end
  for col = 1, c.cols do
    local ch, color = c.text[r][col], nil
    if ch then
      color = c.textcolor[r][col]
    else
      local b = c.bits[r][col]
      if b then ch, color = utf8.char(0x2800 + b), c.color[r][col] else ch = " " end
    end
    if color ~= runcolor and ch ~= " " then flush() runcolor = color end
    run[#run + 1] = ch
  end
  flush()
  return table.concat(out)
end
M._canvas = {new = canvas, segment = segment, text = puttext, row = canvas_row,
             setdot = setdot}

---------------------------------------------------------------- axes

local function ranges(fig, opts)
  local xlo, xhi, ylo, yhi = math.huge, -math.huge, math.huge, -math.huge
  local xl, yl = opts.xlim, opts.ylim
  for _, s in ipairs(fig.series) do
    for i = 1, #s.x do
      local x, y = s.x[i], s.y[i]
      if x == x and y == y and abs(x) < math.huge and abs(y) < math.huge then
        if x < xlo then xlo = x end
        if x > xhi then xhi = x end
        local inx = not xl or (x >= xl[1] and x <= xl[2])
        if inx and (not fig.log or y > 0) then
          if y < ylo then ylo = y end
          if y > yhi then yhi = y end
        end
      end
    end
  end
  if xl then xlo, xhi = xl[1], xl[2] end
  if xlo > xhi then xlo, xhi = 0, 1 end
  if ylo > yhi then
    if fig.log then ylo, yhi = 1e-6, 1 else ylo, yhi = 0, 1 end
  end
  if fig.log then
    ylo, yhi = log10(ylo), log10(yhi)
    -- a spectrum starts at zero: keep the six decades below its highest point
    if ylo < yhi - 6 then ylo = yhi - 6 end
  elseif ylo > 0 and ylo < 0.4 * yhi then
    ylo = 0         -- levels of a positive quantity read best from zero
  end
  if yl then
    ylo, yhi = yl[1], yl[2]
    if fig.log then
      if ylo <= 0 or yhi <= 0 then
        error("plot: option 'ylim': a log axis needs limits > 0", 0)
      end
      ylo, yhi = log10(ylo), log10(yhi)
    end
  end
  return xlo, xhi, ylo, yhi
end

local function check_lim(opts, name)
  local l = opts[name]
  if l == nil then return end
  if type(l) ~= "table" or type(l[1]) ~= "number" or type(l[2]) ~= "number"
     or not (l[2] > l[1]) or abs(l[1]) == math.huge or abs(l[2]) == math.huge then
    error(string.format("plot: option '%s': expected {lo, hi}, finite, lo < hi, got %s",
      name, type(l) == "table" and ("{" .. tostring(l[1]) .. ", " .. tostring(l[2]) .. "}")
      or tostring(l)), 0)
  end
end

-- A log axis bound (log10 units) on 1, 2 or 5 times a power of ten: the
-- largest at most l (up = false) or the smallest at least l (up = true).
local function nice125(l, up)
  local k = floor(l)
  local m = 10 ^ (l - k)
  local f
  if up then f = m <= 1 + 1e-9 and 1 or m <= 2 + 1e-9 and 2 or m <= 5 + 1e-9 and 5 or 10
  else f = m >= 10 - 1e-9 and 10 or m >= 5 - 1e-9 and 5 or m >= 2 - 1e-9 and 2 or 1 end
  return k + log10(f)
end

local function fmt_125(v)            -- 2e-2, 5e-3; 1, 2, 5, 10 ... plainly
  local k = floor(log10(v) + 1e-9)
  local m = floor(v / 10 ^ k + 0.5)
  if k >= 0 and k <= 3 then return fmt_num(m * 10 ^ k, 1) end
  return m .. "e" .. k
end

-- y ticks: positions (in axis units: log10 when log) and labels.
local function yticks(fig, lo, hi, n, explicit)
  local t = {}
  if fig.log then
    if not explicit then
      -- whole decades for data spanning many (a spectrum), else close to the
      -- data on 1-2-5 bounds (an RMS over speed between 0.01 and 0.16 gets
      -- 1e-2 ... 2e-1, not 1e-3 ... 1)
      if hi - lo >= 3 then
        lo, hi = floor(lo + 1e-9), ceil(hi - 1e-9)
      else
        lo, hi = nice125(lo, false), nice125(hi, true)
        if hi - lo < log10(2) then hi = lo + log10(2) end
      end
    end
    if hi - lo >= 1.5 then
      local stride = math.max(1, ceil((floor(hi + 1e-9) - ceil(lo - 1e-9) + 1) / n))
      for k = ceil(lo - 1e-9), floor(hi + 1e-9) do
        if (k - ceil(lo - 1e-9)) % stride == 0 then t[#t + 1] = {k, fmt_pow(k)} end
      end
      -- few decades: 2 and 5 times them too, while there is room
      if stride == 1 and #t * 3 <= n then
        for k = floor(lo) , ceil(hi) do
          for _, m in ipairs({2, 5}) do
            local l = k + log10(m)
            if l >= lo - 1e-9 and l <= hi + 1e-9 then t[#t + 1] = {l, fmt_125(m * 10 ^ k)} end
          end
        end
      elseif stride == 1 and #t < n then
        for k = floor(lo), ceil(hi) do         -- the bounds themselves, labelled
          for _, l in ipairs({lo, hi}) do
            if abs(l - k - log10(2)) < 1e-9 or abs(l - k - log10(5)) < 1e-9 then
              t[#t + 1] = {l, fmt_125(10 ^ l)}
            end
          end
        end
      end
    else
      local _, _, vals, step = linticks(10 ^ lo, 10 ^ hi, n, false)
      for _, v in ipairs(vals) do
        if v > 0 then t[#t + 1] = {log10(v), fmt_num(v, step)} end
      end
    end
  else
    local vals, step
    if explicit then vals, step = select(3, linticks(lo, hi, n, false))
    else lo, hi, vals, step = linticks(lo, hi, n, true) end
    for _, v in ipairs(vals) do t[#t + 1] = {v, fmt_num(v, step)} end
  end
  return lo, hi, t
end

---------------------------------------------------------------- terminal

local function terminal(fig, opts)
  local W, H = opts.width, opts.height
  if W == nil or H == nil then
    local c, l = M.term_size()
    if (W == nil and c < 30) or (H == nil and l < 9) then
      error(string.format("plot: the terminal (%dx%d) is too small for a plot (30x9 at least); "
        .. "give the options width and height", c, l), 0)
    end
    W, H = W or math.min(c, 1000), H or math.min(l - 1, 500)
  end
  for _, k in ipairs({"width", "height"}) do
    local v = k == "width" and W or H
    local lo, hi = k == "width" and 30 or 8, k == "width" and 1000 or 500
    if type(v) ~= "number" or v ~= floor(v) or v < lo or v > hi then
      error(string.format("plot: option '%s': expected an integer in [%d, %d], got %s",
        k, lo, hi, tostring(v)), 0)
    end
  end
  local colored = opts.color
  if colored == nil then
    colored = opts.print ~= false and os.getenv("NO_COLOR") == nil and M.isatty(1)
  end

  local xlo, xhi, ylo, yhi = ranges(fig, opts)
  local nser = #fig.series
  local multi = nser > 1
  -- legend entries
  local entries = {}
  if opts.legend ~= false then
    for i, s in ipairs(fig.series) do
      if s.label or multi then
        local mk = multi and markers:sub(i, i) or "⠶"
        entries[#entries + 1] = {esc(palette[(i - 1) % #palette + 1], mk, colored)
          .. " " .. (s.label or ("series " .. i)), i}
      end
    end
  end
  local legend = {}
  do
    local line = ""
    for _, e in ipairs(entries) do
      local txt = cut(e[1], W)
      if line ~= "" and M.width(line) + 3 + M.width(txt) > W then
        legend[#legend + 1] = line
        line = ""
      end
      line = line == "" and txt or (line .. "   " .. txt)
    end
    if line ~= "" then legend[#legend + 1] = line end
  end
  -- peaks of the spectra that have them, highest first
  local peaklist = select_peaks(fig, xlo, xhi, fig.log)
  -- One curve: a line names the peaks marked on it -- exactly those (the
  -- markers are chosen below, on the canvas; here only its line is kept).
  local peakline
  if nser == 1 and #peaklist > 0 then peakline = "▼ peaks [Hz]: " end
  -- the text of that line for the peaks in list (highest first): every
  -- frequency, and the modes' names of the highest ones as far as they fit
  -- in W; nil if not even the frequencies fit
  local function peaktext(list)
    local named = {}
    local function build()
      local sorted = {}
      for i, p in ipairs(list) do sorted[i] = p end
      table.sort(sorted, function(a, b) return a.f < b.f end)
      local parts = {}
      for i, p in ipairs(sorted) do
        parts[i] = fmt_num(p.f, 0.01) .. (named[p] and (" " .. tostring(p.mode)) or "")
      end
      local line = "▼ peaks [Hz]: " .. table.concat(parts, ", ")
      return M.width(line) <= W and line or nil
    end
    local line = build()
    if not line then return nil end
    for _, p in ipairs(list) do
      if p.mode then
        named[p] = true
        local more = build()
        if more then line = more else named[p] = nil end
      end
    end
    return line
  end

  -- vertical budget
  local head = {}
  local title, ylabel = fig.title, fig.ylabel
  if title and ylabel and M.width(title) + M.width(ylabel) + 4 <= W then
    head[1] = ylabel .. string.rep(" ", W - M.width(title) - M.width(ylabel)) .. title
  else
    if title and H >= 14 then head[#head + 1] = cut(title, W) end
    if ylabel then head[#head + 1] = cut(ylabel, W) end
  end
  local foot = 2 + (fig.xlabel and 1 or 0)
  local tail = {}
  for _, l in ipairs(legend) do tail[#tail + 1] = l end
  if peakline then tail[#tail + 1] = peakline end
  local ph = H - #head - foot - #tail
  while ph < 4 and #tail > 0 do table.remove(tail) ph = ph + 1 end
  while ph < 4 and #head > 0 do table.remove(head, 1) ph = ph + 1 end
  if ph < 4 and fig.xlabel then foot = foot - 1 ph = ph + 1 end
  if ph < 3 then error("plot: too little height for a plot", 0) end

  -- y ticks and the left margin
  local yl, yh, yt = yticks(fig, ylo, yhi, math.max(2, floor(ph / 3) + 1), opts.ylim ~= nil)
  ylo, yhi = yl, yh
  local lw = 0
  for _, t in ipairs(yt) do lw = math.max(lw, M.width(t[2])) end
  local pw = W - lw - 1 - 2      -- label, axis, right margin for the last x label
  if pw < 10 then error("plot: too little width for a plot", 0) end
  local c = canvas(pw, ph)

  local function dx(x) return (x - xlo) / (xhi - xlo) * (c.dw - 1) end
  local function dy(y)
    if fig.log then
      if y <= 0 then return nil end
      y = log10(y)
    end
    return (1 - (y - ylo) / (yhi - ylo)) * (c.dh - 1)
  end

  for i, s in ipairs(fig.series) do
    local color = palette[(i - 1) % #palette + 1]
    local px, py
    for j = 1, #s.x do
      local x, y = dx(s.x[j]), dy(s.y[j])
      if y and y == y and x == x and abs(y) < math.huge and abs(x) < math.huge then
        if px then segment(c, px, py, x, y, color)
        else segment(c, x, y, x, y, color) end
        px, py = x, y
      else
        px, py = nil, nil
      end
    end
  end
  -- markers on the curves of a family, spread so they do not collide
  if multi and opts.legend ~= false then
    for i, s in ipairs(fig.series) do
      local color = palette[(i - 1) % #palette + 1]
      for k = 0, 2 do
        local frac = (k + i / (nser + 1)) / 3
        local xt = xlo + frac * (xhi - xlo)
        -- the sample nearest xt
        local best, bd
        for j = 1, #s.x do
          local d = abs(s.x[j] - xt)
          if not bd or d < bd then best, bd = j, d end
        end
        local y = best and dy(s.y[best])
        if y and y >= 0 and y <= c.dh - 1 then
          puttext(c, floor(y / 4) + 1, floor(dx(s.x[best]) / 2) + 1,
            markers:sub(i, i), color, true)
        end
      end
    end
  end
  -- peak markers with their frequency: only where marker and label fit with
  -- a blank cell between them and any other text (at 40x12 they would run
  -- together), and on one curve only as many as its peak line can name
  local drawn = {}
  local function textfree(r, from, to)
    for k = math.max(from, 1), math.min(to, c.cols) do
      if c.text[r][k] then return false end
    end
    return true
  end
  for _, p in ipairs(peaklist) do
    if #drawn >= (peakline and 6 or 8) then break end
    local x, y = dx(p.f), dy(p.psd)
    if y and y >= 0 and y <= c.dh - 1 then
      local col, row = floor(x / 2) + 1, floor(y / 4) + 1
      local r = row - 1
      if r < 1 then r = row end
      local lab = fmt_num(p.f, 0.01)
      local n = M.width(lab)
      local start                                   -- the label's first column
      if textfree(r, col - 1, col + n + 1) and col + n <= c.cols then start = col + 1
      elseif textfree(r, col - n - 1, col + 1) and col - n >= 1 then start = col - n end
      local ok = start ~= nil
      if ok then
        for k = start, start + n - 1 do            -- the label on a blank cell only
          if c.bits[r][k] then ok = false break end
        end
      end
      if ok and peakline then
        drawn[#drawn + 1] = p
        ok = peaktext(drawn) ~= nil
        drawn[#drawn] = nil
      end
      if ok then
        local color = palette[(p.series - 1) % #palette + 1]
        puttext(c, r, col, "▼", color, true)
        puttext(c, r, start, lab, color, true)
        drawn[#drawn + 1] = p
      end
    end
  end
  if peakline then
    local text = #drawn > 0 and peaktext(drawn) or nil
    for i, l in ipairs(tail) do
      if l == peakline then
        if text then tail[i] = text else table.remove(tail, i) end
        break
      end
    end
  end

  -- assemble
  local lines = {}
  for _, h in ipairs(head) do lines[#lines + 1] = h end
  local tickrow = {}
  for _, t in ipairs(yt) do
    local r = floor((1 - (t[1] - ylo) / (yhi - ylo)) * (c.dh - 1) / 4 + 1e-9) + 1
    if r >= 1 and r <= ph and not tickrow[r] then tickrow[r] = t[2] end
  end
  for r = 1, ph do
    local lab = tickrow[r]
    local left = lab and (string.rep(" ", lw - M.width(lab)) .. lab .. "┤")
      or (string.rep(" ", lw) .. "│")
    lines[#lines + 1] = left .. canvas_row(c, r, colored)
  end
  -- x axis and its ticks
  local _, _, xt, xstep = linticks(xlo, xhi, math.max(2, floor(pw / 10)), false)
  local axis = {}
  for i = 1, pw do axis[i] = "─" end
  local labels = {}
  for i = 1, W do labels[i] = " " end
  local lastend = 0
  for _, v in ipairs(xt) do
    local col = floor(dx(v) / 2) + 1
    if col >= 1 and col <= pw then
      axis[col] = "┬"
      local lab = fmt_num(v, xstep)
      local n = M.width(lab)
      local start = lw + 1 + col - floor(n / 2)     -- 1-based column in the line
      if start < 1 then start = 1 end
      if start + n - 1 > W then start = W - n + 1 end
      if start > lastend + 1 then
        local k = 0
        for _, cp in utf8.codes(lab) do labels[start + k] = utf8.char(cp) k = k + 1 end
        lastend = start + n - 1
      end
    end
  end
  lines[#lines + 1] = string.rep(" ", lw) .. "└" .. table.concat(axis)
  lines[#lines + 1] = (table.concat(labels):gsub("%s+$", ""))
  if foot >= 3 and fig.xlabel then
    local xl = cut(fig.xlabel, W)
    local n = M.width(xl)
    lines[#lines + 1] = string.rep(" ", math.max(0, lw + 1 + floor((pw - n) / 2))) .. xl
  end
  for _, l in ipairs(tail) do lines[#lines + 1] = l end
  for i, l in ipairs(lines) do
    lines[i] = l:gsub("%s+$", "")
  end
  return table.concat(lines, "\n") .. "\n"
end

---------------------------------------------------------------- files

-- a shell single-quoted word
local function shq(s) return "'" .. s:gsub("'", "'\\''") .. "'" end
M.shq = shq
local function gq(s)  -- a gnuplot double-quoted string
  return '"' .. tostring(s):gsub('\\', '\\\\'):gsub('"', '\\"') .. '"'
end
local function gsq(s) return "'" .. s:gsub("'", "''") .. "'" end

local terminals   -- gnuplot's terminals, asked once

local function have_gnuplot()
  return os.execute("command -v gnuplot >/dev/null 2>&1") == true
end

local function gnuplot_has(term)
  if not terminals then
    terminals = {}
    local p = io.popen("echo 'set terminal' | gnuplot 2>&1", "r")
    if p then
      for line in p:lines() do
        local name = line:match("^%s*(%S+)%s")
        if name then terminals[name] = true end
      end
      p:close()
    end
  end
  return terminals[term] == true
end

M.missing_gnuplot = "plot: gnuplot is not installed, so PNG/SVG/PDF files cannot be "
  .. "written; install it with: apt-get install gnuplot-nox "
  .. "(plot without 'out' draws in the terminal)"

local function file_plot(fig, opts)
  local out = opts.out
  if type(out) ~= "string" or out == "" then
    error("plot: option 'out': expected a file name, got " .. tostring(out), 0)
  end
  local ext = out:match("%.(%w+)$")
  ext = ext and ext:lower()
  if ext ~= "png" and ext ~= "svg" and ext ~= "pdf" then
    error(string.format("plot: option 'out': expected a name ending in .png, .svg or .pdf, got %q", out), 0)
  end
  if not have_gnuplot() then error(M.missing_gnuplot, 0) end
  local size = opts.size or {1000, 600}
  if type(size) ~= "table" or type(size[1]) ~= "number" or type(size[2]) ~= "number"
     or size[1] < 100 or size[2] < 100 then
    error("plot: option 'size': expected {width, height} in pixels (>= 100)", 0)
  end
  local term
  if ext == "png" then
    if gnuplot_has("pngcairo") then
      term = string.format("pngcairo size %d,%d enhanced font 'Sans,11'", size[1], size[2])
    else
      term = string.format("png size %d,%d enhanced", size[1], size[2])
    end
  elseif ext == "svg" then
    term = string.format("svg size %d,%d dynamic enhanced font 'Sans,11'", size[1], size[2])
  else
    if not gnuplot_has("pdfcairo") then
      error("plot: this gnuplot has no pdfcairo terminal; write .png or .svg instead", 0)
    end
    term = string.format("pdfcairo size %gcm,%gcm enhanced font 'Sans,10'",
      size[1] / 40, size[2] / 40)
  end

  local tmpout = string.format("%s.tmp%d%04d", out, os.time() % 100000, math.random(0, 9999))
  do   -- the folder must take the file: say so plainly, before gnuplot does
    local f, err = io.open(tmpout, "wb")
    if not f then error("plot: cannot write " .. out .. ": " .. tostring(err):gsub("^[^:]*: ", ""), 0) end
    f:close()
  end
  local data, script, errf = os.tmpname(), os.tmpname(), os.tmpname()
  local function cleanup()
    os.remove(data) os.remove(script) os.remove(errf) os.remove(tmpout)
  end
  local ok, err = pcall(function()
    local d = assert(io.open(data, "w"))
    local blocks = {}
    for i, s in ipairs(fig.series) do
      local n = 0
      d:write("# ", (s.label or ("series " .. i)):gsub("\n", " "), "\n")
      for j = 1, #s.x do
        local x, y = s.x[j], s.y[j]
        if x == x and y == y and (not fig.log or y > 0) then
          d:write(string.format("%.17g %.17g\n", x, y))
          n = n + 1
        end
      end
      if n == 0 then d:write("nan nan\n") end
      d:write("\n\n")
      blocks[#blocks + 1] = i - 1
    end
    d:close()
    local g = {}
    g[#g + 1] = "set encoding utf8"
    g[#g + 1] = "set terminal " .. term
    g[#g + 1] = "set output " .. gsq(tmpout)
    if fig.title then g[#g + 1] = "set title " .. gq(fig.title) .. " noenhanced" end
    if fig.xlabel then g[#g + 1] = "set xlabel " .. gq(fig.xlabel) .. " noenhanced" end
    if fig.ylabel then g[#g + 1] = "set ylabel " .. gq(fig.ylabel) .. " noenhanced" end
    g[#g + 1] = "set grid"
    local nser = #fig.series
    local xlo, xhi, ylo, yhi = ranges(fig, opts)
    -- the key goes in the upper corner the curves leave free, else outside
    local ya, yb = ylo, yhi        -- the y range as gnuplot will draw it
    if fig.log and not opts.ylim then ya, yb = floor(ylo + 1e-9), ceil(yhi - 1e-9) + log10(1.5) end
    local function height(a, b)    -- highest point over x in [a, b], 0..1 of the y range
      local top = 0
      for _, s in ipairs(fig.series) do
        for j = 1, #s.x do
          local x, y = s.x[j], s.y[j]
          if x >= a and x <= b and y == y and (not fig.log or y > 0) then
            local v = fig.log and log10(y) or y
            top = math.max(top, (v - ya) / (yb - ya))
          end
        end
      end
      return top
    end
    local w = xhi - xlo
    local left, right = height(xlo, xlo + 0.35 * w), height(xhi - 0.35 * w, xhi)
    local room = 1 - (0.06 + 0.03 * nser)          -- below the key
    if nser > 6 or math.min(left, right) > room then
      g[#g + 1] = "set key outside right top box noenhanced"
    else
      g[#g + 1] = string.format("set key %s top box opaque noenhanced",
        left < right and "left" or "right")
    end
    -- gnuplot's eight line colours, or for a longer family a gradient
    local function color(i)
      local own = fig.series[i].color
      if own then return string.format("rgb '%s'", own) end
      if nser <= 8 then return tostring(i) end
      local t = (i - 1) / (nser - 1)
      local r = math.floor(255 * math.min(1, 1.8 * t) + 0.5)
      local gg = math.floor(160 * (1 - abs(2 * t - 1)) + 0.5)
      local b = math.floor(255 * math.min(1, 1.8 * (1 - t)) + 0.5)
      return string.format("rgb '#%02x%02x%02x'", r, gg, b)
    end
    g[#g + 1] = "set mxtics"
    if fig.log then
      g[#g + 1] = "set logscale y"
      g[#g + 1] = "set format y '10^{%L}'"
    end
    g[#g + 1] = string.format("set xrange [%.17g:%.17g]", xlo, xhi)
    if opts.ylim then     -- as given, as the terminal plot draws them
      g[#g + 1] = string.format("set yrange [%.17g:%.17g]", opts.ylim[1], opts.ylim[2])
    elseif fig.log then   -- whole decades, room above for the peak labels
      g[#g + 1] = string.format("set yrange [%.17g:%.17g]", 10 ^ ya, 10 ^ yb)
    elseif ylo == 0 then
      g[#g + 1] = "set yrange [0:*]"
    end
    for nl, p in ipairs(select_peaks(fig, xlo, xhi, fig.log)) do
      if nl > 12 then break end
      g[#g + 1] = string.format(
        "set label %d %s at %.17g,%.17g point pt 7 ps 0.6 lc %s offset 0.6,0.6 font ',9' noenhanced",
        nl, gq(fmt_num(p.f, 0.01) .. " Hz"), p.f, p.psd, color(p.series))
    end
    local parts = {}
    for i, s in ipairs(fig.series) do
      parts[#parts + 1] = string.format("%s index %d using 1:2 with %s lw 2 lc %s %s",
        i == 1 and gsq(data) or "''", blocks[i], opts.points and "linespoints pt 7 ps 0.8" or "lines",
        color(i), s.label and ("title " .. gq(s.label) .. " noenhanced") or "notitle")
    end
    g[#g + 1] = "plot " .. table.concat(parts, ", \\\n     ")
    g[#g + 1] = "set output"
    local f = assert(io.open(script, "w"))
    f:write(table.concat(g, "\n"), "\n")
    f:close()
    local okx = os.execute("gnuplot " .. shq(script) .. " >/dev/null 2>" .. shq(errf))
    local msg = ""
    local ef = io.open(errf, "r")
    if ef then msg = ef:read("a") ef:close() end
    local o = io.open(tmpout, "rb")
    local size_ok = o and o:seek("end") > 0
    if o then o:close() end
    if okx ~= true or not size_ok then
      error("plot: gnuplot failed to write " .. out .. (msg ~= "" and (": " .. msg:gsub("%s+$", "")) or ""), 0)
    end
    local rok, rerr = os.rename(tmpout, out)
    if not rok then error("plot: cannot write " .. out .. ": " .. tostring(rerr), 0) end
  end)
  cleanup()
  if not ok then error(err, 0) end
  return out
end

---------------------------------------------------------------- entry point

function M.plot(obj, opts)
  if opts ~= nil and type(opts) ~= "table" then
    error("plot: options: expected a table, got " .. type(opts), 0)
  end
  opts = opts or {}
  check_lim(opts, "xlim")
  check_lim(opts, "ylim")
  local fig = M.figure(obj, opts)
  if opts.out ~= nil then return file_plot(fig, opts) end
  local s = terminal(fig, opts)
  if opts.print ~= false then
    io.write(s)
    io.flush()
    M.shown = s
  end
  return s
end

-- Help topics (help "plot", help(plot), help "studies").
if type(railvib) == "table" and type(railvib.addhelp) == "function" then
  railvib.addhelp("plot", [[draw spectra, sweeps and data in the terminal or to a file
plot(s)                     a spectrum: log y, peaks marked and named
plot({s1, s2, s3})          a family of spectra, with a legend
plot(t, {at = "bogie1", what = "nmv"})   a sweep: one curve per combination
plot({x = {...}, y = {...}, label = "..."})  your own data (or a list of such)
plot(s, {out = "fig6a.png"})  a file through gnuplot: .png, .svg or .pdf
Options: width, height (default: the terminal), log (true/false), xlim, ylim
({lo, hi}), title, xlabel, ylabel, legend = false, peaks = false, color,
print = false (only return the drawing), size = {w, h} (pixels, files).
The drawing is returned as a string.  Files need gnuplot (apt-get install
gnuplot-nox); the terminal plot needs nothing.
Example:
  v = vehicle()
  plot({vehicle{case = "none"}:psd{speed = 200}, v:psd{speed = 200}}, {xlim = {0, 20}})]],
    M.plot)
  railvib.addhelp("studies", [[the paper's figures and tables as scripts (scripts/*.lua)
railvib scripts/default.lua    three rod cases at 160-200 km/h, Tables 2 and 3
railvib scripts/paper.lua      every number of the paper beside railvib's
railvib scripts/fig06_07.lua   PSD at 200 km/h (also fig08, fig09_10,
                               fig11_14 with Table 2, fig15_18 with Table 3)
railvib scripts/tour.lua       a walk through the model, step by step
Each takes --csv DIR (data), --plot DIR (figures; --svg, --pdf), --quick.
They use the public API only: read them, copy them, change them.
Example:
  railvib scripts/fig11_14.lua --csv out --plot out]])
end

-- At the prompt, `plot(s)` has drawn already: the REPL must not print the
-- returned drawing a second time.  The REPL prints results through
-- railvib.repl_print; let it skip exactly the drawing just shown.
if type(railvib) == "table" and type(railvib.repl_print) == "function" then
  local print_results = railvib.repl_print
  railvib.repl_print = function(...)
    local shown = M.shown
    M.shown = nil
    if select("#", ...) == 1 and shown ~= nil and rawequal((...), shown) then return end
    return print_results(...)
  end
end

return M

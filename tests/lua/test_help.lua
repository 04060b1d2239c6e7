-- help(), the parameter docs, the pretty printer and the railvib table.
local T = dofile("tests/lua/tap.lua")
local H = require "railvib.help"
local pretty = railvib.pretty

-- the railvib table and the globals
T.is(type(vehicle), "function", "global vehicle")
T.is(type(help), "function", "global help")
T.ok(type(plot) == "function" or (type(plot) == "table" and getmetatable(plot)), "global plot")
T.is(rawequal(require "railvib", railvib), true, "require 'railvib' is the global")
T.ok(type(railvib.version) == "string" and railvib.version:match("^%d+%.%d+"), "railvib.version")
for _, k in ipairs{"case", "at", "track", "what"} do
  T.ok(type(railvib.enums[k]) == "table" and #railvib.enums[k] >= 2, "railvib.enums." .. k)
end
T.is(table.concat(railvib.enums.case, " "), "none damped undamped", "enums.case")
T.is(table.concat(railvib.enums.at, " "), "middle bogie1 bogie2", "enums.at")
T.is(type(railvib.repl_print), "function", "railvib.repl_print")
T.is(type(railvib.vehicle_methods), "table", "railvib.vehicle_methods")
for _, k in ipairs{"ha", "hb", "hab", "track_psd", "comfort", "paramdoc", "paraminfo", "shape"} do
  T.is(type(railvib[k]), "function", "railvib." .. k)
end
T.is(railvib._writefile, nil, "internals stay out of railvib")

-- help: topics, parameters, function values
T.ok(H.text():find('help "topic" explains one', 1, true), "help() lists the topics")
for _, name in ipairs{"vehicle", "params", "copy", "set", "case", "modes", "rms", "nmv", "psd",
                      "spectrum", "peaks", "frf", "sweep", "speed", "at", "track", "band", "df",
                      "what", "filters", "track_psd", "comfort", "paramdoc"} do
  local text = H.text(name)
  T.ok(text and text:find("Example:", 1, true), "help '" .. name .. "' has an example")
  T.ok(H.text():find(name, 1, true), "help() lists " .. name)
end
for _, p in ipairs(railvib.paraminfo()) do
  local text = H.text(p.name)
  T.ok(text and text:find(p.symbol, 1, true) and text:find(p.unit, 1, true) and
       text:find(p.meaning, 1, true), "help '" .. p.name .. "': symbol, unit, meaning")
end
T.ok(H.text("hb"):find("bogie", 1, true) and H.text("hb"):find("filters", 1, true),
     "help 'hb': the parameter, and where the filter is")
T.ok(H.text("ha"):find("railvib.ha(f)", 1, true), "help 'ha' shows the filters")
local v = vehicle()
for _, m in ipairs{"rms", "nmv", "psd", "frf", "sweep", "modes", "params", "copy", "set"} do
  T.is(H.text(v[m]), H.text(m), "help(v." .. m .. ")")
end
T.is(H.text(railvib.hab), H.text("filters"), "help(railvib.hab)")
T.is(H.text(vehicle), H.text("vehicle"), "help(vehicle)")
T.is(H.text(v), H.text("vehicle"), "help(v)")
T.is(H.text(v:psd{speed = 100, df = 1}), H.text("spectrum"), "help(s)")
T.is(H.text(v:modes()), H.text("modes"), "help(modes list)")
T.is(H.text(v:sweep{speed = 100}), H.text("sweep"), "help(sweep result)")
-- plot.lua and animate.lua register their own topics (and install v:animate)
for _, name in ipairs{"plot", "animate", "studies"} do
  T.ok(H.text(name) and H.text(name):find("Example:", 1, true), "help '" .. name .. "' has an example")
end
T.is(H.text(plot), H.text("plot"), "help(plot)")
T.is(type(v.animate), "function", "v:animate is installed")
T.is(H.text(v.animate), H.text("animate"), "help(v.animate)")
T.ok(not H.text("plot"):find("Also used by", 1, true), "help 'plot' is the topic, not plot.lua's comment")
local none, msg = H.text("nvm")
T.ok(none == nil and msg:find('no topic "nvm"', 1, true) and msg:find('did you mean "nmv"', 1, true),
     "help 'nvm': near miss")
T.ok(select(2, H.text(print)):find("no topic for this function", 1, true), "help(print)")
railvib.addhelp("mything", "my thing\nExample:\n  x", print)
T.ok(H.text("mything"):find("my thing", 1, true) and H.text(print) == H.text("mything"), "addhelp")
T.err(function() railvib.addhelp(1) end, "addhelp: expected", "addhelp(1)")

-- paramdoc
do
  local info = railvib.paraminfo()
  local md = railvib.paramdoc("markdown")
  T.ok(md:find("^| name | symbol | unit | default | allowed | meaning |\n|---|"), "markdown head")
  T.is(select(2, md:gsub("\n", "")), #info + 2, "markdown: one row per parameter")
  local man = railvib.paramdoc("man")
  T.is(select(2, man:gsub("\n%.TP\n", "")) + (man:find("^%.TP\n") and 1 or 0), #info, "man: one .TP each")
  local ok = true
  for _, p in ipairs(info) do
    if not md:find("| `" .. p.name .. "` | `" .. p.symbol .. "` | " .. p.unit, 1, true) then ok = false end
    if not man:find(".B " .. p.name .. "\n", 1, true) then ok = false end
  end
  T.ok(ok, "every parameter in both formats")
  T.ok(not man:find("\n[^.\n][^\n]*\n%.B"), "man: entries are .TP/.B/text")
  T.ok(railvib.paramdoc("text"):find("ktr", 1, true), "text format")
  T.err(function() railvib.paramdoc("html") end, [[paramdoc: expected "man", "markdown" or "text", got "html"]],
        "paramdoc(html)")
  if os.execute("command -v mandoc >/dev/null 2>&1") then
    local path = T.tmp .. "/p.1"
    local f = io.open(path, "w")
    f:write(".TH P 1 2026-01-01\n.SH NAME\np \\- p\n.SH DESCRIPTION\n", man)
    f:close()
    local out = io.popen("mandoc -Tlint -W warning '" .. path .. "' 2>&1"):read("a")
    T.ok(not out:find("WARNING") and not out:find("ERROR"), "man text is mandoc-clean", out)
  end
end

-- the pretty printer
local f = pretty.format
T.is(f(1), "1", "integer")
T.is(f(1.5), "1.5", "float")
T.is(f("x"), "x", "a top-level string is raw")
T.is(f({"x"}), '{"x"}', "nested strings quoted")
T.is(f({1, 2, 3}), "{1, 2, 3}", "arrays compact")
T.is(f({b = 1, a = 2, [1] = "z"}), '{"z", a = 2, b = 1}', "sorted keys after the array")
T.is(f({["a b"] = 1, [2.5] = 2, [true] = 3}), '{[2.5] = 2, ["a b"] = 1, [true] = 3}', "other keys bracketed")
T.is(f({["end"] = 1}), '{["end"] = 1}', "keywords bracketed")
local cyc = {}
cyc.self = cyc
T.ok(f(cyc):find("<cycle: table:", 1, true), "cycles")
local deep = {{{{{1}}}}}
T.is(f(deep), "{{{{...}}}}", "depth-limited")
T.is(f(deep, {depth = 10}), "{{{{{1}}}}}", "depth option")
local long = {}
for i = 1, 100 do long[i] = i end
T.ok(f(long):find("... (40 more)", 1, true), "long tables truncated")
T.ok(f(long):find("\n"), "long tables wrap")
T.is(f(setmetatable({}, {__tostring = function() return "custom" end})), "custom", "__tostring used")
T.ok(f(setmetatable({1}, {__tostring = function() error("boom") end})):find("{1}"),
     "a failing __tostring falls back")
T.ok(f(setmetatable({}, {__index = function() error("boom") end, __pairs = function() error("x") end}))
     == "{}", "__index and __pairs not run")
T.is(f(v), tostring(v), "a vehicle prints as its constructor")
T.is(f({0 / 0, math.huge}), "{" .. tostring(0 / 0) .. ", inf}", "nan and inf")
T.ok(f({[{}] = 1, [{}] = 2}):find("%[{}%] = "), "table keys")
T.ok(f({"a\nb"}) == '{"a\\nb"}', "escapes")
do
  local cols = pretty.columns({{a = 1, b = "x"}, {a = 22, b = "yy"}},
                              {{key = "a", title = "A"}, {key = "b", title = "B"}})
  T.is(cols, " A  B\n--  --\n 1  x\n22  yy", "columns align")
end

-- What each built-in spectrum rests on (formula, coefficients, convention,
-- their sources, which convention is assumed), the conventions a user's
-- spectrum declares (converted once: RMS ratios exact), and the FRA
-- classes' speed limits (a warning once a class, silenced by a switch).
local T = dofile("tests/lua/tap.lua")
local sqrt, pi = math.sqrt, math.pi

---------------------------------------------------------------- the built-ins

do
  for _, t in ipairs(railvib.tracks()) do
    local ok = type(t.formula) == "string" and #t.formula > 10 and type(t.coef) == "number"
      and type(t.source) == "string" and #t.source > 10 and type(t.convention) == "string"
      and type(t.convention_source) == "string" and #t.convention_source > 10
      and type(t.convention_assumed) == "boolean"
    T.ok(ok, t.name .. ": formula, coefficient, convention and their sources")
  end
  local function assumed(name) return railvib.track(name).convention_assumed end
  T.ok(not assumed("good") and not assumed("poor") and not assumed("fra3"),
       "the paper's and the FRA conventions rest on their sources")
  T.ok(assumed("german-low") and assumed("german-high"), "the German spectra's is assumed")
  T.ok(railvib.track("german-low").convention_source:find("sqrt(pi)", 1, true) ~= nil,
       "and says what a one-sided reading would do")
  -- a one-sided reading is S = pi A ...: the RMS sqrt(pi) higher, as it says
  local v = vehicle()
  local g = railvib.track("german-low")
  T.close(v:rms{speed = 200, track = {A = g.A, convention = "one-sided"}} /
          v:rms{speed = 200, track = "german-low"}, sqrt(pi), 1e-12,
          "german-low read one-sided: RMS sqrt(pi) times")
  -- the limits: 15, 30, 60, 80, 90, 110 mph, 1 mph = 1.609344 km/h exactly
  local mph = {15, 30, 60, 80, 90, 110}
  for i, m in ipairs(mph) do
    local t = railvib.track("fra" .. i)
    T.ok(t.vmax_mph == m and t.vmax == m * 1.609344 and t.vmax_source:find("213.9", 1, true),
         string.format("fra%d: %d mph = %.4f km/h (49 CFR 213.9)", i, m, m * 1.609344))
  end
  T.is(railvib.track("good").vmax, nil, "the ORE spectra carry no speed limit")
  -- railvib-model(7) quotes the limits in km/h and the one-sided factor: as computed
  local man = assert(io.open("man/railvib-model.7")):read("a"):gsub("\\%-", "-"):gsub("%s+", " ")
  local kmh = {}
  for i = 1, 6 do kmh[i] = string.format("%.2f", railvib.track("fra" .. i).vmax) end
  local quoted = table.concat(kmh, ", ", 1, 5) .. " and " .. kmh[6] .. " km/h"
  T.ok(man:find(quoted, 1, true), "railvib-model(7): the limits in km/h", quoted)
  quoted = string.format("sr\\(*p = %.3f times higher", sqrt(pi))
  T.ok(man:find(quoted, 1, true), "railvib-model(7): the one-sided reading's factor", quoted)
end

---------------------------------------------------------------- declared conventions
-- S = k S_user(Omega / u) / u: k = 1, pi, 2 pi (railvib's, one-sided,
-- two-sided); u = 1 (rad/m) or 2 pi (cycles/m).  Responses are linear in
-- S, so the RMS ratios are sqrt of those factors, exactly.

do
  local v = vehicle()
  local good = railvib.track("good")
  local S = function(O) return good:psd(O) end
  local ref = v:rms{speed = 200, track = S}
  local function r(spec) return v:rms{speed = 200, track = spec} / ref end
  T.close(r{S = S}, 1, 1e-14, "{S = f}: railvib's convention by default")
  T.close(r{S = S, convention = "railvib"}, 1, 1e-14, "convention = \"railvib\"")
  T.close(r{S = S, convention = "one-sided"}, sqrt(pi), 1e-12, "one-sided: RMS sqrt(pi) times")
  T.close(r{S = S, convention = "two-sided"}, sqrt(2 * pi), 1e-12,
          "two-sided: RMS sqrt(2 pi) times")
  -- per cycles/m: a one-sided Sn(n) = 2 S(2 pi n) is railvib's S (S = Sn/2)
  T.close(r{S = function(n) return 2 * S(2 * pi * n) end, convention = "one-sided",
            unit = "cycles/m"}, 1, 1e-9, "one-sided per cycles/m: S = Sn/2 at Omega = 2 pi n")
  T.close(r{S = function(n) return S(2 * pi * n) end, convention = "two-sided",
            unit = "cycles/m"}, 1, 1e-9, "two-sided per cycles/m: S = S2n at Omega = 2 pi n")
  -- the closed form, in cycles/m: A 2/(2 pi)^2, Oc/(2 pi), Or/(2 pi) one-sided is "good"
  local k = 2 * pi
  T.close(v:rms{speed = 200, track = {A = 2 * good.A / k ^ 2, Oc = good.Oc / k, Or = good.Or / k,
                                      convention = "one-sided", unit = "cycles/m"}} /
          v:rms{speed = 200}, 1, 1e-12, "{A, Oc, Or} per cycles/m, one-sided: the same track")
  T.close(v:rms{speed = 200, track = {A = good.A, convention = "two-sided"}} / v:rms{speed = 200},
          sqrt(2 * pi), 1e-12, "{A =} two-sided: RMS sqrt(2 pi) times")
  -- samples: converted once, where they are read
  local Om, Ss, n = {}, {}, {}
  for i = 1, 500 do
    Om[i] = 10 ^ (-3 + i * 0.01)
    Ss[i] = S(Om[i])
    n[i] = Om[i] / k
  end
  local sref = v:rms{speed = 200, track = {Omega = Om, S = Ss}}
  T.close(v:rms{speed = 200, track = {Omega = Om, S = Ss, convention = "one-sided"}} / sref,
          sqrt(pi), 1e-12, "samples, one-sided: RMS sqrt(pi) times")
  local Sn = {}
  for i = 1, 500 do Sn[i] = 2 * Ss[i] end
  local sn = railvib.track{Omega = n, S = Sn, convention = "one-sided", unit = "cycles/m"}
  T.close(v:rms{speed = 200, track = sn} / sref, 1, 1e-12,
          "samples per cycles/m, one-sided: the same track")
  T.close(sn:psd(1), railvib.track{Omega = Om, S = Ss}:psd(1), 1e-12,
          "the object holds the converted spectrum")
  T.ok(sn.convention:find("one-sided", 1, true) and sn.convention:find("cycles/m", 1, true),
       "and says what was declared: " .. sn.convention)
  T.ok(railvib.track(S).convention:find("railvib's", 1, true), "a bare function: railvib's")
  T.err(function() v:rms{speed = 200, track = {S = S, convention = "one-side"}} end,
        {"convention", "did you mean 'one-sided'", "railvib, one-sided, two-sided"},
        "a misspelt convention")
  T.err(function() v:rms{speed = 200, track = {S = S, unit = "Hz"}} end,
        {"unit", "rad/m, cycles/m"}, "an unknown unit")
  T.err(function() v:rms{speed = 200, track = {convention = "one-sided"}} end,
        {"option 'track'", "needs the spectrum"}, "a convention alone")
  T.err(function() v:rms{speed = 200, track = {S = 3}} end, {"option 'track'", "Omega"},
        "S neither a list nor a function")
end

---------------------------------------------------------------- speed limits

do
  local v = vehicle()
  local got, default = {}, railvib.warnings.sink
  T.is(type(default), "function", "railvib.warnings.sink: a function by default (stderr)")
  railvib.warnings.sink = function(msg) got[#got + 1] = msg end
  local a = v:nmv{speed = 300, track = "fra5"}
  T.is(#got, 1, "v:nmv above fra5's limit warns")
  T.ok(got[1] and got[1]:find('track "fra5" (US FRA class 5) is for passenger trains up to 90 '
       .. 'mph (144.8 km/h); 300 km/h is beyond it', 1, true), "naming the class and its limit",
       got[1])
  T.ok(a > 0, "and answers: a warning, not an error")
  v:rms{speed = 250, track = "fra5"}
  T.is(#got, 1, "once a class in a session")
  v:rms{speed = 128, track = "fra4"}
  T.is(#got, 1, "at or below the limit (fra4: 128.7 km/h): nothing")
  v:sweep{speed = {100, 140, 20}, track = "fra4"}
  T.ok(#got == 2 and got[2]:find('"fra4"', 1, true) and got[2]:find("140 km/h", 1, true),
       "v:sweep: its fastest speed", got[2])
  v:simulate{speed = 80, track = "fra2", duration = 2}
  T.ok(#got == 3 and got[3]:find('"fra2"', 1, true), "v:simulate warns too", got[3])
  v:optimize{vary = {ctr = {0, 2e6}}, speed = {40, 60, 10}, track = "fra1", maxevals = 3}
  T.ok(#got == 4 and got[4]:find('"fra1"', 1, true), "an objective's speeds warn", got[4])
  railvib.warnings.track_speed = false
  v:rms{speed = 300, track = "fra6"}
  T.is(#got, 4, "railvib.warnings.track_speed = false silences it")
  railvib.warnings.track_speed = true
  railvib.warnings.sink = function(msg) error("as an error: " .. msg, 0) end
  T.err(function() v:rms{speed = 300, track = "fra6"} end, {"as an error", '"fra6"'},
        "a sink that raises makes it an error")
  railvib.warnings.sink = nil
  T.ok(pcall(v.rms, v, {speed = 300, track = "fra3"}), "sink = nil: the warning goes nowhere")
  -- a profile realised from a class keeps its limit; a profile of samples has none
  railvib.warnings._warned = nil
  got = {}
  railvib.warnings.sink = function(msg) got[#got + 1] = msg end
  local p = railvib.track("fra4"):realise{length = 200, dx = 0.5, seed = 1}
  v:simulate{speed = 100, track = p}
  T.is(#got, 0, "v:simulate on a realisation of fra4 within its limit: nothing")
  v:simulate{speed = 160, track = p}
  T.ok(#got == 1 and got[1]:find('"fra4"', 1, true) and got[1]:find("160 km/h", 1, true),
       "v:simulate on a realisation of fra4 above its limit warns", got[1])
  v:simulate{speed = 300, track = railvib.profile{x = p.x, z = p.z}}
  T.is(#got, 1, "a profile of samples has no class to warn of")
  railvib.warnings._warned = nil
  v:simulate{speed = 160, track = p:window{from = 10, to = 150}}
  T.ok(#got == 2 and got[2]:find('"fra4"', 1, true), "a window of it keeps the class", got[2])
  railvib.warnings._warned = nil
  v:simulate{speed = 160, track = p + railvib.profile.event{shape = "cosine", length = 5,
                                                            depth = 0.01, at = 50}}
  T.ok(#got == 3 and got[3]:find('"fra4"', 1, true), "and so does it with an event", got[3])
  railvib.warnings.sink = default
end

-- tests/lua/tap.lua -- a small TAP producer for the Lua-level tests.
-- Lines are unnumbered ("ok - name"); tests/lua.t adds the plan.
local T = {}

T.quick = (os.getenv("RAILVIB_QUICK") or "") ~= "" and os.getenv("RAILVIB_QUICK") ~= "0"
T.tmp = os.getenv("RAILVIB_TMP") or os.tmpname():match("^(.*)/") or "/tmp"
T.failed = 0

local function diag(s)
  for line in (tostring(s) .. "\n"):gmatch("([^\n]*)\n") do io.write("#   ", line, "\n") end
end
T.diag = diag

function T.ok(cond, name, why)
  name = tostring(name):gsub("\n", " ")
  io.write(cond and "ok - " or "not ok - ", name, "\n")
  if not cond then
    T.failed = T.failed + 1
    if why then diag(why) end
  end
  return cond
end

function T.is(got, want, name)
  return T.ok(got == want, name, string.format("got %s, want %s", tostring(got), tostring(want)))
end

-- |got - want| <= rel * |want| (or abs when want is 0)
function T.close(got, want, rel, name)
  local ok = type(got) == "number" and math.abs(got - want) <= rel * math.max(math.abs(want), 1e-300)
  return T.ok(ok, name, string.format("got %.10g, want %.10g (rel %.3g)", tonumber(got) or 0 / 0,
                                      want, type(got) == "number" and math.abs(got / want - 1) or 0 / 0))
end

function T.near(got, want, abs, name)
  local ok = type(got) == "number" and math.abs(got - want) <= abs
  return T.ok(ok, name, string.format("got %.10g, want %.10g (+- %g)", tonumber(got) or 0 / 0, want, abs))
end

-- f(...) must fail with a string message containing every given piece (plain text)
function T.err(f, pieces, name)
  local ok, msg = pcall(f)
  if ok then return T.ok(false, name, "no error") end
  if type(msg) ~= "string" then return T.ok(false, name, "error is a " .. type(msg)) end
  if type(pieces) == "string" then pieces = {pieces} end
  for _, p in ipairs(pieces) do
    if not msg:find(p, 1, true) then
      return T.ok(false, name, "message: " .. msg .. "\nlacks: " .. p)
    end
  end
  return T.ok(true, name)
end

-- the value f returns, or a failing test
function T.run(f, name)
  local ok, v = pcall(f)
  if not ok then T.ok(false, name, v) return nil end
  return v
end

-- A CSV's text without its header of "# key: value" lines (rvl_csv.h), and
-- those lines as a table.
function T.csvbody(s)
  local meta = {}
  s = s or ""
  while s:sub(1, 1) == "#" do
    local line, rest = s:match("^([^\n]*)\n?(.*)$")
    local k, v = line:match("^# ([^:]+): (.*)$")
    if k then meta[k] = v end
    s = rest
  end
  return s, meta
end

function T.readfile(path)
  local f = io.open(path, "rb")
  if not f then return nil end
  local s = f:read("a")
  f:close()
  return s
end

-- Write text to path (whole, binary); the path.
function T.writefile(path, text)
  local f = assert(io.open(path, "wb"))
  f:write(text)
  f:close()
  return path
end

-- This process's id, for a test that sends it SIGINT (kill -INT), or nil
-- and the reason to skip: no /proc/self, no kill, or SIGINT ignored since
-- the start (a background job, nohup: the program then leaves it ignored,
-- and the signal would do nothing).
function T.killable()
  local pid = (T.readfile("/proc/self/stat") or ""):match("^(%d+)")
  local ign = (T.readfile("/proc/self/status") or ""):match("SigIgn:%s*(%x+)")
  if not pid or not ign then return nil, "no /proc/self/stat or status" end
  if tonumber(ign:sub(-1), 16) & 2 ~= 0 then   -- bit 1: signal 2, SIGINT
    return nil, "SIGINT is ignored (the suite was started in the background or by nohup)"
  end
  if not os.execute("command -v kill >/dev/null 2>&1") then return nil, "no kill command" end
  return pid
end

-- a skipped test, with its reason
function T.skip(why) return T.ok(true, "# SKIP " .. tostring(why)) end

return T

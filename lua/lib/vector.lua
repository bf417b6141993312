-- Vector: the 3-vector utility of the VESVISION-v3 scripts (seed Table 6), preloaded by vesvision
-- before a model script runs (also `require "vector"` returns the Vector table).
--
--   v = Vector.new({x, y, z})  or  Vector.new(x, y, z)
--   v[1], v[2], v[3]           components (a Vector is a plain array with a metatable, so it can
--                              be passed wherever the API wants a 3-vector)
--   a + b, a - b, -a           between vectors
--   s * a, a * s, a / s        with a scalar s
--   a == b, #a, tostring(a)
--   Normalise(a), DotProduct(a, b), CrossProduct(a, b), Norm(a)   globals, as the seed uses them
-- Every wrong use (a vector of the wrong length, a non-numeric component, a vector added to a
-- number, division by a vector, normalising a zero vector) raises an error naming the operation.

local Vector = {}
Vector.__index = Vector

local function is_vector(a)
  return getmetatable(a) == Vector
end

local function describe(a)
  if is_vector(a) then return "a Vector" end
  return "a " .. type(a)
end

-- Checks that t is a table {x, y, z} of three numbers; `what` names the caller in the error.
local function check3(t, what, level)
  if type(t) ~= "table" then
    error(what .. ": expected a 3-vector {x, y, z}, got " .. describe(t), level + 1)
  end
  if #t ~= 3 then
    error(what .. ": expected a 3-vector {x, y, z}, got a table of length " .. #t, level + 1)
  end
  for i = 1, 3 do
    if type(t[i]) ~= "number" then
      error(what .. ": component " .. i .. " is " .. describe(t[i]) .. ", not a number",
            level + 1)
    end
  end
end

function Vector.new(x, y, z)
  if type(x) == "number" or y ~= nil or z ~= nil then
    local t = {x, y, z}
    for i = 1, 3 do
      if type(t[i]) ~= "number" then
        error("Vector.new: component " .. i .. " is " .. describe(t[i]) .. ", not a number", 2)
      end
    end
    return setmetatable(t, Vector)
  end
  check3(x, "Vector.new", 2)
  return setmetatable({x[1], x[2], x[3]}, Vector)
end

function Vector.__add(a, b)
  check3(a, "Vector +", 2)
  check3(b, "Vector +", 2)
  return setmetatable({a[1] + b[1], a[2] + b[2], a[3] + b[3]}, Vector)
end

function Vector.__sub(a, b)
  check3(a, "Vector -", 2)
  check3(b, "Vector -", 2)
  return setmetatable({a[1] - b[1], a[2] - b[2], a[3] - b[3]}, Vector)
end

function Vector.__unm(a)
  return setmetatable({-a[1], -a[2], -a[3]}, Vector)
end

function Vector.__mul(a, b)
  if type(a) == "number" then
    check3(b, "Vector *", 2)
    return setmetatable({a * b[1], a * b[2], a * b[3]}, Vector)
  elseif type(b) == "number" then
    check3(a, "Vector *", 2)
    return setmetatable({a[1] * b, a[2] * b, a[3] * b}, Vector)
  end
  error("Vector *: multiply a Vector by a number (use DotProduct or CrossProduct for two "
        .. "vectors), got " .. describe(a) .. " * " .. describe(b), 2)
end

function Vector.__div(a, b)
  if type(b) ~= "number" then
    error("Vector /: divide a Vector by a number, got " .. describe(a) .. " / " .. describe(b), 2)
  end
  check3(a, "Vector /", 2)
  return setmetatable({a[1] / b, a[2] / b, a[3] / b}, Vector)
end

function Vector.__eq(a, b)
  return a[1] == b[1] and a[2] == b[2] and a[3] == b[3]
end

function Vector.__tostring(a)
  return string.format("Vector(%.17g, %.17g, %.17g)", a[1], a[2], a[3])
end

function DotProduct(a, b)
  check3(a, "DotProduct", 2)
  check3(b, "DotProduct", 2)
  return a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
end

function CrossProduct(a, b)
  check3(a, "CrossProduct", 2)
  check3(b, "CrossProduct", 2)
  return setmetatable({a[2] * b[3] - a[3] * b[2],
                       a[3] * b[1] - a[1] * b[3],
                       a[1] * b[2] - a[2] * b[1]}, Vector)
end

function Norm(a)
  check3(a, "Norm", 2)
  return math.sqrt(a[1] * a[1] + a[2] * a[2] + a[3] * a[3])
end

function Normalise(a)
  check3(a, "Normalise", 2)
  local n = math.sqrt(a[1] * a[1] + a[2] * a[2] + a[3] * a[3])
  if not (n > 0) or n == math.huge then
    error("Normalise: cannot normalise a vector of length " .. tostring(n), 2)
  end
  return setmetatable({a[1] / n, a[2] / n, a[3] / n}, Vector)
end

_G.Vector = Vector
return Vector

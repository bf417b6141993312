-- A small bodies-engine model for the system test of Lua runs under sim_node's pacing
-- (lua_scene_probe.cpp, tests/system/CMakeLists.txt): a box and a point mass on a spring, a
-- window title, rcamera, and a vesKeypressHandler that uses 'x' (shows it in the info string)
-- and declines every other key.
vesSetWindowTitle("Lua keys test model")
vesSetParams({dt=0.1, rcamera=250})
box = vesCreateBody("box", {mass=10, boxsize={2, 3, 4}, colour={0.2, 0.4, 0.9},
                            omega={0, 0, 0.1}})
ball = vesCreateBody("pointmass", {mass=1, rCM={50, 0, 0}, v={0, 1, 0}, colour={1, 0.5, 0}})
spring = vesDefineInteractionForce(box, ball, {0, 0, 0}, {0, 0, 0}, {springconst=0.01, r0=40})
vesSetInfoString("no key yet")
keys_seen = 0

function vesKeypressHandler(key, t)
  if key == "x" then
    keys_seen = keys_seen + 1
    vesSetInfoString(string.format("key x pressed %d times, last at t = %.1f s", keys_seen, t))
    return true
  end
  return false
end

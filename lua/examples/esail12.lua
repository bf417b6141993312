-- A production-style VESVISION-v3 model like the seed's Figures 3-4: a spinning 12-tether
-- E-sail with auxiliary tethers. Each 2.4 km main tether is a chain of point masses joined by
-- massless springs with rest lengths; its tip holds a Remote Unit; auxiliary tethers join
-- neighbouring Remote Units. The main spacecraft is a spinning cylinder.
-- The periodic task logs the spin period (from the tip of tether 0) and tensions to a file and
-- to the info string, as a user would when tuning a model.
-- Tunables may be set before the script runs (e.g. by a wrapper script): ESAIL = {...}.

local P = ESAIL or {}
Nw = P.Nw or 12                        -- number of main tethers
L = P.L or 2400.0                      -- main tether length [m]
Nseg = P.Nseg or 8                     -- springs per main tether
spinperiod = P.spinperiod or 300.0     -- initial spin period [s]
lambda = P.lambda or 1.0e-5            -- tether line density [kg/m] (10 g/km)
EA = P.EA or 550.0                     -- tether axial stiffness E*A [N]
rel_damping = P.rel_damping or 0.05    -- viscous damping of each segment, as a fraction of
                                       -- critical damping of a node on its springs
ru_mass = P.ru_mass or 1.0             -- Remote Unit mass [kg]
sc_mass = P.sc_mass or 100.0           -- main spacecraft mass [kg]
sc_radius = P.sc_radius or 1.0         -- main spacecraft radius [m]
aux_EA = P.aux_EA or 100.0             -- auxiliary tether stiffness [N]
aux_slack = P.aux_slack or 0.999       -- aux rest length / initial tip-to-tip distance
log_interval = P.log_interval or 10.0  -- seconds between log lines
logfile = P.logfile or "esail12_log.dat"

vesSetWindowTitle("12-tether E-sail with auxiliary tethers")
vesSetParams({dt=1.0, eps_rel=1e-8, eps_abs=1e-8, rcamera=3*L})

local omega = 2*math.pi/spinperiod
local seg = L/Nseg
local node_mass = lambda*seg
local k_seg = EA/seg
local D_seg = rel_damping*2*math.sqrt(k_seg*node_mass)

hub = vesCreateBody("cylinder", {mass=sc_mass, radius=sc_radius, height=1.0,
                                 omega={0,0,omega}, colour={0.8,0.8,0.8}})

-- Initial radii of the nodes: the spinning chain in equilibrium (segment j carries
-- T_j = Omega^2 sum_{i>=j} m_i r_i and is stretched by T_j / k), by fixed-point iteration.
local masses, radii = {}, {}
for j = 1, Nseg do
  masses[j] = node_mass
  if j == Nseg then masses[j] = node_mass/2 + ru_mass end  -- last half segment + Remote Unit
  radii[j] = sc_radius + j*seg
end
for iteration = 1, 20 do
  local T, r = {}, sc_radius
  local sum = 0
  for j = Nseg, 1, -1 do sum = sum + masses[j]*radii[j]; T[j] = omega^2*sum end
  for j = 1, Nseg do r = r + seg + T[j]/k_seg; radii[j] = r end
end

nodes = {}    -- nodes[w][j], j = 1..Nseg, j = Nseg is the Remote Unit
segments = {} -- segments[w][j]: spring from node j-1 (or the hub rim) to node j
aux = {}      -- aux[w]: from Remote Unit w to w+1
for w = 1, Nw do
  local phi = 2*math.pi*(w-1)/Nw
  local u = {math.cos(phi), math.sin(phi), 0}
  nodes[w] = {}
  segments[w] = {}
  local previous, rprev = hub, {sc_radius*u[1], sc_radius*u[2], 0}
  for j = 1, Nseg do
    local r = radii[j]
    local node = vesCreateBody("pointmass", {mass=masses[j], rCM={r*u[1], r*u[2], 0},
                                             v={-omega*r*u[2], omega*r*u[1], 0},
                                             colour={1,0.8,0.2}})
    segments[w][j] = vesDefineInteractionForce(previous, node, rprev, {0,0,0},
                                               {springconst=k_seg, r0=seg, dampconst=D_seg})
    nodes[w][j] = node
    previous, rprev = node, {0,0,0}
  end
end
local chord = 2*radii[Nseg]*math.sin(math.pi/Nw)
for w = 1, Nw do
  local w2 = w % Nw + 1
  aux[w] = vesDefineInteractionForce(nodes[w][Nseg], nodes[w2][Nseg], {0,0,0}, {0,0,0},
                                     {springconst=aux_EA/(aux_slack*chord),
                                      r0=aux_slack*chord})
end

-- Centrifugal estimate of the root tension without the auxiliary tethers:
-- Omega^2 [M (R+L) + lambda L (R + L/2)] (seed-style continuous tether, unstretched).
tension_estimate = omega^2*(ru_mass*(sc_radius+L) + lambda*L*(sc_radius+L/2))

log = io.open(logfile, "w")
log:write("# t[s] spin_period[s] root_tension[N] tip_tension[N] aux_tension[N] estimate[N]\n")
local last_angle, last_t, turns = nil, nil, 0
spin_period_measured = spinperiod
function vesPeriodicTask(t)
  local d = vesGetBodyData(nodes[1][Nseg])
  local angle = math.atan(d.y, d.x)
  if last_angle then
    local da = angle - last_angle
    if da < -math.pi then da = da + 2*math.pi end
    if da > math.pi then da = da - 2*math.pi end
    if t > last_t then spin_period_measured = 2*math.pi*(t - last_t)/da end
  end
  last_angle, last_t = angle, t
  if t % log_interval < 1e-9 or log_interval - t % log_interval < 1e-9 then
    local root = vesGetForceValue(segments[1][1])
    local tip = vesGetForceValue(segments[1][Nseg])
    local a = vesGetForceValue(aux[1])
    log:write(string.format("%g %.10g %.10g %.10g %.10g %.10g\n", t, spin_period_measured, root,
                            tip, a, tension_estimate))
    vesSetInfoString(string.format("t = %.0f s, spin period %.2f s, root tension %.3f N", t,
                                   spin_period_measured, root))
  end
end

-- Seed Table 6: a satellite in LEO which has deployed a massless tether with an end mass,
-- affected by Lorentz and gravity gradient forces.
-- Repaired only where the PDF broke it: spaces for underscores (R_E, GM_E, eps_rel,
-- rel_lossmodulus, tether.Young), \{ \} for { }, \sim = for ~=, r[1]^{2} for r[1]^2, numbers
-- split across lines, the missing comma in "1e-5.eps abs", the missing } closing each rCM={...},
-- the _____ rule lines, the comment lines that lost their --; and one slip of the original:
-- its last format string had six %g for five values.
tether = {}

R_E = 6371.2e3
GM_E = 5.9723e24*6.6742e-11
alt = 700e3
dt = 10.0
m1 = 3.0
m2 = 1.0
spinperiod = 900*8
tether.Young = 0.1 * 70e9
tether.rel_lossmodulus = 0.02
tether.rwbase = 37.5e-6
tether.len = 1e3
diptilt = 11*(math.pi/180)

function CheckNum(x)
 if type(x) ~= "number" then
        print(debug.traceback("*** CheckNum: table value is not numeric",2))
        error("")
 end
 return x
end

vesSetParams({eps_rel=1e-5,eps_abs=1e-6,dt=dt,rcamera=CheckNum(15*R_E),planetGM=CheckNum(GM_E)})
vorbit = math.sqrt(GM_E/(R_E+alt)) -- initial orbital speed of CM
L1 = tether.len*m2/(m1+m2)
L2 = tether.len*m1/(m1+m2)
omega = 2*math.pi/spinperiod
tension = m1*L1*omega^2
print(string.format("Tether tension = %g cN",100*tension))
v1 = L1*omega
v2 = L2*omega
mass1=vesCreateBody("pointmass", {mass=CheckNum(m1),rCM={0,0,-(R_E+alt)-L1}, v={vorbit-v1,0,0}})
mass2=vesCreateBody("pointmass", {mass=CheckNum(m2),rCM={0,0,-(R_E+alt)+L2}, v={vorbit+v2,0,0}})
tether.springconst = tether.Young*(math.pi*tether.rwbase^2)/tether.len
forceparams =
 {springconst=CheckNum(tether.springconst),
       rel_lossmodulus=CheckNum(tether.rel_lossmodulus),
       r0=CheckNum(tether.len)}
tether.force = vesDefineInteractionForce(mass1,mass2, {0,0,0}, {0,0,0}, forceparams)
fp = io.open("leotether.dat", "w")
fp:write("# t x y z tension\n")

function Bmodel(r,t)
 local dipmom = -8e22
 local omegaE = 2*math.pi/(24*3600.0)
 local Mz = dipmom*math.cos(diptilt)
 local Mxy = dipmom*math.sin(diptilt)
 local M = Vector.new({Mxy*math.cos(omegaE*t),Mxy*math.sin(omegaE*t),Mz})
 local rmagn2 = r[1]^2 + r[2]^2 + r[3]^2
 local rmagn = math.sqrt(rmagn2)
 local ru = Normalise(r)
 return (1e-7/(rmagn2*rmagn))*((3*DotProduct(M,ru))*ru - M)
end
function vesPeriodicTask(t)
 -- m1 is electron emitter
 -- local coordinates, origin is CM of body pair: m1 is at -L1, m2 is at +L2
 -- current is I(x) = I0*(L2-x)/(L1+L2)
 -- force per length is I(x) x B = I(x)*(u x B) where u is unit vector along tether, pointing
 -- from m1 to m2
 -- force on tether is F=integrate(dx*I(x),x=-L1..L2)*(uxB) = I0*(uxB)*(1/2)*(L1+L2)
 -- torque M = integrate(rxdF) = u x integrate(dx*x*(uxB)*I(x)) =
 -- (ux(uxB))*I0*(1/6)*(L2-2*L1)*(L1+L2)
 --   = (1/3)*(L2-2*L1)*(uxF)
 --   = ((u.B)u-B)*I0*(1/6)*(L2-2*L1)*(L1+L2)
 -- F1=(1-s)*F, F2=s*F, 0<=s<=1, find s from correct torque
 -- torque M2 = u*L2 x F2 = L2*s*(uxF)
 -- torque M1 = (-u*L1) x F1 = -L1*(1-s)*(uxF)
 -- demand M1+M2=M: L2*s-L1*(1-s) = (1/3)*(L2-2*L1) => s=1/3
 --=>F1=(2/3)*F, F2=(1/3)*F
 local I0 = 30e-3
 local data1 = vesGetBodyData(mass1)
 local data2 = vesGetBodyData(mass2)
 local r1 = Vector.new({data1.x,data1.y,data1.z})
 local r2 = Vector.new({data2.x,data2.y,data2.z})
 local v1 = Vector.new({data1.vx,data1.vy,data1.vz})
 local v2 = Vector.new({data2.vx,data2.vy,data2.vz})
 local rmid = (m1*r1+m2*r2)/(m1+m2)
 local vmid = (m1*v1+m2*v2)/(m1+m2)
 local B = Bmodel(rmid,t)
 local u = Normalise(r2-r1)
 local F = (I0*0.5*tether.len)*CrossProduct(u,B)
 if (DotProduct(F,vmid) < 0) then
        local F1 = (2.0/3.0)*F
        local F2 = (1.0/3.0)*F
        vesSetExternalForce(mass1,F1)
        vesSetExternalForce(mass2,F2)
 else
        vesSetExternalForce(mass1, {0,0,0})
        vesSetExternalForce(mass2, {0,0,0})
 end
fp:write(string.format(
"%g %g %g %g %g\n",t,rmid[1],rmid[2],rmid[3],vesGetForceValue(tether.force)))
end

-- Seed Table 5: a minimal VESVISION-v3 model, a box and a point mass joined by a spring.
-- Repaired only where the PDF broke it: the number "1e-4" was split across two lines.
mass1 = vesCreateBody("box", {mass=0.001, boxsize={0.1,0.1,0.1}})
mass2 = vesCreateBody("pointmass", {mass=1e-3,rCM={0.1,0,0}})
vesDefineInteractionForce(mass1,mass2, {0,0,0}, {0,0,0}, {springconst=1e-4,dampconst=0.03e-4})

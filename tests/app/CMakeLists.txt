# In-process tests of the sim_node program (StringSimulation, pacing, flight algorithms linked in).
ves_add_tests(. LABEL app LIBS ves_sim_app)

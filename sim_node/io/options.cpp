// Option registry, parsing and validation; see options.hpp and docs/options.md.
#include "io/options.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>
#include <type_traits>

#include "io/inertia_text.hpp"
#include "io/nearest_name.hpp"
#include "physics/common/number_text.hpp"

namespace ves::io {

namespace {

using Value = Options::Value;
using Rule = OptionSpec::Rule;

// ---- Rules --------------------------------------------------------------------------------

Rule positive() {
  return [](const Value& v) {
    return std::get<double>(v) > 0.0 ? std::string() : std::string("it must be > 0");
  };
}
Rule non_negative() {
  return [](const Value& v) {
    return std::get<double>(v) >= 0.0 ? std::string() : std::string("it must be >= 0");
  };
}
// lo <= v <= hi (closed) or lo < v < hi (open), for doubles.
Rule in_range(double lo, double hi, bool open_lo, bool open_hi) {
  return [=](const Value& v) {
    const double x = std::get<double>(v);
    const bool ok_lo = open_lo ? x > lo : x >= lo;
    const bool ok_hi = open_hi ? x < hi : x <= hi;
    if (ok_lo && ok_hi) return std::string();
    return "it must be in " + std::string(open_lo ? "(" : "[") + exact_number_text(lo) + ", " +
           exact_number_text(hi) + (open_hi ? ")" : "]");
  };
}
Rule int_in_range(std::int64_t lo, std::int64_t hi) {
  return [=](const Value& v) {
    const std::int64_t x = std::get<std::int64_t>(v);
    if (x >= lo && x <= hi) return std::string();
    if (hi == std::numeric_limits<int>::max()) return "it must be >= " + std::to_string(lo);
    return "it must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  };
}
Rule one_of(std::vector<std::string> choices) {
  return [=](const Value& v) {
    const std::string& s = std::get<std::string>(v);
    if (std::find(choices.begin(), choices.end(), s) != choices.end()) return std::string();
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
    return "it must be one of: " + list;
  };
}
Rule non_empty() {
  return [](const Value& v) {
    return std::get<std::string>(v).empty() ? std::string("it must not be empty") : std::string();
  };
}

// ---- Registry construction ----------------------------------------------------------------

// One registry entry. `field` is &SimOptions::name; an option whose field SimOptions inherits
// from StringRigParams is a string-engine parameter (the engine reads it as it is).
template <typename Class, typename T>
OptionSpec make(std::string name, T Class::*field, std::string def, std::string unit,
                std::string meaning, std::string group, std::string rule_text = "",
                Rule rule = {}) {
  static_assert(std::is_same_v<Class, SimOptions> || std::is_same_v<Class, StringRigParams>,
                "an option is a field of SimOptions or of its base StringRigParams");
  OptionSpec s;
  s.name = std::move(name);
  s.field = static_cast<T SimOptions::*>(field);
  s.string_engine_parameter = std::is_same_v<Class, StringRigParams>;
  s.default_text = std::move(def);
  s.unit = std::move(unit);
  s.meaning = std::move(meaning);
  s.group = std::move(group);
  s.rule_text = std::move(rule_text);
  s.rule = std::move(rule);
  return s;
}

std::vector<OptionSpec> build_registry() {
  using S = SimOptions;
  const std::string t1 = "Seed Table 1 (VESVISION-v2 options)";
  const std::string el = "Tether electrics, thermal and reels (added by vesvision)";
  const std::string out = "Output (added by vesvision)";
  const std::string run = "Run control (added by vesvision)";
  const int kIntMax = std::numeric_limits<int>::max();
  std::vector<OptionSpec> r;
  // Table 1, in the seed's order. Units in [ ]; "1" = dimensionless.
  r.push_back(make("SWangle", &S::SWangle, "0.0", "deg",
                   "Additional solar wind angle offset: the wind direction is turned by this "
                   "angle about +z of the Sun-spacecraft frame",
                   t1));
  r.push_back(make("record_frames", &S::record_frames, "false", "",
                   "Record all drawn frames in pixmap files (forwarded to viewers through "
                   "Scene)",
                   t1));
  r.push_back(make("max_resistance", &S::max_resistance, "1e9", "Ohm",
                   "Max. resistance setting of the potentiometer of each tether", t1, ">= 0",
                   non_negative()));
  r.push_back(make("gun_maxcurrent", &S::gun_maxcurrent, "0.05", "A",
                   "Max. current limit of the electron gun", t1, ">= 0", non_negative()));
  r.push_back(make("gun_maxvoltage", &S::gun_maxvoltage, "4e4", "V",
                   "Max. voltage limit of the electron gun", t1, ">= 0", non_negative()));
  r.push_back(make("gun_perveance", &S::gun_perveance, "6e-7", "A/V^(3/2)",
                   "Max. perveance limit of the electron gun (I <= K V^(3/2))", t1, ">= 0",
                   non_negative()));
  r.push_back(make("gun_maxpower", &S::gun_maxpower, "400", "W",
                   "Max. power limit of the electron gun", t1, ">= 0", non_negative()));
  r.push_back(make("circular_initial_auxtethers", &S::circular_initial_auxtethers, "true", "",
                   "Initialise auxiliary tethers as circular arcs instead of straight lines", t1));
  r.push_back(make("fog", &S::fog, "true", "",
                   "Use fog effect in rendering (forwarded to viewers through Scene)", t1));
  r.push_back(make("config", &S::config, "Vesvision.conf", "",
                   "Name of the configuration file (a missing default file is skipped; a file "
                   "named on the command line must exist)",
                   t1, "not empty", non_empty()));
  r.push_back(make("eventfile", &S::eventfile, "SDF.ves", "",
                   "Name of the keypress events definition script file", t1));
  r.push_back(make("tmax", &S::tmax, "-1", "s", "Max. time of simulation (< 0: infinity)", t1));
  r.push_back(
      make("spinperiod", &S::spinperiod, "2500", "s", "Spin period", t1, "> 0", positive()));
  r.push_back(
      make("L0init", &S::L0init, "20e3", "m", "Initial tether length", t1, "> 0", positive()));
  r.push_back(make("t_forced_spinup", &S::t_forced_spinup, "480", "s",
                   "Initial period for smooth spin start", t1, ">= 0", non_negative()));
  r.push_back(make("rw", &S::rw, "1.8e-5", "m", "Wire radius", t1, "> 0", positive()));
  r.push_back(make("rwauxrel", &S::rwauxrel, "1.0", "1", "Aux. vs. main tether wire radius", t1,
                   "> 0", positive()));
  r.push_back(make("rwextrarel", &S::rwextrarel, "1.0", "1", "Extra vs. main tether wire radius",
                   t1, "> 0", positive()));
  r.push_back(make("rwstar", &S::rwstar, "1e-3", "m", "Effective tether electric radius", t1, "> 0",
                   positive()));
  r.push_back(make("extratether_rel_length", &S::extratether_rel_length, "0.5", "1",
                   "Relative length of extra tethers vs. main tethers", t1, "> 0", positive()));
  r.push_back(
      make("rhow", &S::rhow, "2.7e3", "kg/m^3", "Tether material density", t1, "> 0", positive()));
  r.push_back(make("rhowauxrel", &S::rhowauxrel, "1.0", "1",
                   "Aux. vs. main tether material density", t1, "> 0", positive()));
  r.push_back(make("rhowextrarel", &S::rhowextrarel, "1.0", "1",
                   "Extra vs. main tether material density", t1, "> 0", positive()));
  r.push_back(make("Young", &S::Young, "7.2e10", "Pa", "Young modulus of tether material", t1,
                   "> 0", positive()));
  r.push_back(make("Youngauxrel", &S::Youngauxrel, "1.0", "1",
                   "Young modulus of aux. vs. main tether material", t1, "> 0", positive()));
  r.push_back(make("Youngextrarel", &S::Youngextrarel, "1.0", "1",
                   "Young modulus of extra vs. main tether material", t1, "> 0", positive()));
  r.push_back(make("endmass", &S::endmass, "0.3", "kg", "Remote unit mass at tip of each tether",
                   t1, ">= 0", non_negative()));
  r.push_back(make("endmass1_factor", &S::endmass1_factor, "1.0", "1",
                   "Factor by which the end mass of node 1 is different", t1, ">= 0",
                   non_negative()));
  r.push_back(
      make("scmass", &S::scmass, "1e3", "kg", "Spacecraft body mass", t1, "> 0", positive()));
  r.push_back(make("auxmidmass", &S::auxmidmass, "0.0", "kg",
                   "Point mass at middle of each auxiliary tether", t1, ">= 0", non_negative()));
  r.push_back(make("extraendmass", &S::extraendmass, "0.15", "kg",
                   "Extra point mass at tip of each extra tether", t1, ">= 0", non_negative()));
  r.push_back(make("endmassmethod_explicit", &S::endmassmethod_explicit, "true", "",
                   "Whether the end mass is an explicit mass point or a tip enhancement of the "
                   "linear density lambda",
                   t1));
  r.push_back(make("CFL", &S::CFL, "0.7", "1", "Courant-Friedrichs-Lewy timestep parameter", t1,
                   "0 < CFL < 1", in_range(0.0, 1.0, true, true)));
  r.push_back(make("dt_flightalgo", &S::dt_flightalgo, "5.0", "s",
                   "Time between calls of the synchronous flight algorithm", t1, "> 0",
                   positive()));
  r.push_back(make("material_damping", &S::material_damping, "5e-4", "1",
                   "Dimensionless damping coefficient for numerical stability", t1, ">= 0",
                   non_negative()));
  r.push_back(make("hoytether_angle", &S::hoytether_angle, "30", "deg",
                   "Hoytether diagonal/parallel angle", t1, "0 <= angle < 90",
                   in_range(0.0, 90.0, false, true)));
  r.push_back(make("Np", &S::Np, "30", "", "Number of discretisation points in one tether", t1,
                   ">= 2", int_in_range(2, kIntMax)));
  r.push_back(make("Npaux", &S::Npaux, "-1", "",
                   "Number of discretisation points in one auxiliary tether (-1: derived from "
                   "Np and the auxiliary tether length)",
                   t1, "-1 or >= 2", [](const Value& v) {
                     const std::int64_t n = std::get<std::int64_t>(v);
                     return (n == -1 || n >= 2) ? std::string()
                                                : std::string("it must be -1 (derived) or >= 2");
                   }));
  r.push_back(make("auxtethers", &S::auxtethers, "false", "",
                   "Whether we have auxiliary tethers or not", t1));
  r.push_back(make("exclude_auxtether1", &S::exclude_auxtether1, "false", "",
                   "Exclude auxiliary tether number 1 (numbers start from 0)", t1));
  r.push_back(make("exclude_extratether1", &S::exclude_extratether1, "false", "",
                   "Exclude extra tether number 1", t1));
  r.push_back(make("extratethers", &S::extratethers, "false", "",
                   "Whether we have extra tethers or not", t1));
  r.push_back(make("coulomb_repulsion", &S::coulomb_repulsion, "false", "",
                   "Take into account Coulomb repulsion of tethers (approximately)", t1));
  r.push_back(
      make("gravitygradient", &S::gravitygradient, "false", "", "Assume LEO gravity gradient", t1));
  r.push_back(make("gravitygradient_alt", &S::gravitygradient_alt, "5e3", "km",
                   "Orbital altitude where the gravity gradient is calculated", t1, "> 0",
                   positive()));
  r.push_back(make("auxtether_lengthcoeff", &S::auxtether_lengthcoeff, "1.0", "1",
                   "Factor by which auxiliary tethers are longer than the nominal circle", t1,
                   "> 0", positive()));
  r.push_back(
      make("Nw", &S::Nw, "70", "", "Number of tethers", t1, ">= 1", int_in_range(1, kIntMax)));
  r.push_back(make("realsw", &S::realsw, "true", "",
                   "Whether to use real (OMNIWeb) solar wind data or not", t1));
  r.push_back(make("yyyymmdd", &S::yyyymmdd, "20000101", "",
                   "Solar wind starting date YYYYMMDD (UTC)", t1, "a valid calendar date",
                   [](const Value& v) {
                     return is_valid_yyyymmdd(std::get<std::int64_t>(v))
                                ? std::string()
                                : std::string("it is not a valid date YYYYMMDD");
                   }));
  r.push_back(make("hhmm", &S::hhmm, "0000", "", "Solar wind starting hour and minute HHMM (UTC)",
                   t1, "0000..2359 with minutes < 60", [](const Value& v) {
                     return is_valid_hhmm(std::get<std::int64_t>(v))
                                ? std::string()
                                : std::string("it is not a valid time HHMM (0000-2359)");
                   }));
  r.push_back(
      make("sc_radius", &S::sc_radius, "1.0", "m", "Spacecraft radius", t1, "> 0", positive()));
  r.push_back(make("nSW", &S::nSW, "7.3e6", "1/m^3", "Solar wind number density, if realsw=false",
                   t1, ">= 0", non_negative()));
  r.push_back(make("vSW", &S::vSW, "400e3", "m/s", "Solar wind speed, if realsw=false", t1, ">= 0",
                   non_negative()));
  r.push_back(make("gun_rel_energywidth", &S::gun_rel_energywidth, "0.02", "1",
                   "Electron gun beam delta-E/E", t1, ">= 0", non_negative()));
  r.push_back(make("gun_min_energywidth", &S::gun_min_energywidth, "50.0", "eV",
                   "Electron gun delta-E for small energy E", t1, ">= 0", non_negative()));
  r.push_back(make("reel_minspeed", &S::reel_minspeed, "-0.1", "m/s",
                   "Min. allowed outlet speed of reel (positive outward)", t1,
                   "<= 0 (a reel starts at rest) and <= reel_maxspeed", [](const Value& v) {
                     return std::get<double>(v) <= 0.0
                                ? std::string()
                                : std::string("it must be <= 0, since a reel starts at rest");
                   }));
  r.push_back(make("reel_maxspeed", &S::reel_maxspeed, "0.1", "m/s",
                   "Max. allowed outlet speed of reel", t1, ">= 0 and >= reel_minspeed",
                   [](const Value& v) {
                     return std::get<double>(v) >= 0.0
                                ? std::string()
                                : std::string("it must be >= 0, since a reel starts at rest");
                   }));
  r.push_back(make("reel_maxacc", &S::reel_maxacc, "0.1", "m/s^2",
                   "Max. allowed reel outlet acceleration", t1, "> 0", positive()));
  r.push_back(make("r_AU", &S::r_AU, "1.0", "au", "Solar distance", t1, "> 0", positive()));
  r.push_back(make("thermal_alpha", &S::thermal_alpha, "0.1", "1",
                   "Wire optical absorptivity (one minus albedo)", t1, "0 <= alpha <= 1",
                   in_range(0.0, 1.0, false, false)));
  r.push_back(make("thermal_epsilon", &S::thermal_epsilon, "0.03", "1", "Wire infrared emissivity",
                   t1, "0 < epsilon <= 1", in_range(0.0, 1.0, true, false)));
  r.push_back(make("thermal_expansion", &S::thermal_expansion, "2.31e-5", "1/K",
                   "Wire linear thermal expansion coefficient (may be negative, e.g. aramid)", t1));

  // Added: electrics, thermal, reels.
  r.push_back(make("tether_voltage", &S::tether_voltage, "20e3", "V",
                   "Tether voltage relative to the plasma, used until the electron gun model "
                   "sets it self-consistently",
                   el, ">= 0", non_negative()));
  r.push_back(make("resistivity", &S::resistivity, "2.65e-8", "Ohm m",
                   "Electric resistivity of the wire material (default: aluminium at 20 C, CRC "
                   "Handbook of Chemistry and Physics, 'Electrical resistivity of pure metals')",
                   el, ">= 0", non_negative()));
  r.push_back(make("wire_heat_capacity", &S::wire_heat_capacity, "897", "J/(kg K)",
                   "Specific heat capacity of the wire material (default: aluminium at 25 C, "
                   "CRC Handbook, 0.897 J/(g K))",
                   el, "> 0", positive()));
  r.push_back(make("reel_capacity", &S::reel_capacity, "25e3", "m",
                   "Tether length a full main reel holds (auxiliary and extra reels: scaled by "
                   "their initial length over L0init); reeling in stops when the reel is full",
                   el, "> 0 and >= reel_stored_init", positive()));
  r.push_back(make("reel_stored_init", &S::reel_stored_init, "5e3", "m",
                   "Tether length on each main reel at t = 0 (scaled likewise for auxiliary and "
                   "extra reels); reeling out stops when the reel is empty",
                   el, ">= 0 and <= reel_capacity", non_negative()));

  // Added: coupling cadences and model switches of the string engine (docs/string_engine.md).
  r.push_back(make("electric_model", &S::electric_model, "true", "",
                   "Solve each tether's current-voltage profile (OML collection, ohmic drop, "
                   "potentiometer, electron gun charge balance); false: every main tether at "
                   "tether_voltage",
                   el));
  r.push_back(make("electric_dt", &S::electric_dt, "10", "s",
                   "Simulated time between tether circuit solves (also solved at once after a "
                   "gun or potentiometer command or a cut)",
                   el, "> 0", positive()));
  r.push_back(make("thermal_model", &S::thermal_model, "true", "",
                   "Per-point wire temperature from sunlight, shadow and emission drives the rest "
                   "length; false: all wires at the reference temperature",
                   el));
  r.push_back(make("thermal_dt", &S::thermal_dt, "5", "s",
                   "Simulated time between wire temperature updates", el, "> 0", positive()));
  r.push_back(make("coulomb_dt", &S::coulomb_dt, "1", "s",
                   "Simulated time between Coulomb repulsion force updates (coulomb_repulsion)", el,
                   "> 0", positive()));
  r.push_back(make("reel_min_leader", &S::reel_min_leader, "1e3", "m",
                   "Shortest main tether outlet a reel keeps out (the reel counts as full there)",
                   el, ">= 0", non_negative()));
  r.push_back(make("sc_inertia", &S::sc_inertia_text, "", "kg m^2",
                   "Spacecraft inertia tensor about its centre of mass, body frame: 3 principal "
                   "moments \"Ixx,Iyy,Izz\" or 6 components \"Ixx,Iyy,Izz,Ixy,Ixz,Iyz\" (Ixy the "
                   "tensor element, -int x y dm); empty: a uniform sphere, 2/5 scmass sc_radius^2",
                   el, "finite, symmetric positive definite, triangle inequalities",
                   [](const Value& v) {
                     Mat3 tensor_kg_m2;
                     return parse_inertia_tensor_text(std::get<std::string>(v), tensor_kg_m2);
                   }));

  // Added: solar wind data.
  r.push_back(make("omni_dir", &S::omni_dir, "", "",
                   "Folder of the OMNI omni_minYYYY.asc files for realsw=true (empty: "
                   "$VES_OMNI_DIR, else ~/.local/share/vesvision/omni; scripts/download-omni "
                   "fills it)",
                   el));
  r.push_back(make("fill_missing_years", &S::fill_missing_years, "false", "",
                   "With realsw=true: continue past the downloaded years with synthetic solar "
                   "wind of the same statistics (flagged as filled) instead of stopping",
                   el));

  // Added: output.
  r.push_back(make("dt_output", &S::dt_output, "10", "s",
                   "Interval of simulated time between time-series records", out, "> 0",
                   positive()));
  r.push_back(make("output", &S::output, "vesvision", "",
                   "Base name of the time-series files (.csv and/or .nc appended)", out,
                   "not empty", non_empty()));
  r.push_back(make("output_format", &S::output_format, "both", "",
                   "Format of the time-series output", out, "csv, netcdf or both",
                   one_of({"csv", "netcdf", "both"})));
  r.push_back(make("output_flush_every", &S::output_flush_every, "1", "",
                   "Records between flushes of the output files (1: every record, so a killed "
                   "run loses nothing)",
                   out, ">= 1", int_in_range(1, kIntMax)));
  r.push_back(make("progress", &S::progress, "10", "s",
                   "Wall-clock interval between progress lines (sim time, speed, ETA); 0: off", out,
                   ">= 0", non_negative()));

  // Added: run control.
  r.push_back(make("engine", &S::engine, "string", "",
                   "Simulation engine: string (VESVISION-v2 rig) or bodies (VESVISION-v3 Lua "
                   "model); giving --model alone selects bodies",
                   run, "string or bodies", one_of({"string", "bodies"})));
  r.push_back(make("model", &S::model, "", "", "Lua model file for the bodies engine", run));
  r.push_back(make("pacing", &S::pacing, "free", "",
                   "lockstep: wait for the flight node at each tick; realtime: follow the wall "
                   "clock times speed; free: as fast as possible",
                   run, "lockstep, realtime or free", one_of({"lockstep", "realtime", "free"})));
  r.push_back(make("algorithm", &S::algorithm, "none", "",
                   "Flight algorithm linked into sim_node for pacing=free: a built-in name "
                   "(constant_voltage, spin_control, reference) or a shared library path; none: no "
                   "algorithm (lockstep/realtime take it from flight_node)",
                   run, "not empty", non_empty()));
  r.push_back(make("flight_timeout", &S::flight_timeout, "10", "s",
                   "pacing=lockstep: wall time to wait for the flight node's commands of a "
                   "tick before applying flight_lost_policy (tick 0: flight_wait_first)",
                   run, "> 0", positive()));
  r.push_back(make("flight_wait_first", &S::flight_wait_first, "-1", "s",
                   "pacing=lockstep: wall time to wait for a flight node's first answer (tick "
                   "0) before applying flight_lost_policy; < 0: wait until one answers",
                   run));
  r.push_back(make("lockstep_poll", &S::lockstep_poll, "2", "ms",
                   "pacing=lockstep: after publishing a tick's sensors, poll for the answer "
                   "this long (yielding the CPU between polls) before blocking; saves the "
                   "wake-up of an idle CPU on each round trip (0: block at once)",
                   run, ">= 0", non_negative()));
  r.push_back(make("flight_lost_policy", &S::flight_lost_policy, "continue", "",
                   "pacing=lockstep, no answer within flight_timeout: continue (hold the last "
                   "commands, keep waiting a short time each tick, resume when a flight node "
                   "answers again) or stop (end the run, outputs kept)",
                   run, "continue or stop", one_of({"continue", "stop"})));
  r.push_back(make("scene_rate", &S::scene_rate, "10", "1/s",
                   "Scene samples per wall second published for viewers (0: none)", run, ">= 0",
                   non_negative()));
  r.push_back(make("publish_scene", &S::publish_scene, "auto", "",
                   "Publish Scene, Events and Status over DDS for viewers and take their key "
                   "requests: auto (pacing=free: no; lockstep, realtime: yes), true or false",
                   run, "auto, true or false", one_of({"auto", "true", "false"})));
  r.push_back(make("sensor_noise", &S::sensor_noise, "0", "1",
                   "Relative standard deviation of the seeded Gaussian noise on the virtual "
                   "sensors (directions get sensor_noise rad); 0: noise-free",
                   run, ">= 0", non_negative()));
  r.push_back(make("partition", &S::partition, "vesvision", "",
                   "DDS partition shared by the nodes of one run (lets several runs share a "
                   "domain)",
                   run, "not empty", non_empty()));
  r.push_back(make("dds_profile", &S::dds_profile, "ves_local", "",
                   "DDS participant profile of idl/vesvision_qos.xml: ves_local (shared memory "
                   "+ loopback), ves_shm, ves_udp (flight node on another host)",
                   run, "not empty", non_empty()));
  r.back().aliases = {"profile"};  // flight_node's and viewer_node's former spelling
  r.push_back(make("qos_file", &S::qos_file, "", "",
                   "DDS QoS XML file with the participant profiles (a copy of "
                   "idl/vesvision_qos.xml, e.g. with the other host in ves_udp's "
                   "initialPeersList); empty: the built-in profiles",
                   run));
  r.back().aliases = {"qos-file"};
  r.push_back(make("security", &S::security, "", "",
                   "Secure mode (DDS Security: authentication, access control, encryption): the "
                   "sim's folder made by scripts/ves-pki, e.g. pki/sim (docs/security.md); "
                   "empty: off",
                   run));
  r.push_back(make("speed", &S::speed, "1.0", "1",
                   "Simulated seconds per wall second with pacing=realtime", run, "> 0",
                   positive()));
  r.push_back(make("domain_id", &S::domain_id, "0", "", "DDS domain id", run, "0..232",
                   int_in_range(0, 232)));
  r.back().aliases = {"domain"};
  r.push_back(make(
      "seed", &S::seed, "0", "", "Random generator seed (sensor noise, solar wind gap filling)",
      run, ">= 0", [](const Value& v) {
        return std::get<std::int64_t>(v) >= 0 ? std::string() : std::string("it must be >= 0");
      }));
  r.push_back(make("threads", &S::threads, "0", "",
                   "OpenMP threads (0: the OpenMP default, OMP_NUM_THREADS or all cores)", run,
                   ">= 0", int_in_range(0, kIntMax)));

  OptionSpec algorithm_param =
      make("algorithm_param", &S::algorithm_param, "", "",
           "Parameters NAME=VALUE of the in-process flight algorithm (pacing=free), read with "
           "ves_get_parameter(); comma-separated or repeated (flight_node: --param)",
           run);
  algorithm_param.repeatable = true;
  r.push_back(algorithm_param);

  OptionSpec key = make("key", &S::key, "", "",
                        "Scripted keys T:K (a time [s] and a character or key name such as Esc, "
                        "Left), comma-separated or --key repeated; added to the event script as "
                        "`T key K` (both engines)",
                        run);
  key.repeatable = true;
  r.push_back(key);

  // Added: checkpoints (docs/checkpoints.md).
  const std::string cp = "Checkpoints (added by vesvision)";
  r.push_back(make("checkpoint_every", &S::checkpoint_every, "0", "s",
                   "Simulated time between checkpoints OUTPUT.checkpoint.nc (also written at the "
                   "end and on SIGINT/SIGTERM); 0: no checkpoints",
                   cp, ">= 0", non_negative()));
  r.push_back(make("checkpoint_keep", &S::checkpoint_keep, "2", "",
                   "Checkpoint files kept: OUTPUT.checkpoint.nc (newest), OUTPUT.checkpoint.1.nc, "
                   "...",
                   cp, ">= 1", int_in_range(1, 1000)));
  r.push_back(make("restore", &S::restore, "", "",
                   "Continue the run of this checkpoint file: its options are taken over (those "
                   "that define the physics or the files may not differ, docs/checkpoints.md); "
                   "the outputs are continued in place",
                   cp));

  // Added: bodies engine (Lua models).
  const std::string lua = "Bodies engine: Lua models (added by vesvision; docs/lua_api.md)";
  r.push_back(make("output_bodies", &S::output_bodies, "", "",
                   "Bodies in the output: global names of body handles in the script (dotted "
                   "paths such as tether.mass) or numeric ids, comma-separated; empty: all",
                   lua));
  r.push_back(make("output_forces", &S::output_forces, "", "",
                   "Interaction forces (global names) whose tension [N] is written", lua));
  r.push_back(make("dump", &S::dump, "", "",
                   "State file (vesDumpState format) written at the end of the run, also after "
                   "a signal",
                   lua));
  r.push_back(make("blowup_dump", &S::blowup_dump, "", "",
                   "Where the last good state goes if the run blows up (empty: MODEL_blowup.nc "
                   "in the working directory)",
                   lua));
  // The options a Lua model run uses (solar wind for vesGetSolarWind, time, output, pacing,
  // DDS, events, checkpoints); the rest describe the string engine's rig.
  for (const char* name : {"SWangle",
                           "record_frames",
                           "fog",
                           "config",
                           "eventfile",
                           "tmax",
                           "realsw",
                           "yyyymmdd",
                           "hhmm",
                           "nSW",
                           "vSW",
                           "r_AU",
                           "omni_dir",
                           "fill_missing_years",
                           "dt_output",
                           "output",
                           "output_format",
                           "output_flush_every",
                           "progress",
                           "engine",
                           "model",
                           "pacing",
                           "scene_rate",
                           "publish_scene",
                           "partition",
                           "dds_profile",
                           "qos_file",
                           "security",
                           "speed",
                           "domain_id",
                           "seed",
                           "threads",
                           "checkpoint_every",
                           "checkpoint_keep",
                           "restore",
                           "output_bodies",
                           "output_forces",
                           "dump",
                           "blowup_dump",
                           "key"})
    for (OptionSpec& spec : r)
      if (spec.name == name) spec.applies_to_bodies = true;
  return r;
}

// ---- Text helpers -------------------------------------------------------------------------

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string quote(const std::string& s) {
  return "'" + s + "'";
}

std::string unknown_option_message(const std::string& name, const std::string& origin) {
  std::string msg = origin + ": unknown option " + quote(name);
  const std::string near = nearest_option_name(name);
  if (!near.empty()) msg += "; did you mean " + quote(near) + "?";
  msg += " (sim_node --help lists every option)";
  return msg;
}

// Parses text as the type of `spec`; on failure returns false and sets `reason`.
bool parse_value(const OptionSpec& spec, const std::string& raw, Value& out, std::string& reason) {
  const std::string text = trim(raw);
  switch (spec.type()) {
    case OptionType::kBool: {
      bool b = false;
      if (!parse_bool_text(text, b)) {
        reason = "expected a boolean (true/false, yes/no, on/off, 1/0)";
        return false;
      }
      out = b;
      return true;
    }
    case OptionType::kInt: {
      const char* first = text.data();
      const char* last = text.data() + text.size();
      if (first != last && *first == '+') ++first;
      std::int64_t v = 0;
      const auto res = std::from_chars(first, last, v, 10);
      if (text.empty() || res.ec == std::errc::invalid_argument || res.ptr != last) {
        reason = "expected an integer";
        return false;
      }
      const bool is_int32 = std::holds_alternative<int SimOptions::*>(spec.field);
      if (res.ec == std::errc::result_out_of_range || (is_int32 && (v < INT_MIN || v > INT_MAX))) {
        reason = "the integer is out of range";
        return false;
      }
      out = v;
      return true;
    }
    case OptionType::kDouble: {
      const char* first = text.data();
      const char* last = text.data() + text.size();
      if (first != last && *first == '+') ++first;
      double v = 0.0;
      const auto res = std::from_chars(first, last, v, std::chars_format::general);
      if (text.empty() || res.ec == std::errc::invalid_argument || res.ptr != last) {
        reason = "expected a number";
        return false;
      }
      if (res.ec == std::errc::result_out_of_range || !std::isfinite(v)) {
        reason = "the number must be finite";
        return false;
      }
      out = v;
      return true;
    }
    case OptionType::kString:
      out = text;
      return true;
  }
  reason = "internal: unknown option type";
  return false;
}

std::string describe_value(const Value& v) {
  if (const bool* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const std::int64_t* i = std::get_if<std::int64_t>(&v)) return std::to_string(*i);
  if (const double* d = std::get_if<double>(&v)) return exact_number_text(*d);
  return std::get<std::string>(v);
}

// One command-line option after tokenising: name, value (if any) and whether it was --no-X.
struct CommandLineItem {
  std::string name;
  bool has_value = false;
  std::string value;
  bool negated = false;
};

// Splits argv into items; `--help`/`-h` set *help. Throws OptionError for malformed arguments.
std::vector<CommandLineItem> tokenize(int argc, const char* const* argv, bool* help) {
  std::vector<CommandLineItem> items;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i] ? argv[i] : "";
    if (arg == "--help" || arg == "-h") {
      *help = true;
      continue;
    }
    if (arg.size() > 4 && arg.compare(arg.size() - 4, 4, ".lua") == 0 && arg[0] != '-') {
      items.push_back({"model", true, arg, false});  // `sim_node model.lua`: the bodies engine
      continue;
    }
    if (arg.size() < 3 || arg.compare(0, 2, "--") != 0) {
      throw OptionError("command line: unexpected argument " + quote(arg) +
                        "; options are written --name=value, --name value or --flag "
                        "(sim_node --help lists every option)");
    }
    CommandLineItem item;
    const std::string body = arg.substr(2);
    const std::size_t eq = body.find('=');
    item.name = body.substr(0, eq);
    // Dashes and underscores are the same in names (--output-format = --output_format), but a
    // leading "no-" is the negation of a boolean.
    const bool no_prefix = item.name.compare(0, 3, "no-") == 0;
    for (std::size_t c = no_prefix ? 3 : 0; c < item.name.size(); ++c)
      if (item.name[c] == '-') item.name[c] = '_';
    if (eq != std::string::npos) {
      item.has_value = true;
      item.value = body.substr(eq + 1);
    }
    const OptionSpec* spec = find_option(item.name);
    if (!spec && item.name.compare(0, 3, "no-") == 0) {
      const std::string base_name = item.name.substr(3);  // as typed (maybe an alias)
      const OptionSpec* base = find_option(base_name);
      if (base && base->type() == OptionType::kBool) {
        if (item.has_value) {
          throw OptionError("command line: --" + item.name + " takes no value (got " +
                            quote(item.value) + ")");
        }
        item.name = base_name;
        item.negated = true;
        items.push_back(item);
        continue;
      }
      if (base) {
        throw OptionError("command line: --no-" + base_name +
                          ": --no- applies only to "
                          "boolean options, and " +
                          base_name + " is " + option_type_name(base->type()));
      }
    }
    if (!spec) throw OptionError(unknown_option_message(item.name, "command line"));
    // `--flag true` / `--flag false`: a boolean word after a flag is its value.
    bool word = false;
    if (!item.has_value && spec->type() == OptionType::kBool && i + 1 < argc && argv[i + 1] &&
        parse_bool_text(argv[i + 1], word) && std::string(argv[i + 1]).rfind("-", 0) != 0) {
      item.has_value = true;
      item.value = argv[++i];
    }
    if (!item.has_value && spec->type() != OptionType::kBool) {
      if (i + 1 >= argc) {
        throw OptionError("command line: option --" + item.name + " needs a value (" +
                          option_type_name(spec->type()) + ")");
      }
      // The next argument is the value even if it starts with '-' (--tmax -1).
      ++i;
      item.has_value = true;
      item.value = argv[i] ? argv[i] : "";
    }
    items.push_back(item);
  }
  return items;
}

void apply_item(Options& opts, const CommandLineItem& item) {
  if (item.negated) {
    opts.set(item.name, "false", "command line");
  } else if (!item.has_value) {
    opts.set(item.name, "true", "command line");
  } else {
    opts.set(item.name, item.value, "command line");
  }
}

}  // namespace

// ---- Public free functions ----------------------------------------------------------------

const char* option_type_name(OptionType type) {
  switch (type) {
    case OptionType::kBool:
      return "bool";
    case OptionType::kInt:
      return "int";
    case OptionType::kDouble:
      return "double";
    case OptionType::kString:
      return "string";
  }
  return "?";
}

OptionType OptionSpec::type() const {
  switch (field.index()) {
    case 0:
      return OptionType::kBool;
    case 1:
    case 2:
      return OptionType::kInt;
    case 3:
      return OptionType::kDouble;
    default:
      return OptionType::kString;
  }
}

const std::vector<OptionSpec>& option_registry() {
  static const std::vector<OptionSpec> registry = build_registry();
  return registry;
}

const OptionSpec* find_option(const std::string& name) {
  // Every spelling (name and aliases) to its registry index; a spelling used twice is a bug of
  // the registry, reported at the first lookup.
  static const std::map<std::string, std::size_t> index = [] {
    std::map<std::string, std::size_t> m;
    const auto& reg = option_registry();
    for (std::size_t i = 0; i < reg.size(); ++i) {
      std::vector<std::string> spellings = reg[i].aliases;
      spellings.push_back(reg[i].name);
      for (const std::string& spelling : spellings) {
        if (!m.emplace(spelling, i).second) {
          throw std::logic_error("vesvision option registry: the spelling " + spelling +
                                 " is used by two options");
        }
      }
    }
    return m;
  }();
  const auto it = index.find(name);
  return it == index.end() ? nullptr : &option_registry()[it->second];
}

std::string nearest_option_name(const std::string& misspelled) {
  std::vector<std::string> spellings;
  std::vector<const OptionSpec*> owner;  // the option of each spelling
  for (const auto& spec : option_registry()) {
    spellings.push_back(spec.name);
    owner.push_back(&spec);
    for (const std::string& alias : spec.aliases) {
      spellings.push_back(alias);
      owner.push_back(&spec);
    }
  }
  const NearestName nearest = nearest_name(misspelled, spellings, LetterCase::kIgnored);
  if (nearest.name.empty()) return std::string();
  // Close enough: at most a third of the typed length, and at least 2 edits allowed.
  const std::size_t limit = std::max<std::size_t>(2, misspelled.size() / 3);
  if (nearest.distance > limit) return std::string();
  const std::size_t k = static_cast<std::size_t>(
      std::find(spellings.begin(), spellings.end(), nearest.name) - spellings.begin());
  return owner[k]->name;  // the documented spelling, also when an alias was nearest
}

bool parse_bool_text(const std::string& text, bool& out) {
  const std::string t = lower(trim(text));
  if (t == "true" || t == "1" || t == "yes" || t == "on") {
    out = true;
    return true;
  }
  if (t == "false" || t == "0" || t == "no" || t == "off") {
    out = false;
    return true;
  }
  return false;
}

bool is_valid_yyyymmdd(std::int64_t yyyymmdd) {
  const std::int64_t year = yyyymmdd / 10000, month = (yyyymmdd / 100) % 100, day = yyyymmdd % 100;
  if (yyyymmdd < 0 || year < 1000 || year > 9999 || month < 1 || month > 12 || day < 1) {
    return false;
  }
  static const int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  const int days = kDays[month - 1] + ((month == 2 && leap) ? 1 : 0);
  return day <= days;
}

bool is_valid_hhmm(std::int64_t hhmm) {
  return hhmm >= 0 && hhmm / 100 <= 23 && hhmm % 100 <= 59;
}

std::string options_help_text(const std::string& program_name) {
  std::ostringstream os;
  os << "Usage: " << program_name << " [--name=value | --name value | --flag | --no-flag]...\n"
     << "\n"
     << "Options come from the built-in defaults, then the configuration file (--config FILE,\n"
     << "default Vesvision.conf if present; lines 'name = value', '#' comments), then the\n"
     << "command line, which wins. Names are case-sensitive. Booleans accept true/false,\n"
     << "yes/no, on/off, 1/0. Units are SI unless shown otherwise; [1] = dimensionless.\n"
     << "  --help, -h  print this text\n";
  std::string group;
  for (const auto& spec : option_registry()) {
    if (spec.group != group) {
      group = spec.group;
      os << "\n" << group << ":\n";
    }
    os << "  --" << spec.name << "=<" << option_type_name(spec.type()) << ">  default "
       << (spec.default_text.empty() ? std::string("\"\"") : spec.default_text);
    if (!spec.unit.empty()) os << " [" << spec.unit << "]";
    for (const std::string& alias : spec.aliases) os << "  (also --" << alias << ")";
    os << "\n";
    std::string text = spec.meaning + ".";
    if (!spec.rule_text.empty()) text += " Allowed: " + spec.rule_text + ".";
    // Word-wrapped to 100 columns, indented by 6.
    std::istringstream words(text);
    std::string word, line;
    while (words >> word) {
      if (!line.empty() && 6 + line.size() + 1 + word.size() > 100) {
        os << "      " << line << "\n";
        line.clear();
      }
      line += (line.empty() ? "" : " ") + word;
    }
    if (!line.empty()) os << "      " << line << "\n";
  }
  return os.str();
}

// ---- Options ------------------------------------------------------------------------------

Options::Options() {
  for (const auto& spec : option_registry()) {
    Value v;
    std::string reason;
    if (!parse_value(spec, spec.default_text, v, reason)) {
      throw std::logic_error("vesvision option registry: default of " + spec.name + " (" +
                             spec.default_text + ") does not parse: " + reason);
    }
    entries_[spec.name] = Entry{v, "default"};
  }
}

void Options::set(const std::string& name, const std::string& value_text,
                  const std::string& origin) {
  const OptionSpec* spec = find_option(name);
  if (!spec) throw OptionError(unknown_option_message(name, origin));
  Value v;
  std::string reason;
  if (!parse_value(*spec, value_text, v, reason) ||
      (spec->rule && !(reason = spec->rule(v)).empty())) {
    // Named as the user wrote it (an alias stays an alias).
    throw OptionError(origin + ": option " + name + " = " + quote(trim(value_text)) +
                      " is invalid: " + reason);
  }
  // A repeatable option given again on the command line adds to its list.
  const auto it = entries_.find(spec->name);
  if (spec->repeatable && origin == "command line" && it != entries_.end() &&
      it->second.origin == "command line" && !std::get<std::string>(it->second.value).empty())
    v = std::get<std::string>(it->second.value) + "," + std::get<std::string>(v);
  entries_[spec->name] = Entry{v, origin};
}

bool Options::load_file(const std::string& path, bool required) {
  std::ifstream in(path);
  if (!in) {
    if (required) {
      throw OptionError("configuration file " + quote(path) +
                        " cannot be opened (it was named with --config, so it must exist)");
    }
    return false;
  }
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string origin = path + ":" + std::to_string(line_no);
    // Strip a '#' comment that is not inside double quotes.
    bool in_quotes = false;
    std::size_t cut = line.size();
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (line[i] == '"') in_quotes = !in_quotes;
      if (line[i] == '#' && !in_quotes) {
        cut = i;
        break;
      }
    }
    const std::string content = trim(line.substr(0, cut));
    if (content.empty()) continue;
    // name, then optional whitespace and '=', then the value.
    std::size_t i = 0;
    while (i < content.size() && content[i] != '=' &&
           !std::isspace(static_cast<unsigned char>(content[i]))) {
      ++i;
    }
    const std::string name = content.substr(0, i);
    std::string rest = trim(content.substr(i));
    if (!rest.empty() && rest[0] == '=') rest = trim(rest.substr(1));
    if (name.empty()) throw OptionError(origin + ": missing option name before '='");
    const OptionSpec* spec = find_option(name);
    if (!spec) throw OptionError(unknown_option_message(name, origin));
    if (spec->name == "config") {
      throw OptionError(origin + ": option config cannot be set inside a configuration file");
    }
    if (rest.empty()) throw OptionError(origin + ": option " + name + " has no value");
    if (rest.size() >= 2 && rest.front() == '"' && rest.back() == '"') {
      rest = rest.substr(1, rest.size() - 2);
    } else if (rest.find('"') != std::string::npos) {
      throw OptionError(origin + ": option " + name + ": unbalanced quotes in " + quote(rest));
    }
    set(name, rest, origin);
  }
  if (in.bad()) throw OptionError("configuration file " + quote(path) + ": read error");
  config_file_read_ = path;
  return true;
}

void Options::apply_command_line(int argc, const char* const* argv) {
  const auto items = tokenize(argc, argv, &help_requested_);
  for (const auto& item : items) apply_item(*this, item);
}

void Options::validate_combinations() const {
  auto where = [this](const std::string& n) {
    return n + " = " + value_text(n) + " (" + origin(n) + ")";
  };
  if (get<double>("reel_minspeed") > get<double>("reel_maxspeed")) {
    throw OptionError("options " + where("reel_minspeed") + " and " + where("reel_maxspeed") +
                      ": reel_minspeed must not exceed reel_maxspeed");
  }
  if (get<double>("reel_stored_init") > get<double>("reel_capacity")) {
    throw OptionError("options " + where("reel_stored_init") + " and " + where("reel_capacity") +
                      ": a reel cannot start with more tether than it holds");
  }
  if (get<bool>("auxtethers") && get<int>("Nw") < 2) {
    throw OptionError("options " + where("auxtethers") + " and " + where("Nw") +
                      ": auxiliary tethers join neighbouring tips, so they need Nw >= 2");
  }
  const bool has_model = !get<std::string>("model").empty();
  const std::string engine = get<std::string>("engine");
  if (has_model && engine == "string" && !is_default("engine")) {
    throw OptionError("options " + where("engine") + " and " + where("model") +
                      ": a Lua model runs only on the bodies engine");
  }
  if (!has_model && engine == "bodies") {
    throw OptionError("option " + where("engine") +
                      ": the bodies engine needs a Lua model (--model FILE.lua)");
  }
}

const Options::Entry& Options::entry(const std::string& name, const char* caller) const {
  const OptionSpec* spec = find_option(name);
  const auto it = spec ? entries_.find(spec->name) : entries_.end();
  if (it == entries_.end()) {
    throw OptionError(std::string("Options::") + caller + ": " +
                      unknown_option_message(name, "program"));
  }
  return it->second;
}

namespace {
[[noreturn]] void type_mismatch(const std::string& name, const char* wanted) {
  const OptionSpec* spec = find_option(name);
  throw OptionError("Options::get<" + std::string(wanted) + ">(\"" + name + "\"): option " + name +
                    " is " + option_type_name(spec->type()) + ", not " + wanted);
}
}  // namespace

template <>
bool Options::get<bool>(const std::string& name) const {
  const Entry& e = entry(name, "get<bool>");
  if (!std::holds_alternative<bool>(e.value)) type_mismatch(name, "bool");
  return std::get<bool>(e.value);
}

template <>
std::int64_t Options::get<std::int64_t>(const std::string& name) const {
  const Entry& e = entry(name, "get<int64_t>");
  if (!std::holds_alternative<std::int64_t>(e.value)) type_mismatch(name, "int64_t");
  return std::get<std::int64_t>(e.value);
}

template <>
int Options::get<int>(const std::string& name) const {
  const Entry& e = entry(name, "get<int>");
  if (!std::holds_alternative<std::int64_t>(e.value)) type_mismatch(name, "int");
  const std::int64_t v = std::get<std::int64_t>(e.value);
  if (v < INT_MIN || v > INT_MAX) {
    throw OptionError("Options::get<int>(\"" + name + "\"): value " + std::to_string(v) +
                      " does not fit in an int; use get<std::int64_t>");
  }
  return static_cast<int>(v);
}

template <>
double Options::get<double>(const std::string& name) const {
  const Entry& e = entry(name, "get<double>");
  if (!std::holds_alternative<double>(e.value)) type_mismatch(name, "double");
  return std::get<double>(e.value);
}

template <>
std::string Options::get<std::string>(const std::string& name) const {
  const Entry& e = entry(name, "get<string>");
  if (!std::holds_alternative<std::string>(e.value)) type_mismatch(name, "string");
  return std::get<std::string>(e.value);
}

const std::string& Options::origin(const std::string& name) const {
  return entry(name, "origin").origin;
}

bool Options::is_default(const std::string& name) const {
  return entry(name, "is_default").origin == "default";
}

std::string Options::value_text(const std::string& name) const {
  return describe_value(entry(name, "value_text").value);
}

SimOptions Options::values() const {
  SimOptions s;
  for (const auto& spec : option_registry()) {
    const Value& v = entries_.at(spec.name).value;
    std::visit(
        [&](auto member) {
          using M = std::remove_reference_t<decltype(s.*member)>;
          if constexpr (std::is_same_v<M, int>) {
            s.*member = static_cast<int>(std::get<std::int64_t>(v));
          } else {
            s.*member = std::get<M>(v);
          }
        },
        spec.field);
  }
  if (!s.model.empty() && is_default("engine")) s.engine = "bodies";
  return s;
}

Options load_options(int argc, const char* const* argv) {
  Options opts;
  bool help = false;
  const auto items = tokenize(argc, argv, &help);
  // The configuration file named on the command line (the last --config wins) is read first.
  for (const auto& item : items) {
    if (find_option(item.name)->name == "config") apply_item(opts, item);
  }
  opts.load_file(opts.get<std::string>("config"), !opts.is_default("config"));
  opts.apply_command_line(argc, argv);
  opts.validate_combinations();
  return opts;
}

}  // namespace ves::io

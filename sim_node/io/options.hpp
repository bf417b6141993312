// Run options of vesvision: every command-line/configuration-file option of the seed's Table 1
// ("Command line/config. file options for VESVISION-v2", ESAIL D51.1 section 3) by its exact
// name and default, plus the options the later issues need (output, pacing, engine, ...).
//
// Sources and precedence (docs/options.md):
//   1. built-in defaults (the registry below);
//   2. the configuration file: `--config FILE` if given on the command line (then it must
//      exist), otherwise "Vesvision.conf" in the working directory if it exists;
//   3. the command line, which wins regardless of where `--config` appears on it.
// Every value is parsed with its type and checked against its rule as soon as it is set; the
// rules that involve several options (reel_minspeed <= reel_maxspeed, ...) are checked after all
// sources are read. Any failure throws ves::io::OptionError with a message naming the option,
// the value, where it came from (command line or file:line) and the reason.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace ves::io {

// A bad option name, value or combination; what() is the full user-facing message.
class OptionError : public std::runtime_error {
 public:
  explicit OptionError(const std::string& message) : std::runtime_error(message) {}
};

enum class OptionType { kBool, kInt, kDouble, kString };

// "bool", "int", "double" or "string".
const char* option_type_name(OptionType type);

// Every option value, as one plain struct. Member names are the option names exactly (so
// `grep CFL` finds both); the values are the defaults only after Options::values().
struct SimOptions {
  // --- Table 1 of the seed, in the seed's order -------------------------------------------
  double SWangle{};                    // [deg] added solar wind direction angle (about +z)
  bool record_frames{};                // record every drawn frame as an image file
  double max_resistance{};             // [Ohm] maximum potentiometer resistance
  double gun_maxcurrent{};             // [A] electron gun current limit
  double gun_maxvoltage{};             // [V] electron gun voltage limit
  double gun_perveance{};              // [A/V^(3/2)] gun perveance limit, I <= K V^(3/2)
  double gun_maxpower{};               // [W] electron gun power limit
  bool circular_initial_auxtethers{};  // auxiliary tethers start as arcs (else straight)
  bool fog{};                          // fog effect in rendering
  std::string config;                  // configuration file name
  std::string eventfile;               // keypress/event script file name
  double tmax{};                       // [s] end time of the simulation, < 0: no end
  double spinperiod{};                 // [s] spin period of the rig
  double L0init{};                     // [m] initial main tether length
  double t_forced_spinup{};            // [s] duration of the smooth initial spin-up
  double rw{};                         // [m] wire radius
  double rwauxrel{};                   // [1] auxiliary / main tether wire radius
  double rwextrarel{};                 // [1] extra / main tether wire radius
  double rwstar{};                     // [m] effective electric radius of a tether
  double extratether_rel_length{};     // [1] extra / main tether length
  double rhow{};                       // [kg/m^3] tether material density
  double rhowauxrel{};                 // [1] auxiliary / main tether material density
  double rhowextrarel{};               // [1] extra / main tether material density
  double Young{};                      // [Pa] Young's modulus of the tether material
  double Youngauxrel{};                // [1] auxiliary / main tether Young's modulus
  double Youngextrarel{};              // [1] extra / main tether Young's modulus
  double endmass{};                    // [kg] Remote Unit mass at each tether tip
  double endmass1_factor{};            // [1] factor on the end mass of tether (node) 1
  double scmass{};                     // [kg] spacecraft body mass
  double auxmidmass{};                 // [kg] point mass at the middle of each auxiliary tether
  double extraendmass{};               // [kg] point mass at the tip of each extra tether
  bool endmassmethod_explicit{};       // end mass as a point (else tip line-density enhancement)
  double CFL{};                        // [1] Courant-Friedrichs-Lewy number of the time step
  double dt_flightalgo{};              // [s] interval between flight algorithm calls
  double material_damping{};           // [1] dimensionless material damping coefficient
  double hoytether_angle{};            // [deg] Hoytether diagonal/parallel wire angle
  int Np{};                            // points per main tether
  int Npaux{};                         // points per auxiliary tether, -1: derived
  bool auxtethers{};                   // auxiliary tethers between neighbouring tips
  bool exclude_auxtether1{};           // leave out auxiliary tether 1 (numbers start at 0)
  bool exclude_extratether1{};         // leave out extra tether 1
  bool extratethers{};                 // extra tethers outward from the Remote Units
  bool coulomb_repulsion{};            // approximate Coulomb repulsion between tethers
  bool gravitygradient{};              // LEO gravity gradient force
  double gravitygradient_alt{};        // [km] orbital altitude for the gravity gradient
  double auxtether_lengthcoeff{};      // [1] auxiliary tether length / nominal circle arc
  int Nw{};                            // number of main tethers
  bool realsw{};                       // real (OMNIWeb) solar wind, else constant nSW, vSW
  int yyyymmdd{};                      // solar wind start date
  int hhmm{};                          // solar wind start hour and minute (UTC)
  double sc_radius{};                  // [m] spacecraft radius
  double nSW{};                        // [1/m^3] constant solar wind density (realsw false)
  double vSW{};                        // [m/s] constant solar wind speed (realsw false)
  double gun_rel_energywidth{};        // [1] electron beam dE/E
  double gun_min_energywidth{};        // [eV] electron beam dE at small beam energy
  double reel_minspeed{};              // [m/s] minimum reel outlet speed (positive outward)
  double reel_maxspeed{};              // [m/s] maximum reel outlet speed
  double reel_maxacc{};                // [m/s^2] maximum reel outlet acceleration
  double r_AU{};                       // [au] distance from the Sun
  double thermal_alpha{};              // [1] wire optical absorptivity (1 - albedo)
  double thermal_epsilon{};            // [1] wire infrared emissivity
  double thermal_expansion{};          // [1/K] wire linear thermal expansion coefficient

  // --- Added by vesvision for the later issues (docs/options.md) ----------------------------
  double tether_voltage{};         // [V] tether voltage until the electron gun model sets it
  double reel_capacity{};          // [m] tether length a full main reel holds
  double reel_stored_init{};       // [m] tether length on each main reel at t = 0
  double resistivity{};            // [Ohm m] electric resistivity of the wire material
  double wire_heat_capacity{};     // [J/(kg K)] specific heat capacity of the wire material
  bool electric_model{};           // solve the tether circuits (else fixed tether_voltage)
  double electric_dt{};            // [s] between circuit solves
  bool thermal_model{};            // wire temperatures drive the rest length
  double thermal_dt{};             // [s] between temperature updates
  double coulomb_dt{};             // [s] between Coulomb force updates
  double reel_min_leader{};        // [m] shortest outlet a main reel keeps out
  std::string sc_inertia;          // [kg m^2] spacecraft inertia tensor text ("": uniform sphere)
  std::string omni_dir;            // folder of the OMNI yearly files ("" -> $VES_OMNI_DIR, ...)
  bool fill_missing_years{};       // continue past the data with synthetic wind
  double dt_output{};              // [s] interval of the time-series output
  std::string output;              // output file base name (".csv" / ".nc" appended)
  std::string output_format;       // csv | netcdf | both
  int output_flush_every{};        // records between flushes of the output files
  std::string pacing;              // lockstep | realtime | free
  std::string algorithm;           // flight algorithm for pacing=free ("none": none)
  double flight_timeout{};         // [s] lock-step wait for the flight node per tick
  double flight_wait_first{};      // [s] lock-step wait for the first answer (< 0: forever)
  double lockstep_poll{};          // [ms] lock-step: poll for the answer before blocking
  std::string flight_lost_policy;  // continue | stop
  double scene_rate{};             // [1/s] scene samples per wall second for viewers
  std::string publish_scene;       // auto (free: no, else yes) | true | false
  double sensor_noise{};           // [1] relative noise on the virtual sensors
  std::string partition;           // DDS partition of the run
  std::string dds_profile;         // DDS participant profile
  std::string qos_file;            // DDS QoS XML file ("" -> the built-in idl/vesvision_qos.xml)
  double speed{};                  // [1] simulated seconds per wall second with realtime pacing
  int domain_id{};                 // DDS domain id
  std::int64_t seed{};             // random generator seed (sensor noise, gap filling)
  std::string engine;              // string | bodies
  std::string model;               // Lua model file for the bodies engine
  int threads{};                   // OpenMP threads, 0: the OpenMP default
  double progress{};               // [s] wall time between progress lines, 0: none
};

// One registered option.
struct OptionSpec {
  using Field = std::variant<bool SimOptions::*, int SimOptions::*, std::int64_t SimOptions::*,
                             double SimOptions::*, std::string SimOptions::*>;
  // Returns "" if the value is acceptable, otherwise the reason it is not.
  using Rule =
      std::function<std::string(const std::variant<bool, std::int64_t, double, std::string>&)>;
  std::string name;
  Field field;
  std::string default_text;  // the default as the user would type it
  std::string unit;          // "" when not applicable, "1" when dimensionless
  std::string meaning;
  std::string group;      // section in the help text
  std::string rule_text;  // the rule in words, for the help text ("> 0"); "" if none
  Rule rule;              // empty: any value of the type (doubles must always be finite)
  OptionType type() const;
};

// Every option, in the order of the help text (Table 1 first, in the seed's order).
const std::vector<OptionSpec>& option_registry();

// The registered option with this exact name, or nullptr.
const OptionSpec* find_option(const std::string& name);

// The registered option nearest to a misspelled name (case-insensitive Levenshtein distance),
// or "" when nothing is reasonably close.
std::string nearest_option_name(const std::string& misspelled);

// The help text for `sim_node --help`: usage, sources, and every option with its type, default,
// unit and meaning, grouped.
std::string options_help_text(const std::string& program_name);

// A set of option values with where each came from.
class Options {
 public:
  using Value = std::variant<bool, std::int64_t, double, std::string>;

  Options();  // every option at its default

  // Sets one option from text (typed parse, then its rule). `origin` names the source for
  // messages ("command line", "run.conf:12"). Throws OptionError.
  void set(const std::string& name, const std::string& value_text, const std::string& origin);

  // Reads a configuration file (format in docs/options.md). A missing file is an error when
  // `required`, otherwise nothing happens. Returns whether the file was read.
  bool load_file(const std::string& path, bool required);

  // Applies command-line arguments (argv[0] is skipped): `--name=value`, `--name value`,
  // `--flag`, `--no-flag`; `--help`/`-h` only sets help_requested(). Does not read any
  // configuration file (load_options() does the whole sequence).
  void apply_command_line(int argc, const char* const* argv);

  // The checks involving several options; throws OptionError.
  void validate_combinations() const;

  // Typed access; T must match the option's type (bool, int or std::int64_t for int options,
  // double, std::string). Throws OptionError for an unknown name or a type mismatch.
  template <typename T>
  T get(const std::string& name) const;

  // "default", "command line" or "FILE:LINE".
  const std::string& origin(const std::string& name) const;
  bool is_default(const std::string& name) const;

  // The value as text, as the user would write it (doubles exactly, with %.17g).
  std::string value_text(const std::string& name) const;

  // All values as a plain struct, with the derived values resolved (Npaux -1 stays -1: its
  // derivation belongs to the string engine; engine becomes "bodies" when a model is given
  // and engine was not set).
  SimOptions values() const;

  bool help_requested() const { return help_requested_; }
  // Configuration file actually read, "" if none.
  const std::string& config_file_read() const { return config_file_read_; }

 private:
  struct Entry {
    Value value;
    std::string origin;
  };
  const Entry& entry(const std::string& name, const char* caller) const;

  std::map<std::string, Entry> entries_;
  bool help_requested_ = false;
  std::string config_file_read_;
};

template <>
bool Options::get<bool>(const std::string& name) const;
template <>
int Options::get<int>(const std::string& name) const;
template <>
std::int64_t Options::get<std::int64_t>(const std::string& name) const;
template <>
double Options::get<double>(const std::string& name) const;
template <>
std::string Options::get<std::string>(const std::string& name) const;

// The whole sequence: defaults, configuration file, command line, combination checks.
// Throws OptionError.
Options load_options(int argc, const char* const* argv);

// Parses a boolean as the options do: true/false, 1/0, yes/no, on/off (any case).
// Returns false (and leaves `out` alone) for anything else.
bool parse_bool_text(const std::string& text, bool& out);

// Whether yyyymmdd is a valid Gregorian calendar date (years 1000-9999).
bool is_valid_yyyymmdd(std::int64_t yyyymmdd);
// Whether hhmm is a valid time of day, 0000-2359.
bool is_valid_hhmm(std::int64_t hhmm);

}  // namespace ves::io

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

#include "physics/string/string_params.hpp"

namespace ves::io {

// A bad option name, value or combination; what() is the full user-facing message.
class OptionError : public std::runtime_error {
 public:
  explicit OptionError(const std::string& message) : std::runtime_error(message) {}
};

enum class OptionType { kBool, kInt, kDouble, kString };

// "bool", "int", "double" or "string".
const char* option_type_name(OptionType type);

// Every option value, as one plain struct. The string engine's parameters are its base: the
// fields of StringRigParams are the options of the same names, so a run hands them to the
// engine as they are (no copy field by field). Member names are the option names exactly (so
// `grep CFL` finds both). Only Options::values() gives the registry's defaults: the members
// here are zero, and StringRigParams' in-class defaults are checked against the registry by
// tests/io/option_defaults_test.cpp. Never declare a StringRigParams field again here: the
// member would hide the engine's, and the engine would not see the option.
struct SimOptions : StringRigParams {
  // --- Table 1 options that are not string-engine parameters, in the seed's order -----------
  bool record_frames{};          // record every drawn frame as an image file
  bool fog{};                    // fog effect in rendering
  std::string config;            // configuration file name
  std::string eventfile;         // keypress/event script file name
  double tmax{};                 // [s] end time of the simulation, < 0: no end
  double dt_flightalgo{};        // [s] interval between flight algorithm calls
  bool gravitygradient{};        // LEO gravity gradient force
  double gravitygradient_alt{};  // [km] orbital altitude for the gravity gradient
  bool realsw{};                 // real (OMNIWeb) solar wind, else constant nSW, vSW
  int yyyymmdd{};                // solar wind start date
  int hhmm{};                    // solar wind start hour and minute (UTC)

  // --- Added by vesvision for the later issues (docs/options.md) ----------------------------
  // sc_inertia: the option's text; StringSimulation turns it into StringRigParams::sc_inertia
  // (a tensor), so this field's name differs from the option's.
  std::string sc_inertia_text;     // [kg m^2] spacecraft inertia tensor text ("": uniform sphere)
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
  std::string security;            // secure mode: this role's scripts/ves-pki folder ("": off)
  double speed{};                  // [1] simulated seconds per wall second with realtime pacing
  int domain_id{};                 // DDS domain id
  std::int64_t seed{};             // random generator seed (sensor noise, gap filling)
  std::string engine;              // string | bodies
  std::string model;               // Lua model file for the bodies engine
  int threads{};                   // OpenMP threads, 0: the OpenMP default
  double progress{};               // [s] wall time between progress lines, 0: none
  // Checkpoints (docs/checkpoints.md).
  double checkpoint_every{};  // [s] simulated time between checkpoints, 0: no checkpoints
  int checkpoint_keep{};      // checkpoint files kept (the newest and older ones)
  std::string restore;        // checkpoint file to continue ("" : a new run)
  // Bodies engine (Lua models) only.
  std::string output_bodies;  // bodies written to the output: global names or ids, "": all
  std::string output_forces;  // interaction forces whose tension is written
  std::string dump;           // vesDumpState-format state file at the end (also after a signal)
  std::string blowup_dump;    // where the last good state goes after a blow-up
  std::string key;            // scripted keys "T:K[,T:K...]" (added to the event script)
  std::string algorithm_param;  // "NAME=VALUE[,...]" for the in-process algorithm
};

// One registered option.
struct OptionSpec {
  using Field = std::variant<bool SimOptions::*, int SimOptions::*, std::int64_t SimOptions::*,
                             double SimOptions::*, std::string SimOptions::*>;
  // Returns "" if the value is acceptable, otherwise the reason it is not.
  using Rule =
      std::function<std::string(const std::variant<bool, std::int64_t, double, std::string>&)>;
  std::string name;                  // the documented spelling (option names are case-sensitive)
  std::vector<std::string> aliases;  // other accepted spellings, shown in --help next to name
  Field field;
  bool string_engine_parameter = false;  // field is a StringRigParams member
  std::string default_text;              // the default as the user would type it
  std::string unit;                      // "" when not applicable, "1" when dimensionless
  std::string meaning;
  std::string group;      // section in the help text
  std::string rule_text;  // the rule in words, for the help text ("> 0"); "" if none
  Rule rule;              // empty: any value of the type (doubles must always be finite)
  // Repeatable on the command line: each occurrence adds to the list ("a,b"), instead of
  // replacing the value.
  bool repeatable = false;
  // Means something to a bodies-engine Lua model too (else only to the string engine's rig;
  // a Lua run given it says that it is ignored).
  bool applies_to_bodies = false;
  OptionType type() const;
};

// Every option, in the order of the help text (Table 1 first, in the seed's order).
const std::vector<OptionSpec>& option_registry();

// The registered option with this exact name or alias, or nullptr.
const OptionSpec* find_option(const std::string& name);

// The registered option nearest to a misspelled name or alias (case-insensitive Levenshtein
// distance), by its documented name, or "" when nothing is reasonably close.
std::string nearest_option_name(const std::string& misspelled);

// The help text for `sim_node --help`: usage, sources, and every option with its type, default,
// unit and meaning, grouped.
std::string options_help_text(const std::string& program_name);

// A set of option values with where each came from.
class Options {
 public:
  using Value = std::variant<bool, std::int64_t, double, std::string>;

  Options();  // every option at its default

  // Sets one option from text (typed parse, then its rule). `name` may be an alias; messages
  // name the option as it was written. `origin` names the source for messages ("command
  // line", "run.conf:12"). Throws OptionError.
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

  // Typed access by name or alias; T must match the option's type (bool, int or std::int64_t
  // for int options, double, std::string). Throws OptionError for an unknown name or a type
  // mismatch.
  template <typename T>
  T get(const std::string& name) const;

  // "default", "command line" or "FILE:LINE".
  const std::string& origin(const std::string& name) const;
  bool is_default(const std::string& name) const;

  // The value as text, as the user would write it (doubles as the shortest text that reads
  // back to the same value).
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

// Tests of the option registry, parsing, precedence and error messages (sim_node/io/options).
// The seed's Table 1 (ESAIL D51.1, "Command line/config. file options for VESVISION-v2") is
// written out here independently of the registry, with the PDF's garbling repaired as the lead
// engineer specified ("Vesvision. conf" -> "Vesvision.conf", hhmm "0000").
#include "io/options.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using ves::io::find_option;
using ves::io::load_options;
using ves::io::nearest_option_name;
using ves::io::option_registry;
using ves::io::OptionError;
using ves::io::Options;
using ves::io::options_help_text;
using ves::io::OptionSpec;
using ves::io::OptionType;

namespace {

struct SeedRow {
  const char* name;
  const char* default_text;
  OptionType type;
};

// Table 1 as the seed gives it, in its order.
const std::vector<SeedRow>& seed_table1() {
  static const std::vector<SeedRow> rows = {
      {"SWangle", "0.0", OptionType::kDouble},
      {"record_frames", "false", OptionType::kBool},
      {"max_resistance", "1e9", OptionType::kDouble},
      {"gun_maxcurrent", "0.05", OptionType::kDouble},
      {"gun_maxvoltage", "4e4", OptionType::kDouble},
      {"gun_perveance", "6e-7", OptionType::kDouble},
      {"gun_maxpower", "400", OptionType::kDouble},
      {"circular_initial_auxtethers", "true", OptionType::kBool},
      {"fog", "true", OptionType::kBool},
      {"config", "Vesvision.conf", OptionType::kString},
      {"eventfile", "SDF.ves", OptionType::kString},
      {"tmax", "-1", OptionType::kDouble},
      {"spinperiod", "2500", OptionType::kDouble},
      {"L0init", "20e3", OptionType::kDouble},
      {"t_forced_spinup", "480", OptionType::kDouble},
      {"rw", "1.8e-5", OptionType::kDouble},
      {"rwauxrel", "1.0", OptionType::kDouble},
      {"rwextrarel", "1.0", OptionType::kDouble},
      {"rwstar", "1e-3", OptionType::kDouble},
      {"extratether_rel_length", "0.5", OptionType::kDouble},
      {"rhow", "2.7e3", OptionType::kDouble},
      {"rhowauxrel", "1.0", OptionType::kDouble},
      {"rhowextrarel", "1.0", OptionType::kDouble},
      {"Young", "7.2e10", OptionType::kDouble},
      {"Youngauxrel", "1.0", OptionType::kDouble},
      {"Youngextrarel", "1.0", OptionType::kDouble},
      {"endmass", "0.3", OptionType::kDouble},
      {"endmass1_factor", "1.0", OptionType::kDouble},
      {"scmass", "1e3", OptionType::kDouble},
      {"auxmidmass", "0.0", OptionType::kDouble},
      {"extraendmass", "0.15", OptionType::kDouble},
      {"endmassmethod_explicit", "true", OptionType::kBool},
      {"CFL", "0.7", OptionType::kDouble},
      {"dt_flightalgo", "5.0", OptionType::kDouble},
      {"material_damping", "5e-4", OptionType::kDouble},
      {"hoytether_angle", "30", OptionType::kDouble},
      {"Np", "30", OptionType::kInt},
      {"Npaux", "-1", OptionType::kInt},
      {"auxtethers", "false", OptionType::kBool},
      {"exclude_auxtether1", "false", OptionType::kBool},
      {"exclude_extratether1", "false", OptionType::kBool},
      {"extratethers", "false", OptionType::kBool},
      {"coulomb_repulsion", "false", OptionType::kBool},
      {"gravitygradient", "false", OptionType::kBool},
      {"gravitygradient_alt", "5e3", OptionType::kDouble},
      {"auxtether_lengthcoeff", "1.0", OptionType::kDouble},
      {"Nw", "70", OptionType::kInt},
      {"realsw", "true", OptionType::kBool},
      {"yyyymmdd", "20000101", OptionType::kInt},
      {"hhmm", "0000", OptionType::kInt},
      {"sc_radius", "1.0", OptionType::kDouble},
      {"nSW", "7.3e6", OptionType::kDouble},
      {"vSW", "400e3", OptionType::kDouble},
      {"gun_rel_energywidth", "0.02", OptionType::kDouble},
      {"gun_min_energywidth", "50.0", OptionType::kDouble},
      {"reel_minspeed", "-0.1", OptionType::kDouble},
      {"reel_maxspeed", "0.1", OptionType::kDouble},
      {"reel_maxacc", "0.1", OptionType::kDouble},
      {"r_AU", "1.0", OptionType::kDouble},
      {"thermal_alpha", "0.1", OptionType::kDouble},
      {"thermal_epsilon", "0.03", OptionType::kDouble},
      {"thermal_expansion", "2.31e-5", OptionType::kDouble},
  };
  return rows;
}

// Options the later issues need (names fixed by the lead's brief), with their types.
const std::vector<std::pair<const char*, OptionType>>& added_options() {
  static const std::vector<std::pair<const char*, OptionType>> rows = {
      {"dt_output", OptionType::kDouble},
      {"output", OptionType::kString},
      {"output_format", OptionType::kString},
      {"tether_voltage", OptionType::kDouble},
      {"reel_capacity", OptionType::kDouble},
      {"resistivity", OptionType::kDouble},
      {"wire_heat_capacity", OptionType::kDouble},
      {"pacing", OptionType::kString},
      {"speed", OptionType::kDouble},
      {"domain_id", OptionType::kInt},
      {"seed", OptionType::kInt},
      {"engine", OptionType::kString},
      {"model", OptionType::kString},
      {"threads", OptionType::kInt},
      {"progress", OptionType::kDouble},
  };
  return rows;
}

// A temporary file that is removed at the end of the test.
struct TempFile {
  std::string path;
  explicit TempFile(const std::string& contents) {
    char name[] = "/tmp/ves_options_test_XXXXXX";
    const int fd = mkstemp(name);
    close(fd);
    path = name;
    std::ofstream(path) << contents;
  }
  ~TempFile() { std::remove(path.c_str()); }
};

// Runs load_options on a command line given as strings.
Options load(std::vector<std::string> args) {
  args.insert(args.begin(), "sim_node");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  return load_options(static_cast<int>(argv.size()), argv.data());
}

// The message of the OptionError thrown by f, or "" if none was thrown.
template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const OptionError& e) {
    return e.what();
  }
  return "";
}

// Commands run in a fresh empty directory, so no stray Vesvision.conf is picked up.
class OptionsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char dir[] = "/tmp/ves_options_dir_XXXXXX";
    ASSERT_NE(mkdtemp(dir), nullptr);
    dir_ = dir;
    char buf[4096];
    ASSERT_NE(getcwd(buf, sizeof buf), nullptr);
    old_cwd_ = buf;
    ASSERT_EQ(chdir(dir_.c_str()), 0);
  }
  void TearDown() override {
    ASSERT_EQ(chdir(old_cwd_.c_str()), 0);
    std::remove((dir_ + "/Vesvision.conf").c_str());
    rmdir(dir_.c_str());
  }
  std::string dir_, old_cwd_;
};

}  // namespace

TEST(OptionRegistry, EverySeedTable1OptionWithItsDefaultAndType) {
  const Options opts;
  for (const auto& row : seed_table1()) {
    const auto* spec = find_option(row.name);
    ASSERT_NE(spec, nullptr) << row.name;
    EXPECT_EQ(spec->default_text, row.default_text) << row.name;
    EXPECT_EQ(spec->type(), row.type) << row.name;
    EXPECT_FALSE(spec->meaning.empty()) << row.name;
    EXPECT_TRUE(opts.is_default(row.name));
    // The stored value equals the seed's default parsed independently.
    switch (row.type) {
      case OptionType::kDouble:
        EXPECT_EQ(opts.get<double>(row.name), std::stod(row.default_text)) << row.name;
        break;
      case OptionType::kInt:
        EXPECT_EQ(opts.get<std::int64_t>(row.name), std::stoll(row.default_text)) << row.name;
        break;
      case OptionType::kBool:
        EXPECT_EQ(opts.get<bool>(row.name), std::string(row.default_text) == "true") << row.name;
        break;
      case OptionType::kString:
        EXPECT_EQ(opts.get<std::string>(row.name), row.default_text) << row.name;
        break;
    }
  }
  // Table 1 comes first in the registry, in the seed's order.
  const auto& reg = ves::io::option_registry();
  ASSERT_GE(reg.size(), seed_table1().size());
  for (std::size_t i = 0; i < seed_table1().size(); ++i) {
    EXPECT_EQ(reg[i].name, seed_table1()[i].name);
  }
}

TEST(OptionRegistry, AddedOptionsHaveDefaultsUnitsAndMeanings) {
  for (const auto& [name, type] : added_options()) {
    const auto* spec = find_option(name);
    ASSERT_NE(spec, nullptr) << name;
    EXPECT_EQ(spec->type(), type) << name;
    EXPECT_FALSE(spec->meaning.empty()) << name;
  }
  const Options opts;
  EXPECT_EQ(opts.get<double>("tether_voltage"), 20e3);
  EXPECT_EQ(opts.get<double>("resistivity"), 2.65e-8);
  EXPECT_EQ(opts.get<double>("wire_heat_capacity"), 897.0);
  EXPECT_EQ(opts.get<std::string>("output_format"), "both");
  EXPECT_EQ(find_option("tether_voltage")->unit, "V");
  EXPECT_EQ(find_option("resistivity")->unit, "Ohm m");
  EXPECT_EQ(find_option("dt_output")->unit, "s");
  // Registry names are unique.
  std::set<std::string> names;
  for (const auto& spec : ves::io::option_registry()) {
    EXPECT_TRUE(names.insert(spec.name).second) << spec.name;
  }
}

TEST(OptionRegistry, StructMatchesTypedAccess) {
  Options opts;
  opts.set("CFL", "0.25", "test");
  opts.set("Np", "12", "test");
  opts.set("auxtethers", "yes", "test");
  opts.set("output", "run7", "test");
  opts.set("seed", "9000000000", "test");
  const ves::io::SimOptions s = opts.values();
  EXPECT_EQ(s.CFL, 0.25);
  EXPECT_EQ(s.Np, 12);
  EXPECT_TRUE(s.auxtethers);
  EXPECT_EQ(s.output, "run7");
  EXPECT_EQ(s.seed, 9000000000LL);
  EXPECT_EQ(s.L0init, 20e3);
  EXPECT_EQ(s.config, "Vesvision.conf");
  EXPECT_EQ(s.hhmm, 0);
  EXPECT_EQ(s.yyyymmdd, 20000101);
  EXPECT_EQ(s.engine, "string");
}

TEST_F(OptionsTest, CommandLineForms) {
  const Options o = load(
      {"--CFL=0.5", "--Np", "40", "--auxtethers", "--no-realsw", "--tmax", "-1e4", "--output=a b"});
  EXPECT_EQ(o.get<double>("CFL"), 0.5);
  EXPECT_EQ(o.get<int>("Np"), 40);
  EXPECT_TRUE(o.get<bool>("auxtethers"));
  EXPECT_FALSE(o.get<bool>("realsw"));
  EXPECT_EQ(o.get<double>("tmax"), -1e4);  // a value starting with '-' after --tmax
  EXPECT_EQ(o.get<std::string>("output"), "a b");
  EXPECT_EQ(o.origin("CFL"), "command line");
  EXPECT_TRUE(o.is_default("Nw"));
  EXPECT_TRUE(o.config_file_read().empty());  // no Vesvision.conf here: fine
  EXPECT_TRUE(load({"--help"}).help_requested());
  EXPECT_FALSE(o.help_requested());
}

TEST_F(OptionsTest, BooleansAcceptCommonSpellings) {
  for (const char* t : {"true", "TRUE", "1", "yes", "Yes", "on"}) {
    EXPECT_TRUE(load({std::string("--fog=") + t}).get<bool>("fog")) << t;
    EXPECT_FALSE(load({std::string("--fog=") + t, "--no-fog"}).get<bool>("fog")) << t;
  }
  for (const char* f : {"false", "False", "0", "no", "NO", "off"}) {
    EXPECT_FALSE(load({std::string("--fog=") + f}).get<bool>("fog")) << f;
  }
  const std::string e = error_of([] { load({"--fog=maybe"}); });
  EXPECT_NE(e.find("fog"), std::string::npos) << e;
  EXPECT_NE(e.find("maybe"), std::string::npos) << e;
  EXPECT_NE(e.find("boolean"), std::string::npos) << e;
  // --no- is only for booleans.
  EXPECT_NE(error_of([] { load({"--no-CFL"}); }).find("boolean"), std::string::npos);
}

TEST_F(OptionsTest, CommandLineWinsOverConfigRegardlessOfOrder) {
  TempFile conf(
      "# a comment line\n"
      "CFL = 0.3   # trailing comment\n"
      "Np 25\n"
      "Nw=12\n"
      "output = \"my run # 1\"\n"
      "\n"
      "auxtethers yes\n");
  // --config after the option it is overridden by, and before.
  for (const auto& args : {std::vector<std::string>{"--CFL=0.6", "--config", conf.path},
                           std::vector<std::string>{"--config=" + conf.path, "--CFL", "0.6"}}) {
    const Options o = load(args);
    EXPECT_EQ(o.get<double>("CFL"), 0.6);
    EXPECT_EQ(o.get<int>("Np"), 25);
    EXPECT_EQ(o.get<int>("Nw"), 12);
    EXPECT_EQ(o.get<std::string>("output"), "my run # 1");
    EXPECT_TRUE(o.get<bool>("auxtethers"));
    EXPECT_EQ(o.origin("Np"), conf.path + ":3");
    EXPECT_EQ(o.origin("CFL"), "command line");
    EXPECT_EQ(o.config_file_read(), conf.path);
  }
}

TEST_F(OptionsTest, DefaultConfigFileIsReadWhenPresent) {
  std::ofstream("Vesvision.conf") << "spinperiod = 1234\n";
  const Options o = load({});
  EXPECT_EQ(o.get<double>("spinperiod"), 1234.0);
  EXPECT_EQ(o.origin("spinperiod"), "Vesvision.conf:1");
  EXPECT_EQ(load({"--spinperiod=99"}).get<double>("spinperiod"), 99.0);
}

TEST_F(OptionsTest, MissingNamedConfigIsAnError) {
  const std::string e = error_of([] { load({"--config", "/nonexistent/x.conf"}); });
  EXPECT_NE(e.find("/nonexistent/x.conf"), std::string::npos) << e;
}

TEST_F(OptionsTest, UnknownOptionNamesTheNearest) {
  struct Case {
    const char* typed;
    const char* nearest;
  };
  for (const Case c :
       {Case{"cfl", "CFL"}, Case{"L0Init", "L0init"}, Case{"spin_period", "spinperiod"},
        Case{"auxtether", "auxtethers"}, Case{"gravity_gradient", "gravitygradient"},
        Case{"youngauxrel", "Youngauxrel"}, Case{"reel_maxsped", "reel_maxspeed"}}) {
    EXPECT_EQ(ves::io::nearest_option_name(c.typed), c.nearest) << c.typed;
    const std::string e = error_of([&] { load({std::string("--") + c.typed + "=1"}); });
    EXPECT_NE(e.find(std::string("unknown option '") + c.typed + "'"), std::string::npos) << e;
    EXPECT_NE(e.find(std::string("did you mean '") + c.nearest + "'"), std::string::npos) << e;
  }
  // Nothing close: no suggestion.
  EXPECT_EQ(ves::io::nearest_option_name("completely_unrelated_words"), "");
  EXPECT_EQ(error_of([] { load({"--zzzzzzzzzzzzzzzz=1"}); }).find("did you mean"),
            std::string::npos);
}

// Aliases: the DDS options' former flight_node/viewer_node spellings resolve to sim_node's
// options, from the command line and from a configuration file, and messages keep the
// spelling given.
TEST_F(OptionsTest, AliasesResolveToTheirOption) {
  ASSERT_NE(find_option("domain"), nullptr);
  EXPECT_EQ(find_option("domain")->name, "domain_id");
  EXPECT_EQ(find_option("profile")->name, "dds_profile");
  EXPECT_EQ(find_option("qos-file")->name, "qos_file");
  EXPECT_EQ(find_option("domain_id"), find_option("domain"));
  const Options o = load({"--domain", "7", "--profile=ves_udp", "--qos-file", "my.xml"});
  EXPECT_EQ(o.get<int>("domain_id"), 7);
  EXPECT_EQ(o.get<int>("domain"), 7);  // typed access by alias too
  EXPECT_EQ(o.get<std::string>("dds_profile"), "ves_udp");
  EXPECT_EQ(o.get<std::string>("qos_file"), "my.xml");
  EXPECT_EQ(o.origin("domain_id"), "command line");
  EXPECT_EQ(o.values().domain_id, 7);
  // Either spelling sets the same option: the last one given wins.
  EXPECT_EQ(load({"--domain_id", "3", "--domain", "4"}).get<int>("domain_id"), 4);
  EXPECT_EQ(load({"--domain", "4", "--domain_id", "3"}).get<int>("domain_id"), 3);
  TempFile conf("domain = 9\nprofile = ves_shm\n");
  const Options f = load({"--config", conf.path});
  EXPECT_EQ(f.get<int>("domain_id"), 9);
  EXPECT_EQ(f.get<std::string>("dds_profile"), "ves_shm");
  EXPECT_EQ(f.origin("domain_id"), conf.path + ":1");
}

TEST_F(OptionsTest, AliasErrorsNameTheSpellingGiven) {
  std::string e = error_of([] { load({"--domain", "300"}); });
  EXPECT_NE(e.find("option domain = '300' is invalid"), std::string::npos) << e;
  EXPECT_EQ(e.find("domain_id"), std::string::npos) << e;
  e = error_of([] { load({"--domain_id", "300"}); });
  EXPECT_NE(e.find("option domain_id = '300' is invalid"), std::string::npos) << e;
  e = error_of([] { load({"--profile"}); });
  EXPECT_NE(e.find("option --profile needs a value"), std::string::npos) << e;
  TempFile conf("profile = \"\"\n");
  e = error_of([&] { load({"--config", conf.path}); });
  EXPECT_NE(e.find(conf.path + ":1: option profile = '' is invalid"), std::string::npos) << e;
  // A misspelled alias suggests the documented name.
  EXPECT_EQ(nearest_option_name("domian"), "domain_id");
  EXPECT_EQ(nearest_option_name("qos-fil"), "qos_file");
}

TEST(OptionHelp, ShowsAliasesNextToTheirOption) {
  const std::string help = options_help_text("sim_node");
  for (const char* line : {"--domain_id=<int>  default 0  (also --domain)\n",
                           "--dds_profile=<string>  default ves_local  (also --profile)\n",
                           "--qos_file=<string>  default \"\"  (also --qos-file)\n"}) {
    EXPECT_NE(help.find(line), std::string::npos) << line;
  }
  // Every alias is listed, and no spelling belongs to two options.
  std::set<std::string> spellings;
  for (const OptionSpec& spec : option_registry()) {
    EXPECT_TRUE(spellings.insert(spec.name).second) << spec.name;
    for (const std::string& alias : spec.aliases) {
      EXPECT_TRUE(spellings.insert(alias).second) << alias;
      EXPECT_NE(help.find("(also --" + alias + ")"), std::string::npos) << alias;
    }
  }
}

TEST_F(OptionsTest, ConfigErrorsGiveFileAndLine) {
  TempFile bad_name("CFL = 0.5\n\n# ok\nspinperoid = 100\n");
  std::string e = error_of([&] { load({"--config", bad_name.path}); });
  EXPECT_NE(e.find(bad_name.path + ":4"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'spinperiod'"), std::string::npos) << e;

  TempFile bad_value("Np = 30\nNp = 1\n");
  e = error_of([&] { load({"--config", bad_value.path}); });
  EXPECT_NE(e.find(bad_value.path + ":2"), std::string::npos) << e;
  EXPECT_NE(e.find("Np"), std::string::npos) << e;
  EXPECT_NE(e.find("'1'"), std::string::npos) << e;
  EXPECT_NE(e.find(">= 2"), std::string::npos) << e;

  TempFile no_value("fog\n");
  e = error_of([&] { load({"--config", no_value.path}); });
  EXPECT_NE(e.find(no_value.path + ":1"), std::string::npos) << e;
  EXPECT_NE(e.find("no value"), std::string::npos) << e;

  TempFile nested("config = other.conf\n");
  e = error_of([&] { load({"--config", nested.path}); });
  EXPECT_NE(e.find(nested.path + ":1"), std::string::npos) << e;
}

TEST_F(OptionsTest, TypeErrorsNameOptionValueAndReason) {
  struct Case {
    const char* arg;
    const char* option;
    const char* value;
    const char* reason;
  };
  for (const Case c :
       {Case{"--Np=3.5", "Np", "3.5", "integer"}, Case{"--Np=many", "Np", "many", "integer"},
        Case{"--CFL=fast", "CFL", "fast", "number"},
        Case{"--L0init=20km", "L0init", "20km", "number"},
        Case{"--L0init=nan", "L0init", "nan", "finite"},
        Case{"--tmax=inf", "tmax", "inf", "finite"},
        Case{"--Nw=99999999999", "Nw", "99999999999", "range"}}) {
    const std::string e = error_of([&] { load({c.arg}); });
    EXPECT_NE(e.find(std::string("option ") + c.option), std::string::npos) << e;
    EXPECT_NE(e.find(std::string("'") + c.value + "'"), std::string::npos) << e;
    EXPECT_NE(e.find(c.reason), std::string::npos) << e;
  }
  EXPECT_NE(error_of([] { load({"--Np"}); }).find("needs a value"), std::string::npos);
  EXPECT_NE(error_of([] { load({"stray"}); }).find("unexpected argument 'stray'"),
            std::string::npos);
  // Typed access with the wrong type.
  const Options o;
  EXPECT_NE(error_of([&] { o.get<int>("CFL"); }).find("CFL is double"), std::string::npos);
  EXPECT_NE(error_of([&] { o.get<double>("Cfl"); }).find("did you mean 'CFL'"), std::string::npos);
}

TEST_F(OptionsTest, ImpossibleValuesAreRejectedWithTheReason) {
  struct Case {
    const char* arg;
    const char* reason;
  };
  for (const Case c : {Case{"--endmass=-0.1", ">= 0"},
                       Case{"--scmass=0", "> 0"},
                       Case{"--Np=1", ">= 2"},
                       Case{"--Npaux=0", "-1 (derived) or >= 2"},
                       Case{"--Nw=0", ">= 1"},
                       Case{"--CFL=1", "(0, 1)"},
                       Case{"--CFL=0", "(0, 1)"},
                       Case{"--yyyymmdd=20010229", "valid date"},
                       Case{"--yyyymmdd=20001301", "valid date"},
                       Case{"--hhmm=2400", "valid time"},
                       Case{"--hhmm=1260", "valid time"},
                       Case{"--r_AU=0", "> 0"},
                       Case{"--spinperiod=-5", "> 0"},
                       Case{"--thermal_alpha=1.5", "[0, 1]"},
                       Case{"--rw=0", "> 0"},
                       Case{"--output_format=hdf", "csv, netcdf, both"},
                       Case{"--pacing=fast", "lockstep, realtime, free"},
                       Case{"--domain_id=300", "[0, 232]"},
                       Case{"--reel_minspeed=0.05", "<= 0"},
                       Case{"--hoytether_angle=90", "[0, 90)"}}) {
    const std::string e = error_of([&] { load({c.arg}); });
    EXPECT_NE(e.find(c.reason), std::string::npos) << c.arg << " -> " << e;
  }
  // Valid edge values pass.
  EXPECT_NO_THROW(load(
      {"--yyyymmdd=20000229", "--hhmm=2359", "--Npaux=2", "--Np=2", "--endmass=0", "--CFL=0.999"}));
  EXPECT_EQ(load({"--hhmm=0930"}).get<int>("hhmm"), 930);
}

TEST_F(OptionsTest, CombinationRules) {
  std::string e = error_of([] { load({"--reel_minspeed=-0.01", "--reel_maxspeed=0"}); });
  EXPECT_EQ(e, "");
  e = error_of([] { load({"--reel_maxspeed=0.01", "--reel_stored_init=30e3"}); });
  EXPECT_NE(e.find("reel_stored_init = 30000 (command line)"), std::string::npos) << e;
  EXPECT_NE(e.find("reel_capacity = 25000 (default)"), std::string::npos) << e;
  e = error_of([] { load({"--auxtethers", "--Nw=1"}); });
  EXPECT_NE(e.find("Nw >= 2"), std::string::npos) << e;
  e = error_of([] { load({"--engine=bodies"}); });
  EXPECT_NE(e.find("--model"), std::string::npos) << e;
  e = error_of([] { load({"--engine=string", "--model=x.lua"}); });
  EXPECT_NE(e.find("bodies"), std::string::npos) << e;
  // A model alone selects the bodies engine.
  EXPECT_EQ(load({"--model=x.lua"}).values().engine, "bodies");
}

namespace {
// Collapses every run of white space into one blank.
std::string squeeze(const std::string& s) {
  std::string out;
  for (char c : s) {
    const bool blank = c == ' ' || c == '\n' || c == '\t';
    if (blank && (out.empty() || out.back() == ' ')) continue;
    out += blank ? ' ' : c;
  }
  return out;
}
}  // namespace

TEST(OptionHelp, ListsEveryOptionWithDefaultUnitAndMeaning) {
  const std::string help = ves::io::options_help_text("sim_node");
  for (const auto& spec : ves::io::option_registry()) {
    const std::string head = "\n  --" + spec.name + "=<";
    const std::size_t at = help.find(head);
    ASSERT_NE(at, std::string::npos) << spec.name;
    std::size_t end = std::min(help.find("\n  --", at + 1), help.find("\n\n", at + 1));
    const std::string entry = squeeze(help.substr(at, end - at));
    const std::string def = spec.default_text.empty() ? std::string("\"\"") : spec.default_text;
    EXPECT_NE(entry.find("default " + def), std::string::npos) << entry;
    if (!spec.unit.empty()) {
      EXPECT_NE(entry.find("[" + spec.unit + "]"), std::string::npos) << entry;
    }
    EXPECT_NE(entry.find(squeeze(spec.meaning)), std::string::npos) << entry;
  }
  EXPECT_NE(help.find("--help"), std::string::npos);
  EXPECT_NE(help.find("--CFL=<double>  default 0.7 [1]"), std::string::npos);
  // Every line fits in 100 columns.
  std::istringstream lines(help);
  std::string line;
  while (std::getline(lines, line)) EXPECT_LE(line.size(), 100u) << line;
}

TEST(OptionDocs, OptionsMdMentionsEveryOption) {
  std::ifstream in(std::string(VES_SOURCE_DIR) + "/docs/options.md");
  ASSERT_TRUE(in.good()) << "docs/options.md missing";
  std::string doc, line;
  while (std::getline(in, line)) doc += line + "\n";
  for (const auto& spec : ves::io::option_registry()) {
    EXPECT_NE(doc.find("`" + spec.name + "`"), std::string::npos) << spec.name;
  }
}

// Helpers of the in-process sim_node tests: options from "name=value" pairs, temporary files and
// a free-pacing run loop with an optional flight algorithm linked in (the same loop as
// the run layer (pacer.cpp)'s free pacing: events, sensors, algorithm, commands, advance).
#pragma once

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "algorithm_registry.hpp"
#include "flight_runner.hpp"
#include "io/options.hpp"
#include "string_simulation.hpp"

namespace ves::app::test {

// Options at their defaults, then the command-line arguments `args` (no configuration file),
// checked like sim_node checks them.
inline io::Options options_from_command_line(const std::vector<std::string>& args) {
  std::vector<const char*> argv = {"test"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  io::Options o;
  o.apply_command_line(static_cast<int>(argv.size()), argv.data());
  o.validate_combinations();
  return o;
}

// Options at their defaults (constant solar wind), then `--name=value` for each pair.
inline io::SimOptions make_options(const std::vector<std::string>& settings) {
  std::vector<std::string> args = {"--realsw=false"};
  for (const std::string& s : settings) args.push_back("--" + s);
  return options_from_command_line(args).values();
}

// A fresh directory under the system temp dir, unique to this process and name.
inline std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("ves_app_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void write_file(const std::filesystem::path& p, const std::string& text) {
  std::FILE* f = std::fopen(p.c_str(), "wb");
  if (f == nullptr) throw std::runtime_error("cannot write " + p.string());
  std::fwrite(text.data(), 1, text.size(), f);
  std::fclose(f);
}

inline std::string read_file(const std::filesystem::path& p) {
  std::string out;
  std::FILE* f = std::fopen(p.c_str(), "rb");
  if (f == nullptr) return out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) out.append(buf, n);
  std::fclose(f);
  return out;
}

// Runs `sim` free to t_end_s, with `algorithm` ("" = none) in-process and the parameters of the
// option algorithm_param. `on_tick(sensors)` is called at every tick with the sensors the
// algorithm saw.
inline void run_free(StringSimulation& sim, const std::string& algorithm, double t_end_s,
                     const std::function<void(const SensorsData&)>& on_tick = nullptr) {
  std::optional<flight::FlightRunner> runner;
  if (!algorithm.empty()) {
    runner.emplace(flight::find_algorithm(algorithm));
    runner->set_limits(sim.limits());
    runner->set_parameters(flight::parse_algorithm_parameters({sim.options().algorithm_param}));
  }
  const double dt = sim.options().dt_flightalgo;
  for (std::uint64_t k = 0;; ++k) {
    const double t_k = static_cast<double>(k) * dt;
    if (t_k >= t_end_s) break;
    if (!sim.handle_due_events(t_k)) break;
    const SensorsData s = sim.sensors(k);
    if (runner) sim.apply(runner->step(s));
    if (on_tick) on_tick(s);
    sim.take_events();
    sim.advance_to(std::min(t_end_s, t_k + dt));
  }
}

}  // namespace ves::app::test

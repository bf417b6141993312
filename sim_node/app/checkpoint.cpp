#include "checkpoint.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <set>
#include <sstream>

namespace ves::app {

std::string checkpoint_path(const std::string& output_base, int generation) {
  return output_base + ".checkpoint" + (generation > 0 ? "." + std::to_string(generation) : "") +
         ".nc";
}

void rotate_checkpoints(const std::string& output_base, int keep) {
  if (keep < 2) return;  // the new file simply replaces the one there (an atomic rename)
  std::remove(checkpoint_path(output_base, keep - 1).c_str());
  for (int g = keep - 2; g >= 1; --g)
    std::rename(checkpoint_path(output_base, g).c_str(),
                checkpoint_path(output_base, g + 1).c_str());
  // Generation 0 is linked (not moved) to 1, so OUTPUT.checkpoint.nc exists at every moment
  // until the new file replaces it.
  const std::string newest = checkpoint_path(output_base, 0);
  if (::link(newest.c_str(), checkpoint_path(output_base, 1).c_str()) != 0 && errno != ENOENT)
    std::rename(newest.c_str(), checkpoint_path(output_base, 1).c_str());  // no hard links here
}

void put_run_part(io::StateFileWriter& w, const CheckpointRunPart& run) {
  w.put_attribute("checkpoint_format", kCheckpointFormat);
  w.put_attribute("checkpoint_version", kCheckpointVersion);
  w.put_attribute("engine", run.engine);
  w.put_attribute("time_s", run.time_s);
  w.put_int64s("run.tick", {static_cast<std::int64_t>(run.tick)});
  w.put_doubles("run.times", {run.time_s, run.tick_origin_s, run.next_checkpoint_s});
  w.put_string("run.options", run.options_text);
  w.put_string("run.flight_algorithm", run.flight_algorithm);
  w.put_bytes("run.flight_state", run.flight_state);
}

CheckpointRunPart read_run_part(const io::StateFileReader& r) {
  using Kind = io::StateFileError::Kind;
  if (!r.has_attribute("checkpoint_format") ||
      r.get_string_attribute("checkpoint_format") != kCheckpointFormat)
    throw io::StateFileError(Kind::kNotAStateFile,
                             "'" + r.path() +
                                 "' is a vesvision state file but not a run checkpoint (a Lua "
                                 "vesDumpState file? use it with the model's vesRestoreState)");
  const std::int64_t version = r.get_int64_attribute("checkpoint_version");
  if (version > kCheckpointVersion)
    throw io::StateFileError(Kind::kNotAStateFile, "checkpoint '" + r.path() + "' has version " +
                                                       std::to_string(version) +
                                                       "; this sim_node reads up to " +
                                                       std::to_string(kCheckpointVersion));
  CheckpointRunPart run;
  run.engine = r.get_string_attribute("engine");
  run.tick = static_cast<std::uint64_t>(r.get_int64s("run.tick", {1})[0]);
  const std::vector<double> times = r.get_doubles("run.times", {3});
  run.time_s = times[0];
  run.tick_origin_s = times[1];
  run.next_checkpoint_s = times[2];
  run.options_text = r.get_string("run.options");
  run.flight_algorithm = r.get_string("run.flight_algorithm");
  run.flight_state = r.get_bytes("run.flight_state");
  return run;
}

void put_output_position(io::StateFileWriter& w, const io::TimeSeriesResume& at) {
  w.put_int64s("output.position",
               {static_cast<std::int64_t>(at.records), static_cast<std::int64_t>(at.csv_bytes),
                static_cast<std::int64_t>(at.csv_fnv1a64)});
  w.put_doubles("output.last_time", {at.last_time_s});
}

io::TimeSeriesResume get_output_position(const io::StateFileReader& r) {
  const std::vector<std::int64_t> at = r.get_int64s("output.position", {3});
  io::TimeSeriesResume p;
  p.records = static_cast<std::size_t>(at[0]);
  p.csv_bytes = static_cast<std::uint64_t>(at[1]);
  p.csv_fnv1a64 = static_cast<std::uint64_t>(at[2]);
  p.last_time_s = r.get_doubles("output.last_time", {1})[0];
  return p;
}

std::string options_text(const io::Options& options) {
  std::string text;
  for (const io::OptionSpec& spec : io::option_registry())
    text += spec.name + "=" + options.value_text(spec.name) + "\n";
  return text;
}

bool option_may_change_on_restore(const std::string& name) {
  static const std::set<std::string> kMayChange = {"tmax",
                                                   "progress",
                                                   "threads",
                                                   "pacing",
                                                   "speed",
                                                   "scene_rate",
                                                   "publish_scene",
                                                   "domain_id",
                                                   "partition",
                                                   "dds_profile",
                                                   "qos_file",
                                                   "security",
                                                   "flight_timeout",
                                                   "flight_wait_first",
                                                   "lockstep_poll",
                                                   "flight_lost_policy",
                                                   "checkpoint_every",
                                                   "checkpoint_keep",
                                                   "restore",
                                                   "config",
                                                   "omni_dir",
                                                   "output_flush_every",
                                                   "record_frames",
                                                   "fog"};
  return kMayChange.count(name) > 0;
}

void adopt_checkpoint_options(io::Options& options, const std::string& text,
                              const std::string& checkpoint_file) {
  std::istringstream in(text);
  std::string line, refused;
  const std::string origin = "checkpoint " + checkpoint_file;
  while (std::getline(in, line)) {
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string name = line.substr(0, eq), value = line.substr(eq + 1);
    if (io::find_option(name) == nullptr) continue;  // an option this version no longer has
    if (options.value_text(name) == value) continue;
    if (options.is_default(name)) {
      options.set(name, value, origin);
    } else if (!option_may_change_on_restore(name)) {
      refused += "\n  " + name + " = " + options.value_text(name) + " (" + options.origin(name) +
                 "), the checkpointed run had " + value;
    }
  }
  if (!refused.empty())
    throw io::OptionError("cannot restore '" + checkpoint_file +
                          "' with changed options (they define the physics or the output "
                          "files; docs/checkpoints.md lists the options that may change):" +
                          refused);
}

}  // namespace ves::app

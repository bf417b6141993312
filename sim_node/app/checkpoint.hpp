// Checkpoint files of sim_node runs (docs/checkpoints.md): a netCDF-4 state file
// (io/state_file.hpp: self-describing, versioned, written atomically through PATH.part and a
// rename, with a content checksum) named OUTPUT.checkpoint.nc, the older ones kept as
// OUTPUT.checkpoint.1.nc ... (checkpoint_keep files in all). One file holds
//   - the run part (this header): format and version, engine, tick and time, the next
//     checkpoint time, every option the run was started with, the flight algorithm's state;
//   - the engine's part (SimEngine::save_checkpoint): its physics state, event script
//     position, sensor-noise streams, pending record, output file positions.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/options.hpp"
#include "io/state_file.hpp"
#include "io/timeseries_writer.hpp"

namespace ves::app {

constexpr const char* kCheckpointFormat = "vesvision run checkpoint";
constexpr std::int64_t kCheckpointVersion = 1;

struct CheckpointRunPart {
  std::string engine;  // "string" | "bodies"
  std::uint64_t tick = 0;
  double time_s = 0.0;
  double tick_origin_s = 0.0;
  double next_checkpoint_s = 0.0;
  std::string options_text;      // "name=value\n" for every option (io::Options::value_text)
  std::string flight_algorithm;  // "" without a flight algorithm
  std::vector<std::uint8_t> flight_state;  // empty: none (or no state hook)
};

// OUTPUT.checkpoint.nc for generation 0 (the newest), OUTPUT.checkpoint.G.nc for older ones.
std::string checkpoint_path(const std::string& output_base, int generation);
// Shifts the kept files one generation older (the oldest beyond `keep` is removed), so that a
// new checkpoint can be committed as generation 0 (call it just before the new file's rename,
// StateFileWriter::commit's before_rename). Each file stays whole at every moment, and
// generation 0 is never missing: a run killed at any instant leaves a checkpoint to restore.
void rotate_checkpoints(const std::string& output_base, int keep);

void put_run_part(io::StateFileWriter& w, const CheckpointRunPart& run);
// Throws io::StateFileError (kNotAStateFile) for a state file that is no run checkpoint, or
// one of a newer version.
CheckpointRunPart read_run_part(const io::StateFileReader& r);

// Where an engine's time-series output stood (variables output.position, output.last_time).
void put_output_position(io::StateFileWriter& w, const io::TimeSeriesResume& at);
io::TimeSeriesResume get_output_position(const io::StateFileReader& r);

// Every option as "name=value" lines, for put_run_part.
std::string options_text(const io::Options& options);

// Options that may differ between a checkpointed run and its restore (how long, how fast,
// where its DDS peers are, how often to checkpoint); the rest define the physics or the files.
bool option_may_change_on_restore(const std::string& name);

// Takes a checkpoint's options into `options`: an option left at its default takes the
// checkpoint's value; one given (command line or config file) with another value is refused
// unless option_may_change_on_restore. Throws io::OptionError listing every refused option
// with both values and where they come from.
void adopt_checkpoint_options(io::Options& options, const std::string& options_text,
                              const std::string& checkpoint_file);

}  // namespace ves::app

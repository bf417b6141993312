// The campaign file (docs/campaigns.md): an INI-like text, the syntax of sim_node's
// configuration files (`name = value`, `#` comments) in four sections:
//   [campaign]  how to run: name, output folder, workers, DDS domain ids and partition, flight
//               algorithm placement, outputs kept, summary quantities, program paths;
//   [base]      sim_node options every run gets;
//   [vary]      one axis per option: `a, b, c` (a list), `grid FROM TO COUNT` (evenly spaced),
//               `dates FROM TO DAYS` (calendar dates YYYYMMDD every DAYS days); the runs are
//               every combination of the axes;
//   [random]    `draws = N`, `seed = S`, and per option `uniform LOW HIGH` or
//               `normal MEAN SD`: N draws for every combination of the axes.
// Every error names FILE:LINE and, for a misspelled name, the nearest valid one.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace ves::campaign {

// A bad campaign file; what() is the full message (FILE:LINE: reason).
class CampaignFileError : public std::runtime_error {
 public:
  explicit CampaignFileError(const std::string& message) : std::runtime_error(message) {}
};

// One `name = value` with where it was written.
struct SettingLine {
  std::string name;
  std::string value;
  std::string origin;  // FILE:LINE
};

// An option varied along a list of values (a [vary] line, expanded).
struct Axis {
  std::string option;
  std::vector<std::string> values;
  std::string origin;
};

// An option drawn at random (a [random] line).
struct Dispersion {
  enum class Kind { kUniform, kNormal };
  std::string option;
  Kind kind = Kind::kUniform;
  double a = 0;  // uniform: low;  normal: mean
  double b = 0;  // uniform: high; normal: standard deviation
  std::string origin;
};

// Where the flight algorithm runs.
enum class FlightPlacement {
  kInProcess,  // sim_node --pacing free --algorithm NAME
  kLockstep,   // a flight_node process per run, sim_node --pacing lockstep over DDS
};

struct CampaignFile {
  std::string path;        // as given
  std::string folder;      // absolute folder of the file: relative paths are taken from here
  std::string name;        // [campaign] name
  std::string output_dir;  // absolute; default FOLDER/NAME
  int workers = 0;         // local runner default (0: the number of cores)
  int first_domain_id = 0, last_domain_id = 0;  // runs take domain ids in this range
  std::string partition;                        // DDS partition prefix; each run appends _ID
  FlightPlacement flight = FlightPlacement::kInProcess;
  std::string flight_algorithm;      // built-in name or shared library ("none": no algorithm)
  std::vector<std::string> keep;     // outputs kept per run: csv nc events log checkpoint
  std::vector<std::string> summary;  // summary quantities (summary_quantities.hpp)
  std::string sim_node;              // program paths ("" : found next to vescampaign)
  std::string flight_node;
  bool plots = true;
  std::string slurm_options;  // extra sbatch options (e.g. "--partition=short --time=10")
  int slurm_chunk = 1;        // runs per Slurm array task

  std::vector<SettingLine> base;  // [base], in file order
  std::vector<Axis> axes;         // [vary], in file order
  std::vector<Dispersion> dispersions;
  int draws = 0;  // [random] draws (0: no random section)
  std::uint64_t random_seed = 0;
};

// Reads and checks a campaign file (sections, names, value syntax; sim_node option names
// against its registry). Throws CampaignFileError.
CampaignFile read_campaign_file(const std::string& path);

// The same from text (tests); `path` names it in messages and gives the folder.
CampaignFile parse_campaign_text(const std::string& text, const std::string& path);

// The outputs a run may keep and the summary quantities, as accepted in the file.
const std::vector<std::string>& keepable_outputs();

}  // namespace ves::campaign

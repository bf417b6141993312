// Words quoted for sh, for the commands vescampaign records (the summary table's `command`) and
// those it runs through a shell (sbatch, squeue).
#pragma once

#include <string>
#include <vector>

namespace ves::campaign {

// W as one sh word: as it is when it has only safe characters, else in single quotes.
std::string shell_word(const std::string& w);

// The words joined by spaces, each quoted as needed.
std::string shell_line(const std::vector<std::string>& words);

}  // namespace ves::campaign

// "Did you mean ...?" for a misspelled name: the one Levenshtein distance of vesvision, used by
// the options (io/options), the event scripts (io/event_script) and the Lua bindings
// (lua/vesvision_lua) to suggest the valid name nearest to what the user typed.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace ves::io {

// The number of single-character insertions, deletions and substitutions that turn a into b.
std::size_t levenshtein_distance(const std::string& a, const std::string& b);

enum class LetterCase { kSensitive, kIgnored };

struct NearestName {
  std::string name;  // the candidate as spelled in the list; "" when there are no candidates
  std::size_t distance = std::numeric_limits<std::size_t>::max();  // edits from the typed word
};

// The candidate nearest to `word` (the first of equally near ones, in list order). With
// LetterCase::kIgnored, "cfl" and "CFL" are at distance 0 (ASCII letters only).
NearestName nearest_name(const std::string& word, const std::vector<std::string>& candidates,
                         LetterCase letter_case = LetterCase::kSensitive);

}  // namespace ves::io

// Nearest-name suggestions; see nearest_name.hpp.
#include "io/nearest_name.hpp"

#include <algorithm>
#include <cctype>

namespace ves::io {

namespace {

std::string lower_ascii(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::size_t levenshtein_distance(const std::string& a, const std::string& b) {
  // One row of the (|a|+1) x (|b|+1) table at a time; `diagonal` is the previous row's entry
  // left of the current column.
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({above + 1, row[j - 1] + 1, substitution});
      diagonal = above;
    }
  }
  return row[b.size()];
}

NearestName nearest_name(const std::string& word, const std::vector<std::string>& candidates,
                         LetterCase letter_case) {
  const bool ignore_case = letter_case == LetterCase::kIgnored;
  const std::string typed = ignore_case ? lower_ascii(word) : word;
  NearestName best;
  for (const std::string& candidate : candidates) {
    const std::size_t d =
        levenshtein_distance(typed, ignore_case ? lower_ascii(candidate) : candidate);
    if (d < best.distance) {
      best.distance = d;
      best.name = candidate;
    }
  }
  return best;
}

}  // namespace ves::io

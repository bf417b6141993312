// Nearest-name suggestions (io/nearest_name.hpp): the Levenshtein distance on textbook pairs,
// the choice among candidates (first of equally near ones) and the letter-case option.
#include "io/nearest_name.hpp"

#include <gtest/gtest.h>

namespace ves::io {
namespace {

TEST(LevenshteinDistance, CountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(levenshtein_distance("kitten", "sitting"), 3u);  // 2 substitutions + 1 insertion
  EXPECT_EQ(levenshtein_distance("sitting", "kitten"), 3u);
  EXPECT_EQ(levenshtein_distance("", "abc"), 3u);
  EXPECT_EQ(levenshtein_distance("abc", ""), 3u);
  EXPECT_EQ(levenshtein_distance("flaw", "lawn"), 2u);
  EXPECT_EQ(levenshtein_distance("same", "same"), 0u);
  EXPECT_EQ(levenshtein_distance("CFL", "cfl"), 3u);  // case counts here
}

TEST(NearestName, PicksTheClosestCandidateAndTheFirstOfATie) {
  const std::vector<std::string> names = {"mass", "radius", "height", "masses"};
  NearestName n = nearest_name("mas", names);
  EXPECT_EQ(n.name, "mass");
  EXPECT_EQ(n.distance, 1u);
  n = nearest_name("hieght", names);
  EXPECT_EQ(n.name, "height");
  EXPECT_EQ(n.distance, 2u);
  // "ab" is 1 edit from both "a" and "b": the first listed wins.
  EXPECT_EQ(nearest_name("ab", {"b", "a"}).name, "b");
  EXPECT_EQ(nearest_name("ab", {"a", "b"}).name, "a");
}

TEST(NearestName, IgnoresLetterCaseOnRequestAndKeepsTheCandidatesSpelling) {
  const std::vector<std::string> names = {"CFL", "Nw", "Young"};
  EXPECT_EQ(nearest_name("cfl", names).distance, 3u);
  const NearestName n = nearest_name("cfl", names, LetterCase::kIgnored);
  EXPECT_EQ(n.name, "CFL");
  EXPECT_EQ(n.distance, 0u);
}

TEST(NearestName, NoCandidatesGiveAnEmptyName) {
  const NearestName n = nearest_name("anything", {});
  EXPECT_TRUE(n.name.empty());
  EXPECT_EQ(n.distance, std::numeric_limits<std::size_t>::max());
}

}  // namespace
}  // namespace ves::io

#include <gtest/gtest.h>

#include "common/scene/key_suggestion.h"

namespace isotrace {
namespace {

TEST(EditDistance, CountsATranspositionOfNeighboursAsOneEdit) {
  EXPECT_EQ(edit_distance("step", "stpe"), 1);
  EXPECT_EQ(edit_distance("centre", "center"), 1);
  EXPECT_EQ(edit_distance("step", "step"), 0);
}

TEST(EditDistance, CountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3);
  EXPECT_EQ(edit_distance("", "abc"), 3);
  EXPECT_EQ(edit_distance("abc", ""), 3);
  EXPECT_EQ(edit_distance("shadow", "shadows"), 1);
  EXPECT_EQ(edit_distance("tolerence", "tolerance"), 1);
}

TEST(EditDistance, IsSymmetric) {
  const char* words[] = {"", "a", "step", "stpe", "refine", "rifnee", "max_refine", "max_steps"};
  for (const char* a : words)
    for (const char* b : words) EXPECT_EQ(edit_distance(a, b), edit_distance(b, a)) << a << b;
}

TEST(ClosestName, SuggestsTheNearestKnownKeyForATypo) {
  const std::vector<std::string> march = {"step", "test", "refine", "tolerance", "max_refine"};
  EXPECT_EQ(closest_name("stpe", march), "step");
  EXPECT_EQ(closest_name("tolerence", march), "tolerance");
  EXPECT_EQ(closest_name("max_refin", march), "max_refine");
  EXPECT_EQ(closest_name("Step", march), "step");  // case alone is a typo too
}

TEST(ClosestName, SuggestsNothingWhenNoKeyIsClose) {
  EXPECT_EQ(closest_name("g", {"f"}), "");  // one edit, but the whole word
  EXPECT_EQ(closest_name("xyz", {"max"}), "");
  EXPECT_EQ(closest_name("brightness", {"step", "test", "refine"}), "");
  EXPECT_EQ(did_you_mean("brightness", {"step"}), "");
  EXPECT_EQ(did_you_mean("stpe", {"step"}), " (did you mean 'step'?)");
}

}  // namespace
}  // namespace isotrace

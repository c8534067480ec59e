#include "core/nearest_names.hpp"

#include <gtest/gtest.h>

namespace strata {
namespace nearest_names_test {

TEST(NearestNames, EditDistanceIgnoresCase) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("Steelblue", "STEELBLUE"), 0u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
}

TEST(NearestNames, OffersTheNearestFirstAndNothingUnrelated) {
  const std::vector<std::string> names = {"steelblue", "skyblue", "slateblue", "white"};
  EXPECT_EQ(nearest_names("stelblue", names), (std::vector<std::string>{"steelblue"}));  // slateblue: 3 edits
  EXPECT_EQ(nearest_names("colr", {"colour", "color"}), (std::vector<std::string>{"color", "colour"}));
  EXPECT_EQ(nearest_names("STEEL", names, 1), (std::vector<std::string>{"steelblue"}));  // a prefix
  EXPECT_TRUE(nearest_names("magenta", names).empty());
}

}  // namespace nearest_names_test
}  // namespace strata

// Edit distance and "did you mean" suggestions.
#include <gtest/gtest.h>

#include <array>

#include "scenario/key_suggestion.hpp"

namespace hvisim {
namespace {

constexpr std::array<std::string_view, 5> kKeys{"speed", "shape", "diameter", "material", "obliquity"};

TEST(ScenarioKeySuggestion, EditDistance) {
  EXPECT_EQ(edit_distance("sped", "speed"), 1u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("Speed", "speed"), 0u);
}

TEST(ScenarioKeySuggestion, SuggestsCloseKeys) {
  EXPECT_EQ(closest_match("sped", kKeys), "speed");
  EXPECT_EQ(closest_match("diamter", kKeys), "diameter");
  EXPECT_EQ(closest_match("Material", kKeys), "material");
  EXPECT_EQ(closest_match("obliqity", kKeys), "obliquity");
}

TEST(ScenarioKeySuggestion, NothingForUnrelatedWords) {
  EXPECT_EQ(closest_match("temperature", kKeys), std::nullopt);
  EXPECT_EQ(closest_match("x", kKeys), std::nullopt);
}

}  // namespace
}  // namespace hvisim

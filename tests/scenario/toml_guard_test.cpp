// The pre-parse guard: dots outside strings and comments are counted per line, and only those.
#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "scenario/scenario_loader.hpp"
#include "scenario/toml_guard.hpp"

namespace hvisim {
namespace {

// prefix, then a key of that many segments "x.x.x", then suffix (built by appending: GCC 12 warns of a
// bogus -Wrestrict overlap in "literal" + std::string&&).
std::string dotted_key(std::size_t segments, std::string_view prefix = "", std::string_view suffix = "") {
  std::string text(prefix);
  text += "x";
  for (std::size_t i = 1; i < segments; ++i) text += ".x";
  text += suffix;
  return text;
}

TEST(TomlGuard, AcceptsOrdinaryScenarioText) {
  EXPECT_FALSE(toml_nesting_problem("[projectile]\nspeed = 6.7e3\nsize = [1.0, 2.0, 3.0]\n"));
  EXPECT_FALSE(toml_nesting_problem(dotted_key(kMaxDotsPerLine + 1, "", " = 1\n")));
}

TEST(TomlGuard, RejectsAKeyWithTooManySegmentsAndSaysWhere) {
  const auto problem = toml_nesting_problem(dotted_key(kMaxDotsPerLine + 2, "[run]\n", " = 1\n"));
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->line, 2u);
  EXPECT_EQ(problem->column, 2 * (kMaxDotsPerLine + 1));
  EXPECT_NE(problem->message.find("keys do not nest this deep"), std::string::npos);
}

TEST(TomlGuard, CountsPerLine) {
  std::string text;
  for (int i = 0; i < 100; ++i) text += "a.b.c.d = 1\n";
  EXPECT_FALSE(toml_nesting_problem(text));
}

TEST(TomlGuard, IgnoresDotsInStringsAndComments) {
  const std::string dots(10 * kMaxDotsPerLine, '.');
  EXPECT_FALSE(toml_nesting_problem("a = \"" + dots + "\" # " + dots + "\n"));
  EXPECT_FALSE(toml_nesting_problem("a = '" + dots + "'\n"));
  EXPECT_FALSE(toml_nesting_problem("a = \"\"\"\n" + dots + "\n\\\"\"\"" + dots + "\"\"\"\n"));
  EXPECT_FALSE(toml_nesting_problem("a = '''" + dots + "\n" + dots + "''''\n"));
  EXPECT_FALSE(toml_nesting_problem("a = \"\\\"" + dots + "\"\n"));
  EXPECT_TRUE(toml_nesting_problem("a = '''x'''" + dots + "\n"));
}

TEST(TomlGuard, TheLoaderReportsItWithTheFilePosition) {
  try {
    load_scenario_string(dotted_key(100000, "\n", " = 1\n"), "deep.toml");
    FAIL() << "loaded";
  } catch (const ScenarioError& error) {
    EXPECT_NE(std::string(error.what()).find("deep.toml:2:"), std::string::npos) << error.what();
  }
}

TEST(TomlGuard, AnOverrideValueThatIsTooDeepIsTakenAsAString) {
  try {
    load_scenario_string("", "o.toml", {dotted_key(100000, "projectile.speed=1\n", " = 1")});
    FAIL() << "loaded";
  } catch (const ScenarioError& error) {
    EXPECT_NE(std::string(error.what()).find("--set projectile.speed="), std::string::npos);
  }
}

}  // namespace
}  // namespace hvisim

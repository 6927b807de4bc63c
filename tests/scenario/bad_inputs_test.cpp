// Every file in tests/bad_inputs/ must be rejected with a ScenarioError whose text contains
// what the file's first line says: "# expect: <substring>". Plus inputs that are not text at all.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "scenario/scenario_loader.hpp"

namespace hvisim {
namespace {

const std::filesystem::path kBadInputsDir = std::filesystem::path(HVISIM_SOURCE_DIR) / "tests/bad_inputs";

std::vector<std::string> bad_input_names() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(kBadInputsDir))
    if (entry.path().extension() == ".toml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string expected_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string first_line;
  std::getline(in, first_line);
  const std::string marker = "# expect: ";
  return first_line.starts_with(marker) ? first_line.substr(marker.size()) : std::string();
}

// The error text of loading file, or "" if it loaded.
std::string load_error(const std::filesystem::path& file) {
  try {
    load_scenario_file(file);
  } catch (const ScenarioError& error) {
    return error.what();
  }
  return {};
}

std::filesystem::path write_temp_file(const std::string& name, const std::string& bytes) {
  const auto file = std::filesystem::temp_directory_path() / name;
  std::ofstream(file, std::ios::binary) << bytes;
  return file;
}

class ScenarioBadInput : public testing::TestWithParam<std::string> {};

TEST_P(ScenarioBadInput, IsRejectedWithTheExpectedMessage) {
  const auto file = kBadInputsDir / (GetParam() + ".toml");
  const std::string expected = expected_text(file);
  ASSERT_FALSE(expected.empty()) << file << " has no '# expect: ' first line";
  const std::string error = load_error(file);
  ASSERT_FALSE(error.empty()) << file << " loaded without error";
  EXPECT_NE(error.find(expected), std::string::npos) << "expected: " << expected << "\ngot:\n" << error;
  EXPECT_NE(error.find(file.string()), std::string::npos) << "messages should name the file:\n" << error;
}

INSTANTIATE_TEST_SUITE_P(File, ScenarioBadInput, testing::ValuesIn(bad_input_names()),
                         [](const testing::TestParamInfo<std::string>& param_info) {
                           return param_info.param;
                         });

TEST(ScenarioBadInputFiles, ThereAreAtLeastThirty) { EXPECT_GE(bad_input_names().size(), 30u); }

TEST(ScenarioBadInputFiles, EmptyFileReportsEveryMissingSection) {
  const std::string error = load_error(write_temp_file("hvisim_empty.toml", ""));
  for (const char* section : {"[projectile]", "[[plate]]", "[model]", "[run]"})
    EXPECT_NE(error.find(std::string("missing section ") + section), std::string::npos) << error;
}

TEST(ScenarioBadInputFiles, BinaryGarbageIsACleanError) {
  std::string garbage;
  for (int i = 0; i < 512; ++i) garbage += static_cast<char>((i * 131 + 7) % 256);
  const auto file = write_temp_file("hvisim_garbage.toml", garbage);
  const std::string error = load_error(file);
  EXPECT_NE(error.find(file.string()), std::string::npos) << error;
  EXPECT_NE(error.find("TOML syntax error"), std::string::npos) << error;
}

TEST(ScenarioBadInputFiles, InvalidUtf8InAStringIsACleanError) {
  const std::string error =
      load_error(write_temp_file("hvisim_bad_utf8.toml", "[projectile]\nmaterial = \"Al\xff\xfe\"\n"));
  EXPECT_NE(error.find("hvisim_bad_utf8.toml:2:"), std::string::npos) << error;
  EXPECT_NE(error.find("utf-8"), std::string::npos) << error;
}

TEST(ScenarioBadInputFiles, NulBytesAreACleanError) {
  constexpr char kText[] = "[run]\nend_time = \"1\0 us\"\n";
  const std::string error =
      load_error(write_temp_file("hvisim_nul.toml", std::string(kText, sizeof kText - 1)));
  EXPECT_NE(error.find("hvisim_nul.toml:2:"), std::string::npos) << error;
}

TEST(ScenarioBadInputFiles, MissingFileNamesThePath) {
  const std::string error = load_error("/nonexistent/hvisim/scenario.toml");
  EXPECT_NE(error.find("/nonexistent/hvisim/scenario.toml: scenario file not found"), std::string::npos)
      << error;
}

TEST(ScenarioBadInputFiles, FolderInsteadOfFile) {
  const std::string error = load_error(kBadInputsDir);
  EXPECT_NE(error.find("is a folder"), std::string::npos) << error;
}

}  // namespace
}  // namespace hvisim

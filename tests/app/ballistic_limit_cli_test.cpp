// hvisim ballistic-limit end to end on tiny scenes: a threshold found and bracketed, the
// same command again reuses every run, a Whipple scene gets the JSC value, bad input is exit 2
// and a range that does not bracket is exit 4.
#include "cli_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace hvisim {
namespace {

using namespace hvisim::testing;
namespace fs = std::filesystem;

TEST(BallisticLimitCli, FindsTheSpeedThatPerforatesAPlateAndReusesFinishedRuns) {
  const fs::path dir = fresh_dir("ballistic_limit_speed");
  const fs::path scenario = write_scenario(dir, kTinyScenario);
  const std::string command =
      "ballistic-limit " + scenario.string() +
      " --vary projectile.speed --range \"0.1 km/s\" \"3 km/s\" --tolerance \"0.4 km/s\"" +
      " --set run.end_time=1.5us -j 2 --threads 2 -o " + (dir / "limit").string();
  Result r = run_hvisim(command);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(read_file(dir / "limit" / "ballistic_limit.json"));
  ASSERT_EQ(j["searches"].size(), 1u);
  const nlohmann::json& s = j["searches"][0];
  EXPECT_EQ(s["status"], "found");
  EXPECT_EQ(j["criterion"], "plate perforated");
  const double low = s["low"], high = s["high"];
  EXPECT_LE(high - low, 400.0);
  EXPECT_GT(low, 100.0);  // 0.1 km/s does not perforate a 0.4 mm plate with a 1.6 mm sphere
  EXPECT_LT(high, 3000.0);
  EXPECT_FALSE(s["failed_at_low"].get<bool>());
  // Every run's own verdict agrees with the bracket: held at or below low, failed at or above high.
  for (const auto& e : s["evaluations"]) {
    const double v = e["value"];
    if (v <= low) {
      EXPECT_FALSE(e["failed"].get<bool>()) << v;
    }
    if (v >= high) {
      EXPECT_TRUE(e["failed"].get<bool>()) << v;
    }
    EXPECT_TRUE(fs::exists(fs::path(e["case_dir"].get<std::string>()) / "analysis.json"));
  }
  EXPECT_TRUE(fs::exists(dir / "limit" / "ballistic_limit.csv"));
  EXPECT_NE(r.output.find("threshold in ["), std::string::npos) << r.output;

  // The same command again: every run is on disk, none is redone, same answer.
  const auto first_case = fs::path(s["evaluations"][0]["case_dir"].get<std::string>()) / "summary.json";
  const auto stamp = fs::last_write_time(first_case);
  r = run_hvisim(command);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("exit 0 after"), std::string::npos) << r.output;
  EXPECT_EQ(fs::last_write_time(first_case), stamp);
  const nlohmann::json again = nlohmann::json::parse(read_file(dir / "limit" / "ballistic_limit.json"));
  EXPECT_EQ(again["searches"][0]["low"], s["low"]);
  EXPECT_EQ(again["searches"][0]["high"], s["high"]);
}

TEST(BallisticLimitCli, AWhippleSceneIsJudgedOnItsRearWallAndComparedWithTheJscEquation) {
  const fs::path dir = fresh_dir("ballistic_limit_whipple");
  const fs::path scenario = write_scenario(dir, tiny_whipple_scenario());
  // Only the two ends: a tolerance as wide as the range.
  const Result r =
      run_hvisim("ballistic-limit " + scenario.string() +
                 " --vary projectile.diameter --range \"0.4 mm\" \"1.6 mm\" --tolerance \"1.5 mm\"" +
                 " --speeds \"6 km/s\" -j 2 --threads 2 -q -o " + (dir / "limit").string());
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 4) << r.output;
  const nlohmann::json j = nlohmann::json::parse(read_file(dir / "limit" / "ballistic_limit.json"));
  EXPECT_EQ(j["criterion"], "rear wall perforated or detached spall (any plate after the bumper)");
  const nlohmann::json& s = j["searches"][0];
  EXPECT_EQ(s["speed_m_s"], 6000.0);
  EXPECT_EQ(s["evaluations"].size(), 2u);
  // At Vn = 6 km/s the JSC equation is the intermediate blend (docs/empirical.md); with
  // tw = tb = 0.04 cm, S = 0.2 cm, sigma = 276 MPa = 40.03 ksi, rho_p = 2.8, rho_b = 2.703 g/cm3:
  //   LV end  [(0.04 (40.03/40)^0.5 + 0.04) / (1.248 * 2.8^0.5)]^(18/19) = 0.045492 cm
  //   HV end  1.071 * 0.04^(2/3) 2.8^(-1/3) 2.703^(-1/9) 0.2^(1/3) (40.03/70)^(1/3) = 0.038628 cm
  //   dc = 0.045492 (1.75 - 1.5) + 0.038628 (1.5 - 0.75) = 0.040344 cm
  ASSERT_TRUE(s["jsc_critical_diameter_m"].is_number());
  EXPECT_NEAR(s["jsc_critical_diameter_m"].get<double>(), 0.40344e-3, 0.00001e-3);
}

TEST(BallisticLimitCli, BadInputIsExitCode2AndARangeWithoutAChangeIsExitCode4) {
  const fs::path dir = fresh_dir("ballistic_limit_errors");
  const fs::path scenario = write_scenario(dir, kTinyScenario);
  const std::string base = "ballistic-limit " + scenario.string() + " -q -o " + (dir / "limit").string();
  Result r = run_hvisim(base + " --vary projectile.diameter --range \"2 mm\" \"1 mm\"");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("low end must be below"), std::string::npos) << r.output;
  r = run_hvisim(base + " --vary projectile.diameter --range \"1 mm\" \"2 km/s\"");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("same unit kind"), std::string::npos) << r.output;
  r = run_hvisim(base + " --vary projectile.diamter --range \"1 mm\" \"2 mm\"");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("diamter"), std::string::npos) << r.output;
  r = run_hvisim(base + " --vary projectile.speed --range \"1 km/s\" \"2 km/s\" --speeds \"3 km/s\"");
  EXPECT_EQ(r.exit_code, 2);
  r = run_hvisim(base + " --vary projectile.diameter --range \"1 mm\" \"2 mm\" --tolerance \"1 us\"");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--tolerance"), std::string::npos) << r.output;
  // 3 and 4 km/s both perforate: no threshold in the range.
  r = run_hvisim(base + " --vary projectile.speed --range \"3 km/s\" \"4 km/s\" --set run.end_time=0.3us");
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("widen the range"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace hvisim

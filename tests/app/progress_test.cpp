// The progress line of long runs: its rate and ETA count only the steps timed since
// the clock started, and a plain log (not a terminal) gets a line per tenth of the run.
#include "app/progress.hpp"

#include <gtest/gtest.h>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

namespace hvisim {
namespace {

std::string contents(std::FILE* f) {
  std::rewind(f);
  std::string text;
  for (int c; (c = std::fgetc(f)) != EOF;) text += static_cast<char>(c);
  return text;
}

TEST(Progress, CountsTheRateFromItsFirstStepAndPrintsOncePerTenth) {
  std::FILE* log = std::tmpfile();
  ASSERT_NE(log, nullptr);
  const auto before = std::chrono::steady_clock::now();
  Progress p(100, 1e-3, false, log, 10);  // started after 10 steps, as `hvisim bench` does
  p.update(10, 1e-4);                     // nothing timed yet: no line
  EXPECT_EQ(contents(log), "");
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  p.update(20, 2e-4);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - before).count();
  p.update(21, 2.1e-4);  // the same tenth: no second line
  const std::string text = contents(log);
  ASSERT_NE(text.find("step 20 / 100"), std::string::npos) << text;
  EXPECT_EQ(text.find("step 21 / 100"), std::string::npos) << text;
  // 10 steps timed over at least 20 ms and at most `elapsed`: the rate lies between
  // 10 / elapsed and 10 / 0.02 = 500 steps/s. Counting all 20 steps would double it.
  const std::size_t at = text.find(" steps/s");
  ASSERT_NE(at, std::string::npos) << text;
  const std::size_t from = text.rfind("| ", at) + 2;
  const double rate = std::stod(text.substr(from, at - from));
  EXPECT_LE(rate, 10.0 / 0.02 + 1) << text;
  EXPECT_GE(rate, 10.0 / elapsed - 1) << text;
  std::fclose(log);
}

}  // namespace
}  // namespace hvisim

// Progress display for long runs: on a terminal, one line rewritten in place
// (simulated time, steps/s, ETA); otherwise a plain log line every 10 % or minute.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace hvisim {

class Progress {
 public:
  // The clock starts now, at step `first_step`: the rate and the ETA count the steps
  // done after it (a caller that learns the totals only after a few steps passes those).
  Progress(std::int64_t total_steps, double total_time_s, bool quiet, std::FILE* out = stderr,
           std::int64_t first_step = 0);
  void update(std::int64_t step, double time_s);
  void finish(std::int64_t step, double time_s);

 private:
  void print(std::int64_t step, double time_s, bool final_line);

  using Clock = std::chrono::steady_clock;
  std::int64_t total_steps_;
  std::int64_t first_step_;
  double total_time_s_;
  bool quiet_;
  bool terminal_;
  std::FILE* out_;
  Clock::time_point start_;
  Clock::time_point last_print_;
  int last_decile_ = 0;
};

// "1h02m", "3m05s", "12s".
std::string format_duration(double seconds);

}  // namespace hvisim

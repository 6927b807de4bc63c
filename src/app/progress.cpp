#include "app/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

namespace hvisim {

std::string format_duration(double seconds) {
  const auto s = static_cast<long>(seconds + 0.5);
  if (s >= 3600) return fmt::format("{}h{:02}m", s / 3600, (s % 3600) / 60);
  if (s >= 60) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}s", s);
}

Progress::Progress(std::int64_t total_steps, double total_time_s, bool quiet, std::FILE* out,
                   std::int64_t first_step)
    : total_steps_(total_steps),
      first_step_(first_step),
      total_time_s_(total_time_s),
      quiet_(quiet),
      terminal_(isatty(fileno(out)) != 0),
      out_(out),
      start_(Clock::now()),
      last_print_(start_) {}

void Progress::update(std::int64_t step, double time_s) {
  if (quiet_ || step <= first_step_) return;  // no step timed yet
  const auto now = Clock::now();
  const double since_print = std::chrono::duration<double>(now - last_print_).count();
  if (terminal_) {
    if (since_print < 0.25) return;
  } else {
    const int decile = static_cast<int>(10 * step / std::max<std::int64_t>(1, total_steps_));
    if (decile <= last_decile_ && since_print < 60.0) return;
    last_decile_ = decile;
  }
  last_print_ = now;
  print(step, time_s, false);
}

void Progress::finish(std::int64_t step, double time_s) {
  if (!quiet_) print(step, time_s, true);
}

void Progress::print(std::int64_t step, double time_s, bool final_line) {
  const double wall = std::chrono::duration<double>(Clock::now() - start_).count();
  const double rate = wall > 0 ? static_cast<double>(step - first_step_) / wall : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_steps_ - step) / rate : 0.0;
  const std::string line = fmt::format("t = {:.3f} / {:.3f} us | step {} / {} | {:.0f} steps/s | {} {}",
                                       time_s * 1e6, total_time_s_ * 1e6, step, total_steps_, rate,
                                       final_line ? "took" : "ETA", format_duration(final_line ? wall : eta));
  if (terminal_)
    fmt::print(out_, "\r{:<100}{}", line, final_line ? "\n" : "");
  else
    fmt::print(out_, "{}\n", line);
  std::fflush(out_);
}

}  // namespace hvisim

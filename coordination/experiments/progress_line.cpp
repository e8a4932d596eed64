#include "coordination/experiments/progress_line.hpp"

#include <fmt/core.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace icosa::coordination::experiments {

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "?";
  const auto s = static_cast<long long>(std::llround(seconds));
  if (s < 60) return fmt::format("{}s", s);
  if (s < 3600) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}h{:02}m", s / 3600, (s % 3600) / 60);
}

std::string format_progress_line(const ProgressSnapshot& snapshot, std::size_t max_width) {
  const std::string head = fmt::format("runs {}/{}", snapshot.jobs_done, snapshot.jobs_total);
  std::string variants;
  for (std::size_t v = 0; v < snapshot.variants.size(); ++v) {
    const double f = v < snapshot.variant_fraction.size() ? snapshot.variant_fraction[v] : 0.0;
    variants += fmt::format("{}{} {:.0f}%", variants.empty() ? "" : " ", snapshot.variants[v],
                            std::floor(100.0 * std::clamp(f, 0.0, 1.0)));
  }
  const double f = snapshot.session_fraction;
  // Unknown ("?") until a little work is done.
  const double remaining_s = f >= 1.0 ? 0.0 : f > 0.001 ? snapshot.elapsed_s * (1.0 - f) / f : -1.0;
  const std::string tail = fmt::format("{} elapsed, ETA {}", format_duration(snapshot.elapsed_s),
                                       format_duration(remaining_s));
  std::string line = head + " | " + variants + " | " + tail;
  if (variants.empty() || line.size() > max_width) line = head + " | " + tail;
  if (line.size() > max_width) line.resize(max_width);
  return line;
}

ProgressPrinter::ProgressPrinter(std::FILE* stream, bool terminal)
    : stream_(stream), terminal_(terminal) {}

void ProgressPrinter::print(const std::string& line) {
  if (stream_ == nullptr) return;
  if (terminal_) {
    // Blank out what is left of a longer previous line.
    const std::size_t blank = last_length_ > line.size() ? last_length_ - line.size() : 0;
    fmt::print(stream_, "\r{}{}", line, std::string(blank, ' '));
    last_length_ = line.size();
    open_line_ = true;
  } else {
    fmt::print(stream_, "{}\n", line);
  }
  std::fflush(stream_);
}

void ProgressPrinter::finish() {
  if (stream_ == nullptr) return;
  if (open_line_) fmt::print(stream_, "\n");
  open_line_ = false;
  last_length_ = 0;
  std::fflush(stream_);
}

bool is_terminal(std::FILE* stream) { return stream != nullptr && isatty(fileno(stream)) == 1; }

std::size_t terminal_width(std::FILE* stream) {
  winsize size{};
  if (stream != nullptr && ioctl(fileno(stream), TIOCGWINSZ, &size) == 0 && size.ws_col > 0) {
    return size.ws_col;
  }
  return 80;
}

}  // namespace icosa::coordination::experiments

#pragma once

#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

namespace icosa::coordination::experiments {

// Where an experiment stands, as the progress line shows it.
struct ProgressSnapshot {
  std::size_t jobs_done = 0;   // finished runs, loaded ones included
  std::size_t jobs_total = 0;  // all (variant, run) pairs
  std::vector<std::string> variants;
  std::vector<double> variant_fraction;  // per variant, in [0, 1]
  double elapsed_s = 0.0;                // this session
  double session_fraction = 0.0;         // of this session's work, in [0, 1] (for the ETA)
};

// "runs 12/40 | helm-D 45% flat-G 30% | 1m02s elapsed, ETA 2m10s", at most max_width
// characters (the per-variant part is dropped first, then cut).
std::string format_progress_line(const ProgressSnapshot& snapshot, std::size_t max_width = 160);

// "42s", "3m05s", "1h02m"; "?" for a negative or non-finite time.
std::string format_duration(double seconds);

// Prints progress lines: on a terminal one line rewritten in place with '\r', otherwise a
// full line each time (the caller decides how often). finish() ends the line.
class ProgressPrinter {
 public:
  ProgressPrinter(std::FILE* stream, bool terminal);
  void print(const std::string& line);
  void finish();
  bool terminal() const { return terminal_; }

 private:
  std::FILE* stream_;
  bool terminal_;
  std::size_t last_length_ = 0;
  bool open_line_ = false;
};

// True when the stream is a terminal; its width in columns (80 when unknown).
bool is_terminal(std::FILE* stream);
std::size_t terminal_width(std::FILE* stream);

}  // namespace icosa::coordination::experiments

// Progress of a servo run on stderr: a bar redrawn in place on a TTY (iteration/max, feature
// error, rate), plain lines every `every` iterations otherwise (logs, CI).
#pragma once
#include <chrono>
#include <cstdio>

namespace pmvs {

class Progress {
 public:
  // enabled = false: prints nothing. tty < 0: ask isatty(fileno(out)).
  Progress(bool enabled, int max_iterations, std::FILE* out = stderr, int tty = -1,
           int every = 50);
  // After iteration `it` (0-based) with feature-error norm `error`; rate_hz: iterations per
  // second of wall time (<= 0: measured here from the calls).
  void Update(int it, double error, double rate_hz = -1);
  // Ends the bar line (TTY) once; safe to call twice.
  void Finish();
  bool tty() const { return tty_; }

 private:
  bool enabled_, tty_;
  int max_, every_;
  std::FILE* out_;
  bool open_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace pmvs

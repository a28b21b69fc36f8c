#include "loop/progress.h"

#include <unistd.h>

#include <algorithm>
#include <string>

namespace pmvs {

Progress::Progress(bool enabled, int max_iterations, std::FILE* out, int tty, int every)
    : enabled_(enabled),
      tty_(tty < 0 ? (out != nullptr && isatty(fileno(out))) : tty != 0),
      max_(std::max(1, max_iterations)),
      every_(std::max(1, every)),
      out_(out),
      start_(std::chrono::steady_clock::now()) {}

void Progress::Update(int it, double error, double rate_hz) {
  if (!enabled_ || out_ == nullptr) return;
  const auto now = std::chrono::steady_clock::now();
  if (rate_hz <= 0) {
    const double s = std::chrono::duration<double>(now - start_).count();
    rate_hz = s > 0 ? (it + 1) / s : 0;
  }
  if (!tty_) {
    if (it % every_ == 0 &&
        std::fprintf(out_, "  iteration %5d/%d  |e| = %.3e  %.1f it/s\n", it, max_, error,
                     rate_hz) < 0) {
      enabled_ = false;  // a closed pipe: no more progress, the run goes on
    }
    return;
  }
  // Redraw at most ~20 times a second, and always on the last iteration.
  const bool last = it + 1 >= max_;
  if (open_ && !last && now - last_draw_ < std::chrono::milliseconds(50)) return;
  last_draw_ = now;
  constexpr int kWidth = 30;
  const double frac = std::clamp((it + 1) / static_cast<double>(max_), 0.0, 1.0);
  const int fill = static_cast<int>(frac * kWidth + 0.5);
  const std::string bar = std::string(fill, '#') + std::string(kWidth - fill, '-');
  if (std::fprintf(out_, "\r  [%s] %5d/%d  |e| = %.3e  %6.1f it/s \x1b[K", bar.c_str(), it + 1,
                   max_, error, rate_hz) < 0 ||
      std::fflush(out_) != 0) {
    enabled_ = false;  // a closed pipe: no more progress, the run goes on
  }
  open_ = true;
}

void Progress::Finish() {
  if (enabled_ && tty_ && open_ && out_ != nullptr) std::fprintf(out_, "\n");
  open_ = false;
}

}  // namespace pmvs

// The batch progress display of progress.hpp.
#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

#include <fmt/core.h>

namespace demcal::cli {

JobProgressBar::JobProgressBar(std::string label, bool enabled, std::FILE* out)
    : label_(std::move(label)), enabled_(enabled), out_(out), tty_(isatty(fileno(out)) != 0) {}

void JobProgressBar::update(const calib::JobProgress& p) {
  // Quiet for batches that finish at once: nothing before 1 s of wall time, then on a terminal a
  // redraw per report, in a log one line per second at most (and the last one).
  if (!enabled_ || p.total <= 1 || p.elapsed < 1.0) return;
  // A clock behind the last line's is the next batch's (a validation's second round of repeats):
  // without this its lines would wait until it had run as long as the batch before.
  if (p.elapsed < last_line_) last_line_ = -1e300;
  const bool last = p.done == p.total;
  if (!tty_ && !last && p.elapsed - last_line_ < 1.0) return;
  last_line_ = p.elapsed;
  const std::string failed = p.failed > 0 ? fmt::format(", {} failed", p.failed) : "";
  if (tty_) {
    const int width = 30, filled = p.total > 0 ? width * p.done / p.total : 0;
    fmt::print(out_, "\r{} [{}{}] {}/{} done{}, {:.0f} s elapsed, {:.0f} s left ", label_,
               std::string(filled, '#'), std::string(width - filled, ' '), p.done, p.total, failed,
               p.elapsed, p.estimated_remaining);
    shown_ = true;
  } else if (p.done > 0) {
    fmt::print(out_, "{}: {}/{} done{}, {:.1f} s elapsed, {:.1f} s left\n", label_, p.done, p.total,
               failed, p.elapsed, p.estimated_remaining);
  }
  std::fflush(out_);
}

void JobProgressBar::finish() {
  if (shown_) fmt::print(out_, "\n");
  shown_ = false;
}

}  // namespace demcal::cli

// See progress.hpp.
#include "cli/progress.hpp"

#include <cstdio>

#include <fmt/format.h>

#include "cli/command.hpp"

namespace abreast::cli {
namespace {
std::string clock(double s) {
  if (!(s >= 0) || s > 1e7) return "--:--";
  const int t = static_cast<int>(s + 0.5);
  return t >= 3600 ? fmt::format("{}:{:02}:{:02}", t / 3600, (t / 60) % 60, t % 60)
                   : fmt::format("{:02}:{:02}", t / 60, t % 60);
}
}  // namespace

Progress::Progress(std::string label, bool quiet)
    : label_(std::move(label)), quiet_(quiet), terminal_(stderr_is_terminal()),
      created_(std::chrono::steady_clock::now()),
      start_(created_) {}

double Progress::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

study::ProgressCallback Progress::callback() {
  return [this](int done, int total, const std::string& detail) { update(done, total, detail); };
}

void Progress::update(int done, int total, const std::string& detail) {
  if (quiet_) return;
  if (total < 1) total = 1;
  if (done <= 0) {
    // The set-up is done: say what runs, and time the run from here.
    if (!detail.empty()) std::fprintf(stderr, "%s: %s\n", label_.c_str(), detail.c_str());
    start_ = std::chrono::steady_clock::now();
    last_decile_ = 0;
    base_done_ = 0;
    just_started_ = true;
    return;
  }
  const double frac = static_cast<double>(done) / total;
  if (just_started_ && detail.rfind("resumed", 0) == 0) {
    // A resumed run: the items up to `done` were done before the clock started.
    std::fprintf(stderr, "%s: %s (%d/%d)\n", label_.c_str(), detail.c_str(), done, total);
    base_done_ = done;
    last_decile_ = static_cast<int>(frac * 10);
    just_started_ = false;
    start_ = std::chrono::steady_clock::now();
    return;
  }
  just_started_ = false;
  const double t = elapsed_seconds();
  const double eta = done > base_done_ ? t * (total - done) / (done - base_done_) : -1.0;
  if (terminal_) {
    // At most 10 redraws a second (a simulation may report 1000 batches in 50 ms); the last always.
    const auto now = std::chrono::steady_clock::now();
    if (drawn_ && done < total && now - last_draw_ < std::chrono::milliseconds(100)) return;
    last_draw_ = now;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(frac * kWidth);
    std::fprintf(stderr, "\r%s [%s%s] %d/%d  %s elapsed, ETA %s  %s\x1b[K", label_.c_str(),
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(kWidth - filled), '.').c_str(), done, total, clock(t).c_str(),
                 clock(eta).c_str(), detail.c_str());
    std::fflush(stderr);
    drawn_ = true;
  } else {
    const int decile = static_cast<int>(frac * 10);
    if (decile > last_decile_) {
      last_decile_ = decile;
      std::fprintf(stderr, "%s: %d/%d (%d %%), %s elapsed, ETA %s\n", label_.c_str(), done, total,
                   static_cast<int>(100 * frac), clock(t).c_str(), clock(eta).c_str());
    }
  }
}

void Progress::finish() {
  if (quiet_) return;
  if (drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
  std::fprintf(stderr, "%s: done in %.1f s\n", label_.c_str(),
               std::chrono::duration<double>(std::chrono::steady_clock::now() - created_).count());
}

}  // namespace abreast::cli

// The command line's view of a study's progress (study/progress.hpp): on a terminal a bar
// redrawn in place (at most 10 times a second, the last state always) with the elapsed
// time and an ETA; otherwise (a pipe, a file, CI logs) a plain line at every 10 %, no
// carriage returns or escape codes; nothing when quiet. Writes to standard error.
#pragma once

#include <chrono>
#include <string>

#include "study/progress.hpp"

namespace abreast::cli {

class Progress {
 public:
  /// `label` starts every line ("solve", "simulate").
  Progress(std::string label, bool quiet);
  /// The study::ProgressCallback: done = 0 prints "label: detail" (what is being run) and
  /// starts the clock; then done = 1 ... total redraw the bar or print the 10 % lines. A
  /// first call after done = 0 whose detail starts with "resumed" (a resumed simulation)
  /// prints it and counts the items it reports as done before the clock: the ETA is the
  /// rate of this session.
  void update(int done, int total, const std::string& detail = {});
  /// A callback forwarding to update(); valid while this object lives.
  study::ProgressCallback callback();
  /// Final line ("label: done in 12.3 s", since construction); ends the bar's line first.
  void finish();
  /// Seconds since done = 0 (or construction).
  double elapsed_seconds() const;

 private:
  std::string label_;
  bool quiet_, terminal_;
  int last_decile_ = -1;
  int base_done_ = 0;         // items done before the clock started (a resumed run)
  bool just_started_ = false;  // no item reported since done = 0
  bool drawn_ = false;
  std::chrono::steady_clock::time_point created_, start_;  // construction; done = 0 (for the ETA)
  std::chrono::steady_clock::time_point last_draw_{};      // the bar's last redraw
};

}  // namespace abreast::cli

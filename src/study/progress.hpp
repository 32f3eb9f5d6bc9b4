// Progress of a study (study/frequency_study.hpp, study/simulation_study.hpp): a plain
// callback the library calls as it goes, with no terminal code. The CLI draws a bar or
// prints lines with it (cli/progress.hpp); the Python module may forward it to a Python
// function; an empty callback costs nothing.
// Depends on: nothing.
#pragma once

#include <functional>
#include <string>

namespace abreast::study {

/// Called once with done = 0 when the set-up is finished (detail: what is being run, e.g.
/// "2 bodies, 552 panels, 5 frequencies, 4 headings, source formulation"), then after each
/// completed item, done = 1 ... total (a frequency, the free-surface grid, a batch of time
/// steps), `detail` saying which one. A run resumed from a checkpoint (simulation study)
/// reports the batches done before it in one call right after done = 0, with a detail that
/// starts with "resumed" (a progress display times the rest from there). done never
/// decreases; total is fixed for a run. It is
/// called on the thread that runs the study, never from inside an OpenMP region. The
/// callback may throw to abort the run: the exception propagates out of the study call.
using ProgressCallback = std::function<void(int done, int total, const std::string& detail)>;

}  // namespace abreast::study

// Running the project's Python scripts (`abreast plot`: scripts/abreast_plot.py, `abreast
// report`: scripts/abreast_report.py) with Debian's /usr/bin/python3. A script is found at
// $ENV_VAR, next to the installed command (PREFIX/share/abreast/NAME), then at the path in the
// source tree the command was built from; it is started with posix_spawn (no shell) and its
// exit code returned. A missing interpreter or script is exit 1 (the environment, not the
// input) with what to install or set.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace abreast::cli {

inline constexpr const char* kPython = "/usr/bin/python3";

/// Prints `abreast: error: WHAT` and exits 1.
[[noreturn]] void fail_environment(const std::string& what);

/// The script `name` (e.g. "abreast_plot.py"): $env_var (an InputError naming it when that
/// path does not exist), PREFIX/share/abreast/name, then `build_path` (may be empty); else
/// fail_environment.
std::filesystem::path find_python_script(const std::string& name, const char* env_var, const std::string& build_path);

/// Runs args[0] with args (no shell) and waits: its exit code, −1 when it could not be
/// started or did not exit normally.
int run_script(const std::vector<std::string>& args);

/// fail_environment when /usr/bin/python3 is not executable.
void require_python();

}  // namespace abreast::cli

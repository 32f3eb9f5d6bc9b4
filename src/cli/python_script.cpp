// Running the project's Python scripts: cli/python_script.hpp.
#include "cli/python_script.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <iostream>

#include <fmt/format.h>

#include "core/error.hpp"

extern char** environ;

namespace abreast::cli {

namespace fs = std::filesystem;

void fail_environment(const std::string& what) {
  std::cerr << "abreast: error: " << what << "\n";
  std::exit(1);
}

fs::path find_python_script(const std::string& name, const char* env_var, const std::string& build_path) {
  if (const char* env = std::getenv(env_var); env && *env) {
    if (!fs::exists(env)) throw InputError(env_var, fmt::format("'{}' does not exist", env), "the path of " + name);
    return env;
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "abreast" / name;
    if (fs::exists(installed)) return installed;
  }
  if (!build_path.empty() && fs::exists(build_path)) return build_path;
  fail_environment(fmt::format("{} not found (expected PREFIX/share/abreast/{} next to the installed command, or set {})",
                               name, name, env_var));
}

int run_script(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& s : args) argv.push_back(const_cast<char*>(s.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void require_python() {
  if (::access(kPython, X_OK) != 0) fail_environment(fmt::format("{} not found: install python3-matplotlib (scripts/setup.sh)", kPython));
}

}  // namespace abreast::cli

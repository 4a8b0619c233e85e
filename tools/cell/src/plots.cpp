#include "cfik_cell/plots.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <vector>

#ifndef CFIK_SOURCE_DIR
#define CFIK_SOURCE_DIR "."
#endif

extern char** environ;

namespace cfik::cell {

std::string plot_python() {
  if (const char* p = std::getenv("CFIK_PYTHON")) return p;
  return std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

bool draw_plots(const std::string& dir, std::string& error) {
  const std::string python = plot_python();
  const std::string script = CFIK_SOURCE_DIR "/tools/plot/plot_run.py";
  std::vector<std::string> args = {python, script, dir};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string what = python + " " + script + " " + dir;
  pid_t pid = 0;
  if (::posix_spawnp(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
    error = "cannot start " + what;
    return false;
  }
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    error = "plotting failed (" + what + "); needs python3-matplotlib";
    return false;
  }
  return true;
}

}  // namespace cfik::cell

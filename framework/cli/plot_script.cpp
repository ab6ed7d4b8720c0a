#include "plot_script.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <boost/dll/runtime_symbol_info.hpp>
#include <cstdlib>
#include <filesystem>

namespace infosched::cli {

namespace {

std::filesystem::path find_script() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("INFOSCHED_PLOT_SCRIPT")) return env;
  const fs::path program = boost::dll::program_location().string();
  const fs::path installed = program.parent_path().parent_path() / "share" / "infosched" / "infosched_plot.py";
  if (fs::exists(installed)) return installed;
  return fs::path(INFOSCHED_SOURCE_DIR) / "scripts" / "infosched_plot.py";
}

}  // namespace

int run_plot_script(const std::vector<std::string>& arguments) {
  const std::filesystem::path script = find_script();
  if (!std::filesystem::exists(script)) return 127;
  const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  std::vector<std::string> args{python, script.string()};
  args.insert(args.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return 127;
  if (pid == 0) {
    execvp(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return 127;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

}  // namespace infosched::cli

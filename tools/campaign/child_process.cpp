#include "tools/campaign/child_process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>

#include "tools/campaign/campaign_error.hpp"

extern char** environ;

namespace talon::tools {

pid_t SpawnChild(const std::vector<std::string>& argv) {
  std::vector<char*> pointers;
  for (const std::string& argument : argv)
    pointers.push_back(const_cast<char*>(argument.c_str()));
  pointers.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int error =
      posix_spawn(&pid, argv.at(0).c_str(), &actions, nullptr, pointers.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) {
    throw CampaignError("cannot start a worker process '" + argv[0] + "': " + std::strerror(error));
  }
  return pid;
}

EndedChild WaitForAnyChild() {
  int status = 0;
  pid_t pid = 0;
  do {
    pid = waitpid(-1, &status, 0);
  } while (pid < 0 && errno == EINTR);
  if (pid < 0) throw CampaignError(std::string("waiting for a worker: ") + std::strerror(errno));
  EndedChild ended;
  ended.pid = pid;
  if (WIFSIGNALED(status)) {
    ended.exit.signal = WTERMSIG(status);
  } else if (WIFEXITED(status)) {
    ended.exit.exit_code = WEXITSTATUS(status);
  }
  return ended;
}

}  // namespace talon::tools

#include "tools/campaign/child_process.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "tools/campaign/campaign_error.hpp"

namespace talon::tools {

pid_t ForkChild(const std::function<int()>& body) {
  // Whatever is buffered would otherwise be written twice, by the parent and the child.
  std::cout.flush();
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw CampaignError(std::string("cannot start a worker: ") + std::strerror(errno));
  if (pid > 0) return pid;
  const int null = open("/dev/null", O_WRONLY);
  if (null >= 0) dup2(null, STDOUT_FILENO);
  int code = 3;
  try {
    code = body();
  } catch (...) {
  }
  // _exit: no static destructors and no stdio flush of the parent's state in the child.
  _exit(code);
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

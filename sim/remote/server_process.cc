#include "sim/remote/server_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace sim {

ServerProcess::ServerProcess(const std::string& program, const std::vector<std::string>& args, double timeout_s,
                             const std::string& log_path) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, fds[1], 1);
  posix_spawn_file_actions_addclose(&fa, fds[0]);
  posix_spawn_file_actions_addopen(&fa, 2, log_path.empty() ? "/dev/null" : log_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  std::vector<std::string> argv_s = {program, "sim", "serve"};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int rc = posix_spawn(&pid_, program.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(fds[1]);
  out_fd_ = fds[0];
  if (rc != 0) {
    close(out_fd_);
    throw std::runtime_error("cannot run " + program + ": " + std::strerror(rc));
  }
  // Read the first line.
  std::string line;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (line.find('\n') == std::string::npos) {
    const int left_ms = int(std::chrono::duration<double, std::milli>(deadline - std::chrono::steady_clock::now()).count());
    if (left_ms <= 0) break;
    pollfd p{out_fd_, POLLIN, 0};
    if (poll(&p, 1, left_ms) <= 0) break;
    char buf[512];
    const ssize_t n = read(out_fd_, buf, sizeof buf);
    if (n <= 0) break;
    line.append(buf, size_t(n));
  }
  const size_t on = line.find(" on ");
  if (line.rfind("serving ", 0) != 0 || on == std::string::npos) {
    std::string tail;
    if (!log_path.empty()) {
      std::ifstream f(log_path);
      std::stringstream s;
      s << f.rdbuf();
      tail = s.str();
    }
    send_signal(SIGKILL);
    wait_exit();
    throw std::runtime_error("`gift sim serve` did not start: stdout '" + line + "' stderr '" + tail + "'");
  }
  std::istringstream s(line.substr(on + 4));
  s >> endpoint_;
}

ServerProcess::~ServerProcess() {
  if (!reaped_) {
    send_signal(SIGKILL);
    wait_exit();
  }
  if (out_fd_ >= 0) close(out_fd_);
}

void ServerProcess::send_signal(int sig) {
  if (!reaped_ && pid_ > 0) kill(pid_, sig);
}

int ServerProcess::wait_exit() {
  if (reaped_) return exit_code_;
  int status = 0;
  if (waitpid(pid_, &status, 0) == pid_) {
    exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
  }
  reaped_ = true;
  return exit_code_;
}

bool ServerProcess::running() {
  if (reaped_) return false;
  int status = 0;
  const pid_t r = waitpid(pid_, &status, WNOHANG);
  if (r == pid_) {
    exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
    reaped_ = true;
    return false;
  }
  return true;
}

}  // namespace sim

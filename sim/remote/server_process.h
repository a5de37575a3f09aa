// A `gift sim serve` in a child process (tests and `gift bench backend`):
// spawned with a wildcard port, its endpoint read from its first stdout line
// ("serving SCENE on ENDPOINT ..."), killed or frozen on demand.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace sim {

class ServerProcess {
 public:
  // Runs `program sim serve <args...>`; waits up to timeout_s for the
  // "serving ... on ENDPOINT" line. Throws std::runtime_error with the
  // child's stderr tail if it exits or stays silent. stderr goes to
  // log_path ("" = /dev/null).
  ServerProcess(const std::string& program, const std::vector<std::string>& args, double timeout_s = 20.0,
                const std::string& log_path = "");
  ~ServerProcess();  // SIGKILL + reap if still running
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  const std::string& endpoint() const { return endpoint_; }
  pid_t pid() const { return pid_; }
  void send_signal(int sig);
  // Waits for the exit; returns the exit code (-signal if killed).
  int wait_exit();
  // True while the child has not exited.
  bool running();

 private:
  pid_t pid_ = -1;
  int out_fd_ = -1;
  bool reaped_ = false;
  int exit_code_ = 0;
  std::string endpoint_;
};

}  // namespace sim

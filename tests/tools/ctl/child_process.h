#pragma once

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace wsdf::testing {

/// A child process for black-box tests: started with fork/exec, its stdout read line by line through a
/// pipe; SIGTERM and a wait on destruction.
class ChildProcess {
 public:
  explicit ChildProcess(const std::vector<std::string>& argv);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// The next stdout line, or nullopt after `timeout_ms` or at EOF.
  std::optional<std::string> ReadLine(int timeout_ms = 10000);
  /// Sends SIGTERM and waits; returns the exit status (or 128 + signal).
  int Terminate();

 private:
  pid_t pid_ = -1;
  int stdout_fd_ = -1;
  std::string buffer_;
};

/// Runs `command` with /bin/sh, returns its exit code and stdout (stderr goes to `*error_output` when set).
int RunShell(const std::string& command, std::string* output, std::string* error_output = nullptr);

}  // namespace wsdf::testing

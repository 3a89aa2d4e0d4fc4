// Runs the real `isotrace` binary (or any program) as a child, the way a user or a script does:
// arguments passed as bytes (no shell, so a NUL-free argument of any bytes arrives intact),
// stdout and stderr captured, and the exit status read back as a code or a signal. A test may
// change the child's environment, cap the size of the files it writes (RLIMIT_FSIZE, a full
// disk without a small file system), or act on it while it runs (send a signal).
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/read_text.h"

namespace isotrace::test_support {

struct ChildOptions {
  std::map<std::string, std::string> env;  // set in the child
  long max_file_bytes = -1;                // RLIMIT_FSIZE, and SIGXFSZ ignored: writes fail
  bool as_nobody = false;                  // drop root to uid/gid 65534 (permission tests)
};

struct ChildResult {
  int exit_code = -1;  // WEXITSTATUS, or -1 when a signal ended it
  int signal = 0;      // the signal that ended it, or 0
  std::string out, err;
};

class Child {
 public:
  Child(const std::vector<std::string>& argv, const ChildOptions& options = {}) {
    static int counter = 0;
    const std::filesystem::path base =
        std::filesystem::temp_directory_path() /
        ("isotrace-child-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    out_path_ = base.string() + ".out";
    err_path_ = base.string() + ".err";
    // Everything the child needs is built here, before fork: in a parent with threads (a GL
    // driver's, after a probe) only async-signal-safe calls are safe between fork and exec,
    // and setenv or a vector's allocation are not.
    std::map<std::string, std::string> merged;
    for (char** e = environ; *e; ++e) {
      const std::string entry = *e;
      const size_t eq = entry.find('=');
      if (eq != std::string::npos) merged[entry.substr(0, eq)] = entry.substr(eq + 1);
    }
    for (const auto& [k, v] : options.env) merged[k] = v;
    std::vector<std::string> env_text;
    for (const auto& [k, v] : merged) env_text.push_back(k + "=" + v);
    std::vector<char*> envp, args;
    for (std::string& e : env_text) envp.push_back(e.data());
    envp.push_back(nullptr);
    std::vector<std::string> argv_copy = argv;
    for (std::string& a : argv_copy) args.push_back(a.data());
    args.push_back(nullptr);
    const rlimit limit{rlim_t(options.max_file_bytes), rlim_t(options.max_file_bytes)};

    pid_ = ::fork();
    if (pid_ != 0) return;
    const int out = ::open(out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, 1);
    ::dup2(err, 2);
    if (options.max_file_bytes >= 0) {
      ::signal(SIGXFSZ, SIG_IGN);  // so that write(2) fails with EFBIG instead of killing
      ::setrlimit(RLIMIT_FSIZE, &limit);
    }
    if (options.as_nobody && ::getuid() == 0) {
      if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(126);
    }
    ::execve(args[0], args.data(), envp.data());
    ::_exit(127);
  }
  ~Child() {
    if (!waited_) {
      ::kill(pid_, SIGKILL);
      wait();
    }
    std::error_code ignored;
    std::filesystem::remove(out_path_, ignored);
    std::filesystem::remove(err_path_, ignored);
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  pid_t pid() const { return pid_; }
  void send(int sig) { ::kill(pid_, sig); }
  // True once the child has ended (then wait() returns at once).
  bool ended() {
    if (waited_) return true;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) != pid_) return false;
    record(status);
    return true;
  }
  ChildResult wait() {
    if (!waited_) {
      int status = 0;
      ::waitpid(pid_, &status, 0);
      record(status);
    }
    return result_;
  }
  // Waits until the child has a handler for `sig` (bit sig-1 of SigCgt in /proc/PID/status),
  // so that a signal sent next meets the program's handler, not the default action of a
  // process still loading its libraries.
  bool wait_for_handler(int sig) {
    return wait_for([&] {
      const std::string status = read_text_file("/proc/" + std::to_string(pid_) + "/status");
      const size_t at = status.find("SigCgt:");
      if (at == std::string::npos) return false;
      const unsigned long long mask = std::strtoull(status.c_str() + at + 7, nullptr, 16);
      return ((mask >> (sig - 1)) & 1ull) != 0;
    });
  }
  // Polls `ready` every millisecond until it holds (true) or the child ends or `limit` passes.
  bool wait_for(const std::function<bool()>& ready,
                std::chrono::milliseconds limit = std::chrono::seconds(120)) {
    const auto end = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < end) {
      if (ready()) return true;
      if (ended()) return ready();
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return false;
  }

 private:
  void record(int status) {
    waited_ = true;
    result_.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result_.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    result_.out = read_text_file(out_path_);
    result_.err = read_text_file(err_path_);
  }

  pid_t pid_ = -1;
  bool waited_ = false;
  ChildResult result_;
  std::string out_path_, err_path_;
};

// Runs to the end.
inline ChildResult run_child(const std::vector<std::string>& argv,
                             const ChildOptions& options = {}) {
  Child child(argv, options);
  return child.wait();
}

}  // namespace isotrace::test_support

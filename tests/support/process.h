#pragma once
// Child processes for the robustness tests: started with posix_spawn (safe in a threaded test
// process), output read as it comes, stopped by a signal at a chosen moment, and always reaped
// with a time limit, so a hang is a failed test, not a stuck suite.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

extern char** environ;

namespace glow::test {

struct ExitStatus {
  bool exited = false;    // false: killed by a signal (or still running at the time limit)
  int code = -1;          // exit code when exited
  int signal = 0;         // the signal that ended it otherwise
  bool timedOut = false;  // killed by the test's time limit
};

class ChildProcess {
 public:
  // Runs `bash -c command` with stdout and stderr on one pipe.
  explicit ChildProcess(const std::string& command) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) return;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
    posix_spawn_file_actions_adddup2(&actions, fds[1], 2);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    // The child starts with default signal dispositions, whatever the test process set.
    sigset_t all;
    sigfillset(&all);
    posix_spawnattr_setsigdefault(&attr, &all);
    sigset_t none;
    sigemptyset(&none);
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
    const char* argv[] = {"/bin/bash", "-c", command.c_str(), nullptr};
    if (posix_spawn(&pid_, "/bin/bash", &actions, &attr, const_cast<char**>(argv), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    ::close(fds[1]);
    out_ = fds[0];
  }
  ~ChildProcess() {
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (out_ >= 0) ::close(out_);
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  const std::string& output() const { return output_; }

  // Reads output until it contains `needle` (true) or the time is up or the pipe closes (false).
  bool waitForOutput(const std::string& needle, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (output_.find(needle) == std::string::npos) {
      const double left = std::chrono::duration<double>(end - std::chrono::steady_clock::now()).count();
      if (left <= 0 || !readSome(left)) return output_.find(needle) != std::string::npos;
    }
    return true;
  }

  void signal(int sig) const {
    if (pid_ > 0) ::kill(pid_, sig);
  }

  // Reads the rest of the output and reaps the child; SIGKILL after `seconds`.
  ExitStatus wait(double seconds) {
    ExitStatus status;
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    for (;;) {
      const double left = std::chrono::duration<double>(end - std::chrono::steady_clock::now()).count();
      if (left <= 0) {
        ::kill(pid_, SIGKILL);
        status.timedOut = true;
        break;
      }
      if (!readSome(std::min(left, 0.5)) && pipeClosed_) break;
    }
    int raw = 0;
    ::waitpid(pid_, &raw, 0);
    reaped_ = true;
    status.exited = WIFEXITED(raw);
    status.code = status.exited ? WEXITSTATUS(raw) : -1;
    status.signal = WIFSIGNALED(raw) ? WTERMSIG(raw) : 0;
    return status;
  }

 private:
  // One read within `seconds`; false when nothing came (time out or end of output).
  bool readSome(double seconds) {
    if (pipeClosed_) return false;
    pollfd p{out_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(seconds * 1000)) <= 0) return false;
    char buffer[4096];
    const ssize_t n = ::read(out_, buffer, sizeof buffer);
    if (n <= 0) {
      pipeClosed_ = true;
      return false;
    }
    output_.append(buffer, static_cast<size_t>(n));
    return true;
  }

  pid_t pid_ = -1;
  int out_ = -1;
  bool reaped_ = false;
  bool pipeClosed_ = false;
  std::string output_;
};

// The temporaries io/atomic_file.h names ".NAME.tmp*" that are left in `folder`.
inline std::vector<std::string> leftoverTemporaries(const std::string& folder) {
  std::vector<std::string> found;
  for (const auto& e : std::filesystem::directory_iterator(folder)) {
    const std::string name = e.path().filename().string();
    if (name.size() > 1 && name[0] == '.' && name.find(".tmp") != std::string::npos) found.push_back(name);
  }
  return found;
}

// Address-space and time limits for a command that must fail cleanly (issue 19's tests). The
// sanitizer build cannot run under ulimit -v (ASan reserves terabytes of shadow memory); there
// the same budget is given through GLOW_MEMORY_LIMIT, which is what the limit would produce.
inline std::string limited(const std::string& command, int seconds = 120) {
#if defined(__SANITIZE_ADDRESS__)
  return "GLOW_MEMORY_LIMIT=768M timeout -s KILL " + std::to_string(seconds) + " " + command;
#else
  return "ulimit -v 1048576; timeout -s KILL " + std::to_string(seconds) + " " + command;
#endif
}

}  // namespace glow::test

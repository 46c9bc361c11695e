// The top-level guard every executable runs under (app/common/guard.h, issue 16): what escapes
// the program, of any type and from any thread, is one line on standard error and exit code 1.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <stdexcept>
#include <thread>

#include "common/guard.h"

namespace glow {
namespace {

TEST(Guard, EveryKindOfEscapingExceptionIsOneLineAndExitCodeOne) {
  struct Case {
    std::function<int()> body;
    std::string line;
  };
  const std::vector<Case> cases = {
      {[]() -> int { throw GlowError("x.json: $.camera: expected an object"); }, "tool: error: x.json: $.camera: expected an object\n"},
      {[]() -> int { throw std::logic_error("Type not supported"); }, "tool: error: internal error: Type not supported\n"},
      {[]() -> int { throw std::bad_alloc(); }, "tool: error: out of memory"},
      {[]() -> int { throw 42; }, "tool: error: internal error: an unknown exception\n"},
      {[]() -> int { throw std::runtime_error("two\nlines"); }, "tool: error: internal error: two lines\n"},
  };
  for (const Case& c : cases) {
    testing::internal::CaptureStderr();
    const int code = app::runGuarded("tool", c.body);
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(code, 1);
    EXPECT_EQ(err.rfind(c.line, 0), 0u) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  }
  EXPECT_EQ(app::runGuarded("tool", [] { return 3; }), 3);
}

// An exception that escapes a thread calls std::terminate: the guard's handler makes that the
// same one line and exit code 1, not SIGABRT and a core dump.
TEST(Guard, AnExceptionEscapingAThreadIsExitCodeOne) {
  int err[2];
  ASSERT_EQ(pipe(err), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    dup2(err[1], 2);
    app::runGuarded("tool", [] {
      std::thread([] { throw std::runtime_error("from a worker"); }).join();
      return 0;
    });
    _exit(0);
  }
  close(err[1]);
  std::string out;
  char buffer[256];
  for (ssize_t n; (n = read(err[0], buffer, sizeof buffer)) > 0;) out.append(buffer, size_t(n));
  close(err[0]);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_EQ(out, "tool: error: internal error: from a worker\n");
}

}  // namespace
}  // namespace glow

// Runs a piece of a hostile-input test in a forked child with a wall-clock
// limit, so that a crash or a hang fails the one test case instead of taking
// the whole test program (or CI) down with it.
#pragma once

#include <pthread.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <exception>
#include <functional>
#include <string>
#include <thread>

#include "engine/kernel/error.hpp"

namespace arfds::hostile {

struct Isolated {
  enum class How { Ok, LoadError, OtherError, Crashed, TimedOut } how = How::Ok;
  int signal = 0;
  std::string message;  // what() of the exception, or the signal
  double seconds = 0.0;
  long max_rss_kb = 0;
  std::string describe() const {
    const char* n[] = {"ok", "LoadError", "other exception", "crashed", "timed out"};
    return std::string(n[static_cast<int>(how)]) + " after " + std::to_string(seconds) + " s, " +
           std::to_string(max_rss_kb) + " kB: " + message.substr(0, 400);
  }
};

struct Attempt {
  const std::function<void()>* body;
  int code = 0;
  std::string msg;
  static void* run(void* p) {
    auto* a = static_cast<Attempt*>(p);
    try {
      (*a->body)();
    } catch (const LoadError& e) {
      a->code = 10;
      a->msg = e.what();
    } catch (const std::exception& e) {
      a->code = 11;
      a->msg = e.what();
    }
    return nullptr;
  }
};

// `body` runs in the child (on a thread with a `stack_bytes` stack when that is
// not 0); a LoadError or other exception it throws is reported with its
// message. The child is killed after `timeout_s`.
inline Isolated run_isolated(const std::function<void()>& body, double timeout_s,
                             std::size_t stack_bytes = 0) {
  int fd[2];
  if (::pipe(fd) != 0) throw std::runtime_error("pipe failed");
  std::fflush(nullptr);
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fd[0]);
    Attempt a{&body, 0, {}};
    if (stack_bytes == 0) {
      Attempt::run(&a);
    } else {
      pthread_attr_t attr;
      pthread_attr_init(&attr);
      pthread_attr_setstacksize(&attr, stack_bytes);
      pthread_t th;
      if (pthread_create(&th, &attr, &Attempt::run, &a) != 0) ::_exit(12);
      pthread_join(th, nullptr);
    }
    const int code = a.code;
    std::string msg = std::move(a.msg);
    if (msg.size() > 100000) msg.resize(100000);
    for (std::size_t off = 0; off < msg.size();) {
      const ssize_t n = ::write(fd[1], msg.data() + off, msg.size() - off);
      if (n <= 0) break;
      off += static_cast<std::size_t>(n);
    }
    ::close(fd[1]);
    ::_exit(code);
  }
  ::close(fd[1]);
  Isolated r;
  std::string msg;
  std::thread reader([&] {
    char buf[4096];
    for (ssize_t n; (n = ::read(fd[0], buf, sizeof buf)) > 0;) msg.append(buf, static_cast<std::size_t>(n));
  });
  int status = 0;
  struct rusage ru {};
  bool timed_out = false;
  for (;;) {
    const pid_t w = ::wait4(pid, &status, WNOHANG, &ru);
    if (w == pid) break;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > timeout_s) {
      ::kill(pid, SIGKILL);
      ::wait4(pid, &status, 0, &ru);
      timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  reader.join();
  ::close(fd[0]);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.max_rss_kb = ru.ru_maxrss;
  r.message = msg;
  if (timed_out) {
    r.how = Isolated::How::TimedOut;
  } else if (WIFSIGNALED(status)) {
    r.how = Isolated::How::Crashed;
    r.signal = WTERMSIG(status);
    r.message = "signal " + std::to_string(r.signal) + " " + msg;
  } else if (WEXITSTATUS(status) == 10) {
    r.how = Isolated::How::LoadError;
  } else if (WEXITSTATUS(status) == 11) {
    r.how = Isolated::How::OtherError;
  } else if (WEXITSTATUS(status) != 0) {
    r.how = Isolated::How::Crashed;
    r.message = "exit " + std::to_string(WEXITSTATUS(status)) + " " + msg;
  }
  return r;
}

}  // namespace arfds::hostile

#include "headless.hpp"

#include <X11/Xlib.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <thread>

#include "h5read.hpp"

namespace mhdem::render {

namespace {

volatile sig_atomic_t g_xvfb_pid = 0;
std::string g_display;

void kill_xvfb_now() { // async-signal-safe
  pid_t pid = g_xvfb_pid;
  if (pid > 0) {
    g_xvfb_pid = 0;
    kill(pid, SIGTERM);
  }
}

void on_signal(int sig) {
  kill_xvfb_now();
  signal(sig, SIG_DFL);
  raise(sig);
}

std::terminate_handler g_previous_terminate = nullptr;

void on_terminate() {
  kill_xvfb_now();
  if (g_previous_terminate) g_previous_terminate();
  std::abort();
}

bool display_works(const char* name) {
  if (!name || !*name) return false;
  Display* d = XOpenDisplay(name);
  if (!d) return false;
  XCloseDisplay(d);
  return true;
}

bool executable(const std::string& p) {
  return !p.empty() && access(p.c_str(), X_OK) == 0;
}

std::string find_xvfb() {
  if (const char* env = std::getenv("MHDEM_XVFB")) return executable(env) ? env : std::string();
  if (const char* path = std::getenv("PATH")) {
    std::string all = path;
    size_t pos = 0;
    while (pos <= all.size()) {
      size_t end = all.find(':', pos);
      if (end == std::string::npos) end = all.size();
      std::string dir = all.substr(pos, end - pos);
      if (!dir.empty() && executable(dir + "/Xvfb")) return dir + "/Xvfb";
      pos = end + 1;
    }
  }
  return executable("/usr/bin/Xvfb") ? "/usr/bin/Xvfb" : std::string();
}

void install_cleanup() {
  static bool done = false;
  if (done) return;
  done = true;
  std::atexit(stop_display);
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGPIPE})
    sigaction(sig, &sa, nullptr);
  g_previous_terminate = std::set_terminate(on_terminate);
}

void start_xvfb(const std::string& xvfb) {
  int fds[2];
  if (pipe(fds) != 0) throw RenderError("mhdem-render: cannot create a pipe for Xvfb");
  install_cleanup();
  // Block the cleanup signals around fork so no handler runs with a half-recorded pid.
  sigset_t block, old;
  sigemptyset(&block);
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&block, sig);
  sigprocmask(SIG_BLOCK, &block, &old);
  const pid_t parent = getpid();
  pid_t pid = fork();
  if (pid < 0) {
    sigprocmask(SIG_SETMASK, &old, nullptr);
    close(fds[0]);
    close(fds[1]);
    throw RenderError("mhdem-render: cannot fork to start Xvfb");
  }
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(127);
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGPIPE})
      signal(sig, SIG_DFL);
    sigprocmask(SIG_SETMASK, &old, nullptr);
    close(fds[0]);
    int devnull = open("/dev/null", O_RDWR);
    if (devnull >= 0) {
      dup2(devnull, 0);
      dup2(devnull, 1);
      dup2(devnull, 2);
    }
    std::string fd = std::to_string(fds[1]);
    execl(xvfb.c_str(), "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1280x1024x24",
          "-nolisten", "tcp", "-noreset", static_cast<char*>(nullptr));
    _exit(127);
  }
  g_xvfb_pid = pid;
  sigprocmask(SIG_SETMASK, &old, nullptr);
  close(fds[1]);

  // Wait (up to 20 s) for "<number>\n": the server is then ready.
  std::string number;
  auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  bool ok = false;
  while (std::chrono::steady_clock::now() < deadline) {
    pollfd p{fds[0], POLLIN, 0};
    int left = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                    deadline - std::chrono::steady_clock::now())
                                    .count());
    int rc = poll(&p, 1, std::max(left, 1));
    if (rc < 0 && errno == EINTR) continue;
    if (rc <= 0) break;
    char buf[32];
    ssize_t n = read(fds[0], buf, sizeof buf);
    if (n <= 0) break; // EOF: the server exited
    number.append(buf, static_cast<size_t>(n));
    if (number.find('\n') != std::string::npos) {
      number.resize(number.find('\n'));
      ok = !number.empty();
      break;
    }
  }
  close(fds[0]);
  if (!ok) {
    stop_display();
    throw RenderError("mhdem-render: the private X server " + xvfb +
                      " did not start (no display number within 20 s)");
  }
  g_display = ":" + number;
  setenv("DISPLAY", g_display.c_str(), 1);
  if (std::getenv("MHDEM_RENDER_DEBUG"))
    std::fprintf(stderr, "mhdem-render: started Xvfb pid %d on display %s\n", static_cast<int>(pid),
                 g_display.c_str());
}

} // namespace

void ensure_display() {
#if MHDEM_VTK_OFFSCREEN
  return; // VTK renders off-screen by itself (OSMesa or EGL)
#else
  if (g_xvfb_pid > 0) return;
  const char* display = std::getenv("DISPLAY");
  if (display_works(display)) {
    g_display = display;
    return;
  }
  std::string xvfb = find_xvfb();
  if (xvfb.empty())
    throw RenderError(std::string("mhdem-render: no X display (DISPLAY ") +
                      (display && *display ? "= " + std::string(display) + " does not answer"
                                           : std::string("is unset")) +
                      ") and no Xvfb to start one: install the package xvfb "
                      "(apt-get install xvfb)");
  start_xvfb(xvfb);
#endif
}

void stop_display() {
  pid_t pid = g_xvfb_pid;
  if (pid <= 0) return;
  g_xvfb_pid = 0;
  kill(pid, SIGTERM);
  for (int k = 0; k < 200; ++k) { // up to 2 s, then SIGKILL
    int status = 0;
    pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid || (r < 0 && errno == ECHILD)) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
}

std::string display_name() {
  return g_display;
}

} // namespace mhdem::render

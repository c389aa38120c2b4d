// `arfds console SCENARIO.lua [--port N] [--bind ADDR] [--out DIR] [--open]`: fly the
// scenario live from a web page (docs/console.md).
#include <getopt.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

#include "apps/commands.hpp"
#include "console/server.hpp"
#include "console/session.hpp"

#ifndef ARFDS_CONSOLE_WEB_DIR
#define ARFDS_CONSOLE_WEB_DIR "console/web"
#endif

namespace {

namespace fs = std::filesystem;
volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

const char* kUsage =
    "usage: arfds console SCENARIO.lua [--port N] [--bind ADDR] [--out DIR] [--refresh HZ] [--open]\n"
    "\n"
    "Serve a live control station for the scenario: RESET / HOLD / OPERATE, speed, switches,\n"
    "parameters, overrides, a digital display, event lights, a strip chart, RECORD / ERASE.\n"
    "Prints the page's URL (with its session token) and serves until Ctrl-C.\n"
    "  --port N      TCP port (default: any free port)\n"
    "  --bind ADDR   address to listen on (default 127.0.0.1; anything else is reachable\n"
    "                from other machines: a warning is printed)\n"
    "  --out DIR     recorded takes go to DIR/take-NNN (default ./console-runs)\n"
    "  --refresh HZ  telemetry frames per second to the page (default 25, 1-100)\n"
    "  --open        open the page in a browser (xdg-open)\n";

int cmd_console(int argc, char** argv) {
  static const option longopts[] = {{"port", required_argument, nullptr, 'p'},
                                    {"bind", required_argument, nullptr, 'b'},
                                    {"out", required_argument, nullptr, 'o'},
                                    {"open", no_argument, nullptr, 'O'},
                                    {"refresh", required_argument, nullptr, 'r'},
                                    {"help", no_argument, nullptr, 'h'},
                                    {nullptr, 0, nullptr, 0}};
  arfds::console::ServerOptions so;
  fs::path out = "console-runs";
  bool open = false;
  double refresh_hz = 25.0;
  optind = 1;
  for (int c; (c = getopt_long(argc, argv, "p:b:o:Or:h", longopts, nullptr)) != -1;) {
    switch (c) {
      case 'p': {
        char* end = nullptr;
        const long v = std::strtol(optarg, &end, 10);
        if (!end || *end || v < 1 || v > 65535) {
          std::fprintf(stderr, "arfds console: --port must be 1-65535, not '%s'\n", optarg);
          return 2;
        }
        so.port = static_cast<int>(v);
        break;
      }
      case 'b': so.bind = optarg; break;
      case 'o': out = optarg; break;
      case 'O': open = true; break;
      case 'r': {
        char* end = nullptr;
        refresh_hz = std::strtod(optarg, &end);
        if (!end || *end || !(refresh_hz >= 1.0 && refresh_hz <= 100.0)) {
          std::fprintf(stderr, "arfds console: --refresh must be 1-100 frames per second, not '%s'\n", optarg);
          return 2;
        }
        break;
      }
      case 'h': std::fputs(kUsage, stdout); return 0;
      default: std::fputs(kUsage, stderr); return 2;
    }
  }
  if (optind + 1 != argc) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  const fs::path script = argv[optind];
  std::error_code ec;
  if (!fs::is_regular_file(script, ec)) {
    std::fprintf(stderr, "arfds console: %s: no such scenario file\n", script.c_str());
    return 3;
  }
  if (so.bind != "127.0.0.1" && so.bind != "localhost" && so.bind != "::1")
    std::fprintf(stderr,
                 "arfds console: warning: listening on %s, not loopback: anyone who can reach this "
                 "machine and has the URL can fly the simulation\n",
                 so.bind.c_str());
  so.web_dir = ARFDS_CONSOLE_WEB_DIR;
  if (const char* w = std::getenv("ARFDS_CONSOLE_WEB_DIR")) so.web_dir = w;

  arfds::console::SessionOptions o;
  o.script = fs::absolute(script).lexically_normal();
  o.out_dir = fs::absolute(out).lexically_normal();
  o.publish_hz = refresh_hz;
  arfds::console::Session session(o);
  try {
    session.start();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "arfds console: %s\n", e.what());
    return 3;
  }
  try {
    so.token = arfds::console::random_token();
    arfds::console::Server server(session, so);
    const int port = server.bind();
    const std::string host = so.bind.find(':') != std::string::npos ? "[" + so.bind + "]" : so.bind;
    const std::string url = "http://" + host + ":" + std::to_string(port) + "/?token=" + so.token;
    std::printf("arfds console: %s\n  open %s\n  recorded takes go to %s; Ctrl-C stops\n", script.c_str(),
                url.c_str(), o.out_dir.c_str());
    std::fflush(stdout);
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    std::thread t([&] { server.listen(); });
    if (open) {
      const std::string cmd = "xdg-open '" + url + "' >/dev/null 2>&1 &";
      if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "arfds console: could not start a browser\n");
    }
    while (!g_stop) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    std::printf("arfds console: stopping (a recording in progress is committed)\n");
    std::fflush(stdout);
    session.shutdown();  // the run thread commits a recording, then ends; the streams close
    server.stop();
    t.join();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "arfds console: %s\n", e.what());
    session.shutdown();
    return 1;
  }
  return 0;
}

const arfds::app::CommandRegistrar reg{"console", "fly a scenario live from a web page (docs/console.md)",
                                       &cmd_console};

}  // namespace

// The console's web server (cpp-httplib, Debian's libcpp-httplib-dev): the page, its
// files, Debian's dygraphs, a server-sent-events telemetry stream and a command endpoint.
// Every request needs the session token (403 without it); one client controls, the
// others watch read-only (docs/console.md, "Protocol").
#pragma once

#include <atomic>
#include <filesystem>
#include <string>

#include "console/session.hpp"

namespace arfds::console {

struct ServerOptions {
  std::string bind = "127.0.0.1";
  int port = 0;                    // 0 = any free port
  std::string token;               // random, in the page's URL
  std::filesystem::path web_dir;   // index.html, console.js, console.css, panel.json
  std::filesystem::path dygraphs_dir = "/usr/share/javascript/dygraphs";
};

// A random token: 32 hex digits from /dev/urandom.
std::string random_token();
// Constant-time comparison (the token check).
bool same_token(const std::string& a, const std::string& b);

class Server {
 public:
  Server(Session& s, ServerOptions o);
  ~Server();
  // Bind; returns the port, or throws std::runtime_error.
  int bind();
  // Serve until stop() (blocks).
  void listen();
  void stop();

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace arfds::console

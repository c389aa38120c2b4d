#include "console/server.hpp"

#include <httplib.h>

#include <cstdio>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <stdexcept>

namespace arfds::console {

namespace fs = std::filesystem;

std::string random_token() {
  std::ifstream in("/dev/urandom", std::ios::binary);
  unsigned char b[16];
  if (!in.read(reinterpret_cast<char*>(b), sizeof b)) throw std::runtime_error("cannot read /dev/urandom for the session token");
  std::string s;
  char h[3];
  for (unsigned char c : b) {
    std::snprintf(h, sizeof h, "%02x", c);
    s += h;
  }
  return s;
}

bool same_token(const std::string& a, const std::string& b) {
  if (a.size() != b.size() || a.empty()) return false;
  unsigned char d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d |= static_cast<unsigned char>(a[i] ^ b[i]);
  return d == 0;
}

namespace {

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string error_json(const std::string& e) { return nlohmann::json{{"error", e}}.dump(); }

}  // namespace

struct Server::Impl {
  Session& session;
  ServerOptions opt;
  httplib::Server http;
  // The page's files, read once at start (nothing else on disk is served).
  std::map<std::string, std::pair<std::string, std::string>> files;  // path -> (type, body)
  std::mutex mu;
  std::string controller;  // client id that controls ("" = nobody)
  int streams = 0;          // open telemetry streams
  std::map<std::string, int> client_streams;
  std::uint64_t next_client = 1;

  Impl(Session& s, ServerOptions o) : session(s), opt(std::move(o)) {}

  bool authorised(const httplib::Request& req) {
    return req.has_param("token") && same_token(req.get_param_value("token"), opt.token);
  }

  void setup() {
    std::string index = read_file(opt.web_dir / "index.html");
    for (std::size_t p; (p = index.find("{{TOKEN}}")) != std::string::npos;) index.replace(p, 9, opt.token);
    files["/"] = {"text/html; charset=utf-8", index};
    files["/console.js"] = {"text/javascript", read_file(opt.web_dir / "console.js")};
    files["/console.css"] = {"text/css", read_file(opt.web_dir / "console.css")};
    files["/panel.json"] = {"application/json", read_file(opt.web_dir / "panel.json")};
    files["/dygraph.min.js"] = {"text/javascript", read_file(opt.dygraphs_dir / "dygraph.min.js")};
    files["/dygraph.css"] = {"text/css", read_file(opt.dygraphs_dir / "dygraph.css")};

    // Each connection holds a worker for its life, and each of the 4 streams one for good:
    // with the library's default of 8, four open pages and their keep-alive connections
    // left requests waiting. 4 streams + 28 request workers.
    http.new_task_queue = [] { return new httplib::ThreadPool(32); };
    http.set_payload_max_length(8192);
    http.set_keep_alive_max_count(1000);
    http.set_keep_alive_timeout(1);  // Ctrl-C: idle connections close within a second
    // Every request: the token first (403 without it), and never a cache.
    http.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
      res.set_header("Cache-Control", "no-store");
      res.set_header("X-Content-Type-Options", "nosniff");
      if (!authorised(req)) {
        res.status = 403;
        res.set_content("403 forbidden: this console needs the session token printed by `arfds console`\n",
                        "text/plain");
        return httplib::Server::HandlerResponse::Handled;
      }
      return httplib::Server::HandlerResponse::Unhandled;
    });
    for (const auto& [path, f] : files) {
      const auto* file = &f;
      http.Get(path, [file](const httplib::Request&, httplib::Response& res) {
        res.set_content(file->second, file->first.c_str());
      });
    }
    http.Get("/api/hello", [this](const httplib::Request&, httplib::Response& res) { hello(res); });
    http.Get("/api/watch", [this](const httplib::Request&, httplib::Response& res) {
      res.set_content(session.watch_json(), "application/json");
    });
    http.Get("/api/stream", [this](const httplib::Request& req, httplib::Response& res) { stream(req, res); });
    http.Post("/api/cmd", [this](const httplib::Request& req, httplib::Response& res) { command(req, res); });
  }

  void hello(httplib::Response& res) {
    const Catalogue& c = session.catalogue();
    nlohmann::json j;
    std::string id;
    {
      std::lock_guard<std::mutex> lk(mu);
      id = "c" + std::to_string(next_client++) + "-" + random_token().substr(0, 8);
      // Control goes with an open stream (stream()): a hello whose page never opens one, or
      // closes before it does, held control for good and locked every later page out.
      j["controlling"] = controller.empty();  // it will control when its stream opens
    }
    j["client"] = id;
    auto& ps = j["params"] = nlohmann::json::array();
    for (const auto& p : c.params)
      ps.push_back({{"name", p.name}, {"unit", p.unit}, {"meaning", p.meaning}, {"default", p.default_value},
                    {"switch", p.is_switch}});
    auto& ss = j["signals"] = nlohmann::json::array();
    for (const auto& s : c.signals) ss.push_back({{"name", s.name}, {"unit", s.unit}, {"input", s.free_input}});
    j["values"] = nlohmann::json::parse(session.params_json());
    res.set_content(j.dump(), "application/json");
  }

  // Server-sent events: one frame per telemetry snapshot, as the run publishes them.
  void stream(const httplib::Request& req, httplib::Response& res) {
    const std::string client = req.has_param("client") ? req.get_param_value("client") : "";
    {
      std::lock_guard<std::mutex> lk(mu);
      if (streams >= 4) {
        res.status = 429;
        res.set_content("at most 4 pages may watch at once\n", "text/plain");
        return;
      }
      ++streams;
      ++client_streams[client];
      if (controller.empty() && !client.empty()) controller = client;  // the first page watching
    }
    struct State {
      std::uint64_t seq = 0;
      std::size_t log = 0;
    };
    auto st = std::make_shared<State>();
    res.set_header("X-Accel-Buffering", "no");
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, st, client](std::size_t, httplib::DataSink& sink) {
          Session::Frame f = session.wait_frame(st->seq, st->log, std::chrono::milliseconds(1000));
          if (f.ended) return false;
          std::string msg;
          if (f.seq == st->seq) {
            msg = ": keep-alive\n\n";
          } else {
            bool ctl;
            {
              std::lock_guard<std::mutex> lk(mu);
              ctl = controller == client;
            }
            f.json.insert(f.json.size() - 1, std::string(",\"control\":") + (ctl ? "true" : "false"));
            msg = "data: " + f.json + "\n\n";
            st->seq = f.seq;
            st->log = f.log_next;
          }
          return sink.write(msg.data(), msg.size());
        },
        [this, client](bool) {
          std::lock_guard<std::mutex> lk(mu);
          --streams;
          // The controlling page has gone: control is free for the next page that claims it.
          if (--client_streams[client] <= 0) {
            client_streams.erase(client);
            if (controller == client) controller.clear();
          }
        });
  }

  void command(const httplib::Request& req, httplib::Response& res) {
    const std::string client = req.has_param("client") ? req.get_param_value("client") : "";
    const Parsed p = parse_command(req.body, session.catalogue());
    if (!p.command) {
      res.status = 400;
      res.set_content(error_json(p.error), "application/json");
      return;
    }
    const Command& c = *p.command;
    if (c.kind != Kind::Watch) {
      std::lock_guard<std::mutex> lk(mu);
      if (c.kind == Kind::Claim) {
        if (!controller.empty() && controller != client) {
          res.status = 409;
          res.set_content(error_json("another page has control"), "application/json");
          return;
        }
        if (client.empty() || !client_streams.count(client)) {
          res.status = 400;
          res.set_content(error_json("claim from a page with an open stream"), "application/json");
          return;
        }
        controller = client;
        res.set_content("{\"ok\":true,\"control\":true}", "application/json");
        return;
      }
      if (controller.empty() || controller != client) {
        res.status = 403;
        res.set_content(error_json("read-only: another page has control (CLAIM when it closes)"), "application/json");
        return;
      }
    }
    const std::string why = session.submit(c);
    if (!why.empty()) {
      res.status = 409;
      res.set_content(error_json(why), "application/json");
      return;
    }
    res.set_content("{\"ok\":true}", "application/json");
  }
};

Server::Server(Session& s, ServerOptions o) : impl_(new Impl(s, std::move(o))) { impl_->setup(); }
Server::~Server() { delete impl_; }

int Server::bind() {
  int port = impl_->opt.port;
  if (port == 0) {
    port = impl_->http.bind_to_any_port(impl_->opt.bind);
    if (port <= 0) throw std::runtime_error("cannot bind a port on " + impl_->opt.bind);
  } else if (!impl_->http.bind_to_port(impl_->opt.bind, port)) {
    throw std::runtime_error("cannot bind " + impl_->opt.bind + ":" + std::to_string(port) +
                             " (in use, or not an address of this machine)");
  }
  return port;
}

void Server::listen() { impl_->http.listen_after_bind(); }
void Server::stop() { impl_->http.stop(); }

}  // namespace arfds::console

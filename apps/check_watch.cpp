#include "apps/check_watch.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <regex>
#include <set>

#include "engine/kernel/input_cache.hpp"
#include "engine/kernel/input_file.hpp"
#include "engine/kernel/registry.hpp"
#include "engine/kernel/yaml_tree.hpp"

namespace fs = std::filesystem;

namespace arfds::app {
namespace {

volatile sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

std::string normal(const fs::path& p) {
  std::error_code ec;
  const fs::path a = fs::absolute(p, ec);
  return (ec ? p : a).lexically_normal().string();
}

void collect(const fs::path& file, std::set<std::string>& seen, std::vector<std::string>& out, int depth) {
  const std::string f = normal(file);
  if (!seen.insert(f).second || depth > 32) return;
  out.push_back(f);
  const fs::path dir = fs::path(f).parent_path();
  // Regular files of at most the diagram bound only: a FIFO named as a subsystem file blocked
  // the watcher before its first check. Anything else is still watched, read after a save.
  std::string text;
  if (!input_cache::read_whole_file(f, text, kMaxDiagramFileBytes)) return;
  if (file.extension() == ".lua") {
    static const std::regex load(R"re(arfds\s*\.\s*load\s*\(?\s*["']([^"']+)["'])re");
    for (std::sregex_iterator it(text.begin(), text.end(), load), e; it != e; ++it)
      collect(dir / (*it)[1].str(), seen, out, depth + 1);
    return;
  }
  YamlNode doc;
  try {
    doc = parse_yaml(text);
  } catch (const std::exception&) {
    return;  // not YAML now: still watched, read again after the next save
  }
  if (!doc.IsMap() || !doc["diagram"]) return;  // a data file: nothing further
  const auto file_of = [&](const YamlNode& n) {
    if (n && n.IsScalar()) collect(dir / n.Scalar(), seen, out, depth + 1);
  };
  if (const YamlNode ss = doc["subsystems"]; ss && ss.IsSequence())
    for (const auto& s : ss) file_of(s["file"]);
  if (const YamlNode pf = doc["parameters_from"]; pf && pf.IsSequence())
    for (const auto& p : pf) file_of(p["file"]);
  if (const YamlNode bs = doc["blocks"]; bs && bs.IsSequence())
    for (const auto& b : bs) {
      if (!b.IsMap() || !b["type"] || !b["type"].IsScalar() || !b["params"] || !b["params"].IsMap()) continue;
      const BlockTypeInfo* info = nullptr;
      try {
        info = BlockRegistry::instance().find(b["type"].Scalar());
      } catch (const std::exception&) {
      }
      if (!info) continue;
      for (const ParamDoc& p : info->params)
        if (p.type == ParamType::Text && p.unit == "path") file_of(b["params"][p.name]);
    }
}

}  // namespace

std::vector<std::string> watched_files(const std::string& file) {
  std::set<std::string> seen;
  std::vector<std::string> out;
  collect(file, seen, out, 0);
  return out;
}

int watch_checks(const std::vector<std::string>& files, const std::function<int(const std::string&)>& check) {
  const int fd = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (fd < 0) {
    std::fprintf(stderr, "arfds: check --watch: inotify is not available\n");
    return 3;
  }
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  std::map<int, std::string> dirs;  // watch descriptor -> folder
  std::set<std::string> names;      // every file followed, absolute
  const auto rewatch = [&] {
    names.clear();
    std::set<std::string> want;
    for (const auto& f : files)
      for (const auto& w : watched_files(f)) {
        names.insert(w);
        want.insert(fs::path(w).parent_path().string());
      }
    for (const auto& d : want) {
      bool have = false;
      for (const auto& [wd, dir] : dirs) have = have || dir == d;
      if (have) continue;
      // Editors save by writing in place or by renaming a new file over the old one.
      const int wd = inotify_add_watch(fd, d.c_str(), IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE | IN_DELETE | IN_ATTRIB);
      if (wd >= 0) dirs[wd] = d;
    }
  };
  // Watch before checking, so that a save during a check is seen; watch again after it for
  // files the edit added.
  const auto check_all = [&] {
    rewatch();
    for (const auto& f : files) check(f);
    std::fflush(stdout);
    std::fflush(stderr);
    rewatch();
  };
  check_all();
  if (dirs.empty()) {
    std::fprintf(stderr, "arfds: check --watch: no folder of the files can be watched\n");
    close(fd);
    return 3;
  }
  alignas(inotify_event) char buf[16384];
  while (!g_stop) {
    pollfd p{fd, POLLIN, 0};
    const int r = poll(&p, 1, 100);
    if (r <= 0) continue;  // timeout, or EINTR from Ctrl-C
    bool relevant = false;
    // Drain what the save produced (several events per save), then check once.
    for (auto quiet_until = std::chrono::steady_clock::now() + std::chrono::milliseconds(15);;) {
      const ssize_t n = read(fd, buf, sizeof buf);
      if (n > 0) {
        for (char* q = buf; q < buf + n;) {
          const auto* e = reinterpret_cast<const inotify_event*>(q);
          if (e->len > 0 && dirs.count(e->wd) && names.count((fs::path(dirs[e->wd]) / e->name).string())) relevant = true;
          q += sizeof(inotify_event) + e->len;
        }
        quiet_until = std::chrono::steady_clock::now() + std::chrono::milliseconds(15);
        continue;
      }
      if (std::chrono::steady_clock::now() >= quiet_until || g_stop) break;
      pollfd w{fd, POLLIN, 0};
      poll(&w, 1, 5);
    }
    if (relevant && !g_stop) {
      std::printf("--- %s\n", "re-checking after a change");
      check_all();
    }
  }
  close(fd);
  return 0;
}

}  // namespace arfds::app

// Shared by the headless-chromium checks of the run report (browser_check.cpp) and the
// study report (study_browser_check.cpp): find chromium, load a page and dump its DOM,
// take a screenshot, pick out page errors, count checks. Header-only, one program each.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace browser_check {

namespace fs = std::filesystem;

inline int passed = 0, failed = 0;

inline void check(bool ok, const std::string& what) {
  std::printf("%s: %s\n", ok ? "ok" : "FAILED", what.c_str());
  (ok ? passed : failed)++;
}

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline int sh(const std::string& cmd) {
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

inline std::string find_chromium() {
  for (const char* name : {"chromium", "chromium-browser"}) {
    const char* path = std::getenv("PATH");
    std::stringstream ss(path ? path : "/usr/bin:/bin");
    for (std::string d; std::getline(ss, d, ':');)
      if (!d.empty() && ::access((fs::path(d) / name).c_str(), X_OK) == 0) return (fs::path(d) / name).string();
  }
  return "";
}

// The flags that keep chromium off the network and out of the user's profile.
inline std::string chromium_cmd(const std::string& chromium, const fs::path& profile) {
  return chromium +
         " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
         " --disable-background-networking --disable-component-update --disable-sync"
         " --disable-dev-shm-usage --hide-scrollbars --user-data-dir=" + profile.string();
}

inline std::string attr(const std::string& tag, const std::string& name) {
  std::smatch m;
  if (std::regex_search(tag, m, std::regex(name + "=\"([^\"]*)\""))) return m[1];
  return "";
}

// The opening tag of the element with this id, from the dumped DOM.
inline std::string tag_with_id(const std::string& dom, const std::string& id) {
  const auto p = dom.find("id=\"" + id + "\"");
  if (p == std::string::npos) return "";
  const auto a = dom.rfind('<', p), b = dom.find('>', p);
  return dom.substr(a, b - a + 1);
}

struct Page {
  std::string dom, log;
};

inline Page load(const std::string& chromium, const fs::path& work, const fs::path& html, const std::string& tag) {
  const fs::path profile = work / ("profile_" + tag), dom = work / (tag + ".dom.html"), log = work / (tag + ".log");
  fs::remove_all(profile);
  fs::create_directories(profile);
  sh(chromium_cmd(chromium, profile) + " --enable-logging=stderr --v=0 --virtual-time-budget=20000 --dump-dom file://" +
     fs::absolute(html).string() + " > " + dom.string() + " 2> " + log.string());
  return {slurp(dom), slurp(log)};
}

inline bool screenshot(const std::string& chromium, const fs::path& work, const fs::path& html, const std::string& anchor,
                const fs::path& png, int w, int h) {
  const fs::path profile = work / ("profile_shot_" + png.stem().string());
  fs::remove_all(profile);
  fs::create_directories(profile);
  fs::remove(png);
  sh(chromium_cmd(chromium, profile) + " --virtual-time-budget=20000 --window-size=" + std::to_string(w) + "," +
     std::to_string(h) + " --screenshot=" + png.string() + " 'file://" + fs::absolute(html).string() + anchor +
     "' > /dev/null 2>&1");
  const std::string s = slurp(png);
  if (s.size() < 24 || s.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return false;
  auto be = [&](std::size_t o) {
    return (unsigned(static_cast<unsigned char>(s[o])) << 24) | (unsigned(static_cast<unsigned char>(s[o + 1])) << 16) |
           (unsigned(static_cast<unsigned char>(s[o + 2])) << 8) | unsigned(static_cast<unsigned char>(s[o + 3]));
  };
  return be(16) == unsigned(w) && be(20) == unsigned(h);
}

// Chromium's console lines for page errors ("Uncaught ...", console.error).
inline std::vector<std::string> page_errors(const std::string& log) {
  std::vector<std::string> e;
  std::stringstream ss(log);
  for (std::string l; std::getline(ss, l);)
    if (l.find("CONSOLE") != std::string::npos &&
        (l.find("Uncaught") != std::string::npos || l.find(":ERROR:") != std::string::npos ||
         l.find("\"Error") != std::string::npos))
      e.push_back(l);
  return e;
}

// The start of every check: one argument (the work folder, emptied), chromium on the PATH.
// Returns -1 to go on, else the exit status (2 usage, 77 = CTest "skipped").
inline int start(int argc, char** argv, const char* program, const char* page, std::string& chromium,
                 fs::path& work) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s WORK_DIR\n", program);
    return 2;
  }
  chromium = find_chromium();
  if (chromium.empty()) {
    std::printf("SKIPPED: chromium is not installed (apt-get install chromium): the %s was not "
                "checked in a browser\n", page);
    return 77;
  }
  work = fs::absolute(argv[1]);
  fs::remove_all(work);
  fs::create_directories(work);
  return -1;
}

}  // namespace browser_check

// Every arfds command the docs show runs (GUIDE.md: docs claim only what runs). The commands
// of docs/*.md are the lines of fenced and indented code blocks that start with `arfds` or
// `./build/arfds` (a `\` at the end continues the line, "  # ..." is a comment), and the
// inline code spans that start so and name a file of the repository. Each document's
// commands run in order, as a reader would type them, in a scratch folder of its own that
// has the repository's scenarios/ and models/ (symbolic links); each must exit 0.
//
// What is not run, and why:
// - synopses: a command with [options], <names in angle brackets>, "..." or " | ", or a word in capitals
//   other than DIR and OUT (SCENARIO.lua, FILE.yaml, N): they describe, they do not show;
// - inline spans that name no file of the repository (`arfds run --no-plot` names an option);
// - the few commands in kSkipped, each with its reason.
// DIR and OUT stand for a fresh folder, "/tmp/" for the scratch folder's tmp/, and a Monte
// Carlo study's --runs is capped at 20 so that the suite stays short (the rest of the line
// runs as written). README.md's examples are test_readme.cpp's.
#include <sys/wait.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/report/report_test_util.hpp"

namespace fs = std::filesystem;

namespace {

struct DocCommand {
  std::string file;
  int line;
  std::string text;  // as shown, continuations joined, the comment removed
};

struct Skipped {
  const char* file;
  const char* contains;
  const char* why;
};
const Skipped kSkipped[] = {
    {"diagrams.md", "arfds diff r.yaml@HEAD r.yaml", "compares the reader's own file with its git history"},
    {"console.md", "console-runs/take-001/replay.lua", "replays a take recorded at the console (test_session.cpp replays one)"},
    {"architecture.md", "arfds codegen", "writes into the source tree (models/orbiter/generated)"},
};

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  s.erase(0, b);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.pop_back();
  return s;
}

std::string drop_comment(std::string s) {
  if (const auto c = s.find("  #"); c != std::string::npos) s.erase(c);
  return trim(s);
}

// `arfds WORD ...` where WORD is a command or an option ("arfds console: ..." is a program's output).
bool is_arfds(const std::string& s) {
  static const std::regex cmd(R"(^(\./build/)?arfds (-[-a-z]+|[a-z][a-z-]*)( .*)?$)");
  return std::regex_match(s, cmd);
}

std::vector<DocCommand> extract(const fs::path& md) {
  std::ifstream in(md);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::vector<DocCommand> out;
  const std::string name = md.filename().string();
  bool fenced = false;
  std::string para;
  int para_line = 0;
  const auto flush_para = [&] {
    // Inline code spans of the paragraph (a span may cross a line break).
    std::size_t p = 0;
    while ((p = para.find('`', p)) != std::string::npos) {
      const auto q = para.find('`', p + 1);
      if (q == std::string::npos) break;
      const std::string span = trim(para.substr(p + 1, q - p - 1));
      if (is_arfds(span)) out.push_back({name, -para_line, span});  // negative: inline
      p = q + 1;
    }
    para.clear();
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (l.rfind("```", 0) == 0) {
      flush_para();
      fenced = !fenced;
      continue;
    }
    const bool indented = !fenced && l.rfind("    ", 0) == 0 && trim(l).rfind("- ", 0) != 0;
    if (fenced || indented) {
      std::string t = trim(l);
      if (t.rfind("$ ", 0) == 0) t.erase(0, 2);
      if (!is_arfds(t)) continue;
      const int at = static_cast<int>(i) + 1;
      std::string cmd = drop_comment(t);
      while (!cmd.empty() && cmd.back() == '\\' && i + 1 < lines.size()) {
        cmd.pop_back();
        cmd = trim(cmd) + " " + drop_comment(lines[++i]);
      }
      out.push_back({name, at, cmd});
      continue;
    }
    if (trim(l).empty()) {
      flush_para();
      continue;
    }
    if (para.empty()) para_line = static_cast<int>(i) + 1;
    para += l + " ";
  }
  flush_para();
  return out;
}

bool synopsis(const std::string& cmd) {
  static const std::regex marks(R"(\[|<[A-Za-z_]+>|\.\.\.|…| \| )");
  if (std::regex_search(cmd, marks)) return true;
  static const std::regex caps(R"(^[A-Z][A-Z0-9_]*(\.[a-z]+)?$)");
  std::istringstream words(cmd);
  for (std::string w; words >> w;)
    if (std::regex_match(w, caps) && w != "DIR" && w != "OUT") return true;
  return false;
}

bool names_repo_file(const std::string& cmd, const fs::path& src) {
  std::istringstream words(cmd);
  std::string w;
  words >> w;  // the program
  for (; words >> w;)
    if (w.find('/') != std::string::npos && fs::exists(src / w)) return true;
  return false;
}

// The command line the test runs: the binary under test, fresh folders, the runs cap.
std::string runnable(std::string cmd, const fs::path& work, int& folder) {
  cmd = cmd.substr(cmd.rfind("./build/arfds ", 0) == 0 ? 14 : 6);
  std::istringstream words(cmd);
  std::string w, r;
  bool runs_next = false;
  for (; words >> w;) {
    if (w == "DIR" || w == "OUT") w = (work / ("out" + std::to_string(++folder))).string();
    if (runs_next && std::stol(w) > 20) w = "20";
    runs_next = w == "--runs";
    r += " " + w;
  }
  const std::string tmp = " " + (work / "tmp").string() + "/";
  for (std::size_t p = 0; (p = r.find(" /tmp/", p)) != std::string::npos; p += tmp.size()) r.replace(p, 6, tmp);
  return "'" + std::string(ARFDS_BINARY) + "'" + r;
}

}  // namespace

TEST_CASE("docs: every arfds command shown in docs/ runs as written", "[doc_commands]") {
  const fs::path src = ARFDS_SOURCE_DIR;
  std::vector<fs::path> docs;
  for (const auto& e : fs::directory_iterator(src / "docs"))
    if (e.path().extension() == ".md") docs.push_back(e.path());
  std::sort(docs.begin(), docs.end());
  int ran = 0, skipped_by_list = 0;
  for (const auto& md : docs) {
    const fs::path work = arfds::report_test::fresh_dir("arfds_test_doc_commands", md.stem().string());
    for (const char* d : {"scenarios", "models"}) fs::create_directory_symlink(src / d, work / d);
    fs::create_directory(work / "tmp");
    int folder = 0;
    for (const DocCommand& c : extract(md)) {
      const bool inline_span = c.line < 0;
      if (synopsis(c.text) || (inline_span && !names_repo_file(c.text, src))) continue;
      const Skipped* skip = nullptr;
      for (const Skipped& s : kSkipped)
        if (c.file == s.file && c.text.find(s.contains) != std::string::npos) skip = &s;
      if (skip) {
        ++skipped_by_list;
        continue;
      }
      const std::string cmd = runnable(c.text, work, folder);
      INFO("docs/" << c.file << ":" << (inline_span ? -c.line : c.line) << ": " << c.text);
      const std::string line = "cd '" + work.string() + "' && timeout 300 " + cmd + " > '" +
                               (work / "out.txt").string() + "' 2> '" + (work / "err.txt").string() + "'";
      const int st = std::system(line.c_str());
      INFO(arfds::report_test::slurp(work / "err.txt"));
      CHECK((WIFEXITED(st) && WEXITSTATUS(st) == 0));
      ++ran;
    }
  }
  // The extraction finds the docs' examples (a change that made it find none would pass).
  CHECK(ran >= 15);
  CHECK(skipped_by_list >= 2);
}

TEST_CASE("docs: what counts as a synopsis and what runs", "[doc_commands_rules]") {
  CHECK(synopsis("arfds run SCENARIO.lua --out DIR"));
  CHECK(synopsis("arfds montecarlo-merge DIR... --out OUT"));
  CHECK(synopsis("arfds run <case>.lua --out <build>/regression/<case>"));
  CHECK(synopsis("arfds plot --no-images RUN_DIR"));
  CHECK_FALSE(synopsis("arfds run scenarios/regression/_listing_choices.lua --out DIR --no-plot"));
  CHECK_FALSE(synopsis("arfds margins models/orbiter/orbiter.yaml --stop 'h_ft<70000' --out /tmp/m"));
  CHECK_FALSE(synopsis("arfds run scenarios/nominal_entry.lua --out runs/b --set XOFF=1.2in"));
  CHECK(is_arfds("./build/arfds run x.lua"));
  CHECK(is_arfds("arfds --version"));
  CHECK_FALSE(is_arfds("arfds console: scenarios/nominal_entry.lua"));
  int folder = 0;
  const std::string r = runnable("arfds montecarlo s.lua --runs 1000 --out DIR --only 17", "/w", folder);
  CHECK(r.find(" --runs 20 ") != std::string::npos);
  CHECK(r.find(" --out /w/out1 ") != std::string::npos);
  CHECK(runnable("./build/arfds import daveml x.dml --out /tmp/c", "/w", folder).find(" --out /w/tmp/c") != std::string::npos);
}

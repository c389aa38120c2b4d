#include "report/src/html_util.hpp"

#include <charconv>
#include <cmath>

#include "engine/host/recorder.hpp"
#include "report/src/run_data.hpp"

namespace arfds::report {

void put_string(std::string& o, const std::string& s) {
  for (char c : json::quote(s)) {
    switch (c) {
      case '<': o += "\\u003c"; break;
      case '>': o += "\\u003e"; break;
      case '&': o += "\\u0026"; break;
      default: o += c;
    }
  }
}

void put_number(std::string& o, double v) {
  if (!std::isfinite(v)) {
    o += "null";
    return;
  }
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  o.append(buf, r.ptr);
}

void put_numbers(std::string& o, const std::vector<double>& v) {
  o += '[';
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) o += ',';
    put_number(o, v[i]);
  }
  o += ']';
}

std::string script_text(std::string_view js) {
  std::string s(js);
  const auto p = s.rfind("//# sourceMappingURL=");
  if (p != std::string::npos) s.erase(p, s.find('\n', p) == std::string::npos ? std::string::npos : s.find('\n', p) - p);
  return s;
}

std::string html_text(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else o += c;
  }
  return o;
}

std::string fill_template(std::string_view tpl, const std::string& template_name,
                          const std::function<std::optional<std::string>(std::string_view)>& value) {
  std::string out;
  out.reserve(tpl.size() + (4u << 20));  // the page's data is a few MB: no regrowth copies
  std::size_t pos = 0;
  for (;;) {
    const std::size_t a = tpl.find("@@", pos);
    if (a == std::string_view::npos) break;
    const std::size_t b = tpl.find("@@", a + 2);
    if (b == std::string_view::npos) break;
    out.append(tpl.substr(pos, a - pos));
    const std::string_view key = tpl.substr(a + 2, b - a - 2);
    const auto v = value(key);
    if (!v) throw ReportError(template_name + ": unknown placeholder @@" + std::string(key) + "@@");
    out += *v;
    pos = b + 2;
  }
  out.append(tpl.substr(pos));
  return out;
}

void write_page(const std::filesystem::path& file, const std::string& html) {
  try {
    AtomicFile f(file);
    f.write(html);
    f.commit();
  } catch (const std::exception& e) {
    throw ReportError(file.string() + ": error: " + e.what());
  }
}

}  // namespace arfds::report

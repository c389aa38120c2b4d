// Pieces shared by the report pages (the run report, html_report.cpp, and the
// study report, study_report.cpp): script-safe JSON text, numbers printed
// shortest-round-trip, and the @@KEY@@ page templates of report/.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace arfds::report {

// A JSON string safe inside <script>: the recorder's JSON quoting, with <, >
// and & also escaped so "</" and "<!--" cannot close or open anything.
void put_string(std::string& o, const std::string& s);
// Shortest text that reads back as the same double; null for NaN and infinities.
void put_number(std::string& o, double v);
void put_numbers(std::string& o, const std::vector<double>& v);
// A script without its source-map comment (the map is not shipped).
std::string script_text(std::string_view js);
// Text for HTML element content.
std::string html_text(const std::string& s);

// The template with every @@KEY@@ replaced by value(KEY); a key value() does
// not know (nullopt) throws ReportError naming `template_name`.
std::string fill_template(std::string_view tpl, const std::string& template_name,
                          const std::function<std::optional<std::string>(std::string_view)>& value);

// Writes a report page whole or not at all (AtomicFile); a failure is a ReportError
// naming the file.
void write_page(const std::filesystem::path& file, const std::string& html);

}  // namespace arfds::report

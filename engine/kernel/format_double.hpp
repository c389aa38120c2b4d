// Numbers as text, the same characters everywhere: messages, warnings and the recorder's files.
#pragma once

#include <string>

namespace arfds {

// "%.17g": the shortest printf format that round-trips every double, so the
// same run gives bit-identical files.
std::string format_double(double v);
// Appends v as printf's "%.17g" writes it (the same characters), through std::to_chars,
// about 3x faster than snprintf in the recorder, which writes every value this way.
void append_double(std::string& out, double v);

}  // namespace arfds

#pragma once
// Numbers in messages.
#include <cstdio>
#include <string>

namespace poresph {

// %g, six significant digits ("1e-05", not the "0.000010" of std::to_string).
inline std::string format_number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

}  // namespace poresph

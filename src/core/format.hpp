#pragma once
// Text for messages: numbers, and the nearest name for a suggestion.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace poresph {

// %g, six significant digits ("1e-05", not the "0.000010" of std::to_string).
inline std::string format_number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

// printf into a std::string.
template <class... Args>
std::string format(const char* pattern, Args... args) {
  const int n = std::snprintf(nullptr, 0, pattern, args...);
  std::string text(n > 0 ? n : 0, '\0');
  std::snprintf(text.data(), text.size() + 1, pattern, args...);
  return text;
}

// The Levenshtein distance between a and b.
inline std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// The candidate nearest to `name`, if within `within` edits; else "".
inline std::string nearest(const std::string& name, const std::vector<std::string>& candidates, std::size_t within) {
  std::string best;
  std::size_t distance = within + 1;
  for (const auto& c : candidates)
    if (const std::size_t d = edit_distance(name, c); d < distance) distance = d, best = c;
  return best;
}

}  // namespace poresph

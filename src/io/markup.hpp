// Text inside generated SVG and HTML. Internal to src/io.
#pragma once

#include <string>

namespace apfstar::io {

/// Escapes &, <, > and " so that text (titles, labels, file names) cannot break the markup.
inline std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out.push_back(c);
    }
  }
  return out;
}

}  // namespace apfstar::io

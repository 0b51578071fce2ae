// Numbers in messages: one formatting for every message that quotes a value.
#pragma once

#include <sstream>
#include <string>

namespace apfstar {

/// v with `digits` significant digits in the shortest form, as printf's %g ("0.123", "1.35e-07").
[[nodiscard]] inline std::string number_text(double v, int digits = 6) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace apfstar

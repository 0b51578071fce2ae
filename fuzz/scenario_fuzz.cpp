// Any bytes as a scenario file: parsing and resolving either succeed or raise InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "apfstar/core/error.hpp"
#include "apfstar/io/scenario_file.hpp"
#include "apfstar/io/scenario_problem.hpp"
#include "apfstar/planning/problem.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const apfstar::Scenario s = apfstar::parse_scenario_text(text, "fuzz.yaml");
    (void)apfstar::resolve_problem(s);
  } catch (const apfstar::InputError&) {
  }
  return 0;
}

// libFuzzer target: any bytes as a case file. Must end in a ConfigError or a
// valid config, never a crash, hang or sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string>

#include "config/config_error.hpp"
#include "config/load_case.hpp"
#include "setup/case_setup.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const finepack::CaseConfig c = finepack::load_case_text(text, "fuzz.toml");
    // Building the bed is part of reading the input; keep it small so each
    // input stays fast (huge lattices are valid, just slow).
    const auto& n = c.insertion.cells;
    if (c.insertion.method == "lattice" && 1LL * n[0] * n[1] * n[2] <= 2000) {
      (void)finepack::prepare_case(c);
    }
  } catch (const finepack::ConfigError&) {
  }
  return 0;
}

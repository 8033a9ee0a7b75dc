// SPDX-License-Identifier: MIT
// libFuzzer target: arbitrary bytes as a calibration CSV, then the fit on
// whatever parses. Neither may crash, hang, hit undefined behaviour or
// return non-finite parameters from a successful fit.
//   cmake -DPATHCTL_BUILD_FUZZERS=ON -DCMAKE_CXX_COMPILER=clang++ ... && ./tests/fuzz_icr_csv -max_total_time=60
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "pathctl/estimate/icr_fit.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::istringstream in(text);
  auto log = pathctl::read_icr_log_csv<double>(in);
  if (!log) {
    if (log.message().empty()) std::abort();  // every error says why
    return 0;
  }
  if (log.value().size() > 2000) return 0;  // keep each input fast
  pathctl::IcrFitOptions<double> o;
  o.max_evaluations = 50;
  o.robust_rounds = 1;
  auto r = pathctl::fit_icr(log.value(), o);
  if (r) {
    const auto& p = r.value().params;
    if (!(std::isfinite(p.x_icr) && std::isfinite(p.y_icr_l) && std::isfinite(p.y_icr_r) && std::isfinite(p.alpha_l) &&
          std::isfinite(p.alpha_r)))
      std::abort();
    if (!(p.y_icr_l > 0 && p.y_icr_r < 0 && p.alpha_l > 0 && p.alpha_r > 0 && p.alpha_l <= 1.5 && p.alpha_r <= 1.5))
      std::abort();
  } else if (r.message().empty()) {
    std::abort();
  }
  return 0;
}

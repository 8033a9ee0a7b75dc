// SPDX-License-Identifier: MIT
// A consumer of the installed tuner component (pathctl::tune): minimise a
// quadratic in two gains and check the minimum.
#include <cmath>
#include <cstdio>
#include <vector>

#include <pathctl/tune/tune.hpp>

int main() {
  auto f = [](const std::vector<double>& x) { return std::pow(std::log(x[0] / 2.0), 2) + std::pow(x[1] - 0.5, 2); };
  pathctl::tune::TuneOptions o;
  o.max_evaluations = 150;
  const auto m = pathctl::tune::minimize(f, {{"k", 0.1, 10, true, 1.0}, {"b", 0, 1, false, 0.9}}, o);
  const bool ok = m.message.empty() && std::abs(m.x[0] - 2.0) < 0.02 && std::abs(m.x[1] - 0.5) < 0.01;
  std::printf("tune consumer: k %.4f b %.4f after %d evaluations: %s\n", m.x.empty() ? 0.0 : m.x[0],
              m.x.empty() ? 0.0 : m.x[1], m.evaluations, ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}

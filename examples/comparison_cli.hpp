// SPDX-License-Identifier: MIT
// pathctl examples - the command line shared by the comparison tools
// (pathctl_compare, pathctl_physics):
//   [--out DIR] [--traces] [--quick] [--only SUBSTRING]...
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace pathctl_examples {

/// The options of a comparison tool.
struct ComparisonOptions {
  std::string out = ".";          ///< output folder (created)
  bool traces = false;            ///< write a CSV trace per run
  bool quick = false;             ///< fewer speeds
  std::vector<std::string> only;  ///< keep experiments whose name contains one of these

  /// True when `name` is selected (no --only: every name).
  bool wanted(const std::string& name) const {
    if (only.empty()) return true;
    for (const auto& o : only) {
      if (name.find(o) != std::string::npos) return true;
    }
    return false;
  }
};

/// Parse the command line into `opt` (its fields hold the defaults) and
/// create the output folder. Returns -1 to go on, else the exit status: 2
/// after printing the usage, 1 when the folder cannot be created.
inline int parse_comparison_options(int argc, char** argv, ComparisonOptions& opt) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) opt.out = argv[++i];
    else if (a == "--traces") opt.traces = true;
    else if (a == "--quick") opt.quick = true;
    else if (a == "--only" && i + 1 < argc) opt.only.push_back(argv[++i]);
    else {
      std::fprintf(stderr, "usage: %s [--out DIR] [--traces] [--quick] [--only SUBSTRING]...\n", argv[0]);
      return 2;
    }
  }
  std::error_code ec;
  std::filesystem::create_directories(opt.out, ec);
  if (ec) {
    std::fprintf(stderr, "cannot create %s: %s\n", opt.out.c_str(), ec.message().c_str());
    return 1;
  }
  return -1;
}

}  // namespace pathctl_examples

// The epf tools' option checks (window, threshold) on top of the project's one command-line helper, rv::cli
// (declared options, path safety, exit codes 0 / 1 no result / 2 bad input with one line on stderr).
#ifndef EPF_TOOLS_TOOL_CLI_HPP
#define EPF_TOOLS_TOOL_CLI_HPP

#include <opencv2/core.hpp>
#include <opencv2/epf/noise_estimate.hpp>
#include "robovision/cli.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <system_error>
#include <vector>

namespace epf_tool {

namespace fs = std::filesystem;

// The project's one command-line helper (common/include/robovision/cli.hpp).
using rv::cli::Args;
using rv::cli::BadInput;
using rv::cli::isSameOrInside;
using rv::cli::normalised;
using rv::cli::oneLine;
using rv::cli::runMain;

/** True if both paths name the same existing file (hard links and symlinks included). */
inline bool sameFile(const fs::path& a, const fs::path& b) {
    std::error_code ec;
    return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);
}

/** Odd window diameter >= 1, checked here so the user gets the option name rather than a library message. */
inline int checkedWindow(const Args& args, int fallback) {
    const int d = args.integer("--d", fallback);
    if (d < 1 || d % 2 == 0)
        throw BadInput{"option --d: window diameter must be odd and >= 1, got " + std::to_string(d)};
    return d;
}

inline double checkedThreshold(const Args& args, double fallback) {
    if (args.str("--threshold") == "auto") return cv::epf::EPF_THRESHOLD_AUTO;  // estimated from each input
    const double t = args.real("--threshold", fallback);
    if (t < 0) throw BadInput{"option --threshold: must be >= 0, got " + args.str("--threshold")};
    return t;
}

}  // namespace epf_tool

#endif

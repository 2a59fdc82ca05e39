// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Shared command-line handling of the omni tools (omni_sim, omnivo_run, traj_eval): exit codes 0 success, 1 ran but no result, 2 bad input.
#ifndef OPENCV_OMNIEVAL_TOOL_COMMON_HPP
#define OPENCV_OMNIEVAL_TOOL_COMMON_HPP

#include <opencv2/core.hpp>
#include <opencv2/core/utils/filesystem.hpp>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace omni_tool {

enum ExitCode { kOk = 0, kNoResult = 1, kBadInput = 2 };

/** Thrown for bad command-line input; main() prints the message on one line and exits 2. */
struct UsageError {
    std::string message;
};

/** Walks argv: flags with values, boolean switches. */
class Args {
public:
    Args(int argc, char** argv) : args_(argv + 1, argv + argc) {}
    bool done() const { return pos_ >= args_.size(); }
    std::string next() { return args_[pos_++]; }
    std::string value(const std::string& flag) {
        if (done()) throw UsageError{flag + " needs a value"};
        return next();
    }
    double number(const std::string& flag) {
        const std::string v = value(flag);
        char* end = nullptr;
        const double x = std::strtod(v.c_str(), &end);
        if (end == v.c_str() || *end != '\0') throw UsageError{flag + ": '" + v + "' is not a number"};
        return x;
    }
    long integer(const std::string& flag) {
        const std::string v = value(flag);
        char* end = nullptr;
        const long x = std::strtol(v.c_str(), &end, 10);
        if (end == v.c_str() || *end != '\0') throw UsageError{flag + ": '" + v + "' is not an integer"};
        return x;
    }

private:
    std::vector<std::string> args_;
    size_t pos_ = 0;
};

/** One line on stderr (newlines of OpenCV messages folded). */
inline void printError(const std::string& tool, std::string message) {
    for (char& c : message)
        if (c == '\n') c = ' ';
    std::fprintf(stderr, "%s: %s\n", tool.c_str(), message.c_str());
}

/** Creates dir if needed; refuses a non-empty one unless force. */
inline void prepareOutputDir(const std::string& dir, bool force) {
    namespace fs = cv::utils::fs;
    if (fs::exists(dir)) {
        if (!fs::isDirectory(dir)) throw UsageError{"--out '" + dir + "' exists and is not a folder"};
        std::vector<cv::String> entries;
        fs::glob_relative(dir, "", entries, false, true);
        if (!entries.empty() && !force)
            throw UsageError{"--out '" + dir + "' is not empty (use --force to write into it)"};
    } else if (!fs::createDirectories(dir)) {
        throw UsageError{"cannot create --out '" + dir + "'"};
    }
}

}  // namespace omnieval_tool

#endif

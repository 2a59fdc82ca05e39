// Shared by the fuzz targets that run the `sec` tool in-process through runSecTool (sec_tool_args, sec_table):
// the tool's data folder and muted output, and one run whose only answer is the exit code.
#ifndef RV_FUZZ_SEC_TOOL_RUN_HPP
#define RV_FUZZ_SEC_TOOL_RUN_HPP

#include "fuzz_util.hpp"

#include "sec_tool.hpp"

#include <iostream>

namespace rvfuzz {

/** Once per process: SEC_DATA_DIR at the bundled data/sec, the tool's stdout and stderr muted (its tables,
JSON and one-line errors; only the exit code matters here, and sanitizer reports do not go through std::cerr). */
inline void muteSecTool() {
    static const bool done = [] {
        setenv("SEC_DATA_DIR", (std::string(RV_FUZZ_DATA_DIR) + "/sec").c_str(), 1);
        std::cout.rdbuf(nullptr);
        std::cerr.rdbuf(nullptr);
        return true;
    }();
    (void)done;
}

/** Runs `sec args[1] ...` in-process (args[0] is the program name) and returns its exit code; an exception out
of runMain is a finding. */
inline int runSecToolOnce(std::vector<std::string> args) {
    muteSecTool();
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(&a[0]);
    argv.push_back(nullptr);
    try {
        return runSecTool((int)args.size(), argv.data());
    } catch (const std::exception& e) {
        fail("sec tool let an exception out of runMain", e.what());
    }
}

}  // namespace rvfuzz

#endif

// The table file of `sec table38 --table FILE` (the sec tool's own reader of Table 3.8), run in-process
// through runSecTool (modules/sec/tools/sec_tool.hpp). The input is the table; it sits in a scratch folder
// next to copies of the three bundled affordance scenes it may name. Every table must end with exit code 0
// (compared) or 2 (bad input), never a crash, a hang or another exception.
#include "fuzz_util.hpp"

#include "sec_tool.hpp"

#include <fstream>
#include <iostream>
#include <sstream>

namespace {

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) rvfuzz::fail("bundled data", "cannot read " + path);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/** Once: the scenes the bundled table names, copied next to the fuzzed table; the tool's output muted. */
bool prepare() {
    const std::string data = std::string(RV_FUZZ_DATA_DIR) + "/sec/";
    setenv("SEC_DATA_DIR", data.c_str(), 1);
    for (const char* scene : {"affordance_scene1.yml", "affordance_scene2.yml", "affordance_scene3.yml"})
        rvfuzz::writeScratchFile(std::string("table/") + scene, slurp(data + scene));
    std::cout.rdbuf(nullptr);  // the table; only the exit code matters here
    std::cerr.rdbuf(nullptr);  // its one-line errors (sanitizer reports do not go through std::cerr)
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const bool ready = prepare();
    (void)ready;
    std::vector<std::string> args{"sec", "table38", "--table",
                                  rvfuzz::writeScratchFile("table/table.yml", rvfuzz::asText(data, size))};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(&a[0]);
    argv.push_back(nullptr);
    int code = -1;
    try {
        code = runSecTool((int)args.size(), argv.data());
    } catch (const std::exception& e) {
        rvfuzz::fail("sec table38 let an exception out of runMain", e.what());
    }
    if (std::getenv("RVFUZZ_VERBOSE")) std::fprintf(stderr, "sec table38: exit %d\n", code);
    if (code != 0 && code != 2) rvfuzz::fail("sec table38 exit code not 0 or 2", cv::format("%d", code));
    return 0;
}

// The table file of `sec table38 --table FILE` (the sec tool's own reader of Table 3.8), run in-process
// through runSecTool (modules/sec/tools/sec_tool.hpp). The input is the table; it sits in a scratch folder
// next to copies of the three bundled affordance scenes it may name. Every table must end with exit code 0
// (compared) or 2 (bad input), never a crash, a hang or another exception.
#include "sec_tool_run.hpp"

#include <fstream>
#include <sstream>

namespace {

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) rvfuzz::fail("bundled data", "cannot read " + path);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/** Once: the scenes the bundled table names, copied next to the fuzzed table. */
bool copyScenes() {
    const std::string data = std::string(RV_FUZZ_DATA_DIR) + "/sec/";
    for (const char* scene : {"affordance_scene1.yml", "affordance_scene2.yml", "affordance_scene3.yml"})
        rvfuzz::writeScratchFile(std::string("table/") + scene, slurp(data + scene));
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const bool ready = copyScenes();
    (void)ready;
    const int code = rvfuzz::runSecToolOnce(
        {"sec", "table38", "--table", rvfuzz::writeScratchFile("table/table.yml", rvfuzz::asText(data, size))});
    if (std::getenv("RVFUZZ_VERBOSE")) std::fprintf(stderr, "sec table38: exit %d\n", code);
    if (code != 0 && code != 2) rvfuzz::fail("sec table38 exit code not 0 or 2", cv::format("%d", code));
    return 0;
}

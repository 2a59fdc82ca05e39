// The `sec` tool's command line, run in-process (runSecTool, modules/sec/tools/sec_tool.hpp). The input is one
// argument per line (argv[0] = "sec" is added), optionally followed by a line "=====" and the text of a file:
//   @DATA/<name>  becomes <repository>/data/sec/<name> (the bundled scenes, ontology, rules, table);
//   @FILE         becomes the path of a scratch file holding the text after "=====".
// Whatever follows --out is replaced by a path in the scratch folder (the fuzzer never writes elsewhere).
// Every command line must end with an exit code 0, 1 or 2 (the tool's contract), never a crash or another
// exception. The table file of `table38 --table` has its own target (fuzz_sec_table.cpp).
#include "sec_tool_run.hpp"

#include <cctype>

namespace {

/** Where --out values point: a sub-folder of the scratch folder, one name per distinct value. */
std::string outPath(const std::string& value) {
    std::string name = "out_";
    for (char c : value.substr(0, 32)) name += std::isalnum((unsigned char)c) || c == '.' ? c : '_';
    ::mkdir((rvfuzz::scratchDir() + "/out").c_str(), 0700);
    return rvfuzz::scratchDir() + "/out/" + name;
}

std::vector<std::string> commandLine(const std::vector<std::string>& parts) {
    std::vector<std::string> args{"sec"};
    const std::string data = std::string(RV_FUZZ_DATA_DIR) + "/sec/";
    const std::string file = parts.size() > 1 ? rvfuzz::writeScratchFile("input.yml", parts[1]) : std::string();
    size_t begin = 0;
    const std::string& text = parts[0];
    while (begin < text.size() && args.size() < 64) {
        const size_t end = std::min(text.find('\n', begin), text.size());
        std::string arg = text.substr(begin, end - begin);
        begin = end + 1;
        if (arg.compare(0, 6, "@DATA/") == 0)
            arg = data + arg.substr(6);
        else if (arg == "@FILE" && !file.empty())
            arg = file;
        if (args.back() == "--out") arg = outPath(arg);
        args.push_back(arg);
    }
    return args;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::vector<std::string> args = commandLine(rvfuzz::splitSections(rvfuzz::asText(data, size), "====="));
    const int code = rvfuzz::runSecToolOnce(args);
    if (std::getenv("RVFUZZ_VERBOSE"))  // which seeds really run (0) rather than stop at bad input (2)
        std::fprintf(stderr, "sec %s ...: exit %d\n", args.size() > 1 ? args[1].c_str() : "", code);
    if (code < 0 || code > 2) rvfuzz::fail("sec tool exit code outside 0, 1, 2", cv::format("%d", code));
    return 0;
}

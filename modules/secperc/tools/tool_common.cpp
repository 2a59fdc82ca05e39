#include "tool_common.hpp"
#include <opencv2/core.hpp>
#include <opencv2/core/utils/filesystem.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace secperc_tool {

Args::Args(int argc, char** argv, int first, const std::vector<std::string>& switches)
{
    for (int i = first; i < argc; ++i) {
        std::string a = argv[i];
        if (a.rfind("--", 0) != 0)
            throw BadInput{"unexpected argument '" + a + "'"};
        std::string k = a.substr(2);
        if (std::find(switches.begin(), switches.end(), k) != switches.end()) {
            flags.push_back(k);
            continue;
        }
        if (i + 1 >= argc)
            throw BadInput{"option " + a + " needs a value"};
        values[k] = argv[++i];
    }
}

bool Args::flag(const std::string& f) const { return std::find(flags.begin(), flags.end(), f) != flags.end(); }

std::string Args::get(const std::string& k, const std::string& fallback) const
{
    auto it = values.find(k);
    return it == values.end() ? fallback : it->second;
}

std::string Args::require(const std::string& k, const std::string& command) const
{
    if (!has(k))
        throw BadInput{command + " needs --" + k};
    return get(k);
}

int Args::integer(const std::string& k, int fallback) const
{
    if (!has(k))
        return fallback;
    char* end = nullptr;
    long v = std::strtol(get(k).c_str(), &end, 10);
    if (!end || *end || get(k).empty())
        throw BadInput{"--" + k + " must be an integer, got '" + get(k) + "'"};
    return (int)v;
}

void prepareOutputFolder(const std::string& dir, bool force)
{
    if (cv::utils::fs::exists(dir)) {
        if (!cv::utils::fs::isDirectory(dir))
            throw BadInput{"output " + dir + " exists and is not a folder"};
        std::vector<cv::String> content;
        cv::utils::fs::glob(dir, "*", content, false, true);
        if (!content.empty() && !force)
            throw BadInput{"output folder " + dir + " is not empty (use --force)"};
        return;
    }
    if (!cv::utils::fs::createDirectories(dir))
        throw BadInput{"cannot create output folder " + dir};
}

void refuseExistingFile(const std::string& file, bool force)
{
    if (cv::utils::fs::exists(file) && !force)
        throw BadInput{"output file " + file + " exists (use --force)"};
}

std::string frameName(int index)
{
    char buf[16];
    std::snprintf(buf, sizeof(buf), "%05d", index);
    return buf;
}

std::vector<int> listSimFrames(const std::string& dir)
{
    if (!cv::utils::fs::isDirectory(dir))
        throw BadInput{"sequence folder not found: " + dir};
    std::vector<cv::String> files;
    cv::utils::fs::glob(dir, "*_depth.png", files, false, false);
    std::vector<int> out;
    for (const cv::String& f : files) {
        std::string base = f.substr(f.find_last_of('/') + 1);
        if (base.size() == 15 && base.find_first_not_of("0123456789") == 5)
            out.push_back(std::atoi(base.substr(0, 5).c_str()));
    }
    std::sort(out.begin(), out.end());
    if (out.empty())
        throw BadInput{"not a sequence (no NNNNN_depth.png files): " + dir};
    return out;
}

int guardedMain(const char* tool, int (*run)(int, char**), int argc, char** argv)
{
    try {
        return run(argc, argv);
    } catch (const BadInput& e) {
        std::fprintf(stderr, "%s: %s\n", tool, e.message.c_str());
    } catch (const cv::Exception& e) {
        std::fprintf(stderr, "%s: %s\n", tool, e.err.c_str());
    }
    return 2;
}

std::string quote(const std::string& s)
{
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\')
            out += '\\';
        out += c;
    }
    return out + "\"";
}

}  // namespace secperc_tool

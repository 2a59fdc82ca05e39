#include "tool_common.hpp"
#include <opencv2/core.hpp>
#include <opencv2/core/utils/filesystem.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace secperc_tool {

void refuseExistingFile(const std::string& file, bool force) {
    if (cv::utils::fs::exists(file) && !force) throw BadInput{"output file " + file + " exists (use --force)"};
}

std::string frameName(int index) {
    char buf[16];
    std::snprintf(buf, sizeof(buf), "%05d", index);
    return buf;
}

std::vector<int> listSimFrames(const std::string& dir) {
    if (!cv::utils::fs::isDirectory(dir)) throw BadInput{"sequence folder not found: " + dir};
    std::vector<cv::String> files;
    cv::utils::fs::glob(dir, "*_depth.png", files, false, false);
    std::vector<int> out;
    for (const cv::String& f : files) {
        std::string base = f.substr(f.find_last_of('/') + 1);
        if (base.size() == 15 && base.find_first_not_of("0123456789") == 5)
            out.push_back(std::atoi(base.substr(0, 5).c_str()));
    }
    std::sort(out.begin(), out.end());
    if (out.empty()) throw BadInput{"not a sequence (no NNNNN_depth.png files): " + dir};
    return out;
}

}  // namespace secperc_tool

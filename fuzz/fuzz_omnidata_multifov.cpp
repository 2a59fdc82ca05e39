// A Multi-FoV sequence folder (omnidata::OmniSequence::open, depth(), groundTruth()) and its intrinsics.txt
// alone (readMultiFovIntrinsics / isMultiFovIntrinsics). The input holds the text files of one folder, cut at
// lines "=====" in this order: info/images.txt, info/groundtruth.txt, info/intrinsics.txt, the depth map of
// frames 0 and 1 (data/depth/img000N_0.depth), stamped_groundtruth.txt; an empty or missing part leaves that
// file out. Any folder either opens or raises cv::Exception; an opened one has unique frame ids, and reading
// each frame's depth map and the ground truth only raises cv::Exception too.
#include "fuzz_util.hpp"

#include <opencv2/omnidata/multifov_intrinsics.hpp>
#include <opencv2/omnidata/sequence.hpp>

#include <set>

namespace {

const char* const kFiles[] = {"seq/info/images.txt", "seq/info/groundtruth.txt", "seq/info/intrinsics.txt",
                              "seq/data/depth/img0000_0.depth", "seq/stamped_groundtruth.txt"};

void writeFolder(const std::vector<std::string>& parts) {
    for (size_t i = 0; i < 5; ++i) {
        if (i < parts.size() && !parts[i].empty())
            rvfuzz::writeScratchFile(kFiles[i], parts[i]);
        else
            rvfuzz::removeScratchFile(kFiles[i]);
    }
    if (parts.size() > 3 && !parts[3].empty())
        rvfuzz::writeScratchFile("seq/data/depth/img0001_0.depth", parts[3]);
    else
        rvfuzz::removeScratchFile("seq/data/depth/img0001_0.depth");
}

void readIntrinsicsAlone(const std::vector<std::string>& parts) {
    if (parts.size() < 3 || parts[2].empty()) return;
    const std::string path = rvfuzz::scratchDir() + "/" + kFiles[2];
    rvfuzz::expectOnlyCvErrors([&] {
        if (cv::omnidata::isMultiFovIntrinsics(path)) cv::omnidata::readMultiFovIntrinsics(path);
    });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::vector<std::string> parts = rvfuzz::splitSections(rvfuzz::asText(data, size), "=====");
    writeFolder(parts);
    readIntrinsicsAlone(parts);
    return rvfuzz::expectOnlyCvErrors([&] {
        const cv::omnidata::OmniSequence seq = cv::omnidata::OmniSequence::open(rvfuzz::scratchDir() + "/seq");
        std::set<int> ids;
        for (size_t i = 0; i < seq.frames.size(); ++i) {
            if (!ids.insert(seq.frames[i].id).second)
                rvfuzz::fail("duplicate frame id accepted", cv::format("id %d", seq.frames[i].id));
            if (!seq.frames[i].depth.empty()) rvfuzz::expectOnlyCvErrors([&] { seq.depth(i); });
        }
        seq.groundTruth();
    });
}

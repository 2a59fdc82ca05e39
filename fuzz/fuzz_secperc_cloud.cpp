// PCD and PLY point clouds (secperc::readPcd / readPly, through pcl::io). The first byte picks the reader
// (even: PCD, odd: PLY), the rest is the file. Any file either reads or raises cv::Exception; a cloud read is
// CV_32FC3 with a CV_8UC3 colour of the same size, and an organized one passes checkOrganizedFrame.
#include "fuzz_util.hpp"

#include <opencv2/secperc/frame_io.hpp>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0) return 0;
    const bool ply = data[0] & 1;
    const std::string path =
        rvfuzz::writeScratchFile(ply ? "cloud.ply" : "cloud.pcd", rvfuzz::asText(data + 1, size - 1));
    return rvfuzz::expectOnlyCvErrors([&] {
        const cv::secperc::RgbdFrame frame = ply ? cv::secperc::readPly(path) : cv::secperc::readPcd(path);
        if (std::getenv("RVFUZZ_VERBOSE"))  // a seed that really reads (not refused)
            std::fprintf(stderr, "cloud read: %d x %d\n", frame.points.cols, frame.points.rows);
        if (frame.points.type() != CV_32FC3 || frame.colour.type() != CV_8UC3 ||
            frame.colour.size() != frame.points.size())
            rvfuzz::fail("cloud: points / colour of the wrong type or size", ply ? "PLY" : "PCD");
        if (frame.points.rows > 1) cv::secperc::checkOrganizedFrame(frame, "fuzzed cloud");
    });
}

// secperc's pinhole intrinsics YAML (secperc::readCamera, the intrinsics of a depth PNG + colour frame): any
// file either reads or raises cv::Exception; a camera read passes PinholeCamera::validate() and its
// write-back (writeCamera) reads to exactly the same intrinsics.
#include "fuzz_util.hpp"

#include <opencv2/secperc/camera.hpp>

namespace {

bool same(const cv::secperc::PinholeCamera& a, const cv::secperc::PinholeCamera& b) {
    return a.width == b.width && a.height == b.height && a.fx == b.fx && a.fy == b.fy && a.cx == b.cx && a.cy == b.cy;
}

std::string describe(const cv::secperc::PinholeCamera& c) {
    return cv::format("%dx%d fx %.17g fy %.17g cx %.17g cy %.17g", c.width, c.height, c.fx, c.fy, c.cx, c.cy);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace cv::secperc;
    return rvfuzz::expectOnlyCvErrors([&] {
        const PinholeCamera c = readCamera(rvfuzz::writeScratchFile("intrinsics.yml", rvfuzz::asText(data, size)));
        try {
            c.validate("read camera");
        } catch (const cv::Exception& e) {
            rvfuzz::fail("readCamera returned a camera that does not validate", e.what());
        }
        if (std::getenv("RVFUZZ_VERBOSE")) std::fprintf(stderr, "camera %s\n", describe(c).c_str());
        const std::string back = rvfuzz::scratchDir() + "/written.yml";
        writeCamera(back, c);
        const PinholeCamera again = readCamera(back);
        if (!same(c, again)) rvfuzz::fail("write-back changed the camera", describe(c) + " -> " + describe(again));
    });
}

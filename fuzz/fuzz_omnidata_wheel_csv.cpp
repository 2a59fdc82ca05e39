// wheels0/data.csv (omnidata::readWheelCsv): any file either reads or raises cv::Exception; samples read have
// strictly increasing timestamps.
#include "fuzz_util.hpp"

#include <opencv2/omnidata/wheels.hpp>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace cv::omnidata;
    return rvfuzz::expectOnlyCvErrors([&] {
        const std::vector<WheelSample> samples =
            readWheelCsv(rvfuzz::writeScratchFile("wheels.csv", rvfuzz::asText(data, size)));
        for (size_t i = 1; i < samples.size(); ++i)
            if (!(samples[i].t > samples[i - 1].t))
                rvfuzz::fail("wheel timestamps not strictly increasing", cv::format("sample %d", (int)i));
    });
}

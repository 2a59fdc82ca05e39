// EuRoC imu0/data.csv (omnidata::readImuCsv): any file either reads or raises cv::Exception; samples read have
// strictly increasing timestamps and finite values, and write back (writeImuCsv) to a file that reads to as many.
#include "fuzz_util.hpp"

#include <opencv2/omnidata/imu.hpp>

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace cv::omnidata;
    return rvfuzz::expectOnlyCvErrors([&] {
        const std::vector<ImuSample> samples =
            readImuCsv(rvfuzz::writeScratchFile("data.csv", rvfuzz::asText(data, size)));
        for (size_t i = 0; i < samples.size(); ++i) {
            if (i > 0 && !(samples[i].t > samples[i - 1].t))
                rvfuzz::fail("IMU timestamps not strictly increasing", cv::format("sample %d", (int)i));
            for (int k = 0; k < 3; ++k)
                if (!std::isfinite(samples[i].gyro[k]) || !std::isfinite(samples[i].acc[k]))
                    rvfuzz::fail("IMU value not finite", cv::format("sample %d", (int)i));
        }
        const std::string again = rvfuzz::scratchDir() + "/written.csv";
        writeImuCsv(again, samples);
        if (readImuCsv(again).size() != samples.size())
            rvfuzz::fail("IMU write-back changed the sample count", rvfuzz::asText(data, size));
    });
}

// EuRoC / Kalibr sensor.yaml (omnidata::readSensorYaml): any file either reads or raises cv::Exception; a sensor
// read has a positive finite rate and a rotation R_BS (R^T R = I, det 1).
#include "fuzz_util.hpp"

#include <opencv2/omnidata/sensor_yaml.hpp>

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace cv::omnidata;
    return rvfuzz::expectOnlyCvErrors([&] {
        const SensorYaml s = readSensorYaml(rvfuzz::writeScratchFile("sensor.yaml", rvfuzz::asText(data, size)));
        if (!(s.rateHz > 0 && std::isfinite(s.rateHz)))
            rvfuzz::fail("sensor rate not positive", cv::format("%g", s.rateHz));
        if (cv::norm(s.R_BS.t() * s.R_BS - cv::Matx33d::eye()) > 1e-3 || std::abs(cv::determinant(s.R_BS) - 1) > 1e-3)
            rvfuzz::fail("R_BS is not a rotation", rvfuzz::asText(data, size));
    });
}

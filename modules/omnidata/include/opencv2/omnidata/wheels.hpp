// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIDATA_WHEELS_HPP
#define OPENCV_OMNIDATA_WHEELS_HPP

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace cv {
namespace omnidata {

//! @addtogroup omnidata
//! @{

/** @brief One reading of the wheel encoders of a differential-drive robot.

The speeds are wheel rim speeds in m/s (encoder angular rate times the wheel radius), averaged over the
encoder interval that ends at t: what a motor controller reports after counting ticks. Positive is forward.
Slip makes them differ from the ground speed of the wheel contact. */
struct CV_EXPORTS WheelSample {
    double t = 0;      //!< timestamp (s), end of the counting interval
    double left = 0;   //!< left wheel rim speed (m/s)
    double right = 0;  //!< right wheel rim speed (m/s)
};

/** @brief Writes the wheels0/data.csv layout (EuRoC-like): a header line
"#timestamp [ns],v_left [m s^-1],v_right [m s^-1]" and one line per sample, timestamps in integer ns. Throws
StsError if the file cannot be written. */
CV_EXPORTS void writeWheelCsv(const std::string& path, const std::vector<WheelSample>& samples);

/** @brief Reads the same layout: three comma-separated numbers per line, '#' lines are comments, timestamps
strictly increasing, speeds finite. Throws StsParseError naming file, line and entry otherwise, and for a
file without samples. */
CV_EXPORTS std::vector<WheelSample> readWheelCsv(const std::string& path);

//! @}

}  // namespace omnidata
}  // namespace cv

#endif

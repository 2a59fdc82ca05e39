// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The numeric CSV line shared by the EuRoC-style readers (imu0/data.csv, wheels0/data.csv).
#ifndef OPENCV_OMNIDATA_CSV_NUMBERS_HPP
#define OPENCV_OMNIDATA_CSV_NUMBERS_HPP

#include "opencv2/omnieval/detail/text_lines.hpp"
#include <sstream>
#include <string>
#include <vector>

namespace cv {
namespace omnidata {
namespace internal {

/** The comma-separated finite numbers of one line; throws StsParseError naming file, line and column. */
inline std::vector<double> parseCsvNumbers(const std::string& line, const std::string& path, int lineNo) {
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ','))
        v.push_back(cv::omnieval::detail::parseNumber(cell, path, lineNo, (int)v.size() + 1));
    return v;
}

}  // namespace internal
}  // namespace omnidata
}  // namespace cv

#endif

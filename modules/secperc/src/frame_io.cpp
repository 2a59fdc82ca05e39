// RGB-D frames from depth PNG + colour + intrinsics, and the MANIAC folder layout.
#include "precomp.hpp"
#include <opencv2/core/utils/filesystem.hpp>
#include <opencv2/imgcodecs.hpp>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace cv {
namespace secperc {

void checkOrganizedFrame(const RgbdFrame& frame, const std::string& what) {
    if (frame.points.empty()) CV_Error(cv::Error::StsBadArg, what + ".points is empty");
    if (frame.points.type() != CV_32FC3)
        CV_Error(cv::Error::StsBadArg, what + ".points must be CV_32FC3, got " + cv::typeToString(frame.points.type()));
    if (frame.points.rows < 2)
        CV_Error(cv::Error::StsBadArg, what + ".points is unorganized (" + std::to_string(frame.points.cols) + "x" +
                                           std::to_string(frame.points.rows) + "); an organized cloud is needed");
    if (!frame.colour.empty() && (frame.colour.type() != CV_8UC3 || frame.colour.size() != frame.points.size()))
        CV_Error(cv::Error::StsBadArg, what + ".colour must be CV_8UC3 of the size of " + what + ".points");
    if (!frame.labels.empty() && (frame.labels.type() != CV_32SC1 || frame.labels.size() != frame.points.size()))
        CV_Error(cv::Error::StsBadArg, what + ".labels must be CV_32SC1 of the size of " + what + ".points");
}

namespace {

cv::Mat readImageOrFail(const std::string& file, int flags, const char* what) {
    // checked first: imread would also print a warning line of its own
    cv::Mat img = cv::utils::fs::exists(file) ? cv::imread(file, flags) : cv::Mat();
    if (img.empty()) CV_Error(cv::Error::StsBadArg, std::string(what) + " missing or unreadable: " + file);
    return img;
}

std::string maniacName(const std::string& folder, int index, const char* suffix) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%05d", index);
    return folder + "/" + buf + suffix;
}

cv::Mat readLabelMatrix(const std::string& file, const cv::Size& expected) {
    std::ifstream in(file);
    if (!in) CV_Error(cv::Error::StsBadArg, "MANIAC label file missing or unreadable: " + file);
    cv::Mat labels(expected, CV_32SC1);
    std::string line;
    int row = 0;
    while (std::getline(in, line)) {
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        if (row >= expected.height)
            CV_Error(cv::Error::StsBadArg, file + ": more than " + std::to_string(expected.height) + " label rows");
        std::istringstream ss(line);
        int col = 0, value = 0;
        while (ss >> value) {
            if (col >= expected.width)
                CV_Error(cv::Error::StsBadArg, file + ": line " + std::to_string(row + 1) + " has more than " +
                                                   std::to_string(expected.width) + " labels");
            labels.at<int>(row, col++) = value;
        }
        if (!ss.eof() || col != expected.width)
            CV_Error(cv::Error::StsBadArg, file + ": line " + std::to_string(row + 1) + " must hold " +
                                               std::to_string(expected.width) + " integers");
        ++row;
    }
    if (row != expected.height)
        CV_Error(cv::Error::StsBadArg,
                 file + ": " + std::to_string(row) + " label rows, the cloud has " + std::to_string(expected.height));
    return labels;
}

}  // namespace

RgbdFrame readDepthFrame(const std::string& depthFile, const std::string& colourFile,
                         const std::string& intrinsicsFile) {
    PinholeCamera camera = readCamera(intrinsicsFile);
    cv::Mat depth = readImageOrFail(depthFile, cv::IMREAD_UNCHANGED, "depth image");
    if (depth.type() != CV_16UC1)
        CV_Error(cv::Error::StsBadArg, depthFile + ": depth must be a 16-bit single-channel PNG in mm, got " +
                                           cv::typeToString(depth.type()));
    RgbdFrame frame;
    if (!colourFile.empty()) {
        frame.colour = readImageOrFail(colourFile, cv::IMREAD_COLOR, "colour image");
        if (frame.colour.size() != depth.size())
            CV_Error(cv::Error::StsBadArg, "depth " + depthFile + " (" + std::to_string(depth.cols) + "x" +
                                               std::to_string(depth.rows) + ") and colour " + colourFile + " (" +
                                               std::to_string(frame.colour.cols) + "x" +
                                               std::to_string(frame.colour.rows) + ") differ in size");
    } else {
        frame.colour = cv::Mat::zeros(depth.size(), CV_8UC3);
    }
    if (camera.width != depth.cols || camera.height != depth.rows)
        CV_Error(cv::Error::StsBadArg,
                 (intrinsicsFile.empty() ? std::string("Kinect default intrinsics") : intrinsicsFile) + ": camera is " +
                     std::to_string(camera.width) + "x" + std::to_string(camera.height) + " but " + depthFile + " is " +
                     std::to_string(depth.cols) + "x" + std::to_string(depth.rows));
    frame.points = depthToPoints(depth, camera);
    return frame;
}

RgbdFrame readManiacFrame(const std::string& folder, int index) {
    CV_CheckGE(index, 0, "readManiacFrame: index");
    std::string pcd = maniacName(folder, index, "_pc.pcd");
    RgbdFrame frame = readPcd(pcd);
    if (frame.points.rows < 2) CV_Error(cv::Error::StsBadArg, pcd + ": MANIAC clouds must be organized");
    frame.labels = readLabelMatrix(maniacName(folder, index, "_left-labels.dat"), frame.points.size());
    return frame;
}

void writeManiacFrame(const std::string& folder, int index, const RgbdFrame& frame) {
    checkOrganizedFrame(frame, "writeManiacFrame: frame");
    if (frame.labels.empty()) CV_Error(cv::Error::StsBadArg, "writeManiacFrame: frame.labels is empty");
    writePcd(maniacName(folder, index, "_pc.pcd"), frame);
    std::string file = maniacName(folder, index, "_left-labels.dat");
    std::ofstream out(file);
    if (!out) CV_Error(cv::Error::StsBadArg, "cannot write " + file);
    for (int v = 0; v < frame.labels.rows; ++v) {
        const int* l = frame.labels.ptr<int>(v);
        for (int u = 0; u < frame.labels.cols; ++u) out << l[u] << (u + 1 < frame.labels.cols ? ' ' : '\n');
    }
}

std::vector<int> listManiacFrames(const std::string& folder) {
    std::vector<cv::String> files;
    try {
        cv::glob(folder + "/*_pc.pcd", files, false);
    } catch (const cv::Exception&) {
        files.clear();
    }
    std::vector<int> indices;
    for (const cv::String& f : files) {
        std::string base = f.substr(f.find_last_of('/') + 1);
        if (base.size() == 12 && base.find_first_not_of("0123456789") == 5)
            indices.push_back(std::stoi(base.substr(0, 5)));
    }
    if (indices.empty()) CV_Error(cv::Error::StsBadArg, "not a MANIAC sequence (no NNNNN_pc.pcd files): " + folder);
    std::sort(indices.begin(), indices.end());
    return indices;
}

}  // namespace secperc
}  // namespace cv

// PCD and PLY through pcl::io (the only file that includes PCL's io headers).
#include "pcl_convert.hpp"
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <fstream>
#include <sys/stat.h>

namespace cv {
namespace secperc {

namespace {

bool fileExists(const std::string& f) {
    struct stat st;
    return ::stat(f.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

/** True if the file's header declares rgb / red fields (PCL would fill missing colour with zeros anyway,
    but the type decides which reader path we take). */
bool hasColourFields(const pcl::PCLPointCloud2& blob) {
    for (const pcl::PCLPointField& f : blob.fields)
        if (f.name == "rgb" || f.name == "rgba" || f.name == "red") return true;
    return false;
}

/** PCL's readers can crash on arbitrary bytes: accept only files that start like the format. */
bool looksLike(const std::string& filename, const std::string& format) {
    std::ifstream in(filename);
    std::string line;
    for (int i = 0; i < 12 && std::getline(in, line); ++i) {
        if (format == "PLY") return line.rfind("ply", 0) == 0;
        if (line.rfind("FIELDS", 0) == 0) return true;
        if (!line.empty() && line[0] != '#' && line.rfind("VERSION", 0) != 0) return false;
    }
    return false;
}

template <typename Reader>
RgbdFrame readWith(Reader& reader, const std::string& filename, const char* format) {
    if (!fileExists(filename)) CV_Error(cv::Error::StsBadArg, std::string(format) + " file not found: " + filename);
    if (!looksLike(filename, format))
        CV_Error(cv::Error::StsBadArg, std::string(format) + " file has no " + format + " header: " + filename);
    pcl::PCLPointCloud2 blob;
    Eigen::Vector4f origin;
    Eigen::Quaternionf orientation;
    int version = 0;
    int rc = -1;
    try {
        rc = reader.read(filename, blob, origin, orientation, version);
    } catch (const std::exception&) {
        rc = -1;
    }
    if (rc < 0 || blob.width * blob.height == 0)
        CV_Error(cv::Error::StsBadArg, std::string(format) + " file unreadable or empty: " + filename);
    RgbdFrame frame;
    if (hasColourFields(blob)) {
        pcl::PointCloud<pcl::PointXYZRGB> cloud;
        pcl::fromPCLPointCloud2(blob, cloud);
        detail::fromPcl(cloud, frame.points, frame.colour);
    } else {
        pcl::PointCloud<pcl::PointXYZ> cloud;
        pcl::fromPCLPointCloud2(blob, cloud);
        detail::fromPcl(cloud, frame.points, frame.colour);
    }
    return frame;
}

void checkWritable(const RgbdFrame& frame, const std::string& filename) {
    CV_CheckType(frame.points.type(), frame.points.type() == CV_32FC3, "write: frame.points must be CV_32FC3");
    if (frame.points.empty()) CV_Error(cv::Error::StsBadArg, "write " + filename + ": frame.points is empty");
    if (!frame.colour.empty() && frame.colour.size() != frame.points.size())
        CV_Error(cv::Error::StsBadArg, "write " + filename + ": frame.colour size differs from frame.points");
}

}  // namespace

RgbdFrame readPcd(const std::string& filename) {
    pcl::PCDReader reader;
    return readWith(reader, filename, "PCD");
}

void writePcd(const std::string& filename, const RgbdFrame& frame) {
    checkWritable(frame, filename);
    if (pcl::io::savePCDFileBinary(filename, *detail::toPcl(frame.points, frame.colour)) < 0)
        CV_Error(cv::Error::StsError, "cannot write PCD file " + filename);
}

RgbdFrame readPly(const std::string& filename) {
    pcl::PLYReader reader;
    return readWith(reader, filename, "PLY");
}

void writePly(const std::string& filename, const RgbdFrame& frame) {
    checkWritable(frame, filename);
    pcl::PLYWriter writer;
    if (writer.write(filename, *detail::toPcl(frame.points, frame.colour), true, false) < 0)
        CV_Error(cv::Error::StsError, "cannot write PLY file " + filename);
}

}  // namespace secperc
}  // namespace cv

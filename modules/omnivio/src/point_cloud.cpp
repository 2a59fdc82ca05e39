// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Fixed-capacity point cloud and its PLY input/output.
#include "precomp.hpp"
#include "opencv2/omnivio/point_cloud.hpp"

#include <cstring>

namespace cv {
namespace omnivio {

PointCloudBuffer::PointCloudBuffer(int capacity) {
    if (capacity < 1) CV_Error_(Error::StsBadArg, ("PointCloudBuffer: capacity must be >= 1, got %d", capacity));
    points_.resize((size_t)capacity);
}

void PointCloudBuffer::add(const Point3f& p) {
    if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))) {
        ++rejected_;
        return;
    }
    points_[next_] = p;
    next_ = (next_ + 1) % (int)points_.size();
    count_ = std::min(count_ + 1, (int)points_.size());
    ++added_;
}

void PointCloudBuffer::clear() { next_ = count_ = 0; }

std::vector<Point3f> PointCloudBuffer::points() const {
    std::vector<Point3f> out;
    out.reserve(count_);
    const int start = count_ < (int)points_.size() ? 0 : next_;
    for (int i = 0; i < count_; ++i) out.push_back(points_[(start + i) % points_.size()]);
    return out;
}

void PointCloudBuffer::writePly(const std::string& path) const {
    omnieval::detail::rejectFolder(path, "PointCloudBuffer::writePly");
    std::ofstream out(path, std::ios::binary);
    if (!out) CV_Error_(Error::StsError, ("PointCloudBuffer::writePly: cannot write '%s'", path.c_str()));
    out << "ply\nformat binary_little_endian 1.0\ncomment RoboVision cv::omnivio triangulated features\n"
        << "element vertex " << count_ << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
    for (const Point3f& p : points()) {
        const float xyz[3] = {p.x, p.y, p.z};
        out.write(reinterpret_cast<const char*>(xyz), sizeof(xyz));  // x86 and ARM Linux are little-endian
    }
    if (!out) CV_Error_(Error::StsError, ("PointCloudBuffer::writePly: writing '%s' failed", path.c_str()));
}

std::vector<Point3f> readPly(const std::string& path) {
    omnieval::detail::rejectFolder(path, "readPly");
    std::ifstream in(path, std::ios::binary);
    if (!in) CV_Error_(Error::StsBadArg, ("readPly: cannot open '%s'", path.c_str()));
    std::string line, format;
    long vertices = -1;
    int properties = 0, lineNo = 0;
    bool xyzFirst = true, allFloat = true;
    const char* names[3] = {"x", "y", "z"};
    auto fail = [&](const char* what) {
        CV_Error_(Error::StsParseError, ("readPly: %s:%d: %s", path.c_str(), lineNo, what));
    };
    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (lineNo == 1 && line != "ply") fail("not a PLY file (first line must be 'ply')");
        std::istringstream ss(line);
        std::string key;
        ss >> key;
        if (key == "format")
            ss >> format;
        else if (key == "element") {
            std::string name;
            long n = -1;
            ss >> name >> n;
            if (name == "vertex")
                vertices = n;
            else if (vertices < 0)
                fail("elements before 'vertex' are not supported");
        } else if (key == "property" && vertices >= 0 && properties >= 0) {
            std::string type, name;
            ss >> type >> name;
            if (properties < 3) xyzFirst = xyzFirst && type == "float" && name == names[properties];
            allFloat = allFloat && type == "float";
            ++properties;
        } else if (key == "end_header")
            break;
    }
    if (line != "end_header") fail("no end_header");
    if (vertices < 0) fail("no 'element vertex'");
    if (!xyzFirst || properties < 3) fail("the first vertex properties must be float x, y, z");
    std::vector<Point3f> pts((size_t)vertices);
    if (format == "ascii") {
        for (long i = 0; i < vertices; ++i) {
            if (!std::getline(in, line)) fail("fewer vertices than declared");
            std::istringstream ss(line);
            if (!(ss >> pts[i].x >> pts[i].y >> pts[i].z)) fail("vertex line is not three numbers");
        }
    } else if (format == "binary_little_endian") {
        if (!allFloat) fail("binary vertices must have float properties only");
        std::vector<float> row((size_t)properties);  // only float properties supported in binary files
        for (long i = 0; i < vertices; ++i) {
            if (!in.read(reinterpret_cast<char*>(row.data()), (std::streamsize)(row.size() * sizeof(float))))
                fail("file ends before the declared vertices");
            pts[i] = Point3f(row[0], row[1], row[2]);
        }
    } else {
        fail("format must be ascii or binary_little_endian");
    }
    return pts;
}

}  // namespace omnivio
}  // namespace cv

// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Fixed-capacity point cloud and its PLY input/output.
#include "precomp.hpp"
#include "opencv2/omnivio/point_cloud.hpp"

#include <cstring>

namespace cv {
namespace omnivio {

PointCloudBuffer::PointCloudBuffer(int capacity) {
    if (capacity < 1 || capacity > kMaxCloudPoints)
        CV_Error_(Error::StsBadArg,
                  ("PointCloudBuffer: capacity must be in [1, kMaxCloudPoints=%d], got %d", kMaxCloudPoints, capacity));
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

namespace {

/** What readPly needs of a PLY header: the format, the vertex count and the vertex properties. */
struct PlyHeader {
    std::string format;
    long vertices = -1;
    int properties = 0;  // of the vertex element only
    bool xyzFirst = true, allFloat = true;
};

/** Reads the header up to `end_header`; @p fail reports a malformed line. Properties are counted for the
    vertex element only (a `face` element's properties after it are not vertex columns). */
template <class Fail>
PlyHeader readPlyHeader(std::istream& in, int& lineNo, const Fail& fail) {
    PlyHeader h;
    std::string line;
    bool inVertex = false, ended = false;
    const char* names[3] = {"x", "y", "z"};
    while (!ended && std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (lineNo == 1 && line != "ply") fail("not a PLY file (first line must be 'ply')");
        std::istringstream ss(line);
        std::string key;
        ss >> key;
        if (key == "format") {
            ss >> h.format;
        } else if (key == "element") {
            std::string name, extra;
            long n = -1;
            if (!(ss >> name >> n) || n < 0 || (ss >> extra)) fail("'element' must be a name and a count >= 0");
            inVertex = name == "vertex";
            if (inVertex && h.vertices >= 0) fail("a second 'element vertex'");
            if (inVertex)
                h.vertices = n;
            else if (h.vertices < 0)
                fail("elements before 'vertex' are not supported");
        } else if (key == "property" && inVertex) {
            std::string type, name;
            ss >> type >> name;
            if (h.properties < 3) h.xyzFirst = h.xyzFirst && type == "float" && name == names[h.properties];
            h.allFloat = h.allFloat && type == "float";
            ++h.properties;
        } else if (key == "end_header") {
            ended = true;
        }
    }
    if (!ended) fail("no end_header");
    return h;
}

}  // namespace

std::vector<Point3f> readPly(const std::string& path) {
    omnieval::detail::rejectFolder(path, "readPly");
    std::ifstream in(path, std::ios::binary);
    if (!in) CV_Error_(Error::StsBadArg, ("readPly: cannot open '%s'", path.c_str()));
    in.seekg(0, std::ios::end);
    const long long fileBytes = (long long)in.tellg();
    in.seekg(0);
    int lineNo = 0;
    auto fail = [&](const char* what) {
        CV_Error_(Error::StsParseError, ("readPly: %s:%d: %s", path.c_str(), lineNo, what));
    };
    const PlyHeader h = readPlyHeader(in, lineNo, fail);
    if (h.vertices < 0) fail("no 'element vertex'");
    if (!h.xyzFirst || h.properties < 3) fail("the first vertex properties must be float x, y, z");
    // The count is checked against the bytes left before allocating: a header saying 10^15 vertices on a
    // small file is an error, not an out-of-memory (an ascii vertex takes at least 6 bytes, "0 0 0\n", the
    // last one 5 without its newline; a binary one 4 per property).
    const long long left = fileBytes - (long long)in.tellg();
    const long long fits = h.format == "ascii" ? (left + 1) / 6 : left / (4LL * h.properties);
    if (h.vertices > fits) fail("the file is too short for the declared vertex count");
    std::vector<Point3f> pts((size_t)h.vertices);
    std::string line;
    if (h.format == "ascii") {
        for (long i = 0; i < h.vertices; ++i) {
            if (!std::getline(in, line)) fail("fewer vertices than declared");
            std::istringstream ss(line);
            if (!(ss >> pts[i].x >> pts[i].y >> pts[i].z)) fail("vertex line is not three numbers");
        }
    } else if (h.format == "binary_little_endian") {
        if (!h.allFloat) fail("binary vertices must have float properties only");
        std::vector<float> row((size_t)h.properties);  // only float properties supported in binary files
        for (long i = 0; i < h.vertices; ++i) {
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

// PCD and PLY through pcl::io (the only file that includes PCL's io headers).
#include "pcl_convert.hpp"
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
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

[[noreturn]] void badPcd(const std::string& filename, const std::string& what) {
    CV_Error(cv::Error::StsBadArg, "PCD file " + filename + ": " + what);
}

/** A positive integer entry of the header, at most @p limit. */
size_t headerCount(const std::string& filename, const std::string& key, const std::string& token, size_t limit) {
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (token.empty() || *end != '\0' || !(v >= 1) || v > (double)limit || v != std::floor(v))
        badPcd(filename, key + " '" + token + "' is not an integer from 1 to " + std::to_string(limit));
    return (size_t)v;
}

/** PCL 1.13's PCDReader dereferences missing header entries and trusts the sizes it reads (a fuzzed header
    crashed it; fuzz/fuzz_secperc_cloud.cpp), so the header is checked here first: FIELDS, SIZE, TYPE and COUNT
    agree, WIDTH x HEIGHT = POINTS, a known DATA kind, and binary data as long as the header says. */
void checkPcdHeader(const std::string& filename) {
    std::ifstream in(filename, std::ios::binary);
    std::map<std::string, std::vector<std::string>> entries;
    std::string line;
    for (int lineNo = 0; !entries.count("DATA"); ++lineNo) {
        if (lineNo >= 64 || !std::getline(in, line)) badPcd(filename, "no DATA line in the first 64 header lines");
        std::istringstream ss(line);
        std::string key, token;
        if (!(ss >> key) || key[0] == '#') continue;
        static const std::set<std::string> keys{"VERSION", "FIELDS", "SIZE",      "TYPE",   "COUNT",
                                                "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
        if (!keys.count(key)) badPcd(filename, "unknown header entry '" + key + "'");
        if (entries.count(key)) badPcd(filename, "header entry " + key + " given twice");
        std::vector<std::string>& tokens = entries[key];
        while (ss >> token) tokens.push_back(token);
    }
    for (const char* key : {"FIELDS", "SIZE", "TYPE", "WIDTH", "HEIGHT"})
        if (!entries.count(key) || entries[key].empty())
            badPcd(filename, std::string("header entry ") + key + " is missing");
    const size_t fields = entries["FIELDS"].size();
    std::vector<std::string> counts = entries.count("COUNT") ? entries["COUNT"] : std::vector<std::string>(fields, "1");
    if (fields > 256 || entries["SIZE"].size() != fields || entries["TYPE"].size() != fields || counts.size() != fields)
        badPcd(filename, "FIELDS, SIZE, TYPE and COUNT differ in length");
    size_t pointBytes = 0;
    for (size_t f = 0; f < fields; ++f) {
        const std::string& size = entries["SIZE"][f];
        const std::string& type = entries["TYPE"][f];
        const bool sizeOk = size == "1" || size == "2" || size == "4" || size == "8";
        const bool typeOk = type == "I" || type == "U" || (type == "F" && (size == "4" || size == "8"));
        if (!sizeOk || !typeOk)
            badPcd(filename, "field " + entries["FIELDS"][f] + " has SIZE " + size + " and TYPE " + type);
        pointBytes += std::stoul(size) * headerCount(filename, "COUNT", counts[f], 4096);
    }
    const size_t width = headerCount(filename, "WIDTH", entries["WIDTH"][0], 100000000);
    const size_t height = headerCount(filename, "HEIGHT", entries["HEIGHT"][0], 100000000);
    const size_t points = width * height;
    if (points > 100000000) badPcd(filename, "WIDTH x HEIGHT is more than 10^8 points");
    if (entries.count("POINTS") &&
        (entries["POINTS"].size() != 1 || headerCount(filename, "POINTS", entries["POINTS"][0], 100000000) != points))
        badPcd(filename, "POINTS differs from WIDTH x HEIGHT");
    const std::vector<std::string>& data = entries["DATA"];
    if (data.size() != 1 || (data[0] != "ascii" && data[0] != "binary" && data[0] != "binary_compressed"))
        badPcd(filename, "DATA must be ascii, binary or binary_compressed");
    const std::streamoff header = in.tellg();
    in.seekg(0, std::ios::end);
    const size_t body = (size_t)(in.tellg() - header);
    if (data[0] == "binary" && body < points * pointBytes)
        badPcd(filename, "binary data shorter than WIDTH x HEIGHT points");
    if (data[0] == "binary_compressed") {
        uint32_t sizes[2] = {0, 0};  // compressed, uncompressed
        in.seekg(header);
        if (body < 8 || !in.read((char*)sizes, 8) || sizes[0] > body - 8 || sizes[1] != points * pointBytes)
            badPcd(filename, "binary_compressed sizes do not match the file and the header");
    }
}

/** PCL 1.13's PLYReader asserts (aborts) on some headers it does not expect, e.g. colour properties on a vertex
    element without x, y, z (fuzz/fuzz_secperc_cloud.cpp), so the header is checked here first: "ply", a known
    format, elements with counts, properties with known types, and a vertex element that starts with x, y, z. */
void checkPlyHeader(const std::string& filename) {
    auto bad = [&](int lineNo, const std::string& what) {
        CV_Error(cv::Error::StsBadArg, "PLY file " + filename + ":" + std::to_string(lineNo) + ": " + what);
    };
    static const std::set<std::string> types{"char",  "uchar",  "short",   "ushort", "int",   "uint",
                                             "float", "double", "int8",    "uint8",  "int16", "uint16",
                                             "int32", "uint32", "float32", "float64"};
    std::ifstream in(filename, std::ios::binary);
    std::string line, element;
    std::vector<std::string> vertexProperties;
    bool format = false, vertex = false;
    for (int lineNo = 1;; ++lineNo) {
        if (lineNo > 256 || !std::getline(in, line)) bad(lineNo, "no end_header in the first 256 lines");
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::istringstream ss(line);
        std::vector<std::string> t;
        for (std::string token; ss >> token;) t.push_back(token);
        if (lineNo == 1) {
            if (t.size() != 1 || t[0] != "ply") bad(lineNo, "the first line must be 'ply'");
        } else if (t.empty() || t[0] == "comment" || t[0] == "obj_info") {
        } else if (t[0] == "format") {
            if (format || t.size() != 3 || t[2] != "1.0" ||
                (t[1] != "ascii" && t[1] != "binary_little_endian" && t[1] != "binary_big_endian"))
                bad(lineNo, "format must be ascii, binary_little_endian or binary_big_endian 1.0, once");
            format = true;
        } else if (t[0] == "element") {
            if (t.size() != 3) bad(lineNo, "element needs a name and a count");
            char* end = nullptr;
            const double count = std::strtod(t[2].c_str(), &end);
            if (*end != '\0' || !(count >= 0) || count > 1e8 || count != std::floor(count))
                bad(lineNo, "element count '" + t[2] + "' is not an integer from 0 to 10^8");
            element = t[1];
            if (element == "vertex") {
                if (vertex) bad(lineNo, "a second vertex element");
                vertex = true;
            }
        } else if (t[0] == "property") {
            const bool list = t.size() == 5 && t[1] == "list" && types.count(t[2]) && types.count(t[3]);
            if (element.empty() || !(list || (t.size() == 3 && types.count(t[1]))))
                bad(lineNo,
                    "property must be 'property TYPE NAME' or 'property list TYPE TYPE NAME' inside an element");
            if (element == "vertex") {
                if (list) bad(lineNo, "vertex properties must be scalars");
                vertexProperties.push_back(t.back());
            }
        } else if (t[0] == "end_header") {
            break;
        } else {
            bad(lineNo, "unknown header line '" + t[0] + "'");
        }
    }
    if (!format || !vertex || vertexProperties.size() < 3 || vertexProperties[0] != "x" || vertexProperties[1] != "y" ||
        vertexProperties[2] != "z")
        bad(0, "needs a format line and a vertex element whose first properties are x, y, z");
    if (std::set<std::string>(vertexProperties.begin(), vertexProperties.end()).size() != vertexProperties.size())
        bad(0, "a vertex property is declared twice");
}

/** pcl::fromPCLPointCloud2 trusts the blob's sizes; a PLY file PCL read into an empty data buffer with 12 points
    made it read past the buffer (fuzz/fuzz_secperc_cloud.cpp). So: x, y, z fields inside a point, points inside
    a row, rows inside the data. */
void checkBlob(const pcl::PCLPointCloud2& blob, const std::string& filename, const char* format) {
    auto bad = [&](const std::string& what) {
        CV_Error(cv::Error::StsBadArg, std::string(format) + " file " + filename + ": " + what);
    };
    int xyz = 0;
    for (const pcl::PCLPointField& f : blob.fields) {
        if ((uint64_t)f.offset + (uint64_t)pcl::getFieldSize(f.datatype) * std::max<uint32_t>(f.count, 1) >
            blob.point_step)
            bad("field " + f.name + " lies outside the point");
        xyz += f.name == "x" || f.name == "y" || f.name == "z";
    }
    if (xyz != 3) bad("the points need one x, y and z field each");
    if ((uint64_t)blob.point_step * blob.width > blob.row_step ||
        (uint64_t)blob.row_step * blob.height > (uint64_t)blob.data.size())
        bad("the point data is shorter than its width x height points");
}

template <typename Reader>
RgbdFrame readWith(Reader& reader, const std::string& filename, const char* format) {
    if (!fileExists(filename)) CV_Error(cv::Error::StsBadArg, std::string(format) + " file not found: " + filename);
    if (!looksLike(filename, format))
        CV_Error(cv::Error::StsBadArg, std::string(format) + " file has no " + format + " header: " + filename);
    if (std::string(format) == "PCD")
        checkPcdHeader(filename);
    else
        checkPlyHeader(filename);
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
    checkBlob(blob, filename, format);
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

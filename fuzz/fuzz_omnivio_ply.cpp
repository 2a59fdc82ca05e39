// omnivio's PLY point cloud reader (omnivio::readPly) and writer (PointCloudBuffer::writePly): any file either
// reads or raises cv::Exception, never allocates past what the file holds; the finite points read, written
// back, read to exactly the same points.
#include "fuzz_util.hpp"

#include <opencv2/omnivio/point_cloud.hpp>

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace cv::omnivio;
    return rvfuzz::expectOnlyCvErrors([&] {
        const std::vector<cv::Point3f> points =
            readPly(rvfuzz::writeScratchFile("cloud.ply", rvfuzz::asText(data, size)));
        if (points.size() > size) rvfuzz::fail("more points than input bytes", cv::format("%zu", points.size()));
        if (std::getenv("RVFUZZ_VERBOSE")) std::fprintf(stderr, "%zu points\n", points.size());
        PointCloudBuffer buffer(std::max<int>(1, (int)points.size()));
        std::vector<cv::Point3f> finite;
        for (const cv::Point3f& p : points) {
            buffer.add(p);
            if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) finite.push_back(p);
        }
        const std::string back = rvfuzz::scratchDir() + "/written.ply";
        buffer.writePly(back);
        const std::vector<cv::Point3f> again = readPly(back);
        if (again != finite)
            rvfuzz::fail("write-back changed the points",
                         cv::format("%zu finite, %zu back", finite.size(), again.size()));
    });
}

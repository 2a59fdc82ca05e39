// OCamCalib calib_results.txt (PolynomialCamera::readOCamCalib): any file either reads or raises cv::Exception; a
// camera read writes back (writeOCamCalib, 17 digits) to a file that reads to the same model, and projecting
// and lifting a few rays and pixels stays finite or is refused.
#include "fuzz_util.hpp"

#include <opencv2/omnicam/polynomial_camera.hpp>

#include <cmath>

namespace {

bool sameModel(const cv::omnicam::PolynomialCamera& a, const cv::omnicam::PolynomialCamera& b) {
    return a.polynomial() == b.polynomial() && a.inversePolynomial() == b.inversePolynomial() &&
           a.center() == b.center() && a.affine() == b.affine() && a.imageSize() == b.imageSize();
}

void probe(const cv::omnicam::PolynomialCamera& cam) {
    const cv::Vec3d rays[] = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {0.3, -0.2, 0.5}};
    for (const cv::Vec3d& ray : rays) {
        cv::Point2d pixel;
        if (cam.project(ray, pixel) && !(std::isfinite(pixel.x) && std::isfinite(pixel.y)))
            rvfuzz::fail("project gave a non-finite pixel it called valid", cv::format("%g %g", pixel.x, pixel.y));
    }
    const cv::Point2d pixels[] = {
        cam.center(), {0, 0}, {(double)cam.imageSize().width, (double)cam.imageSize().height}};
    for (const cv::Point2d& pixel : pixels) {
        cv::Vec3d bearing;
        if (cam.unproject(pixel, bearing) &&
            !(std::isfinite(bearing[0]) && std::isfinite(bearing[1]) && std::isfinite(bearing[2])))
            rvfuzz::fail("unproject gave a non-finite bearing it called valid", cv::format("%g %g", pixel.x, pixel.y));
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return rvfuzz::expectOnlyCvErrors([&] {
        const std::string path = rvfuzz::writeScratchFile("calib_results.txt", rvfuzz::asText(data, size));
        const cv::omnicam::PolynomialCamera cam = cv::omnicam::PolynomialCamera::readOCamCalib(path);
        const std::string again = rvfuzz::scratchDir() + "/written.txt";
        cam.writeOCamCalib(again);
        if (!sameModel(cv::omnicam::PolynomialCamera::readOCamCalib(again), cam))
            rvfuzz::fail("OCamCalib write-back reads to another model", rvfuzz::asText(data, size));
        probe(cam);
    });
}

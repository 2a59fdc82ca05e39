// secperc's MANIAC label file (`NNNNN_left-labels.dat`, read by secperc::readManiacFrame): the first two bytes
// pick the organized cloud's size (width 1-16, height 2-9; its PCD is written by writePcd), the rest is the
// label file. Any file either reads or raises cv::Exception; labels read are CV_32SC1 of the cloud's size, and
// the frame written back (writeManiacFrame) reads to the same labels.
#include "fuzz_util.hpp"

#include <opencv2/secperc/frame_io.hpp>

namespace {

/** A w x h organized frame of finite points (no labels): the cloud the label file must match. */
cv::secperc::RgbdFrame cloudOfSize(int width, int height) {
    cv::secperc::RgbdFrame f;
    f.points.create(height, width, CV_32FC3);
    for (int v = 0; v < height; ++v)
        for (int u = 0; u < width; ++u) f.points.at<cv::Vec3f>(v, u) = cv::Vec3f(0.01f * u, 0.01f * v, 1.f);
    f.colour = cv::Mat(height, width, CV_8UC3, cv::Scalar(10, 20, 30));
    return f;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace cv::secperc;
    rvfuzz::ByteReader bytes(data, size);
    const int width = 1 + bytes.byte() % 16, height = 2 + bytes.byte() % 8;
    const std::string labels((const char*)bytes.rest(), bytes.remaining());
    const std::string folder = rvfuzz::scratchDir() + "/maniac";
    ::mkdir(folder.c_str(), 0700);
    writePcd(folder + "/00000_pc.pcd", cloudOfSize(width, height));
    rvfuzz::writeScratchFile("maniac/00000_left-labels.dat", labels);
    return rvfuzz::expectOnlyCvErrors([&] {
        const RgbdFrame f = readManiacFrame(folder, 0);
        if (f.labels.type() != CV_32SC1 || f.labels.size() != cv::Size(width, height))
            rvfuzz::fail("labels of the wrong type or size",
                         cv::format("%s %dx%d for a %dx%d cloud", cv::typeToString(f.labels.type()).c_str(),
                                    f.labels.cols, f.labels.rows, width, height));
        if (std::getenv("RVFUZZ_VERBOSE")) std::fprintf(stderr, "labels %dx%d\n", f.labels.cols, f.labels.rows);
        const std::string back = rvfuzz::scratchDir() + "/maniac_back";
        ::mkdir(back.c_str(), 0700);
        writeManiacFrame(back, 0, f);
        const RgbdFrame again = readManiacFrame(back, 0);
        if (cv::norm(f.labels, again.labels, cv::NORM_INF) != 0) rvfuzz::fail("write-back changed the labels", labels);
    });
}

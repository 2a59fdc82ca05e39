#include "bench_util.hpp"

#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <filesystem>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>

namespace epf_bench {

void Table::print(std::ostream& out) const {
    auto line = [&out](const std::vector<std::string>& cells) {
        out << "|";
        for (const std::string& c : cells) out << " " << c << " |";
        out << "\n";
    };
    line(header_);
    out << "|";
    for (size_t i = 0; i < header_.size(); ++i) out << (i ? "---:|" : "---|");
    out << "\n";
    for (const auto& r : rows_) line(r);
}

std::string fmt(double value, int decimals) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(decimals) << value;
    return s.str();
}

static std::string cpuModel() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("model name", 0) == 0) {
            const size_t colon = line.find(':');
            if (colon != std::string::npos) return line.substr(colon + 2);
        }
    }
    return "unknown";
}

std::string machineLine() {
    std::ostringstream s;
    s << "Machine: nproc " << std::thread::hardware_concurrency() << ", CPU " << cpuModel() << ", OpenCV "
      << cv::getVersionString() << ", " << cv::getNumThreads() << " OpenCV threads";
    return s.str();
}

void printPreamble(std::ostream& out, const Options& options) {
    out << machineLine() << "\n\nCommand: `" << options.command() << "`\n\n";
}

double medianMs(const std::function<void()>& fn, int runs) {
    fn();
    std::vector<double> ms;
    for (int i = 0; i < runs; ++i) {
        const int64 t0 = cv::getTickCount();
        fn();
        ms.push_back(double(cv::getTickCount() - t0) * 1000.0 / cv::getTickFrequency());
    }
    std::sort(ms.begin(), ms.end());
    const size_t n = ms.size();
    return n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
}

int runMain(const char* program, int argc, char** argv, int (*run)(int, char**)) {
    try {
        return run(argc, argv);
    } catch (const UsageError& e) {
        std::cerr << program << ": " << e.message << "\n";
        return 2;
    } catch (const cv::Exception& e) {
        std::cerr << program << ": OpenCV error: " << e.what() << "\n";
        return 1;
    }
}

cv::Mat noisySpeedInput(const std::string& dir, cv::Size size) {
    const std::string path = (std::filesystem::path(dir) / "fruits.jpg").string();
    const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
    if (img.empty()) throw UsageError{"cannot read " + path + " (pass --data DIR with fruits.jpg)"};
    cv::Mat resized, noise(size, CV_16SC3), out;
    cv::resize(img, resized, size, 0, 0, cv::INTER_AREA);
    cv::RNG rng(5);
    rng.fill(noise, cv::RNG::NORMAL, 0, 5);
    resized.convertTo(out, CV_16SC3);
    out += noise;
    out.convertTo(out, CV_8UC3);
    return out;
}

}  // namespace epf_bench

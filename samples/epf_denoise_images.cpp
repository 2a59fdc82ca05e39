// Sample: denoise every image of a folder with cv::epf (the edge-preserving filter of thesis chapter 1).
//   epf_denoise_images --input=DIR --output=DIR [--d=9] [--threshold=20|-1]
// --threshold=-1 (EPF_THRESHOLD_AUTO) estimates the threshold from each image's noise. The full tool with noise
// injection, PSNR tables and path checks is modules/epf/tools/epf_denoise_folder.
#include <opencv2/core.hpp>
#include <opencv2/core/utils/filesystem.hpp>
#include <opencv2/epf.hpp>
#include <opencv2/imgcodecs.hpp>
#include <iostream>

int main(int argc, char** argv) {
    const cv::String keys =
        "{help h    |    | print this help}"
        "{input     |    | folder of images (.png, .jpg, .ppm, .pgm, .tif)}"
        "{output    |    | folder for the filtered images (created; must not be the input folder)}"
        "{d         | 9  | window diameter (odd)}"
        "{threshold | 20 | EPF threshold on intensity differences; -1: estimated per image}";
    cv::CommandLineParser parser(argc, argv, keys);
    if (parser.has("help")) {
        parser.printMessage();
        return 0;
    }
    const std::string input = parser.get<std::string>("input"), output = parser.get<std::string>("output");
    const int d = parser.get<int>("d");
    const double threshold = parser.get<double>("threshold");
    if (!parser.check() || input.empty() || output.empty()) {
        std::cerr << "epf_denoise_images: --input and --output are required (numbers must be numbers; see --help)\n";
        return 2;
    }
    if (!cv::utils::fs::isDirectory(input) || cv::utils::fs::canonical(input) == cv::utils::fs::canonical(output)) {
        std::cerr << "epf_denoise_images: --input must be an existing folder other than --output\n";
        return 2;
    }
    cv::utils::fs::createDirectories(output);

    cv::epf::EdgePreservingParams params;  // one filter object, reused for every image
    params.windowSize = {d, d};
    params.threshold = threshold;
    cv::Ptr<cv::epf::EdgePreservingFilter> filter;
    try {
        filter = cv::epf::createEdgePreservingFilter(params);  // rejects an even d or a bad threshold
    } catch (const cv::Exception& e) {
        std::cerr << "epf_denoise_images: " << e.err << "\n";
        return 2;
    }

    std::vector<cv::String> all, files;  // glob sorts by name
    if (cv::utils::fs::isDirectory(input)) cv::utils::fs::glob(input, "*", all, false, false);
    for (const cv::String& f : all) {
        const std::string ext = f.substr(f.find_last_of('.') + 1);
        if (std::string(" png jpg jpeg ppm pgm tif tiff ").find(" " + ext + " ") != std::string::npos)
            files.push_back(f);
    }
    int written = 0;
    for (const cv::String& file : files) {
        const cv::Mat image = cv::imread(file, cv::IMREAD_UNCHANGED);
        if (image.empty()) {
            std::cerr << "skipped (not an image): " << file << "\n";
            continue;
        }
        cv::Mat filtered;
        try {
            filter->apply(image, filtered);  // e.g. a window larger than a tiny image is refused
        } catch (const cv::Exception& e) {
            std::cerr << "skipped (" << e.err << "): " << file << "\n";
            continue;
        }
        const std::string name = file.substr(file.find_last_of('/') + 1);
        if (!cv::imwrite(cv::utils::fs::join(output, name), filtered)) {
            std::cerr << "epf_denoise_images: cannot write into " << output << "\n";
            return 1;
        }
        std::cout << name << ": " << image.cols << "x" << image.rows << "x" << image.channels() << " filtered\n";
        ++written;
    }
    std::cout << written << " of " << files.size() << " images written to " << output << "\n";
    return written > 0 ? 0 : 1;
}

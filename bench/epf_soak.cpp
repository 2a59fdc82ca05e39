// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// epf_soak: the EPF soak run of issue #17: 10^5 frames of video through cv::epf::edgePreservingFilter with the
// filter's defaults and the automatic threshold, with the resident memory sampled every block of frames.
// The video is made on the fly from the bundled photos (data/epf/images): shots of 250 frames of one photo under
// a slow affine motion (shift and rotation), per-frame Gaussian noise whose sigma drifts between 3 and 12 grey
// levels (so the automatic threshold changes from frame to frame) and 0.2 % salt-and-pepper. Each frame goes
// through the entry points chosen with --api: "function" (edgePreservingFilter(src, dst, params)), "object"
// (the video entry point createEdgePreservingFilter()->apply(), which keeps its buffers), "both" (each frame
// through both), "alternate" (the default: even frames through the function, odd ones through the object, half
// the time of "both"). With two entry points the sampled frames also go through the other one, and the two
// outputs must be identical.
//   epf_soak [--frames N] [--size WxH] [--api alternate|both|function|object] [--threads N] [--every N] [--images DIR]
//            [--bound-mib M] [--seed S] [--out FILE.json]
// Prints a Markdown table (frame, RSS, peak RSS, wall and filter time per frame, the automatic threshold and the
// PSNR of the noisy and the filtered frame against the clean one on the sampled frame) with the command and the
// machine, and the verdict. Exit 0 if the memory stayed flat (and the two entry points agreed), 1 if not, 2 on bad input,
// 130 if stopped by Ctrl-C (the table so far is printed and written).
#include "opencv2/epf.hpp"
#include "soak_monitor.hpp"
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <cmath>
#include <filesystem>

using namespace cv;

namespace {

const int kShotFrames = 250;  // frames of one photo before the video cuts to the next

/** The synthetic video: frame(n) is a pure function of n and the seed, made into preallocated buffers. */
class PhotoVideo {
public:
    PhotoVideo(const std::string& folder, Size size, uint64 seed) : size_(size), seed_(seed) {
        std::vector<std::filesystem::path> files;
        for (const auto& e : std::filesystem::directory_iterator(folder))
            if (e.path().extension() == ".jpg" || e.path().extension() == ".png") files.push_back(e.path());
        std::sort(files.begin(), files.end());
        for (const auto& f : files) photos_.push_back(coverCanvas(imread(f.string(), IMREAD_COLOR)));
        if (photos_.empty()) throw rv::cli::BadInput{"option --images: no .jpg or .png photo in '" + folder + "'"};
        noise_.create(size, CV_16SC3);
    }
    int photoCount() const { return (int)photos_.size(); }

    /** Frame n: `clean` is the moved photo, `noisy` adds the noise and the impulses. */
    void frame(long n, Mat& clean, Mat& noisy) {
        const Mat& photo = photos_[(size_t)(n / kShotFrames) % photos_.size()];
        const double phase = 2 * CV_PI * (double)(n % kShotFrames) / kShotFrames;
        const Point2f centre(photo.cols * 0.5f, photo.rows * 0.5f);
        Mat M = getRotationMatrix2D(centre, 3.0 * std::sin(phase), 1.0);
        // the canvas is 1.25 times the frame: a shift of up to 8 % of the frame stays inside it
        M.at<double>(0, 2) += 0.08 * size_.width * std::sin(phase) - (photo.cols - size_.width) * 0.5;
        M.at<double>(1, 2) += 0.08 * size_.height * std::sin(2 * phase) - (photo.rows - size_.height) * 0.5;
        warpAffine(photo, clean, M, size_, INTER_LINEAR, BORDER_REFLECT_101);
        RNG rng(seed_ * 1000003ULL + (uint64)n);
        const double sigma = 7.5 + 4.5 * std::sin(n * 0.0137);  // 3 ... 12 grey levels
        rng.fill(noise_, RNG::NORMAL, 0, sigma);
        add(clean, noise_, noisy, noArray(), CV_8U);
        const int impulses = (int)(0.002 * size_.area());
        for (int k = 0; k < impulses; ++k) {
            // One draw per statement: the order of a call's arguments is unspecified (GCC's order kept).
            const Vec3b value = rng.uniform(0, 2) ? Vec3b(255, 255, 255) : Vec3b(0, 0, 0);
            const int x = rng.uniform(0, size_.width);
            const int y = rng.uniform(0, size_.height);
            noisy.at<Vec3b>(y, x) = value;
        }
    }

private:
    Size size_;
    uint64 seed_;
    std::vector<Mat> photos_;
    Mat noise_;

    /** The photo scaled to cover 1.25 times the frame size, centre-cropped to exactly that. */
    Mat coverCanvas(const Mat& photo) const {
        CV_Assert(!photo.empty());
        const Size canvas(size_.width * 5 / 4, size_.height * 5 / 4);
        const double s = std::max((double)canvas.width / photo.cols, (double)canvas.height / photo.rows);
        Mat scaled;
        resize(photo, scaled, Size((int)std::ceil(photo.cols * s), (int)std::ceil(photo.rows * s)), 0, 0, INTER_AREA);
        const Rect crop((scaled.cols - canvas.width) / 2, (scaled.rows - canvas.height) / 2, canvas.width,
                        canvas.height);
        return scaled(crop).clone();
    }
};

Size parseSize(const std::string& text) {
    int w = 0, h = 0;
    char tail = 0;
    if (std::sscanf(text.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 16 || h < 16 || w > 8192 || h > 8192)
        throw rv::cli::BadInput{"option --size must be WxH with 16 <= W, H <= 8192, got '" + text + "'"};
    return Size(w, h);
}

double millisecondsSince(int64 start) { return (double)(getTickCount() - start) * 1000. / getTickFrequency(); }

}  // namespace

static int run(int argc, char** argv) {
    const rv::cli::Args args(
        argc, argv,
        rv::soak::SoakRun::options(
            {{"--size", true, "frame size WxH (default 640x480)"},
             {"--api", true, "alternate (default), both, function or object"},
             {"--images", true, "folder of the photos the video is made of (default: the bundled ones)"},
             {"--seed", true, "seed of the per-frame noise (default 1)"}}),
        "[options]");
    if (rv::soak::SoakRun::printedHelp(args, "epf_soak")) return rv::cli::kOk;
    const rv::soak::SoakRun soak = rv::soak::SoakRun::fromArgs(args);
    const Size size = parseSize(args.str("--size", "640x480"));
    const std::string api = args.choice("--api", {"alternate", "both", "function", "object"}, "alternate");
    const std::string folder = rv::cli::requireFolder("--images", args.str("--images", RV_EPF_IMAGES_DIR)).string();
    const uint64 seed = (uint64)args.integer("--seed", 1, 0, 1000000000L);
    rv::cli::stopOnSignals();
    setNumThreads(soak.threads);

    epf::EdgePreservingParams params;            // the defaults ...
    params.threshold = epf::EPF_THRESHOLD_AUTO;  // ... with the threshold estimated per frame
    const bool useFunction = api != "object", useObject = api != "function", alternate = api == "alternate";
    Ptr<epf::EdgePreservingFilter> filter = epf::createEdgePreservingFilter(params);
    PhotoVideo video(folder, size, seed);
    Mat clean(size, CV_8UC3), noisy(size, CV_8UC3), outFunction, outObject;

    rv::soak::SoakMonitor monitor(soak.every, {{"filter ms/frame", 2},
                                               {"auto tau", 1},
                                               {"PSNR noisy dB", 2},
                                               {"PSNR filtered dB", 2},
                                               {"object buffer MiB", 1}});
    double filterMs = 0;
    long mismatches = 0, n = 0;
    while (n < soak.frames && !rv::cli::stopRequested()) {
        video.frame(n, clean, noisy);
        const int64 start = getTickCount();
        const bool functionFrame = useFunction && !(alternate && n % 2),
                   objectFrame = useObject && !(alternate && !(n % 2));
        if (functionFrame) epf::edgePreservingFilter(noisy, outFunction, params);
        if (objectFrame) filter->apply(noisy, outObject);
        filterMs += millisecondsSince(start);
        ++n;
        if (!monitor.due(n)) continue;
        const Mat& out = functionFrame ? outFunction : outObject;
        if (useFunction && useObject) {  // the sampled frame through the other entry point too
            if (!functionFrame) epf::edgePreservingFilter(noisy, outFunction, params);
            if (!objectFrame) filter->apply(noisy, outObject);
            mismatches += cv::norm(outFunction, outObject, NORM_INF) != 0;
        }
        const long block = n - (monitor.samples().empty() ? 0 : monitor.samples().back().frame);
        monitor.sample(n, {filterMs / block, epf::estimateThreshold(noisy), PSNR(clean, noisy), PSNR(clean, out),
                           filter->bufferBytes() / 1048576.0});
        filterMs = 0;
    }

    std::printf("Command: `%s` (%s frames %dx%d CV_8UC3 from %d photos of %s, api %s, %d thread(s))\n\n",
                args.commandLine().c_str(), std::to_string(n).c_str(), size.width, size.height, video.photoCount(),
                folder.c_str(), api.c_str(), soak.threads);
    std::printf("Machine: %s\n\n", rv::soak::machineLine().c_str());
    monitor.printTable();
    const rv::soak::MemoryVerdict verdict = monitor.verdict(n, soak.warmupFraction, soak.boundMiB, soak.boundFraction);
    std::printf("\n");
    rv::soak::SoakMonitor::printVerdict(verdict);
    if (useFunction && useObject)
        std::printf("function and object outputs differ on %ld of %zu sampled frames\n", mismatches,
                    monitor.samples().size());

    if (!soak.out.empty()) {
        rv::JsonWriter json;
        json.beginObject().key("program").value("epf_soak").key("command").value(args.commandLine());
        json.key("machine").value(rv::soak::machineLine()).key("frames").value((long long)n);
        json.key("width").value(size.width).key("height").value(size.height).key("api").value(api);
        json.key("threads").value(soak.threads).key("sampled_output_mismatches").value((long long)mismatches);
        monitor.writeJson(json, verdict);
        json.endObject();
        rv::cli::writeOptionFile("--out", soak.out, json.str() + "\n");
    }
    if (rv::cli::stopRequested()) return rv::cli::kInterrupted;
    return verdict.flat && mismatches == 0 ? rv::cli::kOk : rv::cli::kNoResult;
}

int main(int argc, char** argv) {
    return rv::cli::runMain("epf_soak", [&] { return run(argc, argv); });
}

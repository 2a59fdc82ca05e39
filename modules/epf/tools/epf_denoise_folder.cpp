// Sample: denoise every image of a folder with the edge-preserving filter, results as PNG in another folder.
//
//   epf_denoise_folder --in DIR --out DIR [--d 9] [--threshold 20|auto] [--mode default|thesis]
//                      [--add-noise] [--seed N] [--clean DIR] [--csv FILE] [--force]
//
// Every regular file of --in (not recursive, in name order) that cv::imread reads (8- or 16-bit, grey or
// colour, with or without alpha) is filtered and written as --out/<name>.png (<file name>.png when two
// inputs share a name) with the channel count and depth of the input: grey stays grey, 16-bit stays
// 16-bit, and an alpha channel (grey + alpha, BGRA) is copied unchanged while the colour is filtered.
// Files that are not readable images, and images of more than kMaxImagePixels (64 Mpx; OpenCV's decoder
// itself stops at 2^30 pixels), are reported on stderr and skipped before any working buffer is allocated
// (issue #17). The threshold is in data units
// (0..255 for 8-bit, 0..65535 for 16-bit images); "auto" estimates it from each image
// (cv::epf::EPF_THRESHOLD_AUTO).
// --add-noise corrupts each 8-bit image first with the thesis 2.3.3 protocol (Gaussian sigma 5 on every
// channel, salt-and-pepper on one channel of 4 % of the pixels; image i in name order uses seed N + i,
// default N = 20231) and also writes the noisy image as <name>_noisy.png.
// PSNR (thesis Eq. 2.15, peak 255 / 65535) of the filter input and output is shown against a clean
// reference: the file of the same name (or same stem) in --clean, else the input itself with --add-noise.
// --csv FILE writes those PSNRs as CSV (needs --clean or --add-noise).
// Safety: --out must not be or lie inside --in or --clean, and must be empty unless --force; --csv must not
// be inside --in / --clean and is not replaced unless --force.
// Every file is written atomically (a temporary name, then a rename): Ctrl-C or SIGTERM stops the run after
// the current image, with only whole files in --out and the CSV of the images done, and exits 130.
// Exit codes: 0 at least one image written, 1 no image written, 2 bad command line (one line on stderr).
#include "epf_noise_protocol.hpp"
#include "tool_cli.hpp"
#include "robovision/image_output.hpp"

#include <opencv2/epf.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>

using namespace epf_tool;

namespace {

const char* kUsage =
    "usage: epf_denoise_folder --in DIR --out DIR [--d 9] [--threshold 20|auto] [--mode default|thesis] "
    "[--add-noise] [--seed N] [--clean DIR] [--csv FILE] [--force]";

struct Settings {
    fs::path in, out, clean, csv;
    cv::epf::EdgePreservingParams params;
    bool addNoise = false;
    uint64_t seed = 20231;
};

int parseMode(const Args& args) {
    const std::string m = args.str("--mode", "default");
    if (m == "default") return cv::epf::EPF_MODE_DEFAULT;
    if (m == "thesis") return cv::epf::EPF_MODE_THESIS;
    throw BadInput{"option --mode: expected default or thesis, got '" + m + "'"};
}

bool isNonEmptyDir(const fs::path& p) {
    return fs::is_directory(p) && fs::directory_iterator(p) != fs::directory_iterator();
}

/** All checks that protect the inputs happen here, before anything is written. */
Settings parseSettings(const Args& args) {
    Settings s;
    s.in = args.required("--in");
    s.out = args.required("--out");
    s.params.mode = parseMode(args);
    s.params.windowSize = {checkedWindow(args, 9)};
    s.params.threshold = checkedThreshold(args, 20.0);
    s.addNoise = args.flag("--add-noise");
    const int seed = args.integer("--seed", 20231);
    if (seed < 0) throw BadInput{"option --seed: must be >= 0, got " + std::to_string(seed)};
    s.seed = uint64_t(seed);
    if (args.has("--clean")) s.clean = args.required("--clean");
    if (args.has("--csv")) s.csv = args.required("--csv");
    const bool force = args.flag("--force");

    if (!fs::is_directory(s.in)) throw BadInput{"--in '" + s.in.string() + "' is not a folder"};
    if (isSameOrInside(s.out, s.in))
        throw BadInput{"--out '" + s.out.string() + "' is or lies inside --in; refusing to write among the inputs"};
    if (!s.clean.empty()) {
        if (!fs::is_directory(s.clean)) throw BadInput{"--clean '" + s.clean.string() + "' is not a folder"};
        if (isSameOrInside(s.out, s.clean))
            throw BadInput{"--out '" + s.out.string() + "' is or lies inside --clean; refusing to write there"};
    }
    if (fs::exists(s.out) && !fs::is_directory(s.out))
        throw BadInput{"--out '" + s.out.string() + "' exists and is not a folder"};
    if (isNonEmptyDir(s.out) && !force)
        throw BadInput{"--out '" + s.out.string() + "' is not empty; pass --force to write into it"};
    if (!s.csv.empty()) {
        if (s.clean.empty() && !s.addNoise)
            throw BadInput{"option --csv needs a clean reference: --clean DIR or --add-noise"};
        if (isSameOrInside(s.csv, s.in) || (!s.clean.empty() && isSameOrInside(s.csv, s.clean)))
            throw BadInput{"--csv '" + s.csv.string() + "' lies inside an input folder; refusing to write there"};
        if (fs::exists(s.csv) && !force)
            throw BadInput{"--csv '" + s.csv.string() + "' exists; pass --force to replace it"};
    }
    return s;
}

std::vector<fs::path> listFiles(const fs::path& dir) {
    std::vector<fs::path> files;
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
        if (e.is_regular_file()) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

/** Largest image the tool filters (width x height): its working buffers (noisy copy, colour split, filter
    output, PSNR) take several times the image, so a larger one is skipped with a message. */
const long long kMaxImagePixels = 1LL << 26;

/** 8- or 16-bit image as stored (1 to 4 channels, alpha included), or an empty Mat if the file is no such
    image or has more than kMaxImagePixels pixels. */
cv::Mat readImage(const fs::path& p, std::string& why) {
    cv::Mat img;
    try {
        img = cv::imread(p.string(), cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception& e) {
        why = oneLine(e);
        return cv::Mat();
    }
    if (img.empty())
        why = "not a readable image";
    else if (img.depth() != CV_8U && img.depth() != CV_16U)
        why = "depth " + std::to_string(img.depth()) + " is not 8- or 16-bit (PNG output)", img.release();
    else if ((long long)img.cols * img.rows > kMaxImagePixels)
        why = std::to_string(img.cols) + "x" + std::to_string(img.rows) + " is more than the limit of " +
              std::to_string(kMaxImagePixels) + " pixels (kMaxImagePixels, 64 Mpx)",
        img.release();
    return img;
}

/** The clean original of `input`: same file name in --clean, else the same stem with another extension. */
cv::Mat findClean(const Settings& s, const fs::path& input, const cv::Mat& original, std::string& note) {
    if (s.clean.empty()) return s.addNoise ? original : cv::Mat();
    fs::path match = s.clean / input.filename();
    if (!fs::is_regular_file(match)) {
        match.clear();
        for (const fs::path& c : listFiles(s.clean))
            if (c.stem() == input.stem()) {
                match = c;
                break;
            }
    }
    if (match.empty()) return note = "no clean original in --clean", cv::Mat();
    std::string why;
    cv::Mat clean = readImage(match, why);
    if (clean.empty()) return note = "clean original " + match.filename().string() + ": " + why, cv::Mat();
    if (clean.size != original.size || clean.type() != original.type())
        return note = "clean original " + match.filename().string() + " differs in size or type", cv::Mat();
    return clean;
}

double peakOf(const cv::Mat& img) { return img.depth() == CV_16U ? 65535.0 : 255.0; }

/** Whether the last channel is alpha (grey + alpha, BGRA): it is kept, not filtered or corrupted. */
bool hasAlpha(const cv::Mat& img) { return img.channels() == 2 || img.channels() == 4; }

/** The colour channels of img (all but alpha). */
cv::Mat colourOf(const cv::Mat& img) {
    if (!hasAlpha(img)) return img;
    cv::Mat colour(img.size(), CV_MAKETYPE(img.depth(), img.channels() - 1));
    std::vector<int> pairs;
    for (int c = 0; c < colour.channels(); ++c) pairs.push_back(c), pairs.push_back(c);
    cv::mixChannels(std::vector<cv::Mat>{img}, std::vector<cv::Mat>{colour}, pairs);
    return colour;
}

/** colour with the alpha channel of `withAlpha` appended (colour itself if it has none). */
cv::Mat withAlphaOf(const cv::Mat& colour, const cv::Mat& withAlpha) {
    if (!hasAlpha(withAlpha)) return colour;
    cv::Mat out(colour.size(), withAlpha.type());
    const int cn = colour.channels();
    std::vector<int> pairs;
    for (int c = 0; c < cn; ++c) pairs.push_back(c), pairs.push_back(c);
    pairs.push_back(cn + cn), pairs.push_back(cn);  // the alpha channel of withAlpha (after colour's cn)
    cv::mixChannels(std::vector<cv::Mat>{colour, withAlpha}, std::vector<cv::Mat>{out}, pairs);
    return out;
}

/** Output name: <stem>.png, or <file name>.png if that stem was already used by an earlier input. */
fs::path outputName(const fs::path& input, std::set<std::string>& used) {
    std::string name = input.stem().string();
    if (!used.insert(name).second) {
        name = input.filename().string();
        used.insert(name);
    }
    return fs::path(name + ".png");
}

struct PsnrRow {
    std::string file;
    double input, output;
};

void writePsnrCsv(const fs::path& path, const std::vector<PsnrRow>& rows) {
    std::ostringstream out;
    out << "file,psnr_input_db,psnr_filtered_db\n" << std::fixed << std::setprecision(3);
    for (const PsnrRow& r : rows) out << r.file << "," << r.input << "," << r.output << "\n";
    rv::cli::writeOptionFile("--csv", path, out.str());  // a failure is bad input naming --csv, as before
}

/** Writes one output image atomically; false (and why on stderr) if it cannot. */
bool writeOutput(const fs::path& path, const cv::Mat& image, const std::string& progress) {
    try {
        rv::cli::writeImageAtomic(path, image);
        return true;
    } catch (const std::runtime_error& e) {
        std::cerr << progress << e.what() << "\n";
        return false;
    }
}

int run(int argc, char** argv) {
    for (int i = 1; i < argc; ++i)
        if (std::string(argv[i]) == "--help") return std::cout << kUsage << "\n", 0;
    const Args args =
        Args::fromNames(argc, argv, {"--in", "--out", "--d", "--threshold", "--mode", "--seed", "--clean", "--csv"},
                        {"--add-noise", "--force"});
    const Settings s = parseSettings(args);
    const std::vector<fs::path> files = listFiles(s.in);
    fs::create_directories(s.out);
    cv::Ptr<cv::epf::EdgePreservingFilter> filter = cv::epf::createEdgePreservingFilter(s.params);

    std::set<std::string> used;
    std::vector<PsnrRow> psnrRows;
    int written = 0, skipped = 0;
    rv::cli::stopOnSignals();  // Ctrl-C: finish the current image, write the CSV of those done, exit 130
    for (size_t i = 0; i < files.size() && !rv::cli::stopRequested(); ++i) {
        const std::string name = files[i].filename().string();
        const std::string progress = "[" + std::to_string(i + 1) + "/" + std::to_string(files.size()) + "] ";
        std::string why;
        const cv::Mat original = readImage(files[i], why);
        if (original.empty()) {
            std::cerr << progress << name << ": skipped, " << why << "\n";
            ++skipped;
            continue;
        }
        if (s.addNoise && original.depth() != CV_8U) {
            std::cerr << progress << name << ": skipped, --add-noise needs an 8-bit image\n";
            ++skipped;
            continue;
        }
        const fs::path outName = outputName(files[i], used);
        const cv::Mat input =
            s.addNoise ? withAlphaOf(epf_protocol::addThesisNoise(colourOf(original), s.seed + i), original) : original;
        cv::Mat result;
        try {
            cv::Mat colour;
            filter->apply(colourOf(input), colour);
            result = withAlphaOf(colour, input);
        } catch (const cv::Exception& e) {  // e.g. an image smaller than the window
            std::cerr << progress << name << ": skipped, " << oneLine(e) << "\n";
            ++skipped;
            continue;
        }
        if (s.addNoise) {
            const std::string noisyName = outName.stem().string() + "_noisy";
            used.insert(noisyName);  // a later input of that stem gets <file name>.png instead
            writeOutput(s.out / (noisyName + ".png"), input, progress);
        }
        if (!writeOutput(s.out / outName, result, progress)) {
            ++skipped;
            continue;
        }
        ++written;
        std::cout << progress << name << " -> " << (s.out / outName).string();
        std::string note;
        const cv::Mat clean = findClean(s, files[i], original, note);
        if (!clean.empty()) {
            const PsnrRow row{name, epf_protocol::psnr(clean, input, peakOf(clean)),
                              epf_protocol::psnr(clean, result, peakOf(clean))};
            psnrRows.push_back(row);
            std::cout << std::fixed << std::setprecision(2) << "  PSNR " << row.input << " -> " << row.output << " dB"
                      << std::defaultfloat;
        } else if (!note.empty()) {
            std::cout << "  (" << note << ")";
        }
        std::cout << std::endl;
    }
    if (!s.csv.empty()) writePsnrCsv(s.csv, psnrRows);
    std::cout << "epf_denoise_folder: " << written << " written, " << skipped << " skipped, into " << s.out.string()
              << "\n";
    if (rv::cli::stopRequested()) {
        std::cerr << "epf_denoise_folder: interrupted after " << written + skipped << " of " << files.size()
                  << " files (the CSV lists those done)\n";
        return rv::cli::kInterrupted;
    }
    if (written == 0) {
        std::cerr << "epf_denoise_folder: no image written (" << files.size() << " files in " << s.in.string() << ")\n";
        return 1;
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return runMain("epf_denoise_folder", [&] { return run(argc, argv); });
}

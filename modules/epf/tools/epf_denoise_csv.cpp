// Sample: denoise a CSV of sensor readings with the edge-preserving filter (thesis 2.3.4, 1-D data).
//
//   epf_denoise_csv --in FILE.csv --out FILE.csv [--d 9] [--threshold 20] [--mode default|thesis]
//                   [--header] [--keep-columns K] [--force]
//
// One column per channel, one row per sample, comma-separated numbers. All columns together form ONE
// 1-D signal with C channels: the filter measures distances over all channels of a sample (Euclidean), so
// an edge in one channel protects that sample in every channel. Put channels of similar units and scale
// together (the threshold is in data units). --keep-columns K copies the first K columns unchanged and
// filters only the others (e.g. a timestamp column as in EuRoC's imu0/data.csv). With --header the first line is a header, copied unchanged.
// Blank lines are skipped. Values are written with 8 significant digits. Ragged rows, empty fields and non-numbers (also NaN/Inf) are rejected with
// file:line. The output never replaces the input, and an existing output needs --force.
// Exit codes: 0 written, 2 bad command line or bad input (one line on stderr).
#include "signal_csv.hpp"
#include "tool_cli.hpp"

#include <opencv2/epf/edge_preserving_filter.hpp>

#include <fstream>
#include <iomanip>
#include <sstream>

using namespace epf_tool;

namespace {

const char* kUsage =
    "usage: epf_denoise_csv --in FILE.csv --out FILE.csv [--d 9] [--threshold 20] [--mode default|thesis] "
    "[--header] [--keep-columns K] [--force]";

/** Writes the kept columns [0, first) from the input and the filtered ones after them. */
void writeCsv(const std::string& path, const CsvSignal& csv, int first, const cv::Mat& filtered) {
    std::ostringstream out;
    out << std::setprecision(8);  // 8 significant digits: more than the filter's float-level accuracy
    if (!csv.header.empty()) out << csv.header << "\n";
    const double* v = filtered.ptr<double>();
    const size_t cn = size_t(csv.channels - first);
    for (size_t r = 0; r < csv.rows(); ++r) {
        for (int c = 0; c < csv.channels; ++c) {
            out << (c ? "," : "");
            if (c < first)
                out << csv.text[r * size_t(csv.channels) + size_t(c)];
            else
                out << v[r * cn + size_t(c - first)];
        }
        out << "\n";
    }
    rv::cli::writeOptionFile("--out", path, out.str());  // atomic: an interrupted run leaves no half file
}

int parseMode(const Args& args) {
    const std::string m = args.str("--mode", "default");
    if (m == "default") return cv::epf::EPF_MODE_DEFAULT;
    if (m == "thesis") return cv::epf::EPF_MODE_THESIS;
    throw BadInput{"option --mode: expected default or thesis, got '" + m + "'"};
}

int run(int argc, char** argv) {
    for (int i = 1; i < argc; ++i)
        if (std::string(argv[i]) == "--help") return std::cout << kUsage << "\n", 0;
    const Args args = Args::fromNames(argc, argv, {"--in", "--out", "--d", "--threshold", "--mode", "--keep-columns"},
                                      {"--header", "--force"});
    const std::string inPath = args.required("--in"), outPath = args.required("--out");
    cv::epf::EdgePreservingParams params;
    params.mode = parseMode(args);
    params.windowSize = {checkedWindow(args, 9)};
    params.threshold = checkedThreshold(args, 20.0);
    const int keep = args.integer("--keep-columns", 0);
    if (keep < 0) throw BadInput{"option --keep-columns: must be >= 0, got " + std::to_string(keep)};

    if (!fs::is_regular_file(inPath)) throw BadInput{"--in '" + inPath + "' is not a readable file"};
    if (sameFile(inPath, outPath) || normalised(inPath) == normalised(outPath))
        throw BadInput{"--out '" + outPath + "' is the input file; refusing to overwrite it"};
    if (fs::exists(outPath) && !args.flag("--force"))
        throw BadInput{"--out '" + outPath + "' exists; pass --force to replace it"};

    const CsvSignal csv = readCsv(inPath, args.flag("--header"));
    if (size_t(params.windowSize[0]) > csv.rows())
        throw BadInput{"option --d: window " + std::to_string(params.windowSize[0]) + " is longer than the " +
                       std::to_string(csv.rows()) + " samples of " + inPath};

    if (keep >= csv.channels)
        throw BadInput{"option --keep-columns: " + std::to_string(keep) + " leaves none of the " +
                       std::to_string(csv.channels) + " columns of " + inPath + " to filter"};

    cv::Mat filtered;
    cv::epf::edgePreservingFilter(channelsFrom(csv, keep), filtered, params);
    writeCsv(outPath, csv, keep, filtered);
    std::cout << "epf_denoise_csv: " << csv.rows() << " samples x " << csv.channels - keep << " channels, d "
              << params.windowSize[0] << ", threshold " << params.threshold << ", mode "
              << args.str("--mode", "default") << " -> " << outPath << "\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return runMain("epf_denoise_csv", [&] { return run(argc, argv); });
}

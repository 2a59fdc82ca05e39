// The 1-D signal CSV of epf_denoise_csv (epf_tool::readCsv, modules/epf/tools/signal_csv.hpp), then the filter
// over its columns as the tool runs it. The first byte picks the header flag, the kept columns and the window;
// the rest is the file. Any file either reads or is refused with the tool's bad-input error (or cv::Exception);
// a file read has rows x channels finite values, and filtering them gives as many finite values.
#include "fuzz_util.hpp"

#include "signal_csv.hpp"

#include <opencv2/epf/edge_preserving_filter.hpp>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0) return 0;
    const uint8_t options = data[0];
    const std::string path = rvfuzz::writeScratchFile("signal.csv", rvfuzz::asText(data + 1, size - 1));
    try {
        const epf_tool::CsvSignal csv = epf_tool::readCsv(path, options & 1);
        if (csv.channels < 1 || csv.values.size() != csv.rows() * (size_t)csv.channels ||
            csv.text.size() != csv.values.size())
            rvfuzz::fail("signal CSV: values are not rows x channels", rvfuzz::asText(data + 1, size - 1));
        const int keep = std::min((options >> 1) & 3, csv.channels - 1);
        const int d = 1 + 2 * ((options >> 3) & 3);
        if ((size_t)d > csv.rows()) return 0;  // the tool refuses a window longer than the signal
        cv::Mat filtered;
        cv::epf::edgePreservingFilter(epf_tool::channelsFrom(csv, keep), filtered, d, 20.0);
        if ((int)filtered.total() != (int)csv.rows() || filtered.channels() != csv.channels - keep ||
            !cv::checkRange(filtered))
            rvfuzz::fail("signal CSV: filtered signal has another size or a non-finite value",
                         rvfuzz::asText(data + 1, size - 1));
    } catch (const rv::cli::BadInput&) {
    } catch (const cv::Exception&) {}
    return 0;
}

// The 1-D signal CSV files of epf_denoise_csv: one row per sample, one comma-separated number per channel, an
// optional header line. In a header of its own so the fuzz target (fuzz/fuzz_epf_signal_csv.cpp) reads files with
// the tool's very reader.
#ifndef EPF_TOOLS_SIGNAL_CSV_HPP
#define EPF_TOOLS_SIGNAL_CSV_HPP

#include "tool_cli.hpp"

#include <fstream>
#include <sstream>

namespace epf_tool {

/** The parsed file: optional header line and rows x channels values. */
struct CsvSignal {
    std::string header;
    int channels = 0;
    std::vector<double> values;     // row-major, rows() x channels
    std::vector<std::string> text;  // the same fields as written in the file (kept columns are copied)
    size_t rows() const { return channels ? values.size() / size_t(channels) : 0; }
};

inline std::string trimmed(const std::string& s) {
    const size_t a = s.find_first_not_of(" \t\r");
    if (a == std::string::npos) return "";
    const size_t b = s.find_last_not_of(" \t\r");
    return s.substr(a, b - a + 1);
}

inline std::vector<std::string> splitFields(const std::string& line) {
    std::vector<std::string> fields;
    std::stringstream ss(line);
    std::string f;
    while (std::getline(ss, f, ',')) fields.push_back(trimmed(f));
    if (!line.empty() && line.back() == ',') fields.push_back("");  // "1,2," has an empty third field
    return fields;
}

inline double parseField(const std::string& field, const std::string& where, size_t column) {
    const std::string at = where + ": column " + std::to_string(column + 1);
    if (field.empty()) throw BadInput{at + ": empty value"};
    char* end = nullptr;
    const double v = std::strtod(field.c_str(), &end);
    if (*end != '\0') throw BadInput{at + ": '" + field + "' is not a number"};
    if (!std::isfinite(v)) throw BadInput{at + ": '" + field + "' is not finite"};
    return v;
}

/** The one CSV reader of the 1-D signal files (epf_denoise_csv; fuzzed by fuzz/fuzz_epf_signal_csv.cpp): header (optional), then rows of equally many numbers. */
inline CsvSignal readCsv(const std::string& path, bool hasHeader) {
    std::ifstream in(path);
    if (!in) throw BadInput{"cannot open --in file '" + path + "'"};
    CsvSignal csv;
    std::string line;
    size_t lineNo = 0;
    bool headerPending = hasHeader;
    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (trimmed(line).empty()) continue;
        if (headerPending) {
            csv.header = line;
            headerPending = false;
            continue;
        }
        const std::string where = path + ":" + std::to_string(lineNo);
        const std::vector<std::string> fields = splitFields(line);
        if (csv.channels == 0) csv.channels = int(fields.size());
        if (int(fields.size()) != csv.channels)
            throw BadInput{where + ": " + std::to_string(fields.size()) + " values, expected " +
                           std::to_string(csv.channels) + " like the first data row (ragged row)"};
        for (size_t c = 0; c < fields.size(); ++c) csv.values.push_back(parseField(fields[c], where, c));
        csv.text.insert(csv.text.end(), fields.begin(), fields.end());
    }
    if (in.bad()) throw BadInput{"error reading --in file '" + path + "'"};
    if (csv.rows() == 0) throw BadInput{path + ": no data rows"};
    if (csv.channels > CV_CN_MAX)
        throw BadInput{path + ": " + std::to_string(csv.channels) + " columns, at most " + std::to_string(CV_CN_MAX)};
    return csv;
}

/** Columns [first, channels) of the file as one 1 x rows signal with that many channels. */
inline cv::Mat channelsFrom(const CsvSignal& csv, int first) {
    const int cn = csv.channels - first;
    cv::Mat signal(1, int(csv.rows()), CV_MAKETYPE(CV_64F, cn));
    double* s = signal.ptr<double>();
    for (size_t r = 0; r < csv.rows(); ++r)
        for (int c = 0; c < cn; ++c)
            s[r * size_t(cn) + size_t(c)] = csv.values[r * size_t(csv.channels) + size_t(first + c)];
    return signal;
}

}  // namespace epf_tool

#endif

// Small helpers shared by the bench/ programs: command-line options, Markdown tables, machine line,
// timing. Bench programs print Markdown so their output can be pasted into doc/benchmarks.md.
#ifndef EPF_BENCH_UTIL_HPP
#define EPF_BENCH_UTIL_HPP

#include <map>
#include <string>
#include <vector>
#include <opencv2/core.hpp>
#include "robovision/cli.hpp"

#include <functional>
#include <iosfwd>

namespace epf_bench {

/** Bad command line: runMain() prints the message on one line and exits 2 (rv::cli::BadInput). */
using UsageError = rv::cli::BadInput;

/** "--key value" and "--flag" options of a bench program, on the project's one command-line helper. */
class Options : public rv::cli::Args {
public:
    Options(int argc, char** argv, const std::vector<std::string>& valueKeys, const std::vector<std::string>& flagKeys)
        : Args(fromNames(argc, argv, valueKeys, flagKeys)) {}
    std::string str(const std::string& key, const std::string& fallback) const { return Args::str(key, fallback); }
    int integer(const std::string& key, int fallback) const { return int(Args::integer(key, fallback)); }
    /** Comma-separated integers, e.g. "3,5,9". */
    std::vector<int> intList(const std::string& key, const std::vector<int>& fallback) const {
        const std::vector<long> v = integerList(key, std::vector<long>(fallback.begin(), fallback.end()));
        return std::vector<int>(v.begin(), v.end());
    }
    /** The exact command line, for the table header. */
    const std::string& command() const { return commandLine(); }
};

/** A Markdown table built row by row. */
class Table {
public:
    explicit Table(std::vector<std::string> header) : header_(std::move(header)) {}
    void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
    void print(std::ostream& out) const;

private:
    std::vector<std::string> header_;
    std::vector<std::vector<std::string>> rows_;
};

/** Fixed-point formatting: fmt(3.14159, 2) == "3.14". */
std::string fmt(double value, int decimals);

/** "Machine: nproc 2, CPU AMD EPYC, OpenCV 4.6.0" */
std::string machineLine();

/** Prints the machine line and the exact command as a Markdown preamble. */
void printPreamble(std::ostream& out, const Options& options);

/** main() of a bench program: runs run(argc, argv); a UsageError is one line on stderr and exit 2, an
    OpenCV error exit 1. */
int runMain(const char* program, int argc, char** argv, int (*run)(int, char**));

/** The speed benches' input: `dir`/fruits.jpg resized to `size` (area interpolation) with Gaussian noise of
    sigma 5 (fixed seed), 8UC3. UsageError if the image cannot be read. */
cv::Mat noisySpeedInput(const std::string& dir, cv::Size size);

/** Median wall-clock milliseconds of `runs` calls of fn (after one warm-up call). */
double medianMs(const std::function<void()>& fn, int runs);

}  // namespace epf_bench

#endif

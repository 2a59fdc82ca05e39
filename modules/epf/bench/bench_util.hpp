// Small helpers shared by the bench/ programs: command-line options, Markdown tables, machine line,
// timing. Bench programs print Markdown so their output can be pasted into doc/benchmarks.md.
#ifndef EPF_BENCH_UTIL_HPP
#define EPF_BENCH_UTIL_HPP

#include <map>
#include <string>
#include <vector>
#include <opencv2/core.hpp>

#include <functional>
#include <iosfwd>

namespace epf_bench {

/** Thrown for a bad command line; main() prints the message on one line and exits 2. */
struct UsageError {
    std::string message;
};

/** "--key value" and "--flag" options. Every key must be declared; unknown ones are a UsageError. */
class Options {
public:
    Options(int argc, char** argv, const std::vector<std::string>& valueKeys,
            const std::vector<std::string>& flagKeys);
    bool flag(const std::string& key) const;
    bool has(const std::string& key) const;
    std::string str(const std::string& key, const std::string& fallback) const;
    int integer(const std::string& key, int fallback) const;
    double real(const std::string& key, double fallback) const;
    /** Comma-separated integers, e.g. "3,5,9". */
    std::vector<int> intList(const std::string& key, const std::vector<int>& fallback) const;
    std::vector<double> realList(const std::string& key, const std::vector<double>& fallback) const;
    /** The exact command line, for the table header. */
    const std::string& command() const { return command_; }

private:
    std::map<std::string, std::string> values_;
    std::map<std::string, bool> flags_;
    std::string command_;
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

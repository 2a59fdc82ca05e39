// Shared by the libFuzzer targets: the input as text, and the rule every target checks: bad input may only
// raise cv::Exception (a clear error), never crash, hang, leak or trip a sanitizer.
#ifndef RV_FUZZ_UTIL_HPP
#define RV_FUZZ_UTIL_HPP

#include <opencv2/core.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <sys/stat.h>
#include <fstream>
#include <string>
#include <vector>

#include <stdlib.h>
#include <unistd.h>

namespace rvfuzz {

inline std::string asText(const uint8_t* data, size_t size) { return std::string((const char*)data, size); }

/** Stops the run with a report, as a sanitizer would: a wrong answer is a finding like a crash. */
[[noreturn]] inline void fail(const char* what, const std::string& detail) {
    std::fprintf(stderr, "FUZZ CHECK FAILED: %s\n%s\n", what, detail.c_str());
    std::abort();
}

/** Runs @p body; a cv::Exception is the expected answer to bad input and ends the case quietly. */
template <class Body>
int expectOnlyCvErrors(Body body) {
    try {
        body();
    } catch (const cv::Exception&) {}
    return 0;
}

/** The private folder of this process (mkdtemp under $TMPDIR or /tmp), removed at exit: readers that take a
path read the fuzz input from a file in it. */
inline const std::string& scratchDir() {
    // never destroyed: the exit handler below runs after the destructors of statics constructed before it
    static const std::string& dir = *new std::string([] {
        const char* tmp = std::getenv("TMPDIR");
        std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/rvfuzz-XXXXXX";
        if (!mkdtemp(&pattern[0])) fail("scratch folder", "mkdtemp failed for " + pattern);
        std::atexit([] { std::system(("rm -rf '" + scratchDir() + "'").c_str()); });
        return pattern;
    }());
    return dir;
}

/** Writes @p bytes to scratchDir()/@p name (sub-folders of name are created) and returns the path. */
inline std::string writeScratchFile(const std::string& name, const std::string& bytes) {
    const std::string path = scratchDir() + "/" + name;
    for (size_t slash = name.find('/'); slash != std::string::npos; slash = name.find('/', slash + 1))
        ::mkdir((scratchDir() + "/" + name.substr(0, slash)).c_str(), 0700);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), (std::streamsize)bytes.size());
    if (!out) fail("scratch file", "cannot write " + path);
    return path;
}

/** Removes scratchDir()/@p name if it exists (a file of an earlier input that this one does not have). */
inline void removeScratchFile(const std::string& name) { std::remove((scratchDir() + "/" + name).c_str()); }

/** The input cut at every line that is exactly @p separator ("\n" ends the separator line); a short input gives
fewer parts. Targets that fill several files from one input use it (the seed corpus joins real files so). */
inline std::vector<std::string> splitSections(const std::string& text, const std::string& separator) {
    std::vector<std::string> parts(1);
    size_t begin = 0;
    while (begin <= text.size()) {
        size_t end = text.find('\n', begin);
        const bool last = end == std::string::npos;
        const std::string line = text.substr(begin, last ? std::string::npos : end - begin);
        if (line == separator)
            parts.emplace_back();
        else
            parts.back() += line + (last ? "" : "\n");
        if (last) break;
        begin = end + 1;
    }
    return parts;
}

/** Reads typed values off the front of the input (zero once it is used up): targets decode their parameters
with it, the remaining bytes are the data. */
class ByteReader {
public:
    ByteReader(const uint8_t* data, size_t size) : data_(data), size_(size) {}
    uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
    /** An integer in [lo, hi] (inclusive). */
    int range(int lo, int hi) { return lo + (int)(word() % (uint32_t)(hi - lo + 1)); }
    /** A double from 8 raw bytes: any bit pattern, NaN and infinities included. */
    double anyDouble() {
        uint64_t bits = 0;
        for (int i = 0; i < 8; ++i) bits = (bits << 8) | byte();
        double v;
        std::memcpy(&v, &bits, sizeof v);
        return v;
    }
    size_t remaining() const { return size_ - std::min(pos_, size_); }
    const uint8_t* rest() const { return data_ + std::min(pos_, size_); }

private:
    uint32_t word() {
        return (uint32_t)byte() | (uint32_t)byte() << 8 | (uint32_t)byte() << 16 | (uint32_t)byte() << 24;
    }
    const uint8_t* data_;
    size_t size_;
    size_t pos_ = 0;
};

}  // namespace rvfuzz

#endif

// Shared by the libFuzzer targets: the input as text, and the rule every target checks: bad input may only
// raise cv::Exception (a clear error), never crash, hang, leak or trip a sanitizer.
#ifndef RV_FUZZ_UTIL_HPP
#define RV_FUZZ_UTIL_HPP

#include <opencv2/core.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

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

}  // namespace rvfuzz

#endif

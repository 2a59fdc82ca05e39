// Symbolic-layer rules YAML (SymbolicRules::parse): any text either parses or raises cv::Exception.
#include "fuzz_util.hpp"

#include <opencv2/sec.hpp>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return rvfuzz::expectOnlyCvErrors([&] { cv::sec::SymbolicRules::parse(rvfuzz::asText(data, size), "fuzz"); });
}

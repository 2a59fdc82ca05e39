// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The one "expect a cv::Exception naming X" helper of every test suite (issue #15). Header-only, internal (not
// installed); it needs only GoogleTest as both opencv_ts builds provide it (this repository's modules/ts and
// OpenCV's real one inside an OpenCV source tree), so it is included after "opencv2/ts.hpp".
#ifndef ROBOVISION_TEST_CV_ERROR_HPP
#define ROBOVISION_TEST_CV_ERROR_HPP

#include "opencv2/ts.hpp"

#include <functional>
#include <string>

namespace rv {
namespace test {

/** Error code argument of throwsCvErrorNaming() meaning "any code". */
constexpr int kAnyErrorCode = 1 << 30;

/** The message (`cv::Exception::err`) of the cv::Exception that @p f throws; "" when @p f returns normally.
 *  Exceptions of other types propagate, so the test that called it fails with them. */
inline std::string cvErrorMessage(const std::function<void()>& f) {
    try {
        f();
    } catch (const cv::Exception& e) {
        return e.err;
    }
    return "";
}

/** Success when @p f throws a cv::Exception whose message contains @p needle (the parameter, key, file or value
 *  the error must name) and, unless @p code is kAnyErrorCode, has that error code. The failure message says
 *  what happened instead. Use: `EXPECT_TRUE(throwsCvErrorNaming([&] { readThing(path); }, path));` */
inline ::testing::AssertionResult throwsCvErrorNaming(const std::function<void()>& f, const std::string& needle,
                                                      int code = kAnyErrorCode) {
    try {
        f();
    } catch (const cv::Exception& e) {
        if (e.err.find(needle) == std::string::npos)
            return ::testing::AssertionFailure() << "the cv::Exception does not name '" << needle << "': " << e.err;
        if (code != kAnyErrorCode && e.code != code)
            return ::testing::AssertionFailure() << "error code " << e.code << ", expected " << code << ": " << e.err;
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << "no cv::Exception; expected one naming '" << needle << "'";
}

}  // namespace test
}  // namespace rv

#endif

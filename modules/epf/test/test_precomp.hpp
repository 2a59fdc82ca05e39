#ifndef OPENCV_EPF_TEST_PRECOMP_HPP
#define OPENCV_EPF_TEST_PRECOMP_HPP

#include "opencv2/ts.hpp"
#include "opencv2/epf.hpp"
#include "robovision/test/cv_error.hpp"

#include <sstream>

// Fallbacks for OpenCV's real opencv_ts (4.6): EXPECT_MAT_NEAR is defined only by its cuda_test.hpp,
// and its bundled GoogleTest predates GTEST_SKIP; there a test skips by throwing SkipTestException,
// which OpenCV's TEST body catches and prints as "[     SKIP ]".
#ifndef EXPECT_MAT_NEAR
#define EXPECT_MAT_NEAR(m1, m2, eps) EXPECT_LE(cvtest::norm(m1, m2, cv::NORM_INF), (double)(eps))
#endif
#ifndef GTEST_SKIP
namespace opencv_test {
/** Collects the message streamed after GTEST_SKIP(). */
struct SkipMessage {
    std::ostringstream text;
    template <typename T>
    SkipMessage& operator<<(const T& v) {
        text << v;
        return *this;
    }
};
/** `SkipThrower() = SkipMessage() << ...` throws once the whole message is streamed. */
struct SkipThrower {
    void operator=(const SkipMessage& m) const { throw cvtest::SkipTestException(m.text.str()); }
};
}  // namespace opencv_test
#define GTEST_SKIP() return ::opencv_test::SkipThrower() = ::opencv_test::SkipMessage()
#endif

namespace opencv_test {
using rv::test::throwsCvErrorNaming;
}  // namespace opencv_test

#endif

// Standalone subset of OpenCV's opencv_ts (accuracy tests), built on GoogleTest.
//
// Test files include "opencv2/ts.hpp" and are written exactly as in OpenCV contrib:
//   namespace opencv_test { namespace { TEST(Module_Concept, case) { ... } } }
//   CV_TEST_MAIN("")
// so that the same files compile against OpenCV's own opencv_ts inside an OpenCV tree.
// Provided here: the opencv_test namespace with cv and gtest names, CV_TEST_MAIN, cvtest::findDataFile,
// cvtest::TS::ptr()->get_data_path(), cvtest::norm, theRNG seeding.
// Test data are looked up in $OPENCV_TEST_DATA_PATH, defaulting to the repository's data/ folder.
// As strict as the real one where it matters: unqualified norm, add, ... inside opencv_test do not compile
// (the same guard symbols), EXPECT_MAT_NEAR is not defined (the real ts.hpp has it only in cuda_test.hpp) and
// opencv2/ts/ts_perf.hpp must come after opencv2/ts.hpp, so a test that builds here builds in OpenCV's tree.
#ifndef OPENCV_TS_COMPAT_HPP
#define OPENCV_TS_COMPAT_HPP

#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <gtest/gtest.h>

#include <string>
#include <tuple>
#include <vector>

namespace cvtest {

/** Minimal test system object: gives the data folder like OpenCV's cvtest::TS. */
class TS {
public:
    static TS* ptr();
    /** Data folder with a trailing '/': $OPENCV_TEST_DATA_PATH or the compiled-in default. */
    std::string get_data_path() const;
};

/** Full path of a file below the test data folder; throws (fails the test) if required and missing. */
std::string findDataFile(const std::string& relative_path, bool required = true);

/** cv::norm that also accepts n-D and multi-channel arrays of different depth (converted to double). */
double norm(cv::InputArray src1, cv::InputArray src2, int normType);
double norm(cv::InputArray src, int normType);

/** Initialises the test system: seeds cv::theRNG() and reads data path options. Used by CV_TEST_MAIN. */
void testSetUp();
/** Runs cv::parallel_for_ on std::thread workers instead of TBB, so ThreadSanitizer sees their synchronisation;
testSetUp() calls it in a ThreadSanitizer build (at least two workers, so the parallel paths are exercised). */
void useInstrumentedParallelBackend();
void parseCustomOptions(int argc, char** argv);

}  // namespace cvtest

namespace opencv_test {
using namespace cv;
using namespace cvtest;
using namespace testing;
using std::get;
using std::make_tuple;
using std::string;
using std::tuple;
using std::vector;

// OpenCV's real ts.hpp hides these cv:: names inside opencv_test (they collide with cvtest:: ones), so a test
// must write cv::norm or cvtest::norm; the same guards here make the standalone build refuse what it refuses.
#define CVTEST_GUARD_SYMBOL(name)                                    \
    class required_namespace_specificatin_here_for_symbol_##name {}; \
    using name = required_namespace_specificatin_here_for_symbol_##name;
CVTEST_GUARD_SYMBOL(norm)
CVTEST_GUARD_SYMBOL(add)
CVTEST_GUARD_SYMBOL(multiply)
CVTEST_GUARD_SYMBOL(divide)
CVTEST_GUARD_SYMBOL(transpose)
CVTEST_GUARD_SYMBOL(copyMakeBorder)
CVTEST_GUARD_SYMBOL(filter2D)
CVTEST_GUARD_SYMBOL(compare)
CVTEST_GUARD_SYMBOL(minMaxIdx)
CVTEST_GUARD_SYMBOL(threshold)
}  // namespace opencv_test

#define CV_TEST_MAIN(resourcesdir, ...)                                    \
    int main(int argc, char** argv) {                                      \
        ::testing::InitGoogleTest(&argc, argv);                            \
        ::cvtest::parseCustomOptions(argc, argv);                          \
        __VA_ARGS__;                                                       \
        ::testing::AddGlobalTestEnvironment(new ::testing::Environment()); \
        ::cvtest::testSetUp();                                             \
        return RUN_ALL_TESTS();                                            \
    }

#endif

// Splitting a segment that holds two objects of the last frame, on constructed images.
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

using namespace cv::secperc;

cv::Vec3f chromaOf(const cv::Vec3b& c) {
    const float s = float(c[0] + c[1] + c[2]);
    return cv::Vec3f(c[0] / s, c[1] / s, c[2] / s);
}

struct Merged {
    cv::Mat segments = cv::Mat(20, 20, CV_32S, cv::Scalar(5));
    cv::Mat colour = cv::Mat(20, 20, CV_8UC3, cv::Scalar(200, 60, 40));
    cv::Mat previous = cv::Mat(20, 20, CV_32S, cv::Scalar(1 + 3));
    std::map<int, cv::Vec3f> chroma;
    Merged() {
        // the right half was object 4, of another colour; one column of it is now in shadow (same chroma)
        colour.colRange(10, 20).setTo(cv::Scalar(60, 180, 40));
        colour.col(15).setTo(cv::Scalar(30, 90, 20));
        previous.colRange(10, 20).setTo(1 + 4);
        chroma[3] = chromaOf(cv::Vec3b(200, 60, 40));
        chroma[4] = chromaOf(cv::Vec3b(60, 180, 40));
    }
};

TEST(Secperc_ObjectSplit, segment_of_two_last_frame_objects_is_split_by_chromaticity) {
    Merged m;
    m.segments.row(0).setTo(0);  // unlabelled pixels stay 0
    EXPECT_EQ(splitMergedObjects(m.segments, m.colour, m.previous, m.chroma), 1);
    EXPECT_EQ(m.segments.at<int>(0, 3), 0);
    // away from the colour edge (the 5x5 blur mixes 2 columns each side) the halves are exact
    for (int v = 1; v < 20; ++v)
        for (int u = 0; u < 20; ++u) {
            if (std::abs(u - 9.5) < 3) continue;
            EXPECT_EQ(m.segments.at<int>(v, u), u < 10 ? 5 : 6) << u << "," << v;
        }
}

TEST(Secperc_ObjectSplit, no_split_without_two_distinct_objects) {
    Merged one;
    one.previous.setTo(1 + 3);  // the segment held one object only
    cv::Mat before = one.segments.clone();
    EXPECT_EQ(splitMergedObjects(one.segments, one.colour, one.previous, one.chroma), 0);
    EXPECT_EQ(cv::norm(one.segments, before, cv::NORM_INF), 0);
    Merged alike;
    alike.chroma[4] = alike.chroma[3] + cv::Vec3f(0.002f, -0.002f, 0);  // cannot be told apart
    EXPECT_EQ(splitMergedObjects(alike.segments, alike.colour, alike.previous, alike.chroma), 0);
    Merged small;
    small.previous.setTo(1 + 3);
    small.previous.colRange(17, 20).setTo(1 + 4);  // object 4 held 15 % of the segment (< minShare 20 %)
    EXPECT_EQ(splitMergedObjects(small.segments, small.colour, small.previous, small.chroma), 0);
    Merged unknown;
    unknown.chroma.erase(4);  // not a tracked object (the table, the hand)
    EXPECT_EQ(splitMergedObjects(unknown.segments, unknown.colour, unknown.previous, unknown.chroma), 0);
}

TEST(Secperc_ObjectSplit, rejects_bad_input) {
    Merged m;
    cv::Mat wrong = m.previous.rowRange(0, 10).clone();
    EXPECT_TRUE(throwsCvErrorNaming([&] { splitMergedObjects(m.segments, m.colour, wrong, m.chroma); }, "differ"));
    cv::Mat grey(20, 20, CV_8UC1);
    EXPECT_TRUE(throwsCvErrorNaming([&] { splitMergedObjects(m.segments, grey, m.previous, m.chroma); }, "colour"));
    ObjectSplitParams even;
    even.blur = 4;
    EXPECT_TRUE(
        throwsCvErrorNaming([&] { splitMergedObjects(m.segments, m.colour, m.previous, m.chroma, even); }, "blur"));
}

}  // namespace
}  // namespace opencv_test

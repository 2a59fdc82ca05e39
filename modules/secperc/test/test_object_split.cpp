// Splitting a segment that holds two objects of the last frame, on constructed images.
#include "test_precomp.hpp"
#include <set>
#include "robovision/random_draws.hpp"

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

/** Plain reference: the segment labels holding >= minShare each of two or more tracked objects of distinct
    chromaticity, counted pixel by pixel in maps. */
std::set<int> referenceMerged(const cv::Mat& segments, const cv::Mat& previous, const std::map<int, cv::Vec3f>& chroma,
                              const ObjectSplitParams& p) {
    std::map<int, long> size;
    std::map<int, std::map<int, long>> covered;
    for (int v = 0; v < segments.rows; ++v)
        for (int u = 0; u < segments.cols; ++u) {
            const int s = segments.at<int>(v, u), o = previous.at<int>(v, u) - 1;
            if (s <= 0) continue;
            ++size[s];
            if (chroma.count(o)) ++covered[s][o];
        }
    std::set<int> merged;
    for (const auto& c : covered) {
        std::vector<int> objects;
        for (const auto& o : c.second)
            if (o.second >= p.minShare * size[c.first]) objects.push_back(o.first);
        bool distinct = objects.size() >= 2;
        for (size_t i = 0; i < objects.size(); ++i)
            for (size_t j = i + 1; j < objects.size(); ++j)
                distinct = distinct && cv::norm(chroma.at(objects[i]) - chroma.at(objects[j])) >= p.minChromaGap;
        if (distinct) merged.insert(c.first);
    }
    return merged;
}

TEST(Secperc_ObjectSplit, dense_counts_split_the_segments_a_plain_count_finds) {
    cv::RNG rng(7);
    size_t splitSegments = 0;
    for (int trial = 0; trial < 20; ++trial) {
        SCOPED_TRACE(trial);
        // blocks of segments (labels 0..6, sparse ids up to 40) over blocks of last-frame objects (ids 0..5)
        cv::Mat segments(48, 64, CV_32S), previous(48, 64, CV_32S), colour(48, 64, CV_8UC3);
        for (int v = 0; v < 48; v += 8)
            for (int u = 0; u < 64; u += 8) {
                segments(cv::Rect(u, v, 8, 8)).setTo(rng.uniform(0, 7) * (trial % 2 ? 6 : 1));
                previous(cv::Rect(u, v, 8, 8)).setTo(rng.uniform(0, 7));
            }
        rng.fill(colour, cv::RNG::UNIFORM, 20, 240);
        std::map<int, cv::Vec3f> chroma;
        for (int id = 0; id < 6; ++id)
            if (rng.uniform(0, 4))
                chroma[id] = rv::uniformVec(rng, cv::Vec3f(0.1f, 0.1f, 0.2f), cv::Vec3f(0.5f, 0.5f, 0.2f));
        const ObjectSplitParams params;
        const std::set<int> expected = referenceMerged(segments, previous, chroma, params);
        splitSegments += expected.size();
        cv::Mat split = segments.clone();
        EXPECT_EQ(splitMergedObjects(split, colour, previous, chroma, params), (int)expected.size());
        for (int v = 0; v < 48; ++v)
            for (int u = 0; u < 64; ++u) {
                const int s = segments.at<int>(v, u);
                if (!expected.count(s)) ASSERT_EQ(split.at<int>(v, u), s) << u << "," << v;
            }
    }
    EXPECT_GT(splitSegments, 20u);  // the draws do hold merged segments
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
    // the counts are dense: labels are bounded
    cv::Mat huge = m.segments.clone();
    huge.at<int>(3, 3) = kMaxSplitLabel + 1;
    EXPECT_TRUE(throwsCvErrorNaming([&] { splitMergedObjects(huge, m.colour, m.previous, m.chroma); }, "segments"));
    cv::Mat hugePrevious = m.previous.clone();
    hugePrevious.at<int>(0, 0) = kMaxSplitLabel + 1;
    EXPECT_TRUE(throwsCvErrorNaming([&] { splitMergedObjects(m.segments, m.colour, hugePrevious, m.chroma); },
                                    "previousObjects"));
}

}  // namespace
}  // namespace opencv_test

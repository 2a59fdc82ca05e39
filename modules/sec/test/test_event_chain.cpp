// SEC short form (Fig. 3.5) and Enriched SEC (Eq. 3.2-3.5).
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

using namespace cv::sec;

TEST(Sec_EventChain, push_example_short_form) {
    // Fig. 3.5: support, main, hand. The hand touches main in keyframe 2 only: "main - hand: N T N".
    SemanticEventChain chain({"support", "main", "hand"});
    SemanticEventMatrix k1(3);
    k1.set(0, 1, REL_TOUCHING);
    SemanticEventMatrix k2 = k1;
    k2.set(1, 2, REL_TOUCHING);
    chain.append(k1, 0);
    chain.append(k2, 10);
    chain.append(k1, 25);
    EXPECT_EQ(3, chain.length());
    EXPECT_EQ(10, chain.keyframe(1));
    EXPECT_EQ(2, chain.relationChanges());
    ASSERT_EQ(1u, chain.shortForm().size());
    EXPECT_EQ("main - hand: N T N", chain.shortForm()[0]);
}

TEST(Sec_EventChain, rejects_wrong_size_and_order) {
    SemanticEventChain chain({"a", "b"});
    chain.append(SemanticEventMatrix(2), 5);
    EXPECT_THROW(chain.append(SemanticEventMatrix(3), 6), cv::Exception);
    EXPECT_THROW(chain.append(SemanticEventMatrix(2), 5), cv::Exception);
    EXPECT_THROW(chain.sem(1), cv::Exception);
}

TEST(Sec_EnrichedSEC, equation_3_2_mirrors_vectors) {
    // Eq. 3.2: (0,1) = (T, (0,0,1)) and (1,0) = (T, (0,0,-1)); (1,2) = (N, (-0.71, 0, 0.71)).
    EnrichedSemanticEventMatrix k(3, 8);
    k.set(0, 1, REL_TOUCHING, {cv::Vec3d(0, 0, 1)});
    double h = std::sqrt(0.5);
    k.set(1, 2, REL_NOT_TOUCHING, {cv::Vec3d(-h, 0, h)});
    EXPECT_EQ(REL_TOUCHING, k.at(1, 0).relation);
    EXPECT_EQ(cv::Vec3d(0, 0, -1), k.at(1, 0).directions[0]);
    EXPECT_NEAR(-h, k.at(2, 1).directions[0][2], 1e-12);
    EXPECT_EQ(REL_TOUCHING, k.sem().at(0, 1));
}

TEST(Sec_EnrichedSEC, rejects_non_unit_and_too_many_vectors) {
    EnrichedSemanticEventMatrix k(2, 2);
    std::string msg = cvErrorMessage([&] { k.set(0, 1, REL_TOUCHING, {cv::Vec3d(0, 0, 2)}); });
    EXPECT_NE(std::string::npos, msg.find("unit"));
    std::vector<cv::Vec3d> three(3, cv::Vec3d(1, 0, 0));
    msg = cvErrorMessage([&] { k.set(0, 1, REL_TOUCHING, three); });
    EXPECT_NE(std::string::npos, msg.find("k = 2"));
    EXPECT_THROW(k.set(0, 0, REL_TOUCHING), cv::Exception);
}

TEST(Sec_EnrichedSEC, chain_gives_the_plain_short_form) {
    EnrichedSemanticEventChain chain({"support", "main", "hand"});
    EnrichedSemanticEventMatrix k1(3), k2(3);
    k1.set(0, 1, REL_TOUCHING, {cv::Vec3d(0, 0, 1)});
    k2.set(0, 1, REL_TOUCHING, {cv::Vec3d(0, 0, 1)});
    k2.set(1, 2, REL_TOUCHING, {cv::Vec3d(1, 0, 0)});
    chain.append(k1, 0);
    chain.append(k2, 4);
    chain.append(k1, 9);
    EXPECT_EQ(std::vector<std::string>{"main - hand: N T N"}, chain.plain().shortForm());
    EXPECT_EQ(cv::Vec3d(-1, 0, 0), chain.matrix(1).at(2, 1).directions[0]);
    EXPECT_THROW(chain.append(k1, 9), cv::Exception);
    EXPECT_THROW(chain.append(EnrichedSemanticEventMatrix(2), 12), cv::Exception);
}

}  // namespace
}  // namespace opencv_test

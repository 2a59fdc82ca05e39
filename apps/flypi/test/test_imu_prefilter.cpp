// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// ImuPrefilter: causal (never reads ahead), the stated lag, keeps a constant signal and a step, removes a spike.
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

cv::omnidata::ImuSample sample(double t, double accX) {
    cv::omnidata::ImuSample s;
    s.t = t;
    s.acc = cv::Vec3d(accX, 0, 9.81);
    return s;
}

std::vector<cv::omnidata::ImuSample> runFilter(ImuPrefilter& f, const std::vector<double>& accX) {
    std::vector<cv::omnidata::ImuSample> out;
    for (size_t i = 0; i < accX.size(); ++i)
        if (f.push(sample(0.005 * i, accX[i]))) out.push_back(f.output());
    return out;
}

TEST(FlyPi_ImuPrefilter, causal_with_the_stated_lag) {
    ImuPrefilterOptions o;
    o.delaySamples = 2;
    std::vector<double> a(60, 0.0), b = a;
    for (int i = 40; i < 60; ++i) b[i] = 5.0;  // the two signals differ only from sample 40 on
    ImuPrefilter fa(o), fb(o);
    const auto ya = runFilter(fa, a), yb = runFilter(fb, b);
    ASSERT_EQ(ya.size(), 58u);  // the first two samples only enter the window
    EXPECT_NEAR(fa.latencySeconds(200), 0.010, 1e-12);
    for (size_t k = 0; k < ya.size(); ++k) {
        EXPECT_NEAR(ya[k].t, 0.005 * k, 1e-12);  // output k stands for input k
        // outputs up to input 39 were computed before sample 40 arrived: identical
        if (k + o.delaySamples < 40) EXPECT_EQ(ya[k].acc[0], yb[k].acc[0]) << k;
    }
}

TEST(FlyPi_ImuPrefilter, keeps_constant_and_step_removes_spike) {
    ImuPrefilter f;
    std::vector<double> x(80, 1.0);
    for (int i = 40; i < 80; ++i) x[i] = 3.0;  // a step (edge) of 2 m/s^2
    x[25] = 8.0;                               // an impulse
    const auto y = runFilter(f, x);
    ASSERT_EQ(y.size(), x.size());
    EXPECT_NEAR(y[10].acc[0], 1.0, 1e-9);
    EXPECT_NEAR(y[25].acc[0], 1.0, 0.5) << "the spike is suppressed";
    EXPECT_NEAR(y[70].acc[0], 3.0, 1e-9) << "the step is kept";
    EXPECT_NEAR(y[10].acc[2], 9.81, 1e-9);
}

TEST(FlyPi_ImuPrefilter, disabled_passes_through_and_bad_input) {
    ImuPrefilterOptions o;
    o.enabled = false;
    ImuPrefilter f(o);
    ASSERT_TRUE(f.push(sample(0, 7)));
    EXPECT_EQ(f.output().acc[0], 7.0);
    EXPECT_EQ(f.latencySeconds(200), 0.0);
    EXPECT_THROW(f.push(sample(0, 7)), cv::Exception);  // time does not increase
    EXPECT_THROW(f.push(sample(1, std::nan(""))), cv::Exception);
    o = ImuPrefilterOptions();
    o.window = 4;
    EXPECT_THROW(ImuPrefilter g(o), cv::Exception);
    o = ImuPrefilterOptions();
    o.delaySamples = o.history;
    EXPECT_THROW(ImuPrefilter g(o), cv::Exception);
    o = ImuPrefilterOptions();
    o.accThreshold = 0;
    EXPECT_THROW(ImuPrefilter g(o), cv::Exception);
}

}  // namespace
}  // namespace opencv_test

// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Unit tests of SensorSync: topics arriving out of order with each other come out in one time order.
#include "rv_ros/sensor_sync.hpp"

#include "opencv2/ts.hpp"

#include <limits>

namespace opencv_test {
namespace {

using namespace rv::ros_bridge;

SensorEvent imuAt(double t) {
    SensorEvent e;
    e.stream = SensorEvent::IMU;
    e.t = e.imu.t = t;
    return e;
}

SensorEvent imageAt(double t) {
    SensorEvent e;
    e.stream = SensorEvent::IMAGE;
    e.t = t;
    e.image = Mat(2, 2, CV_8UC1, Scalar(1));
    return e;
}

SensorEvent wheelsAt(double t) {
    SensorEvent e;
    e.stream = SensorEvent::WHEELS;
    e.t = e.wheels.t = t;
    return e;
}

std::string order(const std::vector<SensorEvent>& events) {
    std::string s;
    for (const SensorEvent& e : events)
        s += format("%s%.2f ", e.stream == SensorEvent::IMAGE ? "C" : e.stream == SensorEvent::IMU ? "I" : "W", e.t);
    return s;
}

const std::vector<SensorEvent::Stream> kFlyPi = {SensorEvent::IMU, SensorEvent::IMAGE};
const std::vector<SensorEvent::Stream> kWheelPi = {SensorEvent::IMU, SensorEvent::WHEELS, SensorEvent::IMAGE};

TEST(Ros_SensorSync, an_image_waits_for_the_imu_up_to_its_time) {
    SensorSync sync(kFlyPi);
    std::string released;
    ASSERT_TRUE(sync.push(imageAt(0.10)));  // the image topic is ahead of the IMU topic
    EXPECT_EQ("", order(sync.pop()));       // no IMU yet: it may still send samples up to 0.10
    ASSERT_TRUE(sync.push(imuAt(0.05)));
    released += order(sync.pop());
    EXPECT_EQ("I0.05 ", released);  // nothing older can come from the image stream
    ASSERT_TRUE(sync.push(imuAt(0.10)));
    released += order(sync.pop());
    EXPECT_EQ("I0.05 I0.10 C0.10 ", released);
    EXPECT_EQ(0u, sync.pending());
}

TEST(Ros_SensorSync, three_streams_come_out_in_time_order) {
    SensorSync sync(kWheelPi);
    std::string released;
    const SensorEvent in[] = {imuAt(0.00), wheelsAt(0.00), imageAt(0.00),  imuAt(0.02),
                              imuAt(0.04), imageAt(0.033), wheelsAt(0.05), imuAt(0.06)};
    for (const SensorEvent& e : in) {
        ASSERT_TRUE(sync.push(e));
        released += order(sync.pop());
    }
    released += order(sync.flush());
    EXPECT_EQ("I0.00 W0.00 C0.00 I0.02 C0.03 I0.04 W0.05 I0.06 ", released);
}

TEST(Ros_SensorSync, a_stalled_stream_does_not_hold_the_others_for_ever) {
    SensorSync sync(kFlyPi, 2, 1000);
    ASSERT_TRUE(sync.push(imuAt(0.0)));
    std::vector<SensorEvent> out;
    for (int i = 1; i <= 3; ++i) {  // the IMU stops after 0.0
        ASSERT_TRUE(sync.push(imageAt(0.1 * i)));
        for (SensorEvent& e : sync.pop()) out.push_back(e);
    }
    EXPECT_EQ("I0.00 C0.10 ", order(out));  // three images pending > 2: the oldest goes
    EXPECT_EQ(2u, sync.pending());
}

TEST(Ros_SensorSync, late_or_bad_samples_are_refused) {
    SensorSync sync(kFlyPi);
    ASSERT_TRUE(sync.push(imuAt(1.0)));
    EXPECT_FALSE(sync.push(imuAt(1.0)));  // repeated
    EXPECT_FALSE(sync.push(imuAt(0.5)));  // back in time
    EXPECT_FALSE(sync.push(imageAt(std::numeric_limits<double>::quiet_NaN())));
    EXPECT_TRUE(sync.push(imageAt(0.5)));  // another stream has its own clock position
    EXPECT_EQ(3u, sync.refused());
    EXPECT_EQ("C0.50 I1.00 ", order(sync.flush()));  // flush: all that is held, in time order

    EXPECT_THROW(SensorSync(kFlyPi, 0, 10), cv::Exception);
}

}  // namespace
}  // namespace opencv_test

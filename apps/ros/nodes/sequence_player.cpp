// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// sequence_player: replays a sequence folder (omni_sim output or a recording in the same layout) as ROS topics
// with its real timing.
//   sequence_player _sequence:=DIR [_rate:=1.0] [_wait_for_subscribers:=0] [_wait_timeout:=10]
// Publishes (relative names, so one namespace per robot): omni/image_raw (sensor_msgs/Image mono8),
// imu/data_raw (sensor_msgs/Imu), wheels/joint_states (sensor_msgs/JointState, if the sequence has wheels).
// Exit codes: 0 replayed, 1 no subscriber came within the wait, 2 bad input (one line on stderr).
#include "rv_ros/image_conversion.hpp"
#include "rv_ros/imu_conversion.hpp"
#include "rv_ros/node_params.hpp"
#include "rv_ros/replay_schedule.hpp"

#include "robovision/cli.hpp"
#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <thread>

namespace {

using namespace rv::ros_bridge;
using Clock = std::chrono::steady_clock;

struct PlayerOptions {
    std::string sequence, cameraFrame, imuFrame;
    double rate = 1, waitTimeout = 10;
    int waitForSubscribers = 0;
};

PlayerOptions readOptions(const NodeParams& p) {
    PlayerOptions o;
    o.sequence = p.requiredString("sequence");
    o.rate = p.real("rate", 1.0, 1e-3, 1e3);
    o.waitForSubscribers = p.integer("wait_for_subscribers", 0, 0, 100);
    o.waitTimeout = p.real("wait_timeout", 10.0, 0.0, 3600.0);
    o.cameraFrame = p.string("camera_frame", "omni_camera");
    o.imuFrame = p.string("imu_frame", "base_link");
    return o;
}

/** The recorded streams of a sequence folder. */
struct Recording {
    cv::omnidata::OmniSequence sequence;
    std::vector<cv::omnidata::ImuSample> imu;
    std::vector<WheelSpeeds> wheels;
};

Recording load(const std::string& folder) {
    rv::cli::requireFolder("~sequence", folder);
    Recording r;
    r.sequence = cv::omnidata::OmniSequence::open(folder);
    if (!r.sequence.imuCsv.empty()) r.imu = cv::omnidata::readImuCsv(r.sequence.imuCsv);
    if (!r.sequence.wheelCsv.empty()) r.wheels = cv::omnidata::readWheelCsv(r.sequence.wheelCsv);
    return r;
}

class Player {
public:
    Player(ros::NodeHandle& nh, const PlayerOptions& o, const Recording& r) : o_(o), r_(r) {
        image_ = nh.advertise<sensor_msgs::Image>("omni/image_raw", 30);
        imu_ = nh.advertise<sensor_msgs::Imu>("imu/data_raw", 400);
        if (!r.wheels.empty()) wheels_ = nh.advertise<sensor_msgs::JointState>("wheels/joint_states", 200);
    }

    /** Waits until every topic has the wanted number of subscribers (false after the timeout). */
    bool waitForSubscribers() const {
        const auto deadline = Clock::now() + std::chrono::duration<double>(o_.waitTimeout);
        const unsigned need = (unsigned)o_.waitForSubscribers;
        while (!stopRequested() && Clock::now() < deadline) {
            const bool imagesOk = image_.getNumSubscribers() >= need;
            const bool imuOk = r_.imu.empty() || imu_.getNumSubscribers() >= need;
            const bool wheelsOk = r_.wheels.empty() || wheels_.getNumSubscribers() >= need;
            if (imagesOk && imuOk && wheelsOk) return true;
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        return need == 0;
    }

    void play(const std::vector<ReplayEvent>& events) {
        const auto start = Clock::now();
        const double t0 = events.front().t;
        for (const ReplayEvent& e : events) {
            if (stopRequested()) break;
            // Load before waiting: the publish then happens on time, not after the image read.
            sensor_msgs::Image frame;
            if (e.stream == ReplayEvent::IMAGE) frame = loadFrame(e.index);
            std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(
                                                      std::chrono::duration<double>(replayDelay(e.t, t0, o_.rate))));
            publish(e, frame);
        }
        const double wall = std::chrono::duration<double>(Clock::now() - start).count();
        // roscpp sends from its own thread: give the last messages time to leave before the process ends.
        std::this_thread::sleep_for(std::chrono::milliseconds(500));
        ROS_INFO("sequence_player: %zu images, %zu IMU and %zu wheel messages in %.2f s (rate %g)", images_, imuCount_,
                 wheelCount_, wall, o_.rate);
    }

private:
    sensor_msgs::Image loadFrame(size_t index) {
        const cv::omnidata::SequenceFrame& f = r_.sequence.frames[index];
        return toImageMsg(r_.sequence.image(index, cv::IMREAD_GRAYSCALE), ros::Time(f.t), o_.cameraFrame);
    }

    void publish(const ReplayEvent& e, const sensor_msgs::Image& frame) {
        switch (e.stream) {
            case ReplayEvent::IMAGE:
                image_.publish(frame);
                ++images_;
                break;
            case ReplayEvent::IMU:
                imu_.publish(toImuMsg(r_.imu[e.index], o_.imuFrame));
                ++imuCount_;
                break;
            case ReplayEvent::WHEELS:
                wheels_.publish(toJointStateMsg(r_.wheels[e.index]));
                ++wheelCount_;
                break;
        }
    }

    const PlayerOptions& o_;
    const Recording& r_;
    ros::Publisher image_, imu_, wheels_;
    size_t images_ = 0, imuCount_ = 0, wheelCount_ = 0;
};

int run(ros::NodeHandle& nh, ros::NodeHandle& priv) {
    const PlayerOptions o = readOptions(NodeParams(priv));
    const Recording r = load(o.sequence);
    const std::vector<ReplayEvent> events = buildReplaySchedule(r.sequence, r.imu, r.wheels);
    Player player(nh, o, r);
    if (!player.waitForSubscribers()) {
        std::cerr << "sequence_player: fewer than " << o.waitForSubscribers << " subscribers after " << o.waitTimeout
                  << " s\n";
        return rv::cli::kNoResult;
    }
    player.play(events);
    return rv::cli::kOk;
}

}  // namespace

int main(int argc, char** argv) { return runNode(argc, argv, "sequence_player", run); }

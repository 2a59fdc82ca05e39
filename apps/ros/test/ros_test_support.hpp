// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Helpers of the ROS test nodes: child processes (the nodes under test) and a message recorder.
#ifndef RV_ROS_TEST_SUPPORT_HPP
#define RV_ROS_TEST_SUPPORT_HPP

#include <ros/ros.h>

#include <chrono>
#include <cstdlib>
#include <mutex>
#include <string>
#include <vector>

namespace rv_ros_test {

/** @brief A process started with posix_spawn and stopped by its pid (SIGTERM, then SIGKILL) when it is
destroyed before it ended. */
class ChildProcess {
public:
    /** logFile: if not empty, the child's stdout and stderr go to that file (truncated). */
    explicit ChildProcess(const std::vector<std::string>& argv, const std::string& logFile = "");
    ~ChildProcess();
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;
    /** Exit code once it ended within timeoutSec, -1 if it is still running (it is then stopped), 128+N if a
    signal N ended it. */
    int wait(double timeoutSec);
    bool running();
    /** SIGTERM, then SIGKILL after 3 s: the exit code if it ended on SIGTERM, -1 if it had to be killed. */
    int terminate();

private:
    int pid_ = -1;
    int status_ = -1;
};

/** @brief The whole text of a file ("" if it cannot be read). */
std::string readText(const std::string& path);

/** @brief Path from an environment variable the CTest entry sets (the test fails clearly without it). */
std::string requiredEnv(const char* name);

/** @brief Thread-safe list of received messages with their wall-clock arrival times. */
template <class Msg>
class Recorder {
public:
    struct Entry {
        Msg msg;
        std::chrono::steady_clock::time_point arrival;
    };
    void callback(const typename Msg::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex_);
        entries_.push_back({*m, std::chrono::steady_clock::now()});
    }
    std::vector<Entry> entries() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return entries_;
    }
    size_t size() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return entries_.size();
    }

private:
    mutable std::mutex mutex_;
    std::vector<Entry> entries_;
};

/** @brief Seconds between two arrivals. */
inline double secondsBetween(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}

}  // namespace rv_ros_test

#endif

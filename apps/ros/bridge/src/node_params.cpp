// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "rv_ros/node_params.hpp"

#include "robovision/cli.hpp"
#include <ros/callback_queue.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <sstream>

namespace rv {
namespace ros_bridge {

using rv::cli::BadInput;

std::string NodeParams::full(const std::string& name) const { return nh_.resolveName(name); }

std::string NodeParams::requiredString(const std::string& name) const {
    if (!nh_.hasParam(name)) throw BadInput{"parameter " + full(name) + " is required"};
    std::string v;
    if (!nh_.getParam(name, v)) throw BadInput{"parameter " + full(name) + " must be a string"};
    if (v.empty()) throw BadInput{"parameter " + full(name) + " is empty"};
    return v;
}

std::string NodeParams::string(const std::string& name, const std::string& fallback) const {
    if (!nh_.hasParam(name)) return fallback;
    std::string v;
    if (!nh_.getParam(name, v)) throw BadInput{"parameter " + full(name) + " must be a string"};
    return v;
}

double NodeParams::real(const std::string& name, double fallback, double lo, double hi) const {
    if (!nh_.hasParam(name)) return fallback;
    double v = 0;
    int i = 0;
    if (nh_.getParam(name, v)) {
    } else if (nh_.getParam(name, i)) {
        v = i;  // "_rate:=2" arrives as an int
    } else {
        throw BadInput{"parameter " + full(name) + " must be a number"};
    }
    if (!(std::isfinite(v) && v >= lo && v <= hi)) {
        std::ostringstream s;
        s << "parameter " << full(name) << ": " << v << " is outside [" << lo << ", " << hi << "]";
        throw BadInput{s.str()};
    }
    return v;
}

int NodeParams::integer(const std::string& name, int fallback, int lo, int hi) const {
    if (!nh_.hasParam(name)) return fallback;
    int v = 0;
    if (!nh_.getParam(name, v)) throw BadInput{"parameter " + full(name) + " must be an integer"};
    if (v < lo || v > hi)
        throw BadInput{"parameter " + full(name) + ": " + std::to_string(v) + " is outside [" + std::to_string(lo) +
                       ", " + std::to_string(hi) + "]"};
    return v;
}

bool NodeParams::flag(const std::string& name, bool fallback) const {
    if (!nh_.hasParam(name)) return fallback;
    bool v = false;
    if (!nh_.getParam(name, v)) throw BadInput{"parameter " + full(name) + " must be true or false"};
    return v;
}

namespace {
std::atomic<bool> g_stop{false};
extern "C" void requestStopFromSignal(int) { g_stop = true; }
}  // namespace

bool stopRequested() { return g_stop || !ros::ok(); }

void spinUntilStopped() {
    while (!stopRequested()) ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.05));
}

int runNode(int argc, char** argv, const char* name,
            const std::function<int(ros::NodeHandle&, ros::NodeHandle&)>& body) {
    // ros::init sets the "_name:=value" parameters on the master and would retry for ever without one.
    ros::master::setRetryTimeout(ros::WallDuration(3.0));
    // Our own SIGINT/SIGTERM handler (SIGTERM is how launchers and the tests stop a node): the node leaves its
    // loop with ROS still up, so it can log its summary; roscpp's handler would shut ROS down first.
    ros::init(argc, argv, name, ros::init_options::NoSigintHandler);
    std::signal(SIGINT, requestStopFromSignal);
    std::signal(SIGTERM, requestStopFromSignal);
    return rv::cli::runMain(name, [&] {
        if (!ros::master::check()) throw BadInput{"no ROS master answers at " + ros::master::getURI()};
        ros::NodeHandle nh, priv("~");
        return body(nh, priv);
    });
}

}  // namespace ros_bridge
}  // namespace rv

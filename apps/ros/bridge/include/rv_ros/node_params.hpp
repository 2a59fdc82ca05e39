// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Typed, checked private parameters and the common main() of the nodes (exit codes of rv::cli).
#ifndef RV_ROS_NODE_PARAMS_HPP
#define RV_ROS_NODE_PARAMS_HPP

#include <ros/ros.h>

#include <functional>
#include <string>

namespace rv {
namespace ros_bridge {

/** @brief Private parameters (~name) of a node, with the checks rv::cli does for options: a missing
required parameter, a wrong type or a value out of range throws rv::cli::BadInput naming ~name and the value. */
class NodeParams {
public:
    explicit NodeParams(const ros::NodeHandle& privateHandle) : nh_(privateHandle) {}
    std::string requiredString(const std::string& name) const;
    std::string string(const std::string& name, const std::string& fallback) const;
    double real(const std::string& name, double fallback, double lo, double hi) const;
    int integer(const std::string& name, int fallback, int lo, int hi) const;
    bool flag(const std::string& name, bool fallback) const;

private:
    std::string full(const std::string& name) const;
    ros::NodeHandle nh_;
};

/** @brief True once SIGINT or SIGTERM came (or ROS shut down): the nodes' loops end, ROS still up. */
bool stopRequested();
/** @brief Processes callbacks until stopRequested() (what ros::spin() does, but it returns with ROS up). */
void spinUntilStopped();

/** @brief main() of a node: ros::init (SIGINT and SIGTERM then end spinUntilStopped()), then a check that the master answers (bad input if not: one line, exit
2, instead of waiting for ever), then body(publicHandle, privateHandle) under rv::cli::runMain's exit codes. */
int runNode(int argc, char** argv, const char* name,
            const std::function<int(ros::NodeHandle&, ros::NodeHandle&)>& body);

}  // namespace ros_bridge
}  // namespace rv

#endif

// rpg_trajectory_evaluation trajectory file (omnieval::readTrajectory): any file either reads or raises
// cv::Exception; a trajectory read has strictly increasing times and unit quaternions, writes back
// (writeTrajectory, full precision) to a file that reads to the same poses, and its path length is finite.
#include "fuzz_util.hpp"

#include <opencv2/omnieval/trajectory.hpp>

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace cv::omnieval;
    return rvfuzz::expectOnlyCvErrors([&] {
        const Trajectory traj = readTrajectory(rvfuzz::writeScratchFile("traj.txt", rvfuzz::asText(data, size)));
        for (size_t i = 0; i < traj.size(); ++i) {
            if (i > 0 && !(traj[i].t > traj[i - 1].t))
                rvfuzz::fail("timestamps not strictly increasing", cv::format("pose %d", (int)i));
            if (!(std::abs(traj[i].orientation.norm() - 1) < 1e-9))
                rvfuzz::fail("quaternion not normalised", cv::format("pose %d", (int)i));
        }
        const std::string again = rvfuzz::scratchDir() + "/written.txt";
        writeTrajectory(again, traj, "fuzz");
        const Trajectory back = readTrajectory(again);
        if (back.size() != traj.size())
            rvfuzz::fail("trajectory write-back changed the pose count", rvfuzz::asText(data, size));
        for (size_t i = 0; i < traj.size(); ++i)
            if (back[i].t != traj[i].t || back[i].position != traj[i].position ||
                cv::norm(cv::Vec4d(back[i].orientation.w, back[i].orientation.x, back[i].orientation.y,
                                   back[i].orientation.z) -
                         cv::Vec4d(traj[i].orientation.w, traj[i].orientation.x, traj[i].orientation.y,
                                   traj[i].orientation.z)) > 1e-12)
                rvfuzz::fail("trajectory write-back changed a pose", cv::format("pose %d", (int)i));
        if (!std::isfinite(pathLength(traj))) rvfuzz::fail("path length not finite", rvfuzz::asText(data, size));
    });
}

// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "precomp.hpp"
#include "output_trajectory.hpp"

namespace cv {
namespace omnivio {
namespace detail {

void OutputTrajectory::startSegment(double t, const WindowFrame& ref, double baseline) {
    if (firstSegment_) {
        segment_ = Similarity();
        firstSegment_ = false;
        return;
    }
    // Continue from the last tracked pose with the last velocity: the reference camera is put where that
    // motion predicts it, and the unit baseline gets the length the speed covers in the initialisation.
    Vec3d velocity;
    if (posedFrames_ >= 2)
        velocity = (last_.position - previous_.position) * (1.0 / std::max(1e-6, last_.t - previous_.t));
    const double speed = posedFrames_ >= 2 ? cv::norm(velocity) : 1.0;
    segment_.s = std::max(1e-6, speed * (t - ref.t)) / baseline;
    segment_.R = last_.rotation() * ref.R.t();
    const Vec3d refOut = last_.position + velocity * (ref.t - last_.t);
    segment_.t = refOut - segment_.s * (segment_.R * ref.c);
}

Matx66d OutputTrajectory::covariance(const Matx66d& segmentCovariance) const {
    // Rotation stays in the camera frame; the position is rotated and scaled into the output frame.
    Matx66d J = Matx66d::eye();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) J(3 + i, 3 + j) = segment_.s * segment_.R(i, j);
    return J * segmentCovariance * J.t();
}

bool OutputTrajectory::lastStep(Matx33d& R, Vec3d& c, double& stepLength) const {
    if (posedFrames_ < 2) return false;
    R = last_.rotation();
    c = last_.position;
    stepLength = cv::norm(last_.position - previous_.position);
    return true;
}

}  // namespace detail
}  // namespace omnivio
}  // namespace cv

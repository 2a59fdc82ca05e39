// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// OmniVisualOdometry over a sequence folder: images at their timestamps, the IMU in between, the estimate.
#include "precomp.hpp"
#include "opencv2/omnieval/trajectory_array.hpp"
#include "opencv2/omnidata.hpp"

namespace cv {
namespace omnivio {

void appendFramePoses(const VoFrameResult& r, omnieval::Trajectory& trajectory) {
    for (const omnieval::StampedPose& p : r.backfill)
        if (trajectory.empty() || p.t > trajectory.back().t) trajectory.push_back(p);
    if (r.poseValid && (trajectory.empty() || r.pose.t > trajectory.back().t)) trajectory.push_back(r.pose);
}

void runVisualOdometry(const String& sequence, OutputArray trajectory, std::vector<VoFrameState>& states,
                       const VoParams& params, int maxFrames) {
    const omnidata::OmniSequence seq = omnidata::OmniSequence::open(sequence);
    if (!seq.camera)
        CV_Error_(Error::StsBadArg,
                  ("runVisualOdometry: sequence '%s' has no calibration (info/intrinsics.txt)", sequence.c_str()));
    if (seq.frames.empty() || seq.frames.front().image.empty())
        CV_Error_(Error::StsBadArg,
                  ("runVisualOdometry: sequence '%s' lists no images (info/images.txt)", sequence.c_str()));
    if (params.useImu && seq.imuCsv.empty())
        CV_Error_(Error::StsBadArg,
                  ("runVisualOdometry: params.useImu: sequence '%s' has no imu0/data.csv", sequence.c_str()));
    const std::vector<omnidata::ImuSample> imu =
        params.useImu ? omnidata::readImuCsv(seq.imuCsv) : std::vector<omnidata::ImuSample>();
    OmniVisualOdometry vo(*seq.camera, params.toOptions(), seq.mask);
    const size_t n = maxFrames > 0 ? std::min(seq.frames.size(), (size_t)maxFrames) : seq.frames.size();
    omnieval::Trajectory estimate;
    states.clear();
    size_t imuNext = 0;
    for (size_t i = 0; i < n; ++i) {
        const double t = seq.frames[i].t;
        for (; imuNext < imu.size() && imu[imuNext].t <= t; ++imuNext)
            vo.feedImu(imu[imuNext].t, imu[imuNext].gyro, imu[imuNext].acc);
        const VoFrameResult& r = vo.feedImage(t, seq.image(i));
        appendFramePoses(r, estimate);
        states.push_back(VoFrameState(r));
    }
    omnieval::trajectoryToMat(estimate).copyTo(trajectory);
}

}  // namespace omnivio
}  // namespace cv

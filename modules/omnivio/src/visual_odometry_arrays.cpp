// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The array form of the VO facade (VoParams, VoFrameState, OmniVisualOdometry::create / feedImageState /
// cloudPoints / stateName): what cv2.omnivio and the robovision package call.
#include "precomp.hpp"
#include "opencv2/omnieval/trajectory_array.hpp"

namespace cv {
namespace omnivio {

VoParams::VoParams() {
    const OmniVoOptions o;
    method = motionMethodName(o.window.method);
    windowLength = o.window.windowLength;
    maxFeatures = o.tracker.maxFeatures;
    keyframeParallaxDeg = o.keyframeParallaxDeg;
    initParallaxDeg = o.initParallaxDeg;
    refineKeyframeInterval = o.refineKeyframeInterval;
    keepAnchors = o.keepAnchors;
    minTracks = o.minTracks;
    maxFrameGap = o.maxFrameGap;
    useImu = o.useImu;
    imuNoise = "good";  // the preset ImuEkfOptions starts from
    cameraToImuRotation = o.ekf.R_BC;
    cameraToImuTranslation = o.ekf.t_BC;
}

OmniVoOptions VoParams::toOptions() const {
    OmniVoOptions o;
    if (method == "frame-to-frame")
        o.method = VoMethod::FRAME_TO_FRAME;
    else
        o.window.method = parseMotionMethod(method);  // StsBadArg naming the value
    o.window.windowLength = windowLength;
    // a feature must be able to gather its observations inside a shorter window
    o.window.minObservations = std::max(1, std::min(o.window.minObservations, windowLength));
    o.tracker.maxFeatures = maxFeatures;
    o.keyframeParallaxDeg = keyframeParallaxDeg;
    o.initParallaxDeg = initParallaxDeg;
    o.refineKeyframeInterval = refineKeyframeInterval;
    o.keepAnchors = keepAnchors;
    o.minTracks = minTracks;
    o.maxFrameGap = maxFrameGap;
    o.useImu = useImu;
    o.ekf.noise = omnidata::ImuNoise::preset(imuNoise);
    o.ekf.R_BC = cameraToImuRotation;
    o.ekf.t_BC = cameraToImuTranslation;
    o.validate();
    return o;
}

VoFrameState::VoFrameState()
    : frame(-1),
      t(0),
      state(voStateName(VoState::INITIALIZING)),
      status(voTrackingStatusName(VoTrackingStatus::INITIALIZING)),
      segment(-1),
      poseValid(false),
      tracks(0),
      inWindow(0),
      scale(1),
      totalMs(0) {}

VoFrameState::VoFrameState(const VoFrameResult& r)
    : frame((int)r.frame),
      t(r.t),
      state(voStateName(r.state)),
      status(voTrackingStatusName(r.status)),
      segment(r.segment),
      poseValid(r.poseValid),
      backfill(omnieval::trajectoryToMat(r.backfill)),
      tracks(r.tracks),
      inWindow(r.inWindow),
      scale(r.scale),
      totalMs(r.timing.totalMs) {
    if (r.poseValid) pose = omnieval::trajectoryToMat({r.pose});
    for (const VoEvent& e : r.events) events.push_back(e.message);
}

Ptr<OmniVisualOdometry> OmniVisualOdometry::create(const Ptr<omnicam::CameraModel>& camera, const VoParams& params,
                                                   InputArray mask) {
    if (!camera) CV_Error(Error::StsNullPtr, "OmniVisualOdometry::create: camera is empty");
    // the mask is copied: from Python it is a view of an array that may go away after this call
    return makePtr<OmniVisualOdometry>(*camera, params.toOptions(), mask.getMat().clone());
}

VoFrameState OmniVisualOdometry::feedImageState(double t, InputArray image) {
    return VoFrameState(feedImage(t, image.getMat()));
}

void OmniVisualOdometry::cloudPoints(OutputArray points) const {
    const std::vector<Point3f> p = cloud().points();
    Mat((int)p.size(), 3, CV_32F, (void*)p.data()).copyTo(points);
}

String OmniVisualOdometry::stateName() const { return voStateName(state()); }

}  // namespace omnivio
}  // namespace cv

// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Closed loop: quadrotor model <- controller <- estimated pose <- rendered image + synthesized IMU of the true state.
#include "flypi/simulation.hpp"
#include "flypi/mission_path.hpp"
#include "stopwatch.hpp"

#include "opencv2/omnicam/polynomial_camera.hpp"
#include "opencv2/omnisim/imu_synthesizer.hpp"
#include "opencv2/omnisim/renderer.hpp"
#include <opencv2/core/utility.hpp>
#include <algorithm>
#include <cmath>

namespace rv {
namespace apps {

namespace {

using cv::omnieval::StampedPose;

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const size_t k = (size_t)std::ceil(p / 100.0 * v.size());
    return v[std::min(v.size() - 1, k > 0 ? k - 1 : 0)];
}

double mean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0 : s / v.size();
}

double rms(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x * x;
    return v.empty() ? 0 : std::sqrt(s / v.size());
}

StampedPose cameraPose(const cv::omnisim::FlightState& st) {
    cv::Matx33d R_BC;
    cv::Vec3d t_BC;
    cv::omnisim::Flight::cameraToBody(R_BC, t_BC);
    return StampedPose::fromRotation(st.t, st.position + st.R * t_BC, st.R * R_BC);
}

StampedPose positionOnly(double t, const cv::Vec3d& p) {
    StampedPose s;
    s.t = t;
    s.position = p;
    return s;
}

cv::omnicam::PolynomialCamera estimatorCamera(const cv::omnicam::HyperbolicCamera& camera) {
    // The estimator gets the calibration omni_sim writes: Eq. 2.11 fitted to the exact mirror.
    cv::omnicam::PolynomialCamera c = cv::omnicam::PolynomialCamera::fitToModel(
        camera, camera.params().center, cv::Vec2d(camera.params().selfRadius + 1, camera.rimImageRadius() - 1), 4);
    return c;
}

/** Path time at which the mission holds for the estimator: the end of the first hover after the take-off (-1: the
mission has none, or the hold is off). */
double readyHoldTime(const Mission& m, const MissionPath& path, const FlyPiSimConfig& sc) {
    if (sc.readyScaleSigma <= 0) return -1;
    for (size_t i = 1; i < m.waypoints.size(); ++i)
        if (m.waypoints[i].hoverSeconds > 0) {
            double arrive, leave;
            path.waypointWindow(i, arrive, leave);
            return leave;
        }
    return -1;
}

/** Ready to fly the mission: the VO tracks, its poses are fused and the EKF knows their scale well enough. */
bool estimatorReady(const FlyPiFrameResult& r, double readyScaleSigma) {
    return r.valid && r.fusingImu && r.hasVisionFrame && r.voState == cv::omnivio::VoState::TRACKING &&
           r.scaleSigma <= readyScaleSigma;
}

void validate(const SimRunOptions& o) {
    if (!(o.budgetMs >= 0) || !std::isfinite(o.budgetMs))
        CV_Error_(cv::Error::StsBadArg, ("SimRunOptions::budgetMs must be >= 0, got %g", o.budgetMs));
    if (!(o.cpuSlowdown >= 1) || !std::isfinite(o.cpuSlowdown))
        CV_Error_(cv::Error::StsBadArg, ("SimRunOptions::cpuSlowdown must be >= 1, got %g", o.cpuSlowdown));
    if (!(o.maxSeconds >= 0) || !std::isfinite(o.maxSeconds))
        CV_Error_(cv::Error::StsBadArg, ("SimRunOptions::maxSeconds must be >= 0, got %g", o.maxSeconds));
}

}  // namespace

struct ClosedLoopSimulation::Impl {
    FlyPiConfig config;
    Mission mission;
    SimRunOptions options;
    cv::omnicam::HyperbolicCamera camera;
    cv::omnisim::OmniRenderer renderer;
    cv::omnisim::SyntheticScene scene;
    FlyPiPipeline pipeline;
    cv::Vec3d start;

    /** The drone rests on the floor for settleSeconds: the EKF's static start averages (almost) all of it, which
    takes the gyro bias down (10 samples of the 'good' IMU, the VO's 0.05 s default, leave 8e-4 rad/s: a 5 mrad
    tilt of the IMU-only prediction after 6 s). */
    static FlyPiConfig withStaticStart(FlyPiConfig c) {
        c.vo.imuInitSeconds = std::max(c.vo.imuInitSeconds, c.sim.settleSeconds - 0.5);
        return c;
    }

    static cv::omnisim::RenderOptions renderOptions(const FlyPiConfig& c) {
        cv::omnisim::RenderOptions r;
        r.supersample = c.sim.supersample;
        return r;
    }

    Impl(const FlyPiConfig& c, const Mission& m, const SimRunOptions& o)
        : config(c),
          mission(m),
          options(o),
          camera(cv::omnicam::HyperbolicMirrorParams::standardForSize(c.sim.imageSize)),
          renderer(camera, renderOptions(c)),
          scene(cv::omnisim::SyntheticScene::create(cv::omnisim::SceneType::OFFICE_EIGHT, o.seed)),
          pipeline(withStaticStart(c), estimatorCamera(camera), renderer.mask()) {
        validate(o);
        if (m.waypoints.empty()) CV_Error(cv::Error::StsBadArg, "ClosedLoopSimulation: the mission has no waypoints");
        for (size_t i = 0; i < m.waypoints.size(); ++i)
            if (!c.sim.bounds.contains(m.waypoints[i].position))
                CV_Error_(cv::Error::StsBadArg,
                          ("ClosedLoopSimulation: waypoint %zu is outside the bounds (unreachable)", i));
        start = cv::Vec3d(m.waypoints[0].position[0], m.waypoints[0].position[1], c.sim.quad.groundHeight);
    }

    SimReport run(const std::function<void(const SimFrameRecord&)>& onFrame);
};

SimReport ClosedLoopSimulation::Impl::run(const std::function<void(const SimFrameRecord&)>& onFrame) {
    const FlyPiSimConfig& sc = config.sim;
    cv::omnisim::QuadrotorParams qp = sc.quad;
    qp.seed = options.seed * 7919 + 17;
    cv::omnisim::FlightState s0;
    s0.R = cv::Matx33d::eye();
    s0.position = start;
    cv::omnisim::QuadrotorModel quad(qp, s0);
    cv::omnisim::ImuSynthesizer imu(sc.imuRate, cv::omnidata::ImuNoise::preset(sc.imuPreset),
                                    options.seed * 104729 + 3);
    const MissionPath path(mission, start, 0.0, sc.speed);
    FlyPiController controller(config.controller);

    SimReport rep;
    rep.imuFilterLatencyMs = 1e3 * pipeline.imuFilterLatency(sc.imuRate);
    rep.waypointMiss.assign(mission.waypoints.size(), HUGE_VAL);
    const bool realTime = options.budgetMs > 0;
    const double endPadding = 1.5;
    cv::omnisim::QuadrotorCommand command, pending;
    command.thrust = 0;  // motors idle on the floor
    double pendingAt = HUGE_VAL, busyUntil = 0, lastControl = -1;
    double pathStart = -1;  // simulated time at which the commanded path starts
    // The path clock stops at holdAt until the estimator is ready (a real drone cannot see the truth either: it
    // waits in a hover, the VO initialised by the take-off, until its EKF knows the visual scale).
    const double holdAt = readyHoldTime(mission, path, sc);
    bool ready = holdAt < 0;
    double held = 0;  // seconds the path clock stood still
    bool motorsOff = false, visionStarted = false;
    cv::Vec3d lastEstimate = start;
    long imuIndex = 0, frameIndex = 0;
    std::vector<double> trackErr, estErr, estMs, ctrlMs, frameMs, frameCpuMs;
    double now = 0;
    WorldBounds outerBounds = sc.bounds;
    outerBounds.lo -= cv::Vec3d(0.5, 0.5, 0.5);
    outerBounds.hi += cv::Vec3d(0.5, 0.5, 0.5);
    const double hardEnd = options.maxSeconds > 0
                               ? options.maxSeconds
                               : sc.settleSeconds + path.duration() + endPadding + sc.timeoutSeconds +
                                     (holdAt >= 0 ? sc.readyTimeoutSeconds : 0.0);
    for (;;) {
        const double tImu = imuIndex / sc.imuRate, tFrame = frameIndex / sc.cameraRate;
        const double next = std::min(std::min(tImu, tFrame), pendingAt);
        if (next > hardEnd) {
            if (options.maxSeconds > 0)
                rep.completed = true;  // a time-limited run ends here by design
            else
                rep.failure = "timeout: the mission did not end";
            break;
        }
        if (next > now) quad.step(command, next - now);
        now = next;
        const cv::omnisim::FlightState& st = quad.state();
        if (!outerBounds.contains(st.position)) {  // half a metre beyond the room's bounds: crashed
            rep.failure = cv::format("left the room at t = %.2f s: (%.2f, %.2f, %.2f)", now, st.position[0],
                                     st.position[1], st.position[2]);
            break;
        }
        if (now >= pendingAt) {
            command = pending;
            pendingAt = HUGE_VAL;
        }
        if (now == tImu) {
            pipeline.feedImu(imu.sample(st));
            ++imuIndex;
        }
        if (now != tFrame) continue;
        ++frameIndex;

        SimFrameRecord rec;
        rec.frame = frameIndex - 1;
        rec.t = now;
        rec.truth = StampedPose::fromRotation(now, st.position, st.R);
        if (pathStart >= 0 && !ready && now - pathStart - held > holdAt) {
            held = now - pathStart - holdAt;
            if (held > sc.readyTimeoutSeconds) {
                ready = true;
                rep.warnings.push_back(
                    cv::format("t = %.2f s: the estimator was not ready after a hold of %.1f s: "
                               "the mission goes on",
                               now, held));
            }
        }
        const double tau = pathStart >= 0 ? now - pathStart - held : 0.0;
        const ControlReference ref = path.at(tau);
        rec.commanded = pathStart >= 0 ? ref.position : start;
        rec.phase = pathStart < 0 ? "settle" : (motorsOff ? "landed" : "flight");
        const bool late = realTime && busyUntil - now > options.budgetMs * 1e-3;
        if (!late) {
            // The camera is used from visionHeight above the floor on: below, the floor 8 cm under the mirror fills
            // the view with texture the tracker loses within centimetres of climbing, and the VO's reference frame
            // taken there never reaches its initialisation parallax (measured: office_eight seed 0 still
            // initialising after 12 s of flight). Until then the EKF predicts from the IMU alone.
            const bool useCamera = visionStarted || (pathStart >= 0 && lastEstimate[2] - start[2] >= sc.visionHeight);
            visionStarted = useCamera;
            cv::Mat image;
            if (useCamera)
                renderer.render(scene, cameraPose(st), image, nullptr, options.seed * 100003 + (uint64)frameIndex);
            const FlyPiFrameResult& r = useCamera ? pipeline.feedImage(now, image) : pipeline.predict(now);
            rec.processed = true;
            rec.estimate = r;
            if (r.voState == cv::omnivio::VoState::TRACKING && rep.voInitFrame < 0) rep.voInitFrame = (int)rec.frame;
            if (!ready && pathStart >= 0 && estimatorReady(r, sc.readyScaleSigma)) ready = true;
            if (ready && rep.readyTime < 0 && pathStart >= 0) rep.readyTime = now;
            const int64 tick = cv::getTickCount();
            const double cpu0 = threadCpuMs();
            const cv::Vec3d pEst = start + r.bodyPose.position;  // the EKF's origin is the body at its static start
            rec.estimateWorld = StampedPose::fromRotation(now, pEst, r.bodyPose.rotation());
            if (r.valid) lastEstimate = pEst;
            if (pathStart < 0 && r.valid && now >= sc.settleSeconds) {
                pathStart = now;
                controller.reset();
            }
            cv::omnisim::QuadrotorCommand next = command;
            if (pathStart >= 0 && !motorsOff) {
                const double sinceEnd = tau - path.duration();
                const bool landingGoal = mission.waypoints.back().position[2] <= qp.groundHeight + 0.05;
                if (sinceEnd > 0 && (sinceEnd > endPadding || (landingGoal && pEst[2] < qp.groundHeight + 0.03))) {
                    motorsOff = true;
                    next.thrust = 0;
                    next.attitude = cv::Matx33d::eye();
                } else if (r.valid) {
                    const double dt = lastControl >= 0 ? std::min(now - lastControl, 1.0) : 1.0 / sc.cameraRate;
                    const ControlOutput u = controller.update(ref, pEst, r.velocity, dt);
                    next.thrust = u.thrust;
                    next.attitude = u.attitude;
                    lastControl = now;
                }  // an invalid estimate keeps the last command (the attitude loop holds it)
            }
            rec.controllerMs = msSince(tick);
            rec.controllerCpuMs = threadCpuMs() - cpu0;
            const double procMs = r.timing.totalMs + rec.controllerMs;
            // Real-time mode: the robot's core does only this work, so its time is the thread CPU time here (the
            // wall clock of a shared host would count the other jobs too).
            const double procCpuMs = r.timing.cpuMs + rec.controllerCpuMs;
            if (pathStart >= 0 && !motorsOff) {
                estMs.push_back(r.timing.totalMs);
                ctrlMs.push_back(rec.controllerMs);
                frameMs.push_back(procMs);
                frameCpuMs.push_back(procCpuMs);
            }
            if (realTime) {
                const double begin = std::max(now, busyUntil);
                busyUntil = begin + procCpuMs * options.cpuSlowdown * 1e-3;
                pending = next;
                pendingAt = busyUntil;
            } else {
                command = next;
            }
        }
        if (pathStart >= 0 && !motorsOff && tau <= path.duration()) {
            ++rep.frames;
            rep.processed += rec.processed;
            rep.dropped += !rec.processed;
            trackErr.push_back(cv::norm(st.position - ref.position));
            rep.truth.push_back(positionOnly(now, st.position));
            rep.commanded.push_back(positionOnly(now, ref.position));
            if (rec.processed && rec.estimate.valid) {
                estErr.push_back(cv::norm(rec.estimateWorld.position - st.position));
                rep.estimate.push_back(rec.estimateWorld);
            }
            for (size_t i = 0; i < mission.waypoints.size(); ++i) {
                double arrive, leave;
                path.waypointWindow(i, arrive, leave);
                if (tau >= arrive - 0.5 && tau <= leave + 0.5)  // around its window: the closest approach
                    rep.waypointMiss[i] =
                        std::min(rep.waypointMiss[i], cv::norm(st.position - mission.waypoints[i].position));
            }
        }
        if (onFrame) onFrame(rec);
        if (motorsOff && quad.onGround() && tau > path.duration() + 0.3) {
            rep.completed = true;
            break;
        }
        if (rec.processed && !rec.estimate.fusingImu && pathStart >= 0 && rep.warnings.empty())
            rep.warnings.push_back(
                cv::format("t = %.2f s: the estimator is not fusing the IMU (%s)", now, rec.estimate.events.c_str()));
    }
    const cv::omnisim::FlightState& end = quad.state();
    rep.flightSeconds = pathStart >= 0 ? std::min(now - pathStart, path.duration() + held) : 0;
    rep.heldSeconds = held;
    rep.revisit = pipeline.revisitStats();
    rep.trackingRms = rms(trackErr);
    rep.trackingMax = trackErr.empty() ? 0 : *std::max_element(trackErr.begin(), trackErr.end());
    rep.estimateRms = rms(estErr);
    rep.estimateMax = estErr.empty() ? 0 : *std::max_element(estErr.begin(), estErr.end());
    rep.landingError = cv::norm(end.position - mission.waypoints.back().position);
    for (size_t i = 0; i < mission.waypoints.size(); ++i)
        rep.reached.push_back(rep.waypointMiss[i] <= mission.waypoints[i].tolerance);
    rep.estimatorMsMean = mean(estMs);
    rep.estimatorMsP99 = percentile(estMs, 99);
    rep.controllerMsMean = mean(ctrlMs);
    rep.perFrameMsMean = mean(frameMs);
    rep.perFrameMsP99 = percentile(frameMs, 99);
    rep.perFrameCpuMsMean = mean(frameCpuMs);
    rep.perFrameCpuMsP99 = percentile(frameCpuMs, 99);
    if (pathStart < 0 && rep.failure.empty() && !rep.completed) rep.failure = "the estimator never gave a pose";
    return rep;
}

ClosedLoopSimulation::ClosedLoopSimulation(const FlyPiConfig& config, const Mission& mission,
                                           const SimRunOptions& options)
    : impl_(new Impl(config, mission, options)) {}
ClosedLoopSimulation::~ClosedLoopSimulation() = default;
SimReport ClosedLoopSimulation::run(const std::function<void(const SimFrameRecord&)>& onFrame) {
    return impl_->run(onFrame);
}
const FlyPiPipeline& ClosedLoopSimulation::pipeline() const { return impl_->pipeline; }

}  // namespace apps
}  // namespace rv

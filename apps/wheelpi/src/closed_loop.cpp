// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// wheelpi --simulate: the route follower drives the simulated robot on the estimated pose.
#include "wheelpi/closed_loop.hpp"
#include "wheelpi/stops.hpp"
#include <cmath>

namespace rv {
namespace apps {

using namespace cv;
using namespace cv::omnisim;
using cv::omnieval::StampedPose;

StampedPose odometryToWorld(const StampedPose& pose, const Vec2d& start, double yaw, double height) {
    const double c = std::cos(yaw), s = std::sin(yaw);
    const Matx33d R(c, -s, 0, s, c, 0, 0, 0, 1);
    return StampedPose::fromRotation(pose.t, R * pose.position + Vec3d(start[0], start[1], height),
                                     R * pose.rotation());
}

namespace {
double yawOf(const Matx33d& R) { return std::atan2(R(1, 0), R(0, 0)); }
}  // namespace

std::vector<ClosedLoopResult> runSimulatedDrive(const WheelPiSimulation& simulation,
                                                const std::vector<WheelPiOptions>& estimators,
                                                const std::vector<Vec2d>& waypoints, int steering,
                                                const std::vector<Vec2d>& encoderScales,
                                                const std::vector<double>& holds) {
    if (estimators.empty()) CV_Error(Error::StsBadArg, "runSimulatedDrive: no estimators");
    if (!encoderScales.empty() && encoderScales.size() != estimators.size())
        CV_Error_(Error::StsBadArg, ("runSimulatedDrive: %zu encoder scales for %zu estimators", encoderScales.size(),
                                     estimators.size()));
    for (const Vec2d& k : encoderScales)
        if (!(k[0] > 0 && k[1] > 0 && std::isfinite(k[0]) && std::isfinite(k[1])))
            CV_Error_(Error::StsBadArg, ("runSimulatedDrive: encoder scale (%g, %g) must be > 0", k[0], k[1]));
    if (steering < -1 || steering >= (int)estimators.size())
        CV_Error_(Error::StsBadArg, ("runSimulatedDrive: steering %d is not -1 or an estimator index", steering));
    if (steering >= 0 && estimators[steering].sensors == WheelPiSensors::VO)
        CV_Error(Error::StsBadArg,
                 "closed loop: sensors 'vo' give poses of unknown scale; the controller needs "
                 "wheels, vo+imu or all");
    if (!holds.empty() && holds.size() != waypoints.size())
        CV_Error_(Error::StsBadArg, ("runSimulatedDrive: %zu holds for %zu waypoints", holds.size(), waypoints.size()));
    StopAndGoFollower follower({waypoints, holds.empty() ? std::vector<double>(waypoints.size(), 0.0) : holds},
                               simulation.follower);
    const double yaw0 = follower.startYaw();
    WheelPiSimulator sim(simulation, waypoints[0], yaw0);
    std::vector<std::unique_ptr<WheelPiPipeline>> pipelines;
    for (const WheelPiOptions& o : estimators)
        pipelines.emplace_back(new WheelPiPipeline(sim.calibration(), o, sim.mask()));
    const double height = sim.vehicle().options().bodyHeight;
    std::vector<ClosedLoopResult> results(estimators.size());
    double crossSq = 0, crossMax = 0;
    size_t frames = 0;
    auto consume = [&](const std::vector<SimulatedReading>& readings) {
        for (const SimulatedReading& r : readings) {
            for (size_t k = 0; k < pipelines.size(); ++k) {
                const bool fault = r.kind == SimulatedReading::WHEELS && !encoderScales.empty();
                SimulatedReading faulty;  // this estimator's wheel fault (only wheel readings are copied)
                if (fault) {
                    faulty = r;
                    faulty.wheels.left *= encoderScales[k][0];
                    faulty.wheels.right *= encoderScales[k][1];
                }
                const WheelPiEstimate* e = feedReading(*pipelines[k], fault ? faulty : r);
                if (!e) continue;
                WheelPiEstimate w = *e;
                w.camera = odometryToWorld(e->camera, waypoints[0], yaw0, height);
                w.body = odometryToWorld(e->body, waypoints[0], yaw0, height);
                results[k].frames.push_back(w);
                results[k].truth.push_back(r.cameraTruth);
                if (w.valid) results[k].estimate.push_back(w.camera);
            }
            if (r.kind != SimulatedReading::FRAME) continue;
            const Vec3d p = sim.vehicle().planarPose(std::min(r.t, sim.vehicle().time()));
            const double cross = follower.crossTrackError(Vec2d(p[0], p[1]));
            crossSq += cross * cross;
            crossMax = std::max(crossMax, cross);
            ++frames;
        }
    };
    auto worldBody = [&](size_t k, bool& valid) {
        return odometryToWorld(pipelines[k]->bodyPoseNow(valid), waypoints[0], yaw0, height);
    };
    consume(sim.drive(GroundCommand(), 1.0));  // at rest: the EKF's static initialisation
    const double dt = 1 / simulation.controlRate;
    while (!follower.finished() && sim.vehicle().time() < simulation.maxDuration) {
        bool valid = true;
        const Vec3d truth = sim.vehicle().planarPose(sim.vehicle().time());
        Vec3d pose = truth;
        if (steering >= 0) {
            const StampedPose body = worldBody((size_t)steering, valid);
            pose = Vec3d(body.position[0], body.position[1], yawOf(body.rotation()));
        }
        const double now = sim.vehicle().time();
        consume(sim.drive(valid ? follower.command(Vec2d(pose[0], pose[1]), pose[2], now) : GroundCommand(), dt));
    }
    consume(sim.drive(GroundCommand(), 2.0));  // come to rest
    const GroundVehicle& v = sim.vehicle();
    const Vec3d end = v.planarPose(v.time());
    for (size_t k = 0; k < results.size(); ++k) {
        ClosedLoopResult& r = results[k];
        r.finished = follower.finished();
        r.duration = v.time();
        r.pathLength = v.pathLength();
        r.goalError = cv::norm(Vec2d(end[0], end[1]) - waypoints.back());
        r.crossTrackRms = frames ? std::sqrt(crossSq / frames) : 0;
        r.crossTrackMax = crossMax;
        bool valid = false;
        const StampedPose body = worldBody(k, valid);
        r.estimateFinalError = valid ? cv::norm(body.position - v.state().position) : -1;
        r.renderSeconds = sim.renderSeconds();
        r.wheelUpdates = pipelines[k]->wheelUpdates();
        r.wheelRejected = pipelines[k]->wheelRejected();
        r.standstillUpdates = pipelines[k]->standstillUpdates();
        r.stops = follower.stops();
        r.calibrated = pipelines[k]->wheelCalibration(r.wheelCalibration);
    }
    return results;
}

ClosedLoopResult runClosedLoop(const WheelPiConfig& config, const std::vector<Vec2d>& waypoints,
                               const std::vector<double>& holds) {
    return runSimulatedDrive(config.simulation, {config.estimator}, waypoints, 0, {}, holds).front();
}

}  // namespace apps
}  // namespace rv

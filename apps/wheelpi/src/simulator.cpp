// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The simulated WheelPi robot: vehicle, renderer, IMU and encoders stepped together.
#include "wheelpi/simulator.hpp"
#include "opencv2/omnicam/hyperbolic_camera.hpp"
#include "opencv2/omnisim/synthetic_scene.hpp"
#include <opencv2/core/utility.hpp>
#include <algorithm>

namespace rv {
namespace apps {

using namespace cv;
using namespace cv::omnisim;
using cv::omnieval::StampedPose;

namespace {
const double kImuRate = 200.0;

RenderOptions renderOptions(const WheelPiSimulation& c) {
    RenderOptions r;
    r.supersample = c.supersample;
    return r;
}
}  // namespace

struct WheelPiSimulator::Impl {
    WheelPiSimulation config;
    GroundVehicle vehicle;
    omnicam::HyperbolicCamera camera;
    omnicam::PolynomialCamera calibration;
    OmniRenderer renderer;
    SyntheticScene scene;
    ImuSynthesizer imu;
    WheelEncoder encoder;
    long nextFrame = 0, nextImu = 0;
    double renderSeconds = 0;

    Impl(const WheelPiSimulation& c, const Vec2d& start, double yaw)
        : config(c),
          vehicle(c.vehicle, start, yaw),
          camera(omnicam::HyperbolicMirrorParams::standardForSize(c.imageSize)),
          calibration(omnicam::PolynomialCamera::fitToModel(
              camera, camera.params().center, Vec2d(camera.params().selfRadius + 1, camera.rimImageRadius() - 1), 4)),
          renderer(camera, renderOptions(c)),
          scene(SyntheticScene::create(parseScene(c.scene), (uint64)c.seed)),
          imu(kImuRate, omnidata::ImuNoise::preset(c.imuPreset), (uint64)c.seed + 1),
          encoder(c.encoder, (uint64)c.seed * 31 + 7) {
        if (!(c.cameraRate > 0))
            CV_Error_(Error::StsBadArg, ("simulation: camera_rate_hz must be > 0, got %g", c.cameraRate));
    }

    StampedPose cameraPose(double t) const {
        const FlightState st = vehicle.state(t);
        Matx33d R_BC;
        Vec3d t_BC;
        Flight::cameraToBody(R_BC, t_BC);
        return StampedPose::fromRotation(t, st.position + st.R * t_BC, st.R * R_BC);
    }

    std::vector<SimulatedReading> drive(const GroundCommand& command, double dt) {
        vehicle.drive(command, dt);
        std::vector<SimulatedReading> out;
        for (; nextImu / kImuRate <= vehicle.time() + 1e-9; ++nextImu) {
            SimulatedReading r;
            r.kind = SimulatedReading::IMU;
            r.imu = imu.sample(vehicle.state(std::min(nextImu / kImuRate, vehicle.time())));
            r.t = r.imu.t;
            out.push_back(r);
        }
        for (const omnidata::WheelSample& s : encoder.readUpTo(vehicle)) {
            SimulatedReading r;
            r.kind = SimulatedReading::WHEELS;
            r.t = s.t;
            r.wheels = s;
            out.push_back(r);
        }
        for (; nextFrame / config.cameraRate <= vehicle.time() + 1e-9; ++nextFrame) {
            SimulatedReading r;
            r.kind = SimulatedReading::FRAME;
            r.t = nextFrame / config.cameraRate;
            r.cameraTruth = cameraPose(std::min(r.t, vehicle.time()));
            const int64 tick = getTickCount();
            renderer.render(scene, r.cameraTruth, r.image, nullptr, (uint64)(config.seed * 100003 + nextFrame));
            renderSeconds += (double)(getTickCount() - tick) / getTickFrequency();
            out.push_back(r);
        }
        std::stable_sort(out.begin(), out.end(), [](const SimulatedReading& a, const SimulatedReading& b) {
            return a.t < b.t - 1e-12 || (std::abs(a.t - b.t) <= 1e-12 && a.kind < b.kind);
        });
        return out;
    }
};

WheelPiSimulator::WheelPiSimulator(const WheelPiSimulation& config, const Vec2d& start, double yaw)
    : impl_(new Impl(config, start, yaw)) {}
WheelPiSimulator::~WheelPiSimulator() = default;
std::vector<SimulatedReading> WheelPiSimulator::drive(const GroundCommand& command, double dt) {
    return impl_->drive(command, dt);
}
const GroundVehicle& WheelPiSimulator::vehicle() const { return impl_->vehicle; }
const omnicam::PolynomialCamera& WheelPiSimulator::calibration() const { return impl_->calibration; }
const Mat& WheelPiSimulator::mask() const { return impl_->renderer.mask(); }
double WheelPiSimulator::renderSeconds() const { return impl_->renderSeconds; }

const WheelPiEstimate* feedReading(WheelPiPipeline& pipeline, const SimulatedReading& r) {
    switch (r.kind) {
        case SimulatedReading::IMU:
            pipeline.feedImu(r.imu);
            return nullptr;
        case SimulatedReading::WHEELS:
            pipeline.feedWheels(r.t, r.wheels.left, r.wheels.right);
            return nullptr;
        default:
            return &pipeline.feedImage(r.t, r.image);
    }
}

}  // namespace apps
}  // namespace rv

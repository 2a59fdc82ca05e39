// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// omni_sim: renders a synthetic omnidirectional sequence with ground truth and IMU (Multi-FoV layout).
//   omni_sim --scene urban_canyon|indoor|office_eight|urban_loop|fast_yaw --out DIR [--frames N] [--seed K] [--trajectory-only]
//            [--imu-preset ideal|good|cheap] [--time-offset S] [--drop-rate P] [--size PX] [--supersample K]
//            [--depth] [--threads N] [--calibration fit|target] [--force]
//            [--vehicle flight|ground] [--camera-rate HZ] [--slip P] [--lateral-slip S] [--speed M/S]
//            [--yaw-turn-at S [--yaw-turn-deg D] [--yaw-turn-duration S]] [--ideal] [--exposure-time S]
// urban_loop and fast_yaw render with the physical sensor model (motion blur, shot + read noise, auto-exposure,
// vignetting; SensorModel); --ideal switches every effect off (no blur, noise, auto-exposure or vignetting).
// --vehicle ground (scenes urban_canyon: the 200 m street loop, indoor: the 3 m circle twice) drives a
// differential-drive robot along the scene's ground route and also writes wheels0/data.csv (wheel rim speeds).
// Exit codes: 0 success, 1 target calibration found too few boards, 2 bad input.
#include "opencv2/omnidata.hpp"
#include "opencv2/omnisim.hpp"
#include "robovision/image_output.hpp"
#include <opencv2/core/utils/filesystem.hpp>
#include <opencv2/imgcodecs.hpp>
#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>

using namespace cv;
using namespace cv::omnicam;
using namespace cv::omnieval;
using namespace cv::omnidata;
using namespace cv::omnisim;
using UsageError = rv::cli::BadInput;

namespace {

const char* kUsage =
    "usage: omni_sim --scene urban_canyon|indoor|office_eight|urban_loop|fast_yaw --out DIR [--frames N] [--seed K]\n"
    "                [--trajectory-only]"
    "                [--imu-preset ideal|good|cheap] [--time-offset S] [--drop-rate P] [--size PX]\n"
    "                [--supersample K] [--depth] [--threads N] [--calibration fit|target] [--force]\n"
    "                [--vehicle flight|ground] [--camera-rate HZ] [--slip P] [--lateral-slip S] [--speed M/S]\n"
    "                [--yaw-turn-at S [--yaw-turn-deg D] [--yaw-turn-duration S]] [--ideal] [--exposure-time S]\n"
    "  --vehicle ground  a wheeled robot on the scene's ground route (urban_canyon, indoor); writes wheels0/data.csv\n"
    "  --camera-rate     frames per second (default 30)\n"
    "  --slip            ground vehicle: longitudinal wheel slip, fraction in [0, 0.5] (encoders over-read by 1 + P)\n"
    "  --lateral-slip    ground vehicle: sideways skid in turns, seconds (skid speed = S * v * yaw rate)\n"
    "  --speed           ground vehicle: cruise speed in m/s (default 1.5)\n"
    "  --yaw-turn-at     flight: a sudden yaw turn about the body z axis from S seconds (Flight::addYawTurn),\n"
    "                    by --yaw-turn-deg (default 90) within --yaw-turn-duration seconds (default 0.5)";

const double kImuRate = 200.0;

struct Options {
    SceneType scene = SceneType::INDOOR;
    std::string sceneArg, out, imuPreset = "good", calibration = "fit";
    long frames = -1, seed = 0, size = 480, supersample = 2, threads = 2;
    double timeOffset = 0, dropRate = 0, cameraRate = 30, slip = 0, lateralSlip = 0, speed = 1.5;
    double yawTurnAt = -1, yawTurnDeg = 90, yawTurnDuration = 0.5;
    std::string vehicle = "flight";
    bool trajectoryOnly = false, depth = false, force = false, ideal = false;
    double exposureTime = SensorModel().exposureTime;
    /** The physical sensor model renders the issue #19 flights; the older ones keep their legacy images. */
    bool sensorModel() const { return !ideal && (scene == SceneType::URBAN_LOOP || scene == SceneType::FAST_YAW); }
    std::string imageFormation() const { return ideal ? "ideal" : (sensorModel() ? "sensor_model" : "legacy"); }
};

Options parse(const rv::cli::Args& a) {
    Options o;
    o.sceneArg = a.required("--scene");
    o.out = a.required("--out");
    o.frames = a.integer("--frames", -1, 1, 100000000L);
    o.seed = a.integer("--seed", 0, 0, 1000000000L);
    o.trajectoryOnly = a.flag("--trajectory-only");
    o.imuPreset = a.str("--imu-preset", o.imuPreset);
    o.timeOffset = a.real("--time-offset", 0, -1, 1);
    o.dropRate = a.real("--drop-rate", 0, 0, 0.999999);
    o.size = a.integer("--size", o.size, 64, 4096);
    o.supersample = a.integer("--supersample", o.supersample, 1, 4);
    o.depth = a.flag("--depth");
    o.threads = a.integer("--threads", o.threads, 1, 64);
    o.calibration = a.choice("--calibration", {"fit", "target"}, o.calibration);
    o.force = a.flag("--force");
    o.vehicle = a.choice("--vehicle", {"flight", "ground"}, o.vehicle);
    o.cameraRate = a.real("--camera-rate", o.cameraRate, 1, 200);
    o.slip = a.real("--slip", 0, 0, 0.5);
    o.lateralSlip = a.real("--lateral-slip", 0, 0, 1);
    o.speed = a.real("--speed", o.speed, 1e-6, 3);
    o.yawTurnAt = a.real("--yaw-turn-at", -1, 0, 1e6);
    o.yawTurnDeg = a.real("--yaw-turn-deg", o.yawTurnDeg, -3600, 3600);
    o.yawTurnDuration = a.real("--yaw-turn-duration", o.yawTurnDuration, 1e-3, 100);
    o.ideal = a.flag("--ideal");
    o.exposureTime = a.real("--exposure-time", o.exposureTime, 0, 0.1);
    try {
        o.scene = parseScene(o.sceneArg);
        ImuNoise::preset(o.imuPreset);
    } catch (const cv::Exception& e) {
        throw UsageError{e.err};
    }
    if (o.vehicle == "ground" && o.scene != SceneType::URBAN_CANYON && o.scene != SceneType::INDOOR)
        throw UsageError{"--vehicle ground needs --scene urban_canyon or indoor"};
    if (a.has("--exposure-time") && !o.sensorModel())
        throw UsageError{"--exposure-time needs --scene urban_loop or fast_yaw without --ideal"};
    if (o.yawTurnAt >= 0 && o.vehicle != "flight") throw UsageError{"--yaw-turn-at needs --vehicle flight"};
    return o;
}

/** The standard mirror scaled to an image of size px (same field of view). */
HyperbolicMirrorParams mirrorForSize(int size) { return HyperbolicMirrorParams::standardForSize(size); }

void writeCameraYaml(const std::string& path, const HyperbolicCamera& cam, const Options& o) {
    FileStorage fs(path, FileStorage::WRITE);
    if (!fs.isOpened()) throw UsageError{"cannot write '" + path + "'"};
    const HyperbolicMirrorParams& p = cam.params();
    fs << "model"
       << "hyperbolic_mirror"
       << "a" << p.a << "b" << p.b << "focal" << p.focal << "cx" << p.center.x << "cy" << p.center.y << "width"
       << p.size.width << "height" << p.size.height << "rim_radius" << p.rimRadius << "self_radius_px" << p.selfRadius;
    Matx33d R_BC;
    Vec3d t_BC;
    Flight::cameraToBody(R_BC, t_BC);
    fs << "R_body_camera" << Mat(R_BC) << "t_body_camera" << Mat(t_BC);
    fs << "camera_rate_hz" << o.cameraRate << "imu_rate_hz" << kImuRate << "imu_preset" << o.imuPreset
       << "imu_time_offset_s" << o.timeOffset;
    const ImuNoise n = ImuNoise::preset(o.imuPreset);
    fs << "gyroscope_noise_density" << n.gyroNoise << "gyroscope_random_walk" << n.gyroBiasWalk
       << "accelerometer_noise_density" << n.accNoise << "accelerometer_random_walk" << n.accBiasWalk;
}

/** imu0/sensor.yaml (the preset's densities; the IMU is the body) and cam0/sensor.yaml (camera-to-IMU), EuRoC style,
so omnivo_run --imu fuses with the noise and rig this sequence was made with. */
void writeRigYaml(SequenceWriter& writer, const Options& o) {
    SensorYaml imu;
    imu.sensorType = "imu";
    imu.rateHz = kImuRate;
    imu.noise = ImuNoise::preset(o.imuPreset);
    writeSensorYaml(writer.path("imu0/sensor.yaml"), imu);
    SensorYaml cam;
    cam.sensorType = "camera";
    cam.rateHz = o.cameraRate;
    cam.resolution = Size(o.size, o.size);
    Flight::cameraToBody(cam.R_BS, cam.t_BS);
    utils::fs::createDirectories(writer.path("cam0"));
    writeSensorYaml(writer.path("cam0/sensor.yaml"), cam);
}

StampedPose cameraPose(const FlightState& st) {
    Matx33d R_BC;
    Vec3d t_BC;
    Flight::cameraToBody(R_BC, t_BC);
    return StampedPose::fromRotation(st.t, st.position + st.R * t_BC, st.R * R_BC);
}

/** The body motion: a flight of the scene, or the ground vehicle driven along the scene's ground route. */
struct Motion {
    Ptr<Flight> flight;
    Ptr<GroundVehicle> ground;
    double duration() const { return flight ? flight->duration() : ground->time(); }
    double pathLength() const { return flight ? flight->pathLength() : ground->pathLength(); }
    FlightState state(double t) const { return flight ? flight->state(t) : ground->state(t); }
    std::vector<ImuSample> imu(const ImuNoise& noise, uint64 seed, double offset) const {
        return flight ? synthesizeImu(*flight, kImuRate, noise, seed, offset)
                      : synthesizeImu(*ground, kImuRate, noise, seed, offset);
    }
};

/** Camera poses across the exposure centred on t (clamped to the motion), for the motion blur. */
std::vector<StampedPose> exposurePoses(const Motion& motion, double t, const SensorModel& sensor) {
    std::vector<StampedPose> poses;
    const int K = sensor.exposureSamples;
    for (int k = 0; k < K; ++k) {
        const double tk = t + ((k + 0.5) / K - 0.5) * sensor.exposureTime;
        poses.push_back(cameraPose(motion.state(std::min(motion.duration(), std::max(0.0, tk)))));
    }
    return poses;
}

Motion makeMotion(const Options& o) {
    Motion m;
    if (o.vehicle == "flight") {
        m.flight = makePtr<Flight>(o.scene);
        if (o.yawTurnAt >= 0) {
            if (o.yawTurnAt > m.flight->duration())
                throw UsageError{format("--yaw-turn-at %g is after the end of the flight (%g s)", o.yawTurnAt,
                                        m.flight->duration())};
            m.flight->addYawTurn(o.yawTurnAt, o.yawTurnDuration, o.yawTurnDeg * CV_PI / 180);
        }
        return m;
    }
    GroundVehicleOptions vehicle;
    vehicle.lateralSlip = o.lateralSlip;
    RouteFollowerOptions follower;
    follower.cruiseSpeed = o.speed;
    if (o.scene == SceneType::INDOOR) follower.cruiseSpeed = std::min(o.speed, 0.6);  // a 1.5 m radius circle
    m.ground = makePtr<GroundVehicle>(driveRoute(groundRoute(o.scene), vehicle, follower));
    return m;
}

/** wheels0/data.csv of the ground vehicle up to the last frame (encoder seed from the scene seed). */
void writeWheels(SequenceWriter& writer, const Options& o, const GroundVehicle& vehicle, double lastTime) {
    WheelEncoderOptions enc;
    enc.longitudinalSlip = o.slip;
    std::vector<WheelSample> wheels = synthesizeWheels(vehicle, enc, (uint64)o.seed * 31 + 7);
    while (!wheels.empty() && wheels.back().t > lastTime + 1e-9) wheels.pop_back();
    utils::fs::createDirectories(writer.path("wheels0"));
    writeWheelCsv(writer.path("wheels0/data.csv"), wheels);
}

int run(const Options& o) {
    setNumThreads((int)o.threads);
    const Motion motion = makeMotion(o);
    const long available = (long)std::floor(motion.duration() * o.cameraRate + 1e-9) + 1;
    if (o.frames > available)
        throw UsageError{format("--frames %ld exceeds the %ld frames of the %s %s", o.frames, available,
                                o.sceneArg.c_str(), o.vehicle == "flight" ? "flight" : "ground route")};
    const long frames = o.frames > 0 ? o.frames : available;
    rv::cli::prepareOutputDir("--out", o.out, o.force);
    SequenceWriter writer(o.out);
    const HyperbolicCamera camera(mirrorForSize((int)o.size));
    const double rim = camera.rimImageRadius();
    // The calibration file: Eq. 2.11 fitted to the mirror geometry, or calibrated from rendered board views.
    Ptr<PolynomialCamera> calibPtr;
    double calibRms = 0;
    if (o.calibration == "target") {
        try {
            const PolynomialCalibration c = calibrateFromRenderedTarget(camera);
            calibPtr = c.camera;
            calibRms = c.rmsPx;
            std::fprintf(stderr, "omni_sim: calibrated from %d rendered board views, rms %.3f px\n", c.views, c.rmsPx);
        } catch (const cv::Exception& e) {
            if (e.code != Error::StsError) throw;
            std::cerr << "omni_sim: " << e.err << "\n";
            return rv::cli::kNoResult;
        }
    } else {
        calibPtr = makePtr<PolynomialCamera>(PolynomialCamera::fitToModel(
            camera, camera.params().center, Vec2d(camera.params().selfRadius + 1, rim - 1), 4));
    }
    const PolynomialCamera& calib = *calibPtr;
    writeMultiFovIntrinsics(writer.path("info/intrinsics.txt"), calib);  // the Multi-FoV layout
    calib.writeOCamCalib(writer.path("calib_results.txt"));
    writeCameraYaml(writer.path("info/camera.yml"), camera, o);

    Ptr<OmniRenderer> renderer;
    SyntheticScene scene;
    if (!o.trajectoryOnly) {
        RenderOptions ro;
        ro.supersample = (int)o.supersample;
        if (o.ideal) ro.vignetting = ro.noiseSigma = 0;
        ro.sensor.enabled = o.sensorModel();
        ro.sensor.exposureTime = o.exposureTime;
        renderer = makePtr<OmniRenderer>(camera, ro);
        scene = SyntheticScene::create(o.scene, (uint64)o.seed);
        rv::cli::writeImageAtomic(writer.path("info/mask.png"), renderer->mask());
    }
    AutoExposure exposure(renderer ? renderer->options().sensor : SensorModel());
    std::vector<double> gains;
    RNG dropRng((uint64)o.seed * 7 + 3);
    int written = 0, dropped = 0;
    double lastTime = 0;
    const auto start = std::chrono::steady_clock::now();
    // Ctrl-C: the frames rendered so far become a complete, shorter sequence (index, IMU, ground truth), exit 130
    rv::cli::stopOnSignals();
    long simulated = 0;
    for (long i = 0; i < frames && (i == 0 || !rv::cli::stopRequested()); ++i, ++simulated) {  // >= 1 frame
        const double t = i / o.cameraRate;
        lastTime = t;
        if (i > 0 && o.dropRate > 0 && dropRng.uniform(0.0, 1.0) < o.dropRate) {
            ++dropped;
            continue;
        }
        const StampedPose pose = cameraPose(motion.state(t));
        Mat image, depth;
        const uint64 noiseSeed = (uint64)(o.seed * 100003 + i);
        if (renderer && o.sensorModel()) {
            double level = 0;
            renderer->renderExposure(scene, exposurePoses(motion, t, renderer->options().sensor), exposure.gain(),
                                     image, &level, noiseSeed);
            Mat unused;
            if (o.depth) renderer->render(scene, pose, unused, &depth, noiseSeed);  // depth of the mid-exposure pose
            gains.push_back(exposure.gain());
            if (renderer->options().sensor.autoExposure) exposure.update(level, 1.0 / o.cameraRate);
        } else if (renderer) {
            renderer->render(scene, pose, image, o.depth ? &depth : nullptr, noiseSeed);
        }
        writer.addFrame((int)i + 1, t, pose, image, depth);  // Multi-FoV ids start at 1
        ++written;
        if (renderer && (i % 50 == 0 || i + 1 == frames)) {
            const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            std::fprintf(stderr, "\romni_sim: %s frame %ld/%ld (%.3f s/frame)", o.sceneArg.c_str(), i + 1, frames,
                         s / (written ? written : 1));
        }
    }
    if (renderer) std::fprintf(stderr, "\n");
    writer.finish();

    // IMU over the rendered time span (plus the whole flight when all frames are requested).
    std::vector<ImuSample> imu = motion.imu(ImuNoise::preset(o.imuPreset), (uint64)o.seed + 1, o.timeOffset);
    while (!imu.empty() && imu.back().t > lastTime + o.timeOffset + 1e-9) imu.pop_back();
    utils::fs::createDirectories(writer.path("imu0"));
    writeImuCsv(writer.path("imu0/data.csv"), imu);
    writeRigYaml(writer, o);
    if (motion.ground) writeWheels(writer, o, *motion.ground, lastTime);

    Trajectory body;
    for (long i = 0; i < simulated; ++i) {
        const FlightState st = motion.state(i / o.cameraRate);
        body.push_back(StampedPose::fromRotation(st.t, st.position, st.R));
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::ostringstream js;
    js << "{\n  \"scene\": \"" << o.sceneArg << "\",\n  \"seed\": " << o.seed << ",\n  \"frames\": " << written
       << ",\n  \"dropped_frames\": " << dropped << ",\n  \"rendered\": " << (renderer ? "true" : "false")
       << ",\n  \"image_size\": [" << o.size << ", " << o.size << "],\n  \"camera_rate_hz\": " << o.cameraRate
       << ",\n  \"imu_rate_hz\": " << kImuRate << ",\n  \"imu_samples\": " << imu.size() << ",\n  \"imu_preset\": \""
       << o.imuPreset << "\",\n  \"imu_time_offset_s\": " << o.timeOffset << ",\n  \"duration_s\": " << lastTime
       << ",\n  \"path_length_m\": " << pathLength(body) << ",\n  \"flight_path_length_m\": " << motion.pathLength()
       << ",\n  \"flight_duration_s\": " << motion.duration() << ",\n  \"vehicle\": \"" << o.vehicle
       << "\",\n  \"wheel_slip\": " << o.slip << ",\n  \"calibration\": \"" << o.calibration
       << "\",\n  \"image_formation\": \"" << o.imageFormation()
       << "\",\n  \"exposure_time_s\": " << (o.sensorModel() ? o.exposureTime : 0)
       << ",\n  \"exposure_gain_min\": " << (gains.empty() ? 1 : *std::min_element(gains.begin(), gains.end()))
       << ",\n  \"exposure_gain_max\": " << (gains.empty() ? 1 : *std::max_element(gains.begin(), gains.end()))
       << ",\n  \"calibration_rms_px\": " << calibRms << ",\n  \"wall_time_s\": " << seconds << "\n}\n";
    rv::cli::writeFileAtomic(writer.path("summary.json"), js.str());
    std::printf("omni_sim: wrote %d frames (%d dropped) of %s to %s\n", written, dropped, o.sceneArg.c_str(),
                o.out.c_str());
    if (simulated < frames) {
        std::fprintf(stderr, "omni_sim: interrupted after %ld of %ld frames (a complete shorter sequence is written)\n",
                     simulated, frames);
        return rv::cli::kInterrupted;
    }
    return rv::cli::kOk;
}

}  // namespace

int main(int argc, char** argv) {
    return rv::cli::runMain("omni_sim", [&] {
        const rv::cli::Args args = rv::cli::Args::fromNames(argc, argv,
                                                            {"--scene",
                                                             "--out",
                                                             "--frames",
                                                             "--seed",
                                                             "--imu-preset",
                                                             "--time-offset",
                                                             "--drop-rate",
                                                             "--size",
                                                             "--supersample",
                                                             "--threads",
                                                             "--calibration",
                                                             "--vehicle",
                                                             "--camera-rate",
                                                             "--slip",
                                                             "--lateral-slip",
                                                             "--speed",
                                                             "--yaw-turn-at",
                                                             "--yaw-turn-deg",
                                                             "--yaw-turn-duration",
                                                             "--exposure-time"},
                                                            {"--trajectory-only", "--depth", "--force", "--ideal"});
        if (args.helpRequested()) {
            std::cout << kUsage << "\n";
            return int(rv::cli::kOk);
        }
        return run(parse(args));
    });
}

// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// WheelPi's estimator: wheel dead reckoning, omni VO, VO + IMU, or VO + IMU + wheels in one error-state EKF.
#include "wheelpi/pipeline.hpp"
#include <opencv2/core/utility.hpp>
#include <cmath>

namespace rv {
namespace apps {

using namespace cv;
using namespace cv::omnivio;
using cv::omnieval::StampedPose;

namespace {
double msSince(int64 tick) { return 1e3 * (double)(getTickCount() - tick) / getTickFrequency(); }

StampedPose compose(const StampedPose& a, const Matx33d& R, const Vec3d& t) {
    return StampedPose::fromRotation(a.t, a.position + a.rotation() * t, a.rotation() * R);
}
}  // namespace

WheelPiSensors parseWheelPiSensors(const std::string& name) {
    if (name == "wheels") return WheelPiSensors::WHEELS;
    if (name == "wheels+imu") return WheelPiSensors::WHEELS_IMU;
    if (name == "vo") return WheelPiSensors::VO;
    if (name == "vo+imu") return WheelPiSensors::VO_IMU;
    if (name == "all") return WheelPiSensors::ALL;
    CV_Error_(Error::StsBadArg, ("sensors must be wheels, wheels+imu, vo, vo+imu or all, got '%s'", name.c_str()));
}

std::string wheelPiSensorsName(WheelPiSensors s) {
    switch (s) {
        case WheelPiSensors::WHEELS:
            return "wheels";
        case WheelPiSensors::WHEELS_IMU:
            return "wheels+imu";
        case WheelPiSensors::VO:
            return "vo";
        case WheelPiSensors::VO_IMU:
            return "vo+imu";
        default:
            return "all";
    }
}

cv::omnivio::OmniVoOptions groundVoOptions() {
    cv::omnivio::OmniVoOptions o;
    o.imuInitSeconds = 0.9;
    o.ekf.initialGyroBiasSigma = 1e-3;
    o.visionCovarianceScale = 10;
    return o;
}

double restGyroBiasSigma(const omnidata::ImuNoise& noise, double seconds) {
    if (!(seconds > 0) || !std::isfinite(seconds) || !(noise.gyroNoise >= 0) || !std::isfinite(noise.gyroNoise) ||
        !(noise.gyroBiasWalk >= 0) || !std::isfinite(noise.gyroBiasWalk))
        CV_Error_(Error::StsBadArg, ("restGyroBiasSigma: seconds %g must be > 0 and the gyro densities (%g, %g) >= 0",
                                     seconds, noise.gyroNoise, noise.gyroBiasWalk));
    const double white = noise.gyroNoise * noise.gyroNoise / seconds;
    const double walk = noise.gyroBiasWalk * noise.gyroBiasWalk * seconds;
    return std::max(1e-6, std::sqrt(white + walk));
}

void WheelPiOptions::validate() const {
    vo.validate();
    wheels.validate();
    calibration.validate();
    standstill.validate();
    if (!(maxWheelGap > 0) || !std::isfinite(maxWheelGap))
        CV_Error_(Error::StsBadArg, ("WheelPiOptions: maxWheelGap must be > 0 s, got %g", maxWheelGap));
}

struct WheelPiPipeline::Impl {
    WheelPiOptions options;
    std::unique_ptr<OmniVisualOdometry> vo;  // null for WHEELS and WHEELS_IMU
    std::unique_ptr<ImuEkf> ekf;             // WHEELS_IMU: the EKF without vision
    std::vector<omnidata::ImuSample> imuInit;
    WheelOdometry deadReckoning;
    StandstillDetector standstill;
    double fusionStart = HUGE_VAL;  // first wheel sample the fusion EKF was running at
    int standstillUpdates = 0;
    WheelPiEstimate estimate;
    double lastWheelT = -HUGE_VAL, lastImuT = -HUGE_VAL, wheelMs = 0;
    // The yaw-rate row's interval: IMU gyro readings and wheel distances since it started (at a wheel sample).
    Vec3d gyroSum;
    int gyroCount = 0;
    double leftDistance = 0, rightDistance = 0, yawInterval = 0;
    bool calibrated = false;  // the fusion EKF carries the wheel calibration states
    int gaps = 0, updates = 0, rejected = 0;

    Impl(const omnicam::CameraModel& camera, const WheelPiOptions& o, const Mat& mask)
        : options(o), deadReckoning(o.wheels), standstill(o.standstill) {
        options.vo.useImu = o.sensors == WheelPiSensors::VO_IMU || o.sensors == WheelPiSensors::ALL;
        options.validate();
        if (options.gyroBiasFromRest)
            options.vo.ekf.initialGyroBiasSigma = restGyroBiasSigma(options.vo.ekf.noise, options.vo.imuInitSeconds);
        calibrated = options.calibration.enabled &&
                     (o.sensors == WheelPiSensors::WHEELS_IMU || o.sensors == WheelPiSensors::ALL);
        if (calibrated) options.calibration.addStatesTo(options.vo.ekf, options.wheels.trackWidth);
        if (o.sensors == WheelPiSensors::WHEELS_IMU)
            ekf.reset(new ImuEkf(options.vo.ekf));
        else if (o.sensors != WheelPiSensors::WHEELS)
            vo.reset(new OmniVisualOdometry(camera, options.vo, mask));
    }

    /** The EKF that takes the wheel updates, if it is running: the VO's (all) or our own (wheels+imu). */
    const ImuEkf* fusionEkf() const {
        if (ekf) return ekf->isInitialized() ? ekf.get() : nullptr;
        return vo && vo->isFusingImu() && vo->ekf().isInitialized() ? &vo->ekf() : nullptr;
    }

    void feedImu(const omnidata::ImuSample& s) {
        gyroSum += s.gyro;
        ++gyroCount;
        standstill.addImu(s);
        if (vo) vo->feedImu(s.t, s.gyro, s.acc);  // ignored by the VO unless it fuses the IMU
        if (!ekf) return;
        if (ekf->isInitialized()) {
            ekf->propagate(s);
            return;
        }
        // Static initialisation as the VO does it: a window of imuInitSeconds at rest, slid until it is.
        imuInit.push_back(s);
        if (imuInit.back().t - imuInit.front().t < options.vo.imuInitSeconds) return;
        try {
            ekf->initializeAtRest(imuInit);
        } catch (const cv::Exception&) {
            imuInit.erase(imuInit.begin(), imuInit.begin() + imuInit.size() / 2);
        }
    }

    void feedWheels(double t, double left, double right) {
        if (!std::isfinite(t) || !std::isfinite(left) || !std::isfinite(right))
            CV_Error_(Error::StsBadArg,
                      ("WheelPiPipeline::feedWheels: t=%g left=%g right=%g must be finite", t, left, right));
        if (!(t > lastWheelT))
            CV_Error_(Error::StsBadArg,
                      ("WheelPiPipeline::feedWheels: t=%.9f does not increase (previous %.9f)", t, lastWheelT));
        const int64 tick = getTickCount();
        if (t - lastWheelT > options.maxWheelGap && std::isfinite(lastWheelT)) ++gaps;
        const double dt = std::isfinite(lastWheelT) ? t - lastWheelT : 0;
        lastWheelT = t;
        const omnidata::WheelSample s{t, left, right};
        deadReckoning.feed(s);
        const ImuEkf* fused = fusionEkf();
        if (fused && (ekf || options.sensors == WheelPiSensors::ALL)) {
            Mat residual, H, R;
            if (calibrated)
                calibratedWheelMeasurement(fused->state(), WheelCalibration::fromEkf(*fused), s, options.wheels,
                                           residual, H, R);
            else
                wheelVelocityMeasurement(fused->state(), s, options.wheels, residual, H, R);
            ++updates;
            if (!updateFusion(residual, H, R)) ++rejected;
            if (calibrated && options.calibration.useYawRate) fuseYawRate(*fused, s, dt);
        }
        fuseStandstill(fused, s);
        if (!fused || (!ekf && options.sensors != WheelPiSensors::ALL)) {
            resetYawInterval();  // the interval starts once the EKF runs
        }
        wheelMs += msSince(tick);
    }

    /** A still window that ends at this wheel sample: the zero-rate (and zero-velocity) rows, unless the window
    began before the EKF ran (its initialisation already averaged those gyro samples). */
    void fuseStandstill(const ImuEkf* fused, const omnidata::WheelSample& s) {
        if (fused && !std::isfinite(fusionStart)) fusionStart = s.t;
        Vec3d meanGyro;
        double seconds = 0;
        if (!standstill.addWheels(s, meanGyro, seconds) || !options.standstill.enabled) return;
        if (!fused || (!ekf && options.sensors != WheelPiSensors::ALL) || s.t - seconds < fusionStart) return;
        Mat residual, H, R;
        if (options.standstill.zeroRate) {
            zeroRateMeasurement(fused->state(), meanGyro, seconds, options.vo.ekf.noise.gyroNoise, residual, H, R);
            updateFusion(residual, H, R);
        }
        if (options.standstill.velocitySigma > 0) {
            zeroVelocityMeasurement(fused->state(), options.standstill.velocitySigma, residual, H, R);
            updateFusion(residual, H, R);
        }
        ++standstillUpdates;
    }

    bool updateFusion(const Mat& residual, const Mat& H, const Mat& R) {
        return ekf ? ekf->update(residual, H, R) : vo->updateEkf(residual, H, R);
    }

    void resetYawInterval() {
        gyroSum = Vec3d();
        gyroCount = 0;
        leftDistance = rightDistance = yawInterval = 0;
    }

    /** Adds the sample (held over dt) to the yaw-rate interval; at its end, the yaw-rate row of the interval. */
    void fuseYawRate(const ImuEkf& fused, const omnidata::WheelSample& s, double dt) {
        leftDistance += s.left * dt;
        rightDistance += s.right * dt;
        yawInterval += dt;
        if (yawInterval < options.calibration.yawRateInterval) return;
        if (gyroCount > 0) {
            Mat residual, H, R;
            const omnidata::WheelSample mean{s.t, leftDistance / yawInterval, rightDistance / yawInterval};
            wheelYawRateMeasurement(fused.state(), WheelCalibration::fromEkf(fused), mean, gyroSum * (1.0 / gyroCount),
                                    yawInterval, options.vo.ekf.noise.gyroNoise, options.calibration, residual, H, R);
            updateFusion(residual, H, R);
        }
        resetYawInterval();
    }

    const WheelPiEstimate& feedImage(double t, const Mat& image) {
        const int64 tick = getTickCount();
        WheelPiEstimate e;
        e.t = t;
        Matx33d R_BC = options.vo.ekf.R_BC;
        Vec3d t_BC = options.vo.ekf.t_BC;
        if (vo) {
            const VoFrameResult& r = vo->feedImage(t, image);
            e.timing.voMs = r.timing.totalMs;
            e.valid = r.poseValid;
            e.camera = r.pose;
            e.covariance = r.covariance;
            e.state = voStateName(r.state);
            e.events = r.eventText();
            if (vo->isFusingImu() && vo->ekf().isInitialized()) e.velocity = vo->ekf().state().v;
        } else if (ekf) {
            e.valid = ekf->isInitialized();
            if (e.valid) {
                ekf->propagateTo(std::max(t, ekf->state().t));
                e.camera = ekf->cameraPose();
                e.velocity = ekf->state().v;
                const Matx<double, 16, 16> P = ekf->covariance();
                for (int i = 0; i < 3; ++i) e.covariance(3 + i, 3 + i) = P(i, i);
            }
            e.state = e.valid ? "imu+wheels" : "waiting-for-imu";
        } else {
            e.valid = deadReckoning.started();
            e.camera = compose(deadReckoning.bodyPose(), R_BC, t_BC);
            e.state = e.valid ? "dead-reckoning" : "no-wheels";
            const Vec2d rates = deadReckoning.rates();
            const double yaw = deadReckoning.planarPose()[2];
            e.velocity = Vec3d(rates[0] * std::cos(yaw), rates[0] * std::sin(yaw), 0);
        }
        e.camera.t = t;
        e.body = compose(e.camera, R_BC.t(), -(R_BC.t() * t_BC));
        if (options.sensors == WheelPiSensors::ALL && !std::isfinite(lastWheelT))
            e.events += std::string(e.events.empty() ? "" : "; ") + "no wheel samples yet";
        e.timing.wheelsMs = wheelMs;
        e.timing.totalMs = msSince(tick) + wheelMs;
        wheelMs = 0;
        estimate = e;
        return estimate;
    }

    StampedPose bodyPoseNow(bool& valid) const {
        if (const ImuEkf* f = fusionEkf()) {
            valid = true;
            return f->bodyPose();
        }
        if (ekf) {
            valid = false;
            return StampedPose();
        }
        if (!vo) {
            valid = deadReckoning.started();
            return deadReckoning.bodyPose();
        }
        valid = estimate.valid;
        return estimate.body;
    }
};

WheelPiPipeline::WheelPiPipeline(const omnicam::CameraModel& camera, const WheelPiOptions& options, const Mat& mask)
    : impl_(new Impl(camera, options, mask)) {}
WheelPiPipeline::~WheelPiPipeline() = default;

void WheelPiPipeline::feedImu(const omnidata::ImuSample& s) {
    if (!(s.t > impl_->lastImuT))
        CV_Error_(Error::StsBadArg,
                  ("WheelPiPipeline::feedImu: t=%.9f does not increase (previous %.9f)", s.t, impl_->lastImuT));
    impl_->lastImuT = s.t;
    impl_->feedImu(s);
}
void WheelPiPipeline::feedWheels(double t, double left, double right) { impl_->feedWheels(t, left, right); }
const WheelPiEstimate& WheelPiPipeline::feedImage(double t, const Mat& image) { return impl_->feedImage(t, image); }
const WheelPiEstimate& WheelPiPipeline::last() const { return impl_->estimate; }
StampedPose WheelPiPipeline::bodyPoseNow(bool& valid) const { return impl_->bodyPoseNow(valid); }
bool WheelPiPipeline::wheelCalibration(WheelCalibration& calibration) const {
    const ImuEkf* fused = impl_->fusionEkf();
    if (!impl_->calibrated || !fused) return false;
    calibration = WheelCalibration::fromEkf(*fused);
    return true;
}
int WheelPiPipeline::wheelGaps() const { return impl_->gaps; }
int WheelPiPipeline::wheelUpdates() const { return impl_->updates; }
int WheelPiPipeline::wheelRejected() const { return impl_->rejected; }
int WheelPiPipeline::standstillUpdates() const { return impl_->standstillUpdates; }
const OmniVisualOdometry* WheelPiPipeline::visualOdometry() const { return impl_->vo.get(); }
const WheelPiOptions& WheelPiPipeline::options() const { return impl_->options; }

}  // namespace apps
}  // namespace rv

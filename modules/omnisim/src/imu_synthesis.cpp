// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// IMU synthesis from a body motion: white noise + bias random walk (Kalibr / EuRoC noise model).
#include "precomp.hpp"
#include "opencv2/omnisim/imu_synthesizer.hpp"
#include "random_draws.hpp"

namespace cv {
namespace omnisim {

ImuSynthesizer::ImuSynthesizer(double rate, const ImuNoise& noise, uint64 seed, double timeOffset)
    : noise_(noise),
      rng_(seed),
      sqrtRate_(std::sqrt(rate)),
      timeOffset_(timeOffset),
      bg_(noise.gyroBias0),
      ba_(noise.accBias0) {
    if (!(rate > 0) || !std::isfinite(rate))
        CV_Error_(Error::StsBadArg, ("synthesizeImu: rate must be > 0, got %g", rate));
    if (!(noise.gyroNoise >= 0 && noise.accNoise >= 0 && noise.gyroBiasWalk >= 0 && noise.accBiasWalk >= 0))
        CV_Error(Error::StsBadArg, "ImuSynthesizer: noise densities must be >= 0");
    if (!std::isfinite(timeOffset)) CV_Error(Error::StsBadArg, "ImuSynthesizer: timeOffset must be finite");
}

Vec3d ImuSynthesizer::gauss3(double sigma) { return detail::gaussianVec3(rng_, sigma); }

ImuSample ImuSynthesizer::sample(const FlightState& st) {
    ImuSample s;
    s.t = st.t + timeOffset_;
    s.gyro = st.omegaBody + bg_ + gauss3(noise_.gyroNoise * sqrtRate_);
    s.acc = st.R.t() * (st.acceleration + Vec3d(0, 0, 9.81)) + ba_ + gauss3(noise_.accNoise * sqrtRate_);
    bg_ += gauss3(noise_.gyroBiasWalk / sqrtRate_);
    ba_ += gauss3(noise_.accBiasWalk / sqrtRate_);
    return s;
}

namespace {
/** The samples at i / rate, i = 0 .. floor(duration * rate), of a motion with a state(t). */
template <class Motion>
std::vector<ImuSample> sampleMotion(const Motion& motion, double duration, double rate, const ImuNoise& noise,
                                    uint64 seed, double timeOffset) {
    ImuSynthesizer imu(rate, noise, seed, timeOffset);
    std::vector<ImuSample> out;
    const long n = (long)std::floor(duration * rate + 1e-9);
    for (long i = 0; i <= n; ++i) out.push_back(imu.sample(motion.state(i / rate)));
    return out;
}
}  // namespace

std::vector<ImuSample> synthesizeImu(const Flight& flight, double rate, const ImuNoise& noise, uint64 seed,
                                     double timeOffset) {
    return sampleMotion(flight, flight.duration(), rate, noise, seed, timeOffset);
}

std::vector<ImuSample> synthesizeImu(const GroundVehicle& vehicle, double rate, const ImuNoise& noise, uint64 seed,
                                     double timeOffset) {
    return sampleMotion(vehicle, vehicle.time(), rate, noise, seed, timeOffset);
}

}  // namespace omnisim
}  // namespace cv

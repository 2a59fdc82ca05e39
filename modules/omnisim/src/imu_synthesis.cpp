// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// IMU synthesis from a body motion: white noise + bias random walk (Kalibr / EuRoC noise model).
#include "precomp.hpp"

namespace cv {
namespace omnisim {

ImuSynthesizer::ImuSynthesizer(double rate, const ImuNoise& noise, uint64 seed, double timeOffset)
    : rate_(rate), timeOffset_(timeOffset), noise_(noise), rng_(seed), bg_(noise.gyroBias0), ba_(noise.accBias0) {
    if (!(rate > 0) || !std::isfinite(rate)) CV_Error_(Error::StsBadArg, ("synthesizeImu: rate must be > 0, got %g", rate));
}

std::vector<ImuSample> ImuSynthesizer::readUpTo(const std::function<FlightState(double)>& state, double tEnd) {
    const double sqrtRate = std::sqrt(rate_);
    auto gauss3 = [this](double sigma) {
        return Vec3d(rng_.gaussian(sigma), rng_.gaussian(sigma), rng_.gaussian(sigma));
    };
    std::vector<ImuSample> out;
    for (; next_ <= (long)std::floor(tEnd * rate_ + 1e-9); ++next_) {
        const FlightState st = state(next_ / rate_);
        ImuSample s;
        s.t = st.t + timeOffset_;
        s.gyro = st.omegaBody + bg_ + gauss3(noise_.gyroNoise * sqrtRate);
        s.acc = st.R.t() * (st.acceleration + Vec3d(0, 0, 9.81)) + ba_ + gauss3(noise_.accNoise * sqrtRate);
        out.push_back(s);
        bg_ += gauss3(noise_.gyroBiasWalk / sqrtRate);
        ba_ += gauss3(noise_.accBiasWalk / sqrtRate);
    }
    return out;
}

std::vector<ImuSample> synthesizeImu(const Flight& flight, double rate, const ImuNoise& noise, uint64 seed,
                                     double timeOffset) {
    ImuSynthesizer imu(rate, noise, seed, timeOffset);
    return imu.readUpTo([&flight](double t) { return flight.state(t); }, flight.duration());
}

std::vector<ImuSample> synthesizeImu(const GroundVehicle& vehicle, double rate, const ImuNoise& noise, uint64 seed,
                                     double timeOffset) {
    ImuSynthesizer imu(rate, noise, seed, timeOffset);
    return imu.readUpTo([&vehicle](double t) { return vehicle.state(t); }, vehicle.time());
}

}  // namespace omnisim
}  // namespace cv

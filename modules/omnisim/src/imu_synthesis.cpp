// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// IMU synthesis from a flight: white noise + bias random walk (Kalibr / EuRoC noise model).
#include "precomp.hpp"

namespace cv {
namespace omnisim {

std::vector<ImuSample> synthesizeImu(const Flight& flight, double rate, const ImuNoise& noise, uint64 seed,
                                     double timeOffset) {
    if (!(rate > 0)) CV_Error_(Error::StsBadArg, ("synthesizeImu: rate must be > 0, got %g", rate));
    RNG rng(seed);
    const double sqrtRate = std::sqrt(rate);
    Vec3d bg = noise.gyroBias0, ba = noise.accBias0;
    auto gauss3 = [&rng](double sigma) {
        return Vec3d(rng.gaussian(sigma), rng.gaussian(sigma), rng.gaussian(sigma));
    };
    std::vector<ImuSample> out;
    const int n = (int)std::floor(flight.duration() * rate + 1e-9);
    for (int i = 0; i <= n; ++i) {
        const FlightState st = flight.state(i / rate);
        ImuSample s;
        s.t = st.t + timeOffset;
        s.gyro = st.omegaBody + bg + gauss3(noise.gyroNoise * sqrtRate);
        s.acc = st.R.t() * (st.acceleration + Vec3d(0, 0, 9.81)) + ba + gauss3(noise.accNoise * sqrtRate);
        out.push_back(s);
        bg += gauss3(noise.gyroBiasWalk / sqrtRate);
        ba += gauss3(noise.accBiasWalk / sqrtRate);
    }
    return out;
}

}  // namespace omnisim
}  // namespace cv

// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Wheel encoder synthesis: quantised tick counts, traction slip and timing noise (issue #13, WheelPi).
#include "precomp.hpp"
#include "option_check.hpp"

namespace cv {
namespace omnisim {

void WheelEncoderOptions::validate() const {
    const detail::OptionCheck check("WheelEncoderOptions");
    check.positive("rate", rate);
    check(ticksPerRevolution >= 1, "ticksPerRevolution", ticksPerRevolution, ">= 1");
    check.positive("wheelRadius", wheelRadius);
    check(longitudinalSlip >= 0 && longitudinalSlip <= 0.5, "longitudinalSlip", longitudinalSlip, "in [0, 0.5]");
    check(speedNoise >= 0, "speedNoise", speedNoise, ">= 0");
}

WheelEncoder::WheelEncoder(const WheelEncoderOptions& options, uint64 seed) : options_(options), rng_(seed) {
    options_.validate();
}

double WheelEncoder::speed(double ticks, double ticksPerMetreSecond) {
    // A wheel that did not turn reads exactly zero; the timing jitter only blurs moving counts.
    return ticks == 0 ? 0.0 : ticks / ticksPerMetreSecond + rng_.gaussian(options_.speedNoise);
}

std::vector<WheelSample> WheelEncoder::readUpTo(const GroundVehicle& vehicle) {
    const WheelEncoderOptions& o = options_;
    const double ticksPerMetre = o.ticksPerRevolution / (2 * CV_PI * o.wheelRadius);
    const double dt = 1 / o.rate;
    std::vector<WheelSample> out;
    for (; next_ / o.rate <= vehicle.time() + 1e-9; ++next_) {
        const double t = next_ / o.rate;
        const Vec2d distance = vehicle.wheelDistances(std::min(t, vehicle.time())) * (1 + o.longitudinalSlip);
        const Vec2d ticks(std::floor(distance[0] * ticksPerMetre), std::floor(distance[1] * ticksPerMetre));
        WheelSample s;
        s.t = t;
        s.left = speed(ticks[0] - lastTicks_[0], ticksPerMetre * dt);
        s.right = speed(ticks[1] - lastTicks_[1], ticksPerMetre * dt);
        lastTicks_ = ticks;
        out.push_back(s);
    }
    return out;
}

std::vector<WheelSample> synthesizeWheels(const GroundVehicle& vehicle, const WheelEncoderOptions& options,
                                          uint64 seed) {
    return WheelEncoder(options, seed).readUpTo(vehicle);
}

}  // namespace omnisim
}  // namespace cv

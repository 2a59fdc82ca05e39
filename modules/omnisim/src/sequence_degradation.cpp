// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Degraded sensor data (issue #17): broken frames, timestamps and IMU streams derived from a clean sequence.
#include "precomp.hpp"
#include "opencv2/omnisim/sequence_degradation.hpp"
#include "option_check.hpp"
#include "random_draws.hpp"

namespace cv {
namespace omnisim {

namespace {

struct CaseName {
    DegradationCase kind;
    const char* name;
};

const CaseName kCaseNames[] = {{DegradationCase::NONE, "none"},
                               {DegradationCase::BLACK_FRAMES, "black"},
                               {DegradationCase::BLANK_FRAMES, "blank"},
                               {DegradationCase::OVEREXPOSED_FRAMES, "overexposed"},
                               {DegradationCase::LENS_COVERED, "lens-covered"},
                               {DegradationCase::DROPPED_FRAMES, "dropped"},
                               {DegradationCase::DUPLICATE_TIMESTAMPS, "duplicate-timestamps"},
                               {DegradationCase::NONMONOTONIC_TIMESTAMPS, "nonmonotonic-timestamps"},
                               {DegradationCase::IMU_GAP, "imu-gap"},
                               {DegradationCase::IMU_SPIKES, "imu-spikes"},
                               {DegradationCase::IMU_SATURATION, "imu-saturation"},
                               {DegradationCase::CLOCK_JUMP, "clock-jump"}};

// Independent random streams per purpose, so e.g. the spike directions do not depend on which samples spike.
enum Stream : uint64 { kSelect = 1, kNoise = 2, kDirection = 3 };

void checkIncreasing(const std::vector<double>& times, const char* what) {
    for (size_t i = 1; i < times.size(); ++i)
        if (!(times[i] > times[i - 1]))
            CV_Error_(Error::StsBadArg, ("SequenceDegradation: %s time %zu (%.9f) does not increase (previous %.9f)",
                                         what, i, times[i], times[i - 1]));
}

Vec3d randomDirection(RNG& rng) {
    const Vec3d d = detail::gaussianVec3(rng, 1.0);
    const double n = cv::norm(d);
    return n > 0 ? d * (1.0 / n) : Vec3d(1, 0, 0);
}

Vec3d clipPerAxis(const Vec3d& v, double range) {
    return Vec3d(std::min(std::max(v[0], -range), range), std::min(std::max(v[1], -range), range),
                 std::min(std::max(v[2], -range), range));
}

}  // namespace

DegradationCase parseDegradationCase(const std::string& name) {
    for (const CaseName& c : kCaseNames)
        if (name == c.name) return c.kind;
    std::string names;
    for (const CaseName& c : kCaseNames) names += std::string(names.empty() ? "" : ", ") + c.name;
    CV_Error_(Error::StsBadArg, ("degradation case must be one of %s, got '%s'", names.c_str(), name.c_str()));
}

std::string degradationCaseName(DegradationCase kind) {
    for (const CaseName& c : kCaseNames)
        if (kind == c.kind) return c.name;
    CV_Error_(Error::StsBadArg, ("degradationCaseName: unknown case %d", (int)kind));
}

std::vector<DegradationCase> allDegradationCases() {
    std::vector<DegradationCase> all;
    for (const CaseName& c : kCaseNames)
        if (c.kind != DegradationCase::NONE) all.push_back(c.kind);
    return all;
}

void DegradationOptions::validate() const {
    const detail::OptionCheck check("DegradationOptions");
    degradationCaseName(kind);  // throws for a value outside the enum
    check(start >= 0, "start", start, ">= 0");
    check.positive("duration", duration);
    check(rate > 0 && rate <= 1, "rate", rate, "in (0, 1]");
    check.positive("spikeGyro", spikeGyro);
    check.positive("spikeAcc", spikeAcc);
    check.positive("gyroRange", gyroRange);
    check.positive("accRange", accRange);
    check.positive("clockJump", clockJump);
}

SequenceDegradation::SequenceDegradation(const DegradationOptions& options) : options_(options) { options_.validate(); }

bool SequenceDegradation::inWindow(double t) const {
    return t >= options_.start && t < options_.start + options_.duration;
}

/** A generator per (frame or sample, purpose): the draws do not depend on the order of the calls. */
RNG SequenceDegradation::rngFor(int index, uint64 stream) const {
    return RNG(options_.seed * 0x9E3779B97F4A7C15ULL + (uint64)index * 4 + stream + 1);
}

bool SequenceDegradation::drawn(int index, uint64 stream) const {
    return rngFor(index, stream).uniform(0.0, 1.0) < options_.rate;
}

bool SequenceDegradation::breaksTimestampOrder() const {
    return options_.kind == DegradationCase::DUPLICATE_TIMESTAMPS ||
           options_.kind == DegradationCase::NONMONOTONIC_TIMESTAMPS;
}

std::vector<double> SequenceDegradation::frameTimes(const std::vector<double>& times) const {
    checkIncreasing(times, "frame");
    std::vector<double> out = times;
    if (!breaksTimestampOrder()) return out;
    for (size_t i = 1; i < times.size(); ++i) {
        if (!inWindow(times[i]) || !drawn((int)i, kSelect)) continue;
        const double period = times[i] - times[i - 1];
        out[i] = options_.kind == DegradationCase::DUPLICATE_TIMESTAMPS ? out[i - 1] : times[i] - 1.5 * period;
    }
    return out;
}

bool SequenceDegradation::keepFrame(int index, double t) const {
    return !(options_.kind == DegradationCase::DROPPED_FRAMES && inWindow(t) && drawn(index, kSelect));
}

bool SequenceDegradation::degradeImage(int index, double t, Mat& image) const {
    if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3))
        CV_Error_(Error::StsBadArg, ("SequenceDegradation::degradeImage: image must be CV_8UC1 or CV_8UC3, got %s",
                                     image.empty() ? "an empty image" : typeToString(image.type()).c_str()));
    if (!inWindow(t)) return false;
    switch (options_.kind) {
        case DegradationCase::BLACK_FRAMES:
            if (!drawn(index, kSelect)) return false;
            image.setTo(Scalar::all(0));
            return true;
        case DegradationCase::BLANK_FRAMES:
            if (!drawn(index, kSelect)) return false;
            image.setTo(Scalar::all(128));
            return true;
        case DegradationCase::OVEREXPOSED_FRAMES:
            if (!drawn(index, kSelect)) return false;
            image.convertTo(image, -1, 4.0, 100.0);  // saturates: most of the mirror goes white
            return true;
        case DegradationCase::LENS_COVERED: {
            Mat noise(image.size(), image.type());
            RNG rng = rngFor(index, kNoise);
            rng.fill(noise, RNG::NORMAL, Scalar::all(3), Scalar::all(2));
            noise.copyTo(image);
            return true;
        }
        default:
            return false;
    }
}

std::vector<omnidata::ImuSample> SequenceDegradation::imu(const std::vector<omnidata::ImuSample>& samples) const {
    std::vector<double> times(samples.size());
    for (size_t i = 0; i < samples.size(); ++i) times[i] = samples[i].t;
    checkIncreasing(times, "IMU");
    std::vector<omnidata::ImuSample> out;
    out.reserve(samples.size());
    for (size_t i = 0; i < samples.size(); ++i) {
        omnidata::ImuSample s = samples[i];
        const bool in = inWindow(s.t);
        switch (options_.kind) {
            case DegradationCase::IMU_GAP:
                if (in) continue;
                break;
            case DegradationCase::IMU_SPIKES:
                if (in && drawn((int)i, kSelect)) {
                    RNG rng = rngFor((int)i, kDirection);
                    s.gyro += randomDirection(rng) * options_.spikeGyro;
                    s.acc += randomDirection(rng) * options_.spikeAcc;
                }
                break;
            case DegradationCase::IMU_SATURATION:
                if (in) {
                    s.gyro = clipPerAxis(s.gyro, options_.gyroRange);
                    s.acc = clipPerAxis(s.acc, options_.accRange);
                }
                break;
            case DegradationCase::CLOCK_JUMP:
                if (s.t >= options_.start) s.t += options_.clockJump;
                break;
            default:
                break;
        }
        out.push_back(s);
    }
    return out;
}

}  // namespace omnisim
}  // namespace cv

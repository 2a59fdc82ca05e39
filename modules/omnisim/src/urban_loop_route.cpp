// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The urban_loop route (issue #19): straight legs along the street centrelines joined by 90 degree turns flown at
// constant speed, every leg's cruise time solved so that the turns are centred on the intersections.
#include "urban_loop_route.hpp"
#include "smoothstep.hpp"
#include <cmath>

namespace cv {
namespace omnisim {
namespace detail {

namespace {

struct Leg {
    int blocks;     // length in blocks
    int turn;       // turn at its end: +1 left, -1 right, 0 the end of the route
    double cruise;  // m/s
    bool stop;      // a stop halfway
};

const Leg kLegs[] = {{4, +1, 10, false}, {2, +1, 8, false}, {2, -1, 8, false},
                     {2, +1, 10, false}, {2, +1, 8, true},  {4, 0, 10, false}};

// Distance from the start of a turn to the intersection of the incoming and outgoing centrelines: the along-track
// displacement of the turn (the smoothstep is symmetric, so the exit distance is the same). Simpson's rule.
double turnReach() {
    const int n = 2000;
    double sum = 0;
    for (int i = 0; i <= n; ++i) {
        const double x = (double)i / n, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        sum += w * std::cos(0.5 * CV_PI * smoothstep(x));
    }
    return kUrbanTurnSpeed * kUrbanTurnSeconds * sum / (3.0 * n);
}

// Duration of a speed change: peak acceleration 1.875 dv / T of at most 2 m/s^2, at least 1.5 s.
double speedChangeSeconds(double from, double to) { return std::max(1.5, 1.875 * std::abs(to - from) / 2.0); }

// Distance covered by a speed change (the smoothstep's mean is 1/2).
double speedChangeDistance(double from, double to) { return speedChangeSeconds(from, to) * 0.5 * (from + to); }

void addSpeedChange(SpeedHeadingPath& path, double to) { path.add(speedChangeSeconds(path.speed(), to), to, 0); }

// A straight of `distance` metres at `cruise` ending at speed `end`, with a stop halfway if asked.
void addStraight(SpeedHeadingPath& path, double distance, double cruise, double end, bool stop) {
    const double start = path.speed();
    double rest = distance - speedChangeDistance(start, cruise) - speedChangeDistance(cruise, end);
    if (stop) rest -= speedChangeDistance(cruise, 0) + speedChangeDistance(0, cruise);
    CV_Assert(rest > 0);
    addSpeedChange(path, cruise);
    path.add(stop ? 0.5 * rest / cruise : rest / cruise, cruise, 0);
    if (stop) {
        addSpeedChange(path, 0);
        path.add(kUrbanStopSeconds, 0, 0);
        addSpeedChange(path, cruise);
        path.add(0.5 * rest / cruise, cruise, 0);
    }
    addSpeedChange(path, end);
}

}  // namespace

SpeedHeadingPath urbanLoopRoute() {
    SpeedHeadingPath path(Vec3d(0, 0, kUrbanAltitude), 0);
    path.add(2, 0, 0);  // at rest: the IMU's static start
    const double reach = turnReach();
    const int legs = (int)(sizeof(kLegs) / sizeof(kLegs[0]));
    for (int i = 0; i < legs; ++i) {
        const Leg& leg = kLegs[i];
        const double entry = i == 0 ? 0 : reach, exit = leg.turn == 0 ? 0 : reach;
        addStraight(path, leg.blocks * kUrbanBlock - entry - exit, leg.cruise, leg.turn ? kUrbanTurnSpeed : 0,
                    leg.stop);
        if (leg.turn) path.add(kUrbanTurnSeconds, kUrbanTurnSpeed, leg.turn * 0.5 * CV_PI);
    }
    path.add(2, 0, 0);  // at rest on the start point
    path.finish();
    return path;
}

}  // namespace detail
}  // namespace omnisim
}  // namespace cv

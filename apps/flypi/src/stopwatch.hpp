// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Internal: wall-clock and thread-CPU stopwatches of FlyPi's timing (pipeline stages, controller, budget mode).
#ifndef FLYPI_STOPWATCH_HPP
#define FLYPI_STOPWATCH_HPP

#include <opencv2/core/utility.hpp>
#include <ctime>

namespace rv {
namespace apps {

/** Milliseconds of wall clock since tick (cv::getTickCount()). */
inline double msSince(int64 tick) { return 1e3 * (double)(cv::getTickCount() - tick) / cv::getTickFrequency(); }

/** CPU time of the calling thread (ms): what one core spends on the work, whatever else runs on the host. */
inline double threadCpuMs() {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return 1e3 * (double)ts.tv_sec + 1e-6 * (double)ts.tv_nsec;
}

}  // namespace apps
}  // namespace rv

#endif

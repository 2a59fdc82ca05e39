// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The quintic smoothstep S(x) = 10x^3 - 15x^4 + 6x^5 (S' and S'' vanish at both ends, so motions built from it are
// C^2 at the joins), its derivatives and its integral; shared by the flights.
#ifndef OPENCV_OMNISIM_SMOOTHSTEP_HPP
#define OPENCV_OMNISIM_SMOOTHSTEP_HPP

namespace cv {
namespace omnisim {
namespace detail {

inline double smoothstep(double x) { return x * x * x * (10 - 15 * x + 6 * x * x); }
inline double smoothstepSlope(double x) { return 30 * x * x * (1 - x) * (1 - x); }
inline double smoothstepCurvature(double x) { return 60 * x * (1 - x) * (1 - 2 * x); }
inline double smoothstepIntegral(double x) { return x * x * x * x * (2.5 - 3 * x + x * x); }

}  // namespace detail
}  // namespace omnisim
}  // namespace cv

#endif

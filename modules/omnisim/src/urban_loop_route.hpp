// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The urban_loop street grid and the route flown through it (issue #19).
#ifndef OPENCV_OMNISIM_URBAN_LOOP_ROUTE_HPP
#define OPENCV_OMNISIM_URBAN_LOOP_ROUTE_HPP

#include "speed_heading_path.hpp"

namespace cv {
namespace omnisim {
namespace detail {

const double kUrbanBlock = 62.5;     // metres between neighbouring street centrelines (x and y)
const int kUrbanGridBlocks = 4;      // the loop spans blocks 0..4 in x and y
const double kUrbanAltitude = 3.5;   // flight height (m)
const double kUrbanStopSeconds = 4;  // the stop in the fifth leg (a red light)
const double kUrbanTurnSpeed = 4;    // m/s through the intersections
const double kUrbanTurnSeconds = 4;  // duration of a 90 degree turn

/** The urban_loop route: 2 s at rest at (0, 0), legs of 4, 2, 2, 2, 2, 4 blocks with turns left, left, right,
left, left, the stop in leg 5, back to (0, 0) and 2 s at rest. */
SpeedHeadingPath urbanLoopRoute();

}  // namespace detail
}  // namespace omnisim
}  // namespace cv

#endif

// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Faults injected into the simulated world (issue #14): dropped, moved by someone else, slipping grasp, missing
// tool, a heavily noisy sensor frame.
#ifndef RV_ARM_FAULTS_HPP
#define RV_ARM_FAULTS_HPP

#include "arm/task.hpp"

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace rv {
namespace arm {

/** @brief One fault. Steps count the executed plan steps from 1 (replans included). */
struct Fault {
    /** @brief What goes wrong. */
    enum Kind {
        DROP = 0,       //!< the object carried in step `step` falls half way
        DISPLACE = 1,   //!< after step `step` someone moves `object` to (x, y) (or a random free place)
        SLIP = 2,       //!< the grasp of step `step` slips: the object stays
        MISSING = 3,    //!< `object` is taken away before the start (e.g. the knife)
        NOISE = 4,      //!< the first frame after step `step` (0: the first frame) has heavy sensor noise
        DISCONNECT = 5  //!< the sensor is disconnected after step `step` (0: before the first frame): no frame comes
    };
    Kind kind = DROP;       //!< which fault
    int step = 1;           //!< when (see Kind)
    std::string object;     //!< DISPLACE / MISSING: the object's name
    bool hasPlace = false;  //!< DISPLACE: (x, y) given; otherwise a random free place on the table
    cv::Vec2d place;        //!< DISPLACE: where to
};

/** @brief "drop", "displace", "slip", "missing", "noise", "disconnect". */
std::string faultName(Fault::Kind kind);
/** @brief One line describing @p f ("slip at step 2", "displace red_apple after step 1 to (0.2, -0.1)"). */
std::string describeFault(const Fault& f);

/** @brief The faults of a run. */
struct FaultPlan {
    std::vector<Fault> faults;  //!< in file order

    /** @brief Reads a fault file (YAML through rv::apps::ConfigReader):
    @code
        faults:
          - { kind: drop, step: 2 }
          - { kind: displace, step: 1, object: green_apple, x: 0.2, y: -0.1 }
          - { kind: slip, step: 1 }
          - { kind: missing, object: knife }
          - { kind: noise, step: 0 }
          - { kind: disconnect, step: 1 }
    @endcode
    Rejected (StsBadArg naming file, key and value): an unknown kind, a step outside [0, 50] (drop, displace,
    slip need >= 1; noise and disconnect take 0), an object that is not in @p task, x/y off the table, only one of x and y, a missing list. */
    static FaultPlan load(const std::string& file, const ArmTask& task);
    /** @brief One random fault of the four recoverable kinds (drop, displace, slip, noise) at a step in
    [1, @p steps] (noise: [0, steps - 1]), drawn from @p seed. */
    static FaultPlan random(uint64 seed, int steps);
    /** @brief The faults of @p kind at @p step. */
    std::vector<Fault> at(Fault::Kind kind, int step) const;
};

/** @brief The heavy sensor noise of a NOISE fault: depth sigma x 12, 25 % dropouts, colour sigma 40. */
cv::secperc::DepthNoise heavyNoise();

}  // namespace arm
}  // namespace rv

#endif

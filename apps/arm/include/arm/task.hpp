// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// ArmTask: a world file (objects as primitives with colours and properties, the goal) and its random variants.
#ifndef RV_ARM_TASK_HPP
#define RV_ARM_TASK_HPP

#include <opencv2/secperc/tabletop.hpp>

#include <map>
#include <string>
#include <vector>

namespace rv {
namespace arm {

/** @brief What the arm is given: the world (true scene), the object models it may recognise (names, colours,
properties) and the goal. The arm's loop reads only `models()` and `goal` (never the poses). */
struct ArmTask {
    std::string name;                                            //!< e.g. "scenario2"
    cv::secperc::TabletopScene scene;                            //!< table first, hand last, hidden objects invisible
    std::map<std::string, std::vector<std::string>> properties;  //!< object name -> property words
    std::map<std::string, cv::Vec3b> pieceColours;               //!< cuttable object -> colour of its cut piece
    std::string goal;       //!< "<action> <main> [<secondary>]" (may be empty in a file)
    bool symbolic = false;  //!< plan through the symbolic layer (data/sec/rules.yml)
};

/** @brief Reads a world file (YAML, see data/apps/arm/README in apps/arm/README.md):
@code
    name: scenario2
    goal: "pick_and_place cutting_board plate"
    symbolic: false
    objects:
      - { name: cutting_board, shape: box, size: [0.09, 0.07, 0.015], x: -0.12, y: 0.02, colour: [40, 100, 160] }
      - { name: red_apple, shape: sphere, size: [0.03, 0, 0], x: -0.16, y: 0.02, on: cutting_board, colour: [40, 40, 200] }
      - { name: sauce, shape: cylinder, size: [0.035, 0, 0.01], hidden: true, colour: [20, 90, 140], properties: [liquid] }
@endcode
`on` names the object it stands on (default the table, any object of the file), or `bottom: z` lets it hang
with its lowest point z metres above the table (a knife in its holder). The table ("table") comes first and the gripper ("hand") last, added by the reader. Every error is a
cv::Exception (StsBadArg) naming the file, the key (`objects[2].shape`) and the value: unknown shape, sizes out of
(0, 0.5] m, a position off the table, `on` naming an unknown or later object, a duplicated or reserved name,
overlapping solids, a property that is not one word. */
ArmTask loadArmTask(const std::string& file);

/** @brief The world file of scenario @p n (1..4) of thesis 3.3.3 in @p dataDir (data/apps/arm). */
ArmTask scenarioTask(int n, const std::string& dataDir);

/** @brief A random placement of @p task: every group of objects connected by contact (above the table) is
shifted by up to @p shift metres in x and y, keeping at least 4 cm between groups and staying on the table;
the same @p seed gives the same scene. The relations of the scene do not change. */
ArmTask randomPlacement(const ArmTask& task, uint64 seed, double shift = 0.04);

}  // namespace arm
}  // namespace rv

#endif

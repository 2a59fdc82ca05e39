// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef ROBOVISION_APPS_OUTPUT_FOLDER_HPP
#define ROBOVISION_APPS_OUTPUT_FOLDER_HPP

#include "robovision/json_writer.hpp"
#include "opencv2/omnieval/trajectory.hpp"
#include "opencv2/omnieval/trajectory_eval.hpp"
#include <functional>
#include <string>
#include <vector>

namespace rv {
namespace apps {

/** @brief The output folder of an app run, with the house rules of rv::cli::prepareOutputDir (created if absent,
a non-empty folder only with force, never an input folder or one that holds an input) and atomic writes (every
file is written next to its name and renamed, so a reader never sees half a file).
@code
    const OutputFolder out("--out", args.required("--out"), args.flag("--force"), {args.str("--sequence")});
    out.writeTrajectory("trajectory.txt", estimate, "flypi --sequence ...");
@endcode */
class OutputFolder {
public:
    /** @brief Applies the folder rules; throws rv::cli::BadInput naming option and folder. */
    OutputFolder(const std::string& option, const std::string& folder, bool force,
                 const std::vector<std::string>& inputs = {});

    /** @brief Path of a file in the folder. */
    std::string path(const std::string& name) const;
    /** @brief Writes a text file atomically (std::runtime_error if the disk refuses). */
    void writeText(const std::string& name, const std::string& text) const;
    /** @brief Writes an image in the format of the name's extension (PNG for ".png"); StsBadArg if OpenCV cannot
    encode it. */
    void writeImage(const std::string& name, const cv::Mat& image) const;
    /** @brief Writes an rpg_trajectory_evaluation file ("t tx ty tz qx qy qz qw"), header lines as '#' comments. */
    void writeTrajectory(const std::string& name, const cv::omnieval::Trajectory& trajectory,
                         const std::string& header = "") const;
    /** @brief Atomic write through a library's own writer: write(tmpPath) writes the file (e.g.
    PointCloudBuffer::writePly), then it is renamed to name. */
    void writeVia(const std::string& name, const std::function<void(const std::string& tmpPath)>& write) const;
    /** @brief The folder. */
    const std::string& folder() const { return folder_; }

private:
    std::string folder_;
};

/** @brief Writes the errors of omnieval::evaluateTrajectory as one JSON object (ATE, rotation ATE, final
displacement, path length, scale error, matched poses, alignment, and the relative errors) into w. */
void writeTrajectoryErrors(rv::JsonWriter& w, const cv::omnieval::TrajectoryErrors& errors);

/** @brief Evaluates estimate against groundTruth (omnieval), writes jsonName (the errors under the key "trajectory",
plus "label") and plotName (omnieval::plotTrajectories, PNG) into out; returns the errors. Throws
StsBadArg if fewer than 3 poses match. The app may write a richer eval.json itself with writeTrajectoryErrors. */
cv::omnieval::TrajectoryErrors writeEvaluation(const OutputFolder& out, const cv::omnieval::Trajectory& groundTruth,
                                               const cv::omnieval::Trajectory& estimate,
                                               cv::omnieval::Alignment alignment, const std::string& label,
                                               const std::string& jsonName = "eval.json",
                                               const std::string& plotName = "trajectory.png");

}  // namespace apps
}  // namespace rv

#endif

// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "robovision/apps/output_folder.hpp"
#include "robovision/cli.hpp"

#include <opencv2/imgcodecs.hpp>
#include <cstdio>

namespace rv {
namespace apps {

namespace fs = std::filesystem;

OutputFolder::OutputFolder(const std::string& option, const std::string& folder, bool force,
                           const std::vector<std::string>& inputs)
    : folder_(folder) {
    if (folder.empty()) throw rv::cli::BadInput{"option " + option + ": empty folder name"};
    rv::cli::prepareOutputDir(option, folder, force, inputs);
}

std::string OutputFolder::path(const std::string& name) const { return (fs::path(folder_) / name).string(); }

void OutputFolder::writeText(const std::string& name, const std::string& text) const {
    rv::cli::writeFileAtomic(path(name), text);
}

void OutputFolder::writeImage(const std::string& name, const cv::Mat& image) const {
    std::vector<uchar> bytes;
    const std::string ext = fs::path(name).extension().string();
    if (image.empty() || !cv::imencode(ext.empty() ? ".png" : ext, image, bytes))
        CV_Error(cv::Error::StsBadArg, "OutputFolder::writeImage: cannot encode '" + name + "'");
    rv::cli::writeFileAtomic(path(name), std::string(bytes.begin(), bytes.end()));
}

void OutputFolder::writeVia(const std::string& name, const std::function<void(const std::string&)>& write) const {
    rv::cli::writeViaAtomic(path(name), write);
}

void OutputFolder::writeTrajectory(const std::string& name, const cv::omnieval::Trajectory& trajectory,
                                   const std::string& header) const {
    // omnieval owns the rpg format: it writes the temporary file.
    writeVia(name, [&](const std::string& tmp) { cv::omnieval::writeTrajectory(tmp, trajectory, header); });
}

void writeTrajectoryErrors(rv::JsonWriter& w, const cv::omnieval::TrajectoryErrors& e) {
    w.beginObject();
    w.key("align").value(cv::omnieval::alignmentName(e.alignment));
    w.key("matched_poses").value(e.matched);
    w.key("ate_rmse_m").value(e.ate_rmse_m, 5);
    w.key("ate_rot_rmse_deg").value(e.ate_rot_rmse_deg, 4);
    w.key("final_displacement_m").value(e.final_displacement_m, 5);
    w.key("path_length_m").value(e.path_length_m, 4);
    w.key("scale_error").value(e.scale_error, 6);
    w.key("rpe").beginArray();
    for (const cv::omnieval::RelativeError& r : e.rpe) {
        w.beginObject();
        w.key("fraction").value(r.fraction, 2);
        w.key("length_m").value(r.length_m, 3);
        w.key("pairs").value(r.pairs);
        w.key("trans_rmse_m").value(r.trans_rmse_m, 5);
        w.key("trans_mean_pct").value(r.trans_mean_pct, 4);
        w.key("rot_rmse_deg").value(r.rot_rmse_deg, 4);
        w.endObject();
    }
    w.endArray();
    w.endObject();
}

cv::omnieval::TrajectoryErrors writeEvaluation(const OutputFolder& out, const cv::omnieval::Trajectory& gt,
                                               const cv::omnieval::Trajectory& est, cv::omnieval::Alignment alignment,
                                               const std::string& label, const std::string& jsonName,
                                               const std::string& plotName) {
    const cv::omnieval::TrajectoryErrors e = cv::omnieval::evaluateTrajectory(gt, est, alignment);
    rv::JsonWriter w;
    w.beginObject().key("label").value(label).key("trajectory");
    writeTrajectoryErrors(w, e);
    w.endObject();
    out.writeText(jsonName, w.str() + "\n");
    out.writeImage(plotName, cv::omnieval::plotTrajectories({e}, {label}));
    return e;
}

}  // namespace apps
}  // namespace rv

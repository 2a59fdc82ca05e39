// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// traj_eval: evaluates estimated trajectories against ground truth (rpg-style files).
//   traj_eval --gt FILE --est FILE [--est FILE ...] [--label NAME ...] [--align sim3|se3|posyaw|none]
//             [--max-dt S] [--json] [--plot OUT.png] [--plot-distance OUT.png] [--force] [--segments FILE]
// --segments FILE (omnivo_run's segments.txt, "t segment" per pose of the one --est): each VO segment is also
// evaluated on its own (cv::omnieval::evaluateSegments); --json then prints that evaluation (the layout of
// omnivo_run's segments.json) instead of the whole trajectory's.
// Exit codes (rv::cli): 0 success, 1 no poses matched in time, 2 bad input.
#include "opencv2/omnieval.hpp"
#include "robovision/image_output.hpp"
#include "segment_report.hpp"
#include <opencv2/core/utils/filesystem.hpp>
#include <opencv2/imgcodecs.hpp>
#include <iostream>

using namespace cv;
using namespace cv::omnieval;
using rv::cli::BadInput;

namespace {

struct Options {
    std::string gt, plot, plotDistance, segments;
    std::vector<std::string> est, labels;
    Alignment align = Alignment::SIM3;
    double maxDt = 0.02;
    bool json = false, force = false;
};

const std::vector<rv::cli::Option> kOptions = {
    {"--gt", true, "ground-truth trajectory (rpg format: t tx ty tz qx qy qz qw)"},
    {"--est", true, "estimated trajectory; repeat for several", true},
    {"--label", true, "name of the matching --est in the output; repeat, one per --est", true},
    {"--align", true, "sim3 (default), se3, posyaw or none"},
    {"--max-dt", true, "largest time difference of associated poses (s, default 0.02)"},
    {"--json", false, "print the metrics as JSON"},
    {"--plot", true, "write a top-view plot with the x, y, z errors over time (.png)"},
    {"--plot-distance", true, "write the position error over the distance travelled (.png)"},
    {"--force", false, "replace an existing --plot file"},
    {"--segments", true, "segment of each pose of the one --est (omnivo_run's segments.txt): per-segment errors"}};

Options parse(const rv::cli::Args& a) {
    Options o;
    o.gt = a.required("--gt");
    o.est = a.all("--est");
    o.labels = a.all("--label");
    if (a.has("--align")) {
        try {
            o.align = parseAlignment(a.str("--align"));
        } catch (const cv::Exception& e) {
            throw BadInput{"option --align: " + e.err};
        }
    }
    o.maxDt = a.real("--max-dt", o.maxDt, 1e-9, 1e6);
    o.json = a.flag("--json");
    o.plot = a.str("--plot");
    o.plotDistance = a.str("--plot-distance");
    o.force = a.flag("--force");
    o.segments = a.str("--segments");
    if (a.has("--segments") && o.segments.empty()) throw BadInput{"option --segments: empty value"};
    if (o.est.empty()) throw BadInput{"option --est is required (try --help)"};
    if (!o.labels.empty() && o.labels.size() != o.est.size()) throw BadInput{"give one --label per --est"};
    if (!o.segments.empty() && o.est.size() != 1) throw BadInput{"--segments needs exactly one --est"};
    if (o.labels.empty())
        for (const std::string& e : o.est) o.labels.push_back(e.substr(e.find_last_of('/') + 1));
    for (const std::string* plot : {&o.plot, &o.plotDistance}) {
        if (plot->empty()) continue;
        if (*plot == o.gt || std::find(o.est.begin(), o.est.end(), *plot) != o.est.end())
            throw BadInput{"'" + *plot + "' would overwrite an input"};
        if (utils::fs::exists(*plot) && !o.force) throw BadInput{"'" + *plot + "' exists (use --force)"};
        const size_t dot = plot->find_last_of('.');
        if (dot == std::string::npos || plot->substr(dot) != ".png")
            throw BadInput{"plot '" + *plot + "' must end in .png"};
    }
    if (!o.plot.empty() && o.plot == o.plotDistance) throw BadInput{"--plot and --plot-distance name the same file"};
    return o;
}

void printTable(const std::string& label, const TrajectoryErrors& e) {
    std::printf("%s (align %s, %d poses, path %.3f m)\n", label.c_str(), alignmentName(e.alignment).c_str(), e.matched,
                e.path_length_m);
    std::printf("  ATE RMSE %.4f m, %.3f deg; final displacement %.4f m (%.2f %%); scale error %+.4f\n", e.ate_rmse_m,
                e.ate_rot_rmse_deg, e.final_displacement_m,
                100 * e.final_displacement_m / std::max(e.path_length_m, 1e-12), e.scale_error);
    for (const RelativeError& r : e.rpe)
        std::printf("  RPE %2.0f %% (%.2f m, %d pairs): trans RMSE %.4f m, mean %.2f %%; rot RMSE %.3f deg\n",
                    100 * r.fraction, r.length_m, r.pairs, r.trans_rmse_m, r.trans_mean_pct, r.rot_rmse_deg);
}

/** Each segment of the one --est on its own; a labels file that does not fit the estimate is bad input. */
std::vector<SegmentErrors> evaluateSegmentsOf(const Options& o, const Trajectory& gt) {
    const std::vector<SegmentLabel> labels = readSegmentLabels(o.segments);
    try {
        return evaluateSegments(gt, readTrajectory(o.est[0]), labels, o.align, o.maxDt);
    } catch (const cv::Exception& e) {
        throw BadInput{"--segments '" + o.segments + "' does not fit '" + o.est[0] + "': " + e.err};
    }
}

int run(int argc, char** argv) {
    const rv::cli::Args args(argc, argv, kOptions, "--gt FILE --est FILE [--est FILE ...] [options]");
    if (args.helpRequested()) {
        std::cout << args.helpText("traj_eval");
        return rv::cli::kOk;
    }
    const Options o = parse(args);
    std::vector<TrajectoryErrors> results;
    const Trajectory gt = readTrajectory(o.gt);
    for (const std::string& path : o.est) {
        const Trajectory est = readTrajectory(path);
        Trajectory g, e;
        associate(gt, est, o.maxDt, g, e);
        if (g.size() < 3) {
            std::cerr << format("traj_eval: only %d poses of '%s' match ground truth within %g s\n", (int)g.size(),
                                path.c_str(), o.maxDt);
            return rv::cli::kNoResult;
        }
        results.push_back(evaluateTrajectory(gt, est, o.align, o.maxDt));
    }
    std::vector<SegmentErrors> segments;
    if (!o.segments.empty()) segments = evaluateSegmentsOf(o, gt);
    if (o.json && !o.segments.empty()) {
        std::cout << rv::omnitools::segmentErrorsJson(alignmentName(o.align), segments) << "\n";
    } else if (o.json) {
        if (results.size() == 1) {
            std::cout << toJson(results[0]) << "\n";
        } else {
            std::cout << "[\n";
            for (size_t i = 0; i < results.size(); ++i)
                std::cout << toJson(results[i], 2) << (i + 1 < results.size() ? ",\n" : "\n");
            std::cout << "]\n";
        }
    } else {
        for (size_t i = 0; i < results.size(); ++i) printTable(o.labels[i], results[i]);
        for (const SegmentErrors& s : segments) std::printf("  %s\n", rv::omnitools::segmentSummary(s).c_str());
    }
    if (!o.plot.empty()) rv::cli::writeOptionImage("--plot", o.plot, plotTrajectories(results, o.labels));
    if (!o.plotDistance.empty())
        rv::cli::writeOptionImage("--plot-distance", o.plotDistance, plotErrorOverDistance(results, o.labels));
    return rv::cli::kOk;
}

}  // namespace

int main(int argc, char** argv) {
    return rv::cli::runMain("traj_eval", [&] { return run(argc, argv); });
}

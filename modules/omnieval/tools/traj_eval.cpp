// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// traj_eval: evaluates estimated trajectories against ground truth (rpg-style files).
//   traj_eval --gt FILE --est FILE [--est FILE ...] [--label NAME ...] [--align sim3|se3|posyaw|none]
//             [--max-dt S] [--json] [--plot OUT.png] [--force]
// Exit codes: 0 success, 1 no poses matched in time, 2 bad input.
#include "opencv2/omnieval.hpp"
#include "tool_common.hpp"
#include <opencv2/imgcodecs.hpp>
#include <iostream>

using namespace cv;
using namespace cv::omnieval;
using namespace omni_tool;

namespace {

const char* kUsage =
    "usage: traj_eval --gt FILE --est FILE [--est FILE ...] [--label NAME ...] [--align sim3|se3|posyaw|none]\n"
    "                 [--max-dt SECONDS] [--json] [--plot OUT.png] [--force]";

struct Options {
    std::string gt, plot;
    std::vector<std::string> est, labels;
    Alignment align = Alignment::SIM3;
    double maxDt = 0.02;
    bool json = false, force = false;
};

Options parse(int argc, char** argv) {
    Options o;
    Args a(argc, argv);
    while (!a.done()) {
        const std::string f = a.next();
        if (f == "--gt") o.gt = a.value(f);
        else if (f == "--est") o.est.push_back(a.value(f));
        else if (f == "--label") o.labels.push_back(a.value(f));
        else if (f == "--align") {
            try { o.align = parseAlignment(a.value(f)); }
            catch (const cv::Exception& e) { throw UsageError{"--align: " + e.err}; }
        }
        else if (f == "--max-dt") o.maxDt = a.number(f);
        else if (f == "--json") o.json = true;
        else if (f == "--plot") o.plot = a.value(f);
        else if (f == "--force") o.force = true;
        else if (f == "--help" || f == "-h") { std::cout << kUsage << "\n"; std::exit(kOk); }
        else throw UsageError{"unknown argument '" + f + "'"};
    }
    if (o.gt.empty()) throw UsageError{"--gt is required"};
    if (o.est.empty()) throw UsageError{"--est is required"};
    if (!(o.maxDt > 0)) throw UsageError{"--max-dt must be > 0"};
    if (!o.labels.empty() && o.labels.size() != o.est.size()) throw UsageError{"give one --label per --est"};
    if (o.labels.empty())
        for (const std::string& e : o.est) o.labels.push_back(e.substr(e.find_last_of('/') + 1));
    if (!o.plot.empty()) {
        if (o.plot == o.gt || std::find(o.est.begin(), o.est.end(), o.plot) != o.est.end())
            throw UsageError{"--plot '" + o.plot + "' would overwrite an input"};
        if (utils::fs::exists(o.plot) && !o.force) throw UsageError{"--plot '" + o.plot + "' exists (use --force)"};
        const size_t dot = o.plot.find_last_of('.');
        if (dot == std::string::npos || o.plot.substr(dot) != ".png") throw UsageError{"--plot must end in .png"};
    }
    return o;
}

void printTable(const std::string& label, const TrajectoryErrors& e) {
    std::printf("%s (align %s, %d poses, path %.3f m)\n", label.c_str(), alignmentName(e.alignment).c_str(), e.matched,
                e.path_length_m);
    std::printf("  ATE RMSE %.4f m, %.3f deg; final displacement %.4f m (%.2f %%); scale error %+.4f\n", e.ate_rmse_m,
                e.ate_rot_rmse_deg, e.final_displacement_m, 100 * e.final_displacement_m / std::max(e.path_length_m, 1e-12),
                e.scale_error);
    for (const RelativeError& r : e.rpe)
        std::printf("  RPE %2.0f %% (%.2f m, %d pairs): trans RMSE %.4f m, mean %.2f %%; rot RMSE %.3f deg\n",
                    100 * r.fraction, r.length_m, r.pairs, r.trans_rmse_m, r.trans_mean_pct, r.rot_rmse_deg);
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    std::vector<TrajectoryErrors> results;
    try {
        o = parse(argc, argv);
        const Trajectory gt = readTrajectory(o.gt);
        for (const std::string& path : o.est) {
            const Trajectory est = readTrajectory(path);
            Trajectory g, e;
            associate(gt, est, o.maxDt, g, e);
            if (g.size() < 3) {
                printError("traj_eval", format("only %d poses of '%s' match ground truth within %g s", (int)g.size(),
                                               path.c_str(), o.maxDt));
                return kNoResult;
            }
            results.push_back(evaluateTrajectory(gt, est, o.align, o.maxDt));
        }
    } catch (const UsageError& e) {
        printError("traj_eval", e.message + " (see --help)");
        return kBadInput;
    } catch (const cv::Exception& e) {
        printError("traj_eval", e.err);
        return kBadInput;
    }
    if (o.json) {
        if (results.size() == 1) {
            std::cout << toJson(results[0]) << "\n";
        } else {
            std::cout << "[\n";
            for (size_t i = 0; i < results.size(); ++i) std::cout << toJson(results[i], 2) << (i + 1 < results.size() ? ",\n" : "\n");
            std::cout << "]\n";
        }
    } else {
        for (size_t i = 0; i < results.size(); ++i) printTable(o.labels[i], results[i]);
    }
    if (!o.plot.empty() && !imwrite(o.plot, plotTrajectories(results, o.labels))) {
        printError("traj_eval", "cannot write --plot '" + o.plot + "'");
        return kBadInput;
    }
    return kOk;
}

// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Per-segment evaluation of a visual odometry that restarts (issue #17).
#include "precomp.hpp"
#include "opencv2/omnieval/segment_eval.hpp"
#include <iomanip>

namespace cv {
namespace omnieval {

std::vector<SegmentLabel> readSegmentLabels(const std::string& path) {
    std::vector<SegmentLabel> labels;
    detail::forEachDataLine(path, "readSegmentLabels", [&](int lineNo, const std::string& line) {
        std::istringstream ss(line);
        std::vector<double> v;
        std::string token;
        while (ss >> token) v.push_back(detail::parseNumber(token, path, lineNo, (int)v.size() + 1));
        if (v.size() != 2)
            CV_Error_(Error::StsParseError,
                      ("%s:%d: expected 2 columns 't segment', got %d", path.c_str(), lineNo, (int)v.size()));
        if (!(v[1] >= -1 && v[1] == std::floor(v[1]) && v[1] < 1e9))
            CV_Error_(Error::StsParseError,
                      ("%s:%d: segment '%g' is not an integer >= -1", path.c_str(), lineNo, v[1]));
        if (!labels.empty() && !(v[0] > labels.back().t))
            CV_Error_(Error::StsParseError, ("%s:%d: timestamp %.9f does not increase (previous %.9f)", path.c_str(),
                                             lineNo, v[0], labels.back().t));
        labels.push_back(SegmentLabel{v[0], (int)v[1]});
    });
    return labels;
}

void writeSegmentLabels(const std::string& path, const std::vector<SegmentLabel>& labels) {
    std::ofstream out(path);
    if (!out) CV_Error_(Error::StsError, ("writeSegmentLabels: cannot write '%s'", path.c_str()));
    out << "# timestamp segment\n" << std::setprecision(17);
    for (const SegmentLabel& l : labels) out << l.t << " " << l.segment << "\n";
    if (!out) CV_Error_(Error::StsError, ("writeSegmentLabels: error writing '%s'", path.c_str()));
}

std::vector<SegmentErrors> evaluateSegments(const Trajectory& gt, const Trajectory& est,
                                            const std::vector<SegmentLabel>& labels, Alignment alignment,
                                            double maxDt) {
    if (labels.size() != est.size())
        CV_Error_(Error::StsBadArg, ("evaluateSegments: %zu labels for %zu poses", labels.size(), est.size()));
    std::vector<SegmentErrors> out;
    std::vector<Trajectory> parts;
    for (size_t i = 0; i < est.size(); ++i) {
        if (!(std::abs(labels[i].t - est[i].t) <= 1e-6))
            CV_Error_(Error::StsBadArg,
                      ("evaluateSegments: label %zu is at t=%.9f, its pose at t=%.9f", i, labels[i].t, est[i].t));
        size_t k = 0;
        while (k < out.size() && out[k].segment != labels[i].segment) ++k;
        if (k == out.size()) {
            out.push_back(SegmentErrors());
            out.back().segment = labels[i].segment;
            out.back().start = est[i].t;
            parts.emplace_back();
        }
        out[k].end = est[i].t;
        ++out[k].poses;
        parts[k].push_back(est[i]);
    }
    for (size_t k = 0; k < out.size(); ++k) {
        Trajectory g, e;
        associate(gt, parts[k], maxDt, g, e);
        out[k].evaluated = g.size() >= 3;
        if (out[k].evaluated) out[k].errors = evaluateTrajectory(gt, parts[k], alignment, maxDt);
    }
    return out;
}

}  // namespace omnieval
}  // namespace cv

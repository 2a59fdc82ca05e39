// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The per-segment report of the tools (issue #17): the JSON of cv::omnieval::evaluateSegments and a line per
// segment, shared by traj_eval --segments and omnivo_run --eval (its segments.json), so both write one format.
#ifndef ROBOVISION_OMNIEVAL_SEGMENT_REPORT_HPP
#define ROBOVISION_OMNIEVAL_SEGMENT_REPORT_HPP

#include "opencv2/omnieval.hpp"
#include "robovision/json_writer.hpp"
#include <string>
#include <vector>

namespace rv {
namespace omnitools {

/** {"align": ..., "segments": [{"segment", "start_s", "end_s", "poses", "evaluated", and if evaluated
    "ate_rmse_m", "final_displacement_m", "path_length_m", "scale_error"}, ...]}. */
inline std::string segmentErrorsJson(const std::string& align, const std::vector<cv::omnieval::SegmentErrors>& segs) {
    JsonWriter js;
    js.beginObject().key("align").value(align).key("segments").beginArray();
    for (const cv::omnieval::SegmentErrors& s : segs) {
        js.beginObject().key("segment").value(s.segment).key("start_s").value(s.start, 6).key("end_s");
        js.value(s.end, 6).key("poses").value(s.poses).key("evaluated").value(s.evaluated);
        if (s.evaluated) {
            js.key("ate_rmse_m").value(s.errors.ate_rmse_m, 6).key("final_displacement_m");
            js.value(s.errors.final_displacement_m, 6).key("path_length_m").value(s.errors.path_length_m, 6);
            js.key("scale_error").value(s.errors.scale_error, 6);
        }
        js.endObject();
    }
    js.endArray().endObject();
    return js.str();
}

/** "segment 1 (7.03-9.97 s, 89 poses): ATE 0.0412 m over 2.31 m" (or "too short to evaluate"). */
inline std::string segmentSummary(const cv::omnieval::SegmentErrors& s) {
    const std::string head = cv::format("segment %d (%.2f-%.2f s, %d poses): ", s.segment, s.start, s.end, s.poses);
    if (!s.evaluated) return head + "too short to evaluate";
    return head + cv::format("ATE %.4f m over %.2f m", s.errors.ate_rmse_m, s.errors.path_length_m);
}

}  // namespace omnitools
}  // namespace rv

#endif

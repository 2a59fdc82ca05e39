// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Run outputs (see report.hpp).
#include "arm/report.hpp"

#include "robovision/json_writer.hpp"

#include <opencv2/imgproc.hpp>
#include <opencv2/sec/planner.hpp>

#include <algorithm>
#include <map>
#include <set>

namespace rv {
namespace arm {

namespace {

void writeStrings(rv::JsonWriter& j, const std::string& key, const std::vector<std::string>& values) {
    j.key(key).beginArray();
    for (const std::string& v : values) j.value(v);
    j.endArray();
}

/** One plan's steps with the role names of the scene each step starts in. */
void writePlanSteps(rv::JsonWriter& j, const cv::sec::Scene& scene, const cv::sec::Ontology& ontology,
                    const cv::sec::Plan& plan) {
    const std::vector<cv::sec::Scene> after = cv::sec::predictScenes(scene, ontology, plan);
    j.key("steps").beginArray();
    for (size_t k = 0; k < plan.steps.size(); ++k) {
        const cv::sec::Scene& at = k == 0 ? scene : after[k - 1];
        const cv::sec::PlanStep& s = plan.steps[k];
        const cv::sec::ActionDefinition& def = ontology.actions()[s.action];
        j.beginObject().key("action").value(def.name).key("main").value(at.name(s.roles.main));
        if (def.needsPrimary && s.roles.primary >= 0) j.key("primary").value(at.name(s.roles.primary));
        j.key("secondary").value(s.roles.secondary >= 0 ? at.name(s.roles.secondary) : std::string());
        j.endObject();
    }
    j.endArray();
}

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

std::string plansJson(const SimulationResult& run, const cv::sec::Ontology& ontology) {
    return plansJson(run.plans, ontology);
}

std::string plansJson(const std::vector<PlanRecord>& plans, const cv::sec::Ontology& ontology) {
    rv::JsonWriter j;
    const bool found = !plans.empty() && !plans[0].plan.steps.empty();
    j.beginObject().key("status").value(found ? "ok" : "no_plan").key("plans").beginArray();
    for (const PlanRecord& p : plans) {
        j.beginObject().key("after_step").value(p.afterStep).key("why").value(p.why);
        writePlanSteps(j, p.scene, ontology, p.plan);
        j.key("actions").value(p.plan.steps.size()).key("relation_changes").value(p.plan.relationChanges).endObject();
    }
    j.endArray().endObject();
    return j.str() + "\n";
}

namespace {
void writeKeyframe(cv::FileStorage& fs, int afterStep, const std::string& action, const std::string& status,
                   const std::vector<std::string>& names, const std::vector<std::string>& rows) {
    fs << "{"
       << "after_step" << afterStep << "action" << action << "status" << status;
    fs << "objects" << names << "sem" << rows << "}";
}
}  // namespace

std::string eventChainYaml(const std::vector<PlanRecord>& plans, const std::vector<CycleRecord>& cycles) {
    cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    fs << "keyframes"
       << "[";
    if (!plans.empty()) {
        const cv::sec::Scene& first = plans.front().scene;
        std::vector<std::string> names;
        for (const cv::sec::Object& o : first.objects) names.push_back(o.name);
        writeKeyframe(fs, 0, "", "initial", names, first.sem.rows());
    }
    for (const CycleRecord& c : cycles)
        if (!c.perceived.empty()) writeKeyframe(fs, c.step, c.action, c.status, c.names, c.perceived);
    fs << "]";
    return fs.releaseAndGetString();
}

std::string stepsJson(const SimulationResult& run) {
    rv::JsonWriter j;
    j.beginObject().key("steps").beginArray();
    for (const CycleRecord& c : run.cycles) {
        j.beginObject().key("step").value(c.step).key("action").value(c.action);
        writeStrings(j, "commands", c.commands);
        writeStrings(j, "results", c.results);
        j.key("no_commands").value(c.noCommands).key("collision").value(c.collision).key("status").value(c.status);
        j.key("changed_afterwards").value(c.changedAfterwards);
        j.key("looks").value(c.looks).key("degraded_frames").value(c.degradedFrames);
        j.key("contact_felt").value(c.contactFelt);
        writeStrings(j, "objects", c.names);
        writeStrings(j, "predicted_sem", c.predicted);
        writeStrings(j, "perceived_sem", c.perceived);
        writeStrings(j, "faults", c.faults);
        j.key("perception_ms").value(c.perceptionMs, 2).key("monitor_ms").value(c.monitorMs, 2);
        j.key("executor_ms").value(c.executorMs, 2).key("reasoning_ms").value(c.reasoningMs, 2);
        j.key("approach_free_half_angle_deg").value(c.approachHalfAngleDeg, 1).endObject();
    }
    j.endArray().endObject();
    return j.str() + "\n";
}

std::vector<double> cycleTimes(const SimulationResult& run) {
    std::vector<double> t;
    for (size_t i = 0; i < run.cycles.size(); ++i)
        t.push_back(run.cycles[i].perceptionMs + run.cycles[i].monitorMs + (i == 0 ? run.startMs : 0.0));
    return t;
}

std::string summaryJson(const SimulationResult& run, const std::string& goal, const std::string& command) {
    const std::vector<double> t = cycleTimes(run);
    rv::JsonWriter j;
    j.beginObject().key("command").value(command).key("goal").value(goal);
    j.key("status").value(run.state == ArmLoop::DONE ? "done" : "stopped").key("reason").value(run.reason);
    j.key("goal_reached")
        .value(run.goalReached)
        .key("steps")
        .value(run.cycles.size())
        .key("replans")
        .value(run.plans.empty() ? 0 : run.plans.size() - 1);
    j.key("collisions").value(run.collisions).key("frames").value(run.frames);
    j.key("cycle_ms_median")
        .value(median(t), 2)
        .key("cycle_ms_max")
        .value(t.empty() ? 0.0 : *std::max_element(t.begin(), t.end()), 2);
    j.key("first_perception_and_plan_ms").value(run.startMs, 2);
    writeStrings(j, "true_final_sem", run.truth.sem.rows());
    std::vector<std::string> names;
    for (const cv::sec::Object& o : run.truth.objects) names.push_back(o.name);
    writeStrings(j, "true_final_objects", names);
    j.endObject();
    return j.str() + "\n";
}

std::string eventLog(const SimulationResult& run) {
    std::string s;
    for (const std::string& e : run.events) s += e + "\n";
    return s;
}

namespace {

const cv::Scalar kTouching(60, 170, 60), kNotTouching(215, 215, 215), kAbsent(90, 90, 90), kInk(30, 30, 30);

/** The perceived scenes over time: the start, then after every step; with the names of each. */
struct Column {
    std::vector<std::string> names;
    std::vector<std::string> rows;
};

cv::sec::Relation relationIn(const Column& c, const std::string& a, const std::string& b) {
    const auto ia = std::find(c.names.begin(), c.names.end(), a), ib = std::find(c.names.begin(), c.names.end(), b);
    if (ia == c.names.end() || ib == c.names.end() || c.rows.empty()) return cv::sec::REL_ABSENT;
    const int i = (int)(ia - c.names.begin()), j = (int)(ib - c.names.begin());
    // a row is "0 N T ..." with the id on the diagonal: entry j is the (j)-th token
    std::vector<std::string> tokens;
    std::string token;
    for (char ch : c.rows[i] + " ")
        if (ch == ' ') {
            if (!token.empty()) tokens.push_back(token);
            token.clear();
        } else {
            token += ch;
        }
    const std::string& t = tokens.at(j);
    return t == "T" ? cv::sec::REL_TOUCHING : t == "N" ? cv::sec::REL_NOT_TOUCHING : cv::sec::REL_ABSENT;
}

}  // namespace

cv::Mat drawTimeline(const SimulationResult& run) {
    std::vector<Column> columns;
    if (!run.plans.empty()) {
        Column start;
        for (const cv::sec::Object& o : run.plans[0].scene.objects) start.names.push_back(o.name);
        start.rows = run.plans[0].scene.sem.rows();
        columns.push_back(start);
    }
    for (const CycleRecord& c : run.cycles) {
        Column col;
        col.names.assign(c.names.begin(), c.names.begin() + std::min(c.names.size(), (size_t)(c.perceived.size())));
        col.rows = c.perceived;
        columns.push_back(col);
    }
    std::vector<std::string> names;
    for (const Column& c : columns)
        for (const std::string& n : c.names)
            if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
    std::vector<std::pair<std::string, std::string>> pairs;
    for (size_t a = 0; a < names.size(); ++a)
        for (size_t b = a + 1; b < names.size(); ++b) {
            bool touches = false;
            for (const Column& c : columns) touches |= relationIn(c, names[a], names[b]) == cv::sec::REL_TOUCHING;
            if (touches) pairs.push_back({names[a], names[b]});
        }
    const int cellW = 70, cellH = 22, left = 300, top = 40;
    const int legend = 24 * ((int)run.cycles.size() + 2);
    cv::Mat img(top + cellH * (int)pairs.size() + 20 + legend,
                left + cellW * std::max<int>(1, (int)columns.size()) + 20, CV_8UC3, cv::Scalar(255, 255, 255));
    const int font = cv::FONT_HERSHEY_SIMPLEX;
    for (size_t k = 0; k < columns.size(); ++k)
        cv::putText(img, k == 0 ? std::string("start") : "step " + std::to_string(k),
                    cv::Point(left + cellW * (int)k + 4, top - 12), font, 0.45, kInk, 1, cv::LINE_AA);
    for (size_t p = 0; p < pairs.size(); ++p) {
        const int y = top + cellH * (int)p;
        cv::putText(img, pairs[p].first + " - " + pairs[p].second, cv::Point(8, y + 16), font, 0.45, kInk, 1,
                    cv::LINE_AA);
        for (size_t k = 0; k < columns.size(); ++k) {
            const cv::sec::Relation r = relationIn(columns[k], pairs[p].first, pairs[p].second);
            const cv::Rect cell(left + cellW * (int)k, y, cellW - 2, cellH - 2);
            cv::rectangle(img, cell,
                          r == cv::sec::REL_TOUCHING       ? kTouching
                          : r == cv::sec::REL_NOT_TOUCHING ? kNotTouching
                                                           : kAbsent,
                          cv::FILLED);
            cv::putText(img, std::string(1, cv::sec::relationLetter(r)), cv::Point(cell.x + cellW / 2 - 5, y + 15),
                        font, 0.45, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
        }
    }
    int y = top + cellH * (int)pairs.size() + 30;
    for (const CycleRecord& c : run.cycles) {
        const cv::Scalar ink = c.status == "replanned" || c.status == "failed" ? cv::Scalar(30, 30, 200) : kInk;
        cv::putText(
            img, std::to_string(c.step) + ": " + c.action + " (" + c.status + (c.collision ? ", collision" : "") + ")",
            cv::Point(8, y), font, 0.45, ink, 1, cv::LINE_AA);
        y += 24;
    }
    cv::putText(img,
                run.state == ArmLoop::DONE ? (run.goalReached ? "goal reached" : "done, but the world differs")
                                           : "stopped: " + run.reason,
                cv::Point(8, y), font, 0.45, kInk, 1, cv::LINE_AA);
    return img;
}

cv::Mat drawKeyframe(const Keyframe& frame) {
    CV_CheckTypeEQ(frame.colour.type(), CV_8UC3, "drawKeyframe: frame.colour");
    CV_CheckTypeEQ(frame.labels.type(), CV_32SC1, "drawKeyframe: frame.labels");
    cv::Mat out = frame.colour.clone();
    const int n = (int)frame.names.size();
    std::vector<cv::Point2d> centre(n + 1, cv::Point2d(0, 0));
    std::vector<int> count(n + 1, 0);
    for (int v = 0; v < out.rows; ++v)
        for (int u = 0; u < out.cols; ++u) {
            const int l = frame.labels.at<int>(v, u);
            if (l <= 1 || l > n) continue;  // 1 = the table: left untinted
            // a fixed hue per object id (golden-angle steps), half blended over the image
            const cv::Vec3b tint((uchar)(37 * l % 256), (uchar)(97 * l % 256), (uchar)(173 * l % 256));
            cv::Vec3b& px = out.at<cv::Vec3b>(v, u);
            for (int k = 0; k < 3; ++k) px[k] = (uchar)((px[k] + tint[k]) / 2);
            centre[l] += cv::Point2d(u, v);
            ++count[l];
        }
    for (int l = 2; l <= n; ++l)
        if (count[l] > 0) {
            const cv::Point at((int)(centre[l].x / count[l]) - 30, (int)(centre[l].y / count[l]));
            cv::putText(out, frame.names[l - 1], at, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 3,
                        cv::LINE_AA);
            cv::putText(out, frame.names[l - 1], at, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(255, 255, 255), 1,
                        cv::LINE_AA);
        }
    cv::putText(out, frame.afterStep == 0 ? std::string("start") : "after step " + std::to_string(frame.afterStep),
                cv::Point(10, 24), cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
    return out;
}

}  // namespace arm
}  // namespace rv

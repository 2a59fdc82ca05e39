// secperc: perception on the shell. segment / sec / recognise / reason, each with --json.
#include "tool_common.hpp"
#include "robovision/image_output.hpp"
#include "robovision/json_writer.hpp"
#include <opencv2/secperc.hpp>
#include <opencv2/sec/ontology.hpp>
#include <opencv2/core/utils/filesystem.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

using namespace cv::secperc;
using namespace secperc_tool;

namespace {

const char* kUsage =
    "usage: secperc segment   (--depth PNG [--colour PNG] [--intrinsics YML] | --pcd FILE) [--overlay PNG] [--json]\n"
    "       secperc sec       --sequence DIR [--intrinsics YML] --out SCENE.yml [--labels DIR] [--json]\n"
    "       secperc recognise --sequence DIR [--intrinsics YML] [--ontology FILE] [--json]\n"
    "       secperc reason    --depth PNG --colour PNG [--intrinsics YML] --a NAME --b NAME\n"
    "                         [--mode thesis|improved] [--json]\n"
    "common: --force (overwrite an existing output file). DIR: a secperc_sim view folder (NNNNN_depth.png,\n"
    "NNNNN_colour.png, intrinsics.yml) or a MANIAC folder (NNNNN_pc.pcd). Exit: 0 ok, 1 no result, 2 bad input.\n";

RgbdFrame readSingleFrame(const Args& a) {
    if (a.has("--pcd")) return readPcd(a.str("--pcd"));
    return readDepthFrame(a.required("--depth"), a.str("--colour"), a.str("--intrinsics"));
}

/** Feeds every frame of a sequence folder (secperc_sim or MANIAC layout) to @p perception. */
/** Frames of a sequence run: how many there are and how many were processed before a stop signal. */
struct SequenceRun {
    size_t frames = 0, processed = 0;
    bool interrupted() const { return processed < frames; }
};

/** Feeds the frames of --sequence (MANIAC layout or secperc_sim's) in order; stops early after SIGINT/SIGTERM.
    With @p labelsDir, every frame's objects (16-bit PNG, 1 + perceived id, 0 = none) go there as
    NNNNN_objects.png, the input of secperc_eval. */
SequenceRun runSequence(const Args& a, SecPerception& perception, const std::string& labelsDir = "") {
    std::string dir = a.required("--sequence");
    if (!cv::utils::fs::isDirectory(dir)) throw BadInput{"sequence folder not found: " + dir};
    std::vector<cv::String> pcds;
    cv::utils::fs::glob(dir, "*_pc.pcd", pcds, false, false);
    const bool maniac = !pcds.empty();
    const std::vector<int> ids = maniac ? listManiacFrames(dir) : listSimFrames(dir);
    const std::string intrinsics = maniac ? "" : a.str("--intrinsics", dir + "/intrinsics.yml");
    SequenceRun run;
    run.frames = ids.size();
    for (int i : ids) {
        if (rv::cli::stopRequested()) break;
        const std::string base = dir + "/" + frameName(i);
        FrameResult r = perception.process(
            maniac ? readManiacFrame(dir, i) : readDepthFrame(base + "_depth.png", base + "_colour.png", intrinsics));
        if (!labelsDir.empty()) {
            cv::Mat objects16;
            r.objects.convertTo(objects16, CV_16U);  // ids stay far below 65535 (one per confirmed track)
            rv::cli::writeOptionImage("--labels", labelsDir + "/" + frameName(i) + "_objects.png", objects16);
        }
        ++run.processed;
    }
    return run;
}

void writeVec(rv::JsonWriter& j, const cv::Vec3d& v) { j.beginArray().value(v[0]).value(v[1]).value(v[2]).endArray(); }

std::string vec(const cv::Vec3d& v) {
    char buf[96];
    std::snprintf(buf, sizeof(buf), "[%.4f, %.4f, %.4f]", v[0], v[1], v[2]);
    return buf;
}

int segment(const Args& a) {
    RgbdFrame frame = readSingleFrame(a);
    checkOrganizedFrame(frame, "input frame");
    if (a.has("--overlay")) refuseExistingFile(a.str("--overlay"), a.flag("--force"));
    SupportPlane plane = fitSupportPlane(frame.points);
    cv::Mat labels = segmentObjects(frame.points, frame.colour, plane.mask);
    double maxLabel = 0;
    cv::minMaxLoc(labels, nullptr, &maxLabel);
    rv::JsonWriter js;
    js.beginObject().key("support_pixels").value(plane.inliers).key("segments").beginArray();
    for (int l = 1; l <= (int)maxLabel; ++l) {
        cv::Mat m = labels == l;
        cv::Scalar c = cv::mean(frame.points, m);
        js.beginObject().key("label").value(l).key("pixels").value(cv::countNonZero(m)).key("centroid");
        writeVec(js, cv::Vec3d(c[0], c[1], c[2]));
        js.endObject();
        if (!a.flag("--json"))
            std::printf("segment %d: %d pixels, centroid %s m\n", l, cv::countNonZero(m),
                        vec(cv::Vec3d(c[0], c[1], c[2])).c_str());
    }
    js.endArray().endObject();
    if (a.flag("--json")) std::printf("%s\n", js.str().c_str());
    if (a.has("--overlay")) {
        cv::Mat vis = frame.colour.clone();
        for (int l = 1; l <= (int)maxLabel; ++l) {
            cv::RNG rng(l * 7919);
            cv::Scalar c;  // the last channel drawn first on every compiler (see src/random_draws.hpp)
            for (int i = 2; i >= 0; --i) c[i] = rng.uniform(60, 255);
            cv::Mat colour(vis.size(), CV_8UC3, c);
            cv::Mat blended;
            cv::addWeighted(vis, 0.4, colour, 0.6, 0, blended);
            blended.copyTo(vis, labels == l);
        }
        rv::cli::writeOptionImage("--overlay", a.str("--overlay"), vis);
    }
    return maxLabel > 0 ? 0 : 1;
}

int sec(const Args& a) {
    std::string out = a.required("--out");
    refuseExistingFile(out, a.flag("--force"));
    // --labels may be the folder of --out: it is checked (empty) before the scene file is written there
    const std::string labels = a.str("--labels");
    if (!labels.empty()) rv::cli::prepareOutputDir("--labels", labels, a.flag("--force"), {a.str("--sequence")});
    SecPerception perception;
    rv::cli::stopOnSignals();  // Ctrl-C: the chain of the frames done so far is written, exit 130
    const SequenceRun run = runSequence(a, perception, labels);
    cv::sec::Scene scene = perception.scene(false);
    scene.validate("perceived scene");
    cv::sec::SemanticEventChain chain = perception.chain();
    std::vector<int> keys = perception.keyframes();
    // the scene of the last frame (what `sec plan` plans from), then the chain as extra keys readScene skips
    std::string text = cv::sec::formatScene(scene) + formatPerceivedChain(perception.objectNames(), chain, keys);
    rv::cli::writeOptionFile("--out", out, text);
    if (a.flag("--json")) {
        rv::JsonWriter j;
        j.beginObject().key("objects").value(perception.objectNames().size()).key("keyframes").beginArray();
        for (int k : keys) j.value(k);
        j.endArray().key("short_form").beginArray();
        for (const std::string& line : chain.shortForm()) j.value(line);
        j.endArray().key("out").value(out).endObject();
        std::printf("%s\n", j.str().c_str());
    } else {
        for (const std::string& line : chain.shortForm()) std::printf("%s\n", line.c_str());
        std::printf("%d keyframes, scene written to %s\n", chain.length(), out.c_str());
    }
    if (run.interrupted()) {
        std::fprintf(stderr, "secperc_tool: interrupted after %zu of %zu frames (the chain of those is written)\n",
                     run.processed, run.frames);
        return rv::cli::kInterrupted;
    }
    return 0;
}

int recognise(const Args& a) {
    cv::sec::Ontology ontology =
        cv::sec::Ontology::load(a.str("--ontology", std::string(SECPERC_DEFAULT_DATA_DIR) + "/sec/ontology.yml"));
    SecPerception perception;
    runSequence(a, perception);
    if (perception.hand() < 0) {
        std::printf(a.flag("--json") ? "{\"status\": \"no_hand\"}\n" : "no hand seen: nothing to recognise\n");
        return 1;
    }
    std::vector<Recognition> r = recogniseAction(perception.chain(), perception.objectNames(), perception.supports(),
                                                 perception.hand(), ontology, scriptedActions());
    if (r.empty()) {
        std::printf(a.flag("--json") ? "{\"status\": \"no_action\"}\n" : "no action matches the perceived chain\n");
        return 1;
    }
    const std::vector<std::string>& names = perception.objectNames();
    auto name = [&](int id) { return id < 0 ? std::string() : names[id]; };
    if (a.flag("--json"))
        std::printf("%s\n", rv::JsonWriter()
                                .beginObject()
                                .key("status")
                                .value("ok")
                                .key("action")
                                .value(r[0].action)
                                .key("main")
                                .value(name(r[0].roles.main))
                                .key("primary")
                                .value(name(r[0].roles.primary))
                                .key("secondary")
                                .value(name(r[0].roles.secondary))
                                .key("similarity")
                                .value(r[0].similarity, 3)
                                .key("afforded")
                                .value(r[0].afforded)
                                .endObject()
                                .str()
                                .c_str());
    else
        std::printf("%s main=%s primary=%s secondary=%s similarity=%.3f\n", r[0].action.c_str(),
                    name(r[0].roles.main).c_str(), name(r[0].roles.primary).c_str(), name(r[0].roles.secondary).c_str(),
                    r[0].similarity);
    return 0;
}

std::vector<cv::Vec3f> pointsOf(const RgbdFrame& frame, const cv::Mat& objects, int id) {
    std::vector<cv::Vec3f> pts;
    for (int v = 0; v < objects.rows; ++v)
        for (int u = 0; u < objects.cols; ++u)
            if (objects.at<int>(v, u) == id + 1) pts.push_back(frame.points.at<cv::Vec3f>(v, u));
    return pts;
}

int reason(const Args& a) {
    RgbdFrame frame = readSingleFrame(a);
    std::string mode = a.str("--mode", "improved");
    if (mode != "thesis" && mode != "improved") throw BadInput{"--mode must be thesis or improved, got '" + mode + "'"};
    PerceptionParams pp;
    pp.tracker.confirmFrames = 1;  // a single frame: every segment is an object
    SecPerception perception(pp);
    FrameResult res = perception.process(frame);
    const std::vector<std::string>& names = perception.objectNames();
    auto idOf = [&](const std::string& key) {
        std::string n = a.required("--" + key);
        for (size_t i = 0; i < names.size(); ++i)
            if (names[i] == n) return (int)i;
        throw BadInput{"--" + key + " '" + n +
                       "' is not a perceived object (run secperc segment; names: table, hand, object_1, ...)"};
    };
    int ia = idOf("a"), ib = idOf("b");
    ReasoningParams rp;
    rp.mode = mode == "thesis" ? REASON_THESIS : REASON_IMPROVED;
    DirectionSet set = reasonDirections(pointsOf(frame, res.objects, ia), pointsOf(frame, res.objects, ib), rp);
    double half = 0;
    cv::Vec3d centre = set.largestFreeCone(&half);
    if (a.flag("--json")) {
        rv::JsonWriter j;
        j.beginObject().key("frame").value("camera").key("forbidden").beginArray();
        for (const DirectionCone& c : set.forbidden) {
            j.beginObject().key("axis");
            writeVec(j, c.axis);
            j.key("half_angle_deg").value(c.halfAngle * 180 / CV_PI, 2).endObject();
        }
        j.endArray().key("largest_free_cone").beginObject().key("axis");
        writeVec(j, centre);
        j.key("half_angle_deg").value(half * 180 / CV_PI, 2).endObject();
        j.key("free_solid_angle_sr").value(set.freeSolidAngle(), 3).endObject();
        std::printf("%s\n", j.str().c_str());
    } else {
        for (const DirectionCone& c : set.forbidden)
            std::printf("forbidden cone: axis %s, half-angle %.1f deg\n", vec(c.axis).c_str(),
                        c.halfAngle * 180 / CV_PI);
        std::printf("largest free cone: axis %s (camera frame), half-angle %.1f deg; free solid angle %.2f sr\n",
                    vec(centre).c_str(), half * 180 / CV_PI, set.freeSolidAngle());
    }
    return half > 0 ? 0 : 1;
}

int run(int argc, char** argv) {
    if (argc < 2) throw BadInput{"missing subcommand (segment, sec, recognise, reason); run 'secperc --help'"};
    std::string cmd = argv[1];
    if (cmd == "--help" || cmd == "-h") {
        std::cout << kUsage;
        return 0;
    }
    // each subcommand declares its own options: any other is refused (rv::cli)
    const std::vector<std::string> switches{"--json", "--force"};
    if (cmd == "segment")
        return segment(
            Args::fromNames(argc, argv, {"--depth", "--colour", "--intrinsics", "--pcd", "--overlay"}, switches, 2));
    if (cmd == "sec")
        return sec(Args::fromNames(argc, argv, {"--sequence", "--intrinsics", "--out", "--labels"}, switches, 2));
    if (cmd == "recognise")
        return recognise(Args::fromNames(argc, argv, {"--sequence", "--intrinsics", "--ontology"}, switches, 2));
    if (cmd == "reason")
        return reason(Args::fromNames(
            argc, argv, {"--depth", "--colour", "--intrinsics", "--pcd", "--a", "--b", "--mode"}, switches, 2));
    throw BadInput{"unknown subcommand '" + cmd + "' (segment, sec, recognise, reason)"};
}

}  // namespace

int main(int argc, char** argv) {
    return rv::cli::runMain("secperc", [&] { return run(argc, argv); });
}

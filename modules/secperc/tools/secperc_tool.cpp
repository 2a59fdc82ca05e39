// secperc: perception on the shell. segment / sec / recognise / reason, each with --json.
#include "tool_common.hpp"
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
    "       secperc sec       --sequence DIR [--intrinsics YML] --out SCENE.yml [--json]\n"
    "       secperc recognise --sequence DIR [--intrinsics YML] [--ontology FILE] [--json]\n"
    "       secperc reason    --depth PNG --colour PNG [--intrinsics YML] --a NAME --b NAME\n"
    "                         [--mode thesis|improved] [--json]\n"
    "common: --force (overwrite an existing output file). DIR: a secperc_sim view folder (NNNNN_depth.png,\n"
    "NNNNN_colour.png, intrinsics.yml) or a MANIAC folder (NNNNN_pc.pcd). Exit: 0 ok, 1 no result, 2 bad input.\n";

RgbdFrame readSingleFrame(const Args& a, const std::string& command)
{
    if (a.has("pcd"))
        return readPcd(a.get("pcd"));
    return readDepthFrame(a.require("depth", command), a.get("colour"), a.get("intrinsics"));
}

/** Feeds every frame of a sequence folder (secperc_sim or MANIAC layout) to @p perception. */
void runSequence(const Args& a, const std::string& command, SecPerception& perception)
{
    std::string dir = a.require("sequence", command);
    if (!cv::utils::fs::isDirectory(dir))
        throw BadInput{"sequence folder not found: " + dir};
    std::vector<cv::String> pcds;
    cv::utils::fs::glob(dir, "*_pc.pcd", pcds, false, false);
    if (!pcds.empty()) {
        for (int i : listManiacFrames(dir))
            perception.process(readManiacFrame(dir, i));
        return;
    }
    std::string intrinsics = a.get("intrinsics", dir + "/intrinsics.yml");
    for (int i : listSimFrames(dir)) {
        std::string base = dir + "/" + frameName(i);
        perception.process(readDepthFrame(base + "_depth.png", base + "_colour.png", intrinsics));
    }
}

std::string vec(const cv::Vec3d& v)
{
    char buf[96];
    std::snprintf(buf, sizeof(buf), "[%.4f, %.4f, %.4f]", v[0], v[1], v[2]);
    return buf;
}

int segment(const Args& a)
{
    RgbdFrame frame = readSingleFrame(a, "segment");
    checkOrganizedFrame(frame, "input frame");
    if (a.has("overlay"))
        refuseExistingFile(a.get("overlay"), a.flag("force"));
    SupportPlane plane = fitSupportPlane(frame.points);
    cv::Mat labels = segmentObjects(frame.points, frame.colour, plane.mask);
    double maxLabel = 0;
    cv::minMaxLoc(labels, nullptr, &maxLabel);
    std::ostringstream js;
    js << "{\"support_pixels\": " << plane.inliers << ", \"segments\": [";
    for (int l = 1; l <= (int)maxLabel; ++l) {
        cv::Mat m = labels == l;
        cv::Scalar c = cv::mean(frame.points, m);
        js << (l > 1 ? ", " : "") << "{\"label\": " << l << ", \"pixels\": " << cv::countNonZero(m)
           << ", \"centroid\": " << vec(cv::Vec3d(c[0], c[1], c[2])) << "}";
        if (!a.flag("json"))
            std::printf("segment %d: %d pixels, centroid %s m\n", l, cv::countNonZero(m),
                        vec(cv::Vec3d(c[0], c[1], c[2])).c_str());
    }
    js << "]}";
    if (a.flag("json"))
        std::printf("%s\n", js.str().c_str());
    if (a.has("overlay")) {
        cv::Mat vis = frame.colour.clone();
        for (int l = 1; l <= (int)maxLabel; ++l) {
            cv::RNG rng(l * 7919);
            cv::Mat colour(vis.size(), CV_8UC3, cv::Scalar(rng.uniform(60, 255), rng.uniform(60, 255), rng.uniform(60, 255)));
            cv::Mat blended;
            cv::addWeighted(vis, 0.4, colour, 0.6, 0, blended);
            blended.copyTo(vis, labels == l);
        }
        if (!cv::imwrite(a.get("overlay"), vis))
            throw BadInput{"cannot write " + a.get("overlay")};
    }
    return maxLabel > 0 ? 0 : 1;
}

int sec(const Args& a)
{
    std::string out = a.require("out", "sec");
    refuseExistingFile(out, a.flag("force"));
    SecPerception perception;
    runSequence(a, "sec", perception);
    cv::sec::Scene scene = perception.scene(false);
    scene.validate("perceived scene");
    cv::sec::SemanticEventChain chain = perception.chain();
    std::vector<int> keys = perception.keyframes();
    // the scene of the last frame (what `sec plan` plans from), then the chain as extra keys readScene skips
    std::string text = cv::sec::formatScene(scene);
    std::ostringstream extra;
    extra << "chain_objects:\n";
    for (const std::string& n : perception.objectNames())
        extra << "   - " << n << "\n";
    extra << "chain:\n";
    for (int k = 0; k < chain.length(); ++k) {
        extra << "   - { frame: " << keys[k] << ", sem: [";
        std::vector<std::string> rows = chain.sem(k).rows();
        for (size_t r = 0; r < rows.size(); ++r)
            extra << (r ? ", " : " ") << "\"" << rows[r] << "\"";
        extra << " ] }\n";
    }
    std::ofstream f(out);
    if (!f)
        throw BadInput{"cannot write " + out};
    f << text << extra.str();
    f.close();
    if (a.flag("json")) {
        std::printf("{\"objects\": %d, \"keyframes\": [", (int)perception.objectNames().size());
        for (size_t k = 0; k < keys.size(); ++k)
            std::printf("%s%d", k ? ", " : "", keys[k]);
        std::printf("], \"short_form\": [");
        std::vector<std::string> sf = chain.shortForm();
        for (size_t k = 0; k < sf.size(); ++k)
            std::printf("%s%s", k ? ", " : "", quote(sf[k]).c_str());
        std::printf("], \"out\": %s}\n", quote(out).c_str());
    } else {
        for (const std::string& line : chain.shortForm())
            std::printf("%s\n", line.c_str());
        std::printf("%d keyframes, scene written to %s\n", chain.length(), out.c_str());
    }
    return 0;
}

int recognise(const Args& a)
{
    cv::sec::Ontology ontology =
        cv::sec::Ontology::load(a.get("ontology", std::string(SECPERC_DEFAULT_DATA_DIR) + "/sec/ontology.yml"));
    SecPerception perception;
    runSequence(a, "recognise", perception);
    if (perception.hand() < 0) {
        std::printf(a.flag("json") ? "{\"status\": \"no_hand\"}\n" : "no hand seen: nothing to recognise\n");
        return 1;
    }
    std::vector<Recognition> r = recogniseAction(perception.chain(), perception.objectNames(), perception.supports(),
                                                 perception.hand(), ontology, scriptedActions());
    if (r.empty()) {
        std::printf(a.flag("json") ? "{\"status\": \"no_action\"}\n" : "no action matches the perceived chain\n");
        return 1;
    }
    const std::vector<std::string>& names = perception.objectNames();
    auto name = [&](int id) { return id < 0 ? std::string() : names[id]; };
    if (a.flag("json"))
        std::printf("{\"status\": \"ok\", \"action\": %s, \"main\": %s, \"primary\": %s, \"secondary\": %s, "
                    "\"similarity\": %.3f, \"afforded\": %s}\n",
                    quote(r[0].action).c_str(), quote(name(r[0].roles.main)).c_str(),
                    quote(name(r[0].roles.primary)).c_str(), quote(name(r[0].roles.secondary)).c_str(), r[0].similarity,
                    r[0].afforded ? "true" : "false");
    else
        std::printf("%s main=%s primary=%s secondary=%s similarity=%.3f\n", r[0].action.c_str(),
                    name(r[0].roles.main).c_str(), name(r[0].roles.primary).c_str(), name(r[0].roles.secondary).c_str(),
                    r[0].similarity);
    return 0;
}

std::vector<cv::Vec3f> pointsOf(const RgbdFrame& frame, const cv::Mat& objects, int id)
{
    std::vector<cv::Vec3f> pts;
    for (int v = 0; v < objects.rows; ++v)
        for (int u = 0; u < objects.cols; ++u)
            if (objects.at<int>(v, u) == id + 1)
                pts.push_back(frame.points.at<cv::Vec3f>(v, u));
    return pts;
}

int reason(const Args& a)
{
    RgbdFrame frame = readSingleFrame(a, "reason");
    std::string mode = a.get("mode", "improved");
    if (mode != "thesis" && mode != "improved")
        throw BadInput{"--mode must be thesis or improved, got '" + mode + "'"};
    PerceptionParams pp;
    pp.tracker.confirmFrames = 1;  // a single frame: every segment is an object
    SecPerception perception(pp);
    FrameResult res = perception.process(frame);
    const std::vector<std::string>& names = perception.objectNames();
    auto idOf = [&](const std::string& key) {
        std::string n = a.require(key, "reason");
        for (size_t i = 0; i < names.size(); ++i)
            if (names[i] == n)
                return (int)i;
        throw BadInput{"--" + key + " '" + n + "' is not a perceived object (run secperc segment; names: table, hand, object_1, ...)"};
    };
    int ia = idOf("a"), ib = idOf("b");
    ReasoningParams rp;
    rp.mode = mode == "thesis" ? REASON_THESIS : REASON_IMPROVED;
    DirectionSet set = reasonDirections(pointsOf(frame, res.objects, ia), pointsOf(frame, res.objects, ib), rp);
    double half = 0;
    cv::Vec3d centre = set.largestFreeCone(&half);
    if (a.flag("json")) {
        std::printf("{\"frame\": \"camera\", \"forbidden\": [");
        for (size_t i = 0; i < set.forbidden.size(); ++i)
            std::printf("%s{\"axis\": %s, \"half_angle_deg\": %.2f}", i ? ", " : "", vec(set.forbidden[i].axis).c_str(),
                        set.forbidden[i].halfAngle * 180 / CV_PI);
        std::printf("], \"largest_free_cone\": {\"axis\": %s, \"half_angle_deg\": %.2f}, \"free_solid_angle_sr\": %.3f}\n",
                    vec(centre).c_str(), half * 180 / CV_PI, set.freeSolidAngle());
    } else {
        for (const DirectionCone& c : set.forbidden)
            std::printf("forbidden cone: axis %s, half-angle %.1f deg\n", vec(c.axis).c_str(), c.halfAngle * 180 / CV_PI);
        std::printf("largest free cone: axis %s (camera frame), half-angle %.1f deg; free solid angle %.2f sr\n",
                    vec(centre).c_str(), half * 180 / CV_PI, set.freeSolidAngle());
    }
    return half > 0 ? 0 : 1;
}

int run(int argc, char** argv)
{
    if (argc < 2)
        throw BadInput{"missing subcommand (segment, sec, recognise, reason); run 'secperc --help'"};
    std::string cmd = argv[1];
    if (cmd == "--help" || cmd == "-h") {
        std::cout << kUsage;
        return 0;
    }
    Args args(argc, argv, 2, {"json", "force"});
    if (cmd == "segment") return segment(args);
    if (cmd == "sec") return sec(args);
    if (cmd == "recognise") return recognise(args);
    if (cmd == "reason") return reason(args);
    throw BadInput{"unknown subcommand '" + cmd + "' (segment, sec, recognise, reason)"};
}

}  // namespace

int main(int argc, char** argv)
{
    return guardedMain("secperc", run, argc, argv);
}

// secperc_sim: synthetic RGB-D tabletop scenes and scripted action sequences with ground truth.
// Folder layout: see modules/secperc/README.md ("secperc_sim output").
#include "tool_common.hpp"
#include "robovision/image_output.hpp"
#include <opencv2/secperc.hpp>
#include <opencv2/imgcodecs.hpp>
#include <cstdio>
#include <iostream>

using namespace cv::secperc;
using namespace secperc_tool;

namespace {

const char* kUsage =
    "usage: secperc_sim (--scene NAME | --random N | --action NAME) [--seed S] [--views K]\n"
    "                   [--frames-per-phase F] [--no-noise] --out DIR [--force]\n"
    "  --scene: side_by_side, stacked, two_boxes, scene1, scene2, scene3 (one frame);\n"
    "  --random N: random clutter of N objects (one frame); --action: push, pick_and_place, put_on_top,\n"
    "  take_down, push_apart, push_together (a random scene prepared for it); --views K: front views 0..K-1\n"
    "  (1..10); --frames-per-phase F: 2..100.\n";

/** Largest --frames-per-phase: the sequence's frames are all kept in memory and rendered. */
const long kMaxFramesPerPhase = 100;

struct Sequence {
    std::vector<TabletopScene> frames;
    std::vector<cv::sec::SemanticEventMatrix> relations;
    std::vector<int> keyframes;
    std::string action;
    cv::sec::RoleBinding roles;
};

Sequence makeSequence(const Args& args) {
    int sources = args.has("--scene") + args.has("--random") + args.has("--action");
    if (sources != 1) throw BadInput{"give exactly one of --scene, --random, --action"};
    uint64 seed = (uint64)args.integer("--seed", 1);
    Sequence s;
    if (args.has("--action")) {
        std::vector<std::string> actions = scriptedActions();
        auto it = std::find(actions.begin(), actions.end(), args.str("--action"));
        if (it == actions.end()) throw BadInput{"unknown --action '" + args.str("--action") + "'"};
        // at most kMaxFramesPerPhase: every frame of the sequence is kept and rendered (issue #17 limits)
        const int fpp = (int)args.integer("--frames-per-phase", 4, 2, kMaxFramesPerPhase);
        ActionSequence a = randomActionSequence(seed, (int)(it - actions.begin()), fpp);
        s.frames = a.frames;
        s.relations = a.relations;
        s.keyframes = a.keyframes();
        s.action = a.action;
        s.roles = a.roles;
        return s;
    }
    TabletopScene scene;
    if (args.has("--scene")) {
        std::vector<std::string> names = tabletopSceneNames();
        if (std::find(names.begin(), names.end(), args.str("--scene")) == names.end())
            throw BadInput{"unknown --scene '" + args.str("--scene") + "'"};
        scene = makeTabletopScene(args.str("--scene"));
    } else {
        int n = args.integer("--random", 0);
        if (n < 1 || n > 12) throw BadInput{"--random must be 1..12 objects"};
        scene = randomTabletopScene(n, seed);
    }
    s.frames = {scene};
    s.relations = {scene.relations()};
    s.keyframes = {0};
    return s;
}

void writeGroundTruth(const std::string& file, const Sequence& s, const std::vector<RenderView>& views) {
    cv::FileStorage fs(file, cv::FileStorage::WRITE);
    const TabletopScene& first = s.frames.front();
    fs << "objects"
       << "[";
    for (const SceneObject& o : first.objects) {
        fs << "{"
           << "name" << o.name << "shape" << (int)o.solid.shape << "size" << cv::Mat(o.solid.size) << "support"
           << (int)o.support << "hand" << (int)o.hand << "}";
    }
    fs << "]"
       << "views"
       << "[";
    for (const RenderView& v : views)
        fs << "{"
           << "rotation" << cv::Mat(v.rotation) << "position" << cv::Mat(v.position) << "}";
    fs << "]"
       << "frames"
       << "[";
    for (size_t f = 0; f < s.frames.size(); ++f) {
        cv::Mat centres((int)first.objects.size(), 3, CV_64F), visible((int)first.objects.size(), 1, CV_32S);
        for (size_t i = 0; i < first.objects.size(); ++i) {
            for (int k = 0; k < 3; ++k) centres.at<double>((int)i, k) = s.frames[f].objects[i].solid.centre[k];
            visible.at<int>((int)i) = s.frames[f].objects[i].solid.visible;
        }
        fs << "{"
           << "index" << (int)f << "centres" << centres << "visible" << visible << "sem"
           << "[";
        for (const std::string& row : s.relations[f].rows()) fs << row;
        fs << "]"
           << "}";
    }
    fs << "]"
       << "keyframes"
       << "[";
    for (int k : s.keyframes) fs << k;
    fs << "]";
    if (!s.action.empty())
        fs << "action" << s.action << "roles"
           << "{"
           << "main" << s.roles.main << "primary" << s.roles.primary << "secondary" << s.roles.secondary << "}";
}

int run(int argc, char** argv) {
    if (argc == 1) {
        std::cerr << kUsage;
        return 2;
    }
    const Args args = Args::fromNames(
        argc, argv, {"--scene", "--random", "--action", "--seed", "--views", "--frames-per-phase", "--out"},
        {"--force", "--no-noise"});
    if (args.helpRequested()) {
        std::cout << kUsage;
        return 0;
    }
    std::string out = args.required("--out");
    const int views = (int)args.integer("--views", 1, 1, 10);
    Sequence seq = makeSequence(args);
    prepareOutputFolder(out, args.flag("--force"));
    DepthNoise noise;
    noise.enabled = !args.flag("--no-noise");
    uint64 seed = (uint64)args.integer("--seed", 1);
    std::vector<RenderView> vs;
    for (int k = 0; k < views; ++k) {
        vs.push_back(views == 1 && !seq.action.empty()
                         ? RenderView::lookAt(cv::Vec3d(0.05, -0.85, 0.75), cv::Vec3d(0, 0.02, 0.05))
                         : frontView(k));
        std::string dir = out + "/view_" + std::to_string(k);
        prepareOutputFolder(dir, true);
        writeCamera(dir + "/intrinsics.yml", vs.back().camera);
        for (size_t f = 0; f < seq.frames.size(); ++f) {
            RenderedFrame r = renderFrame(seq.frames[f].primitives(), vs.back(), noise, seed * 100003 + f * 17 + k);
            cv::Mat labels16;
            r.labels.convertTo(labels16, CV_16U);
            std::string base = dir + "/" + frameName((int)f);
            rv::cli::writeOptionImage("--out", base + "_depth.png", r.depth);
            rv::cli::writeOptionImage("--out", base + "_colour.png", r.colour);
            rv::cli::writeOptionImage("--out", base + "_labels.png", labels16);
        }
    }
    writeGroundTruth(out + "/ground_truth.yml", seq, vs);
    cv::sec::writeScene(out + "/scene.yml", seq.frames.front().toSecScene(false));
    std::printf("secperc_sim: %zu frame(s) x %d view(s) written to %s\n", seq.frames.size(), views, out.c_str());
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return rv::cli::runMain("secperc_sim", [&] { return run(argc, argv); });
}

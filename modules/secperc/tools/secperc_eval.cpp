// secperc_eval: scores a perceived sequence (`secperc sec --out EST/scene.yml --labels EST`) against the
// ground truth secperc_sim wrote: SEC equality, touching TP/FP/FN, keyframe offsets, action recognition,
// segmentation IoU and over- / under-segmentation. Exit 0 scored, 1 nothing perceived, 2 bad input.
#include "tool_common.hpp"
#include "robovision/json_writer.hpp"
#include <opencv2/secperc.hpp>
#include <opencv2/sec/ontology.hpp>
#include <opencv2/core/utils/filesystem.hpp>
#include <opencv2/imgcodecs.hpp>
#include <cstdio>
#include <iostream>

using namespace cv::secperc;
using namespace secperc_tool;

namespace {

const char* kUsage =
    "usage: secperc_eval --gt DIR --est DIR [--view K] [--ontology FILE] [--min-share S] [--json]\n"
    "  --gt: a secperc_sim output folder (ground_truth.yml, view_K/NNNNN_labels.png);\n"
    "  --est: the folder of `secperc sec --sequence GT/view_K --out EST/scene.yml --labels EST`\n"
    "  (scene.yml with the chain, NNNNN_objects.png); --view K: the view that was perceived (0);\n"
    "  --min-share S: a piece counts for over- / under-segmentation from this share of an object (0.1).\n"
    "Exit: 0 scored, 1 the estimate holds no keyframe, 2 bad input.\n";

/** A 16-bit label PNG as CV_32S; BadInput naming the file if it is missing or not 16-bit single channel. */
cv::Mat readLabels(const std::string& file, const std::string& option) {
    rv::cli::requireFile(option, file);
    cv::Mat m = cv::imread(file, cv::IMREAD_UNCHANGED);
    if (m.empty() || m.type() != CV_16UC1)
        throw BadInput{"option " + option + ": " + file + " is not a 16-bit single-channel PNG"};
    cv::Mat out;
    m.convertTo(out, CV_32S);
    return out;
}

struct Result {
    ChainScore chain;
    SegmentationScore segmentation;
    bool emptyEstimate = false;  //!< the perceived chain holds no keyframe
    bool haveRecognition = false, recognised = false;
    std::string action, main;
    int frames = 0;
};

double f1(const ChainScore& s) {
    const long tp = s.truePositives, fp = s.falsePositives, fn = s.falseNegatives;
    return tp ? 2.0 * tp / (2.0 * tp + fp + fn) : (fp + fn ? 0.0 : 1.0);
}

Result evaluate(const Args& a) {
    const std::string gtDir = a.required("--gt"), estDir = a.required("--est");
    rv::cli::requireFolder("--gt", gtDir);
    rv::cli::requireFolder("--est", estDir);
    const int view = (int)a.integer("--view", 0, 0, 9);
    const double minShare = a.real("--min-share", 0.1, 0.01, 0.5);
    const GroundTruthSequence gt = readGroundTruth(rv::cli::requireFile("--gt", gtDir + "/ground_truth.yml").string());
    const PerceivedChain est = readPerceivedChain(rv::cli::requireFile("--est", estDir + "/scene.yml").string());
    const std::string viewDir = gtDir + "/view_" + std::to_string(view);
    rv::cli::requireFolder("--view", viewDir);
    Result r;
    r.frames = (int)gt.relations.size();
    ObjectMatcher matcher;
    for (int f = 0; f < r.frames; ++f) {
        const cv::Mat truth = readLabels(viewDir + "/" + frameName(f) + "_labels.png", "--gt");
        const cv::Mat objects = readLabels(estDir + "/" + frameName(f) + "_objects.png", "--est");
        if (objects.size() != truth.size())
            throw BadInput{"option --est: " + frameName(f) + "_objects.png is " + std::to_string(objects.cols) + "x" +
                           std::to_string(objects.rows) + ", the ground truth " + std::to_string(truth.cols) + "x" +
                           std::to_string(truth.rows)};
        matcher.add(objects, truth);
        r.segmentation.add(objects, truth, minShare);
    }
    r.emptyEstimate = est.chain.length() == 0;
    if (r.emptyEstimate) return r;
    if (est.keyframes.back() >= r.frames)
        throw BadInput{"option --est: keyframe " + std::to_string(est.keyframes.back()) + " past the " +
                       std::to_string(r.frames) + " frames of the ground truth"};
    const std::vector<int> trueIdOf = matcher.assignment((int)est.names.size());
    r.chain = compareChains(gt.chain(), gt.keyframes, gt.relations, est.chain, est.keyframes,
                            chainFrames(est.chain, est.keyframes, r.frames), trueIdOf);
    if (!gt.action.empty()) {
        r.haveRecognition = true;
        const cv::sec::Ontology ontology =
            cv::sec::Ontology::load(a.str("--ontology", std::string(SECPERC_DEFAULT_DATA_DIR) + "/sec/ontology.yml"));
        if (est.hand() >= 0) {
            std::vector<Recognition> rec =
                recogniseAction(est.chain, est.names, {0}, est.hand(), ontology, scriptedActions());
            if (!rec.empty()) {
                r.action = rec[0].action;
                r.main = rec[0].roles.main >= 0 ? est.names[rec[0].roles.main] : "";
                r.recognised = rec[0].action == gt.action && rec[0].roles.main >= 0 &&
                               trueIdOf[rec[0].roles.main] == gt.roles.main;
            }
        }
    }
    return r;
}

void printText(const Result& r) {
    const ChainScore& c = r.chain;
    std::printf("SEC equal: %s (%d keyframes perceived, %d true)\n", c.equal ? "yes" : "no", c.estimatedKeyframes,
                c.trueKeyframes);
    if (c.equal) std::printf("mean keyframe offset: %.2f frames\n", c.meanKeyframeOffset);
    std::printf("touching: TP %ld FP %ld FN %ld, F1 %.3f\n", c.truePositives, c.falsePositives, c.falseNegatives,
                f1(c));
    if (r.haveRecognition)
        std::printf("action: %s (perceived '%s', main '%s')\n", r.recognised ? "recognised" : "not recognised",
                    r.action.c_str(), r.main.c_str());
    const SegmentationScore& s = r.segmentation;
    std::printf(
        "segmentation over %d frames: mean IoU %.3f over %ld objects, %ld over-segmented, %ld "
        "under-segmented segments of %ld\n",
        r.frames, s.meanIoU(), s.trueObjects, s.overSegmented, s.underSegmented, s.segments);
}

void printJson(const Result& r) {
    const ChainScore& c = r.chain;
    const SegmentationScore& s = r.segmentation;
    rv::JsonWriter j;
    j.beginObject().key("frames").value(r.frames).key("sec_equal").value(c.equal);
    j.key("true_keyframes").value(c.trueKeyframes).key("estimated_keyframes").value(c.estimatedKeyframes);
    j.key("mean_keyframe_offset").value(c.meanKeyframeOffset, 3);
    j.key("touching")
        .beginObject()
        .key("tp")
        .value((long long)c.truePositives)
        .key("fp")
        .value((long long)c.falsePositives);
    j.key("fn").value((long long)c.falseNegatives).key("f1").value(f1(c), 4).endObject();
    if (r.haveRecognition)
        j.key("recognition")
            .beginObject()
            .key("correct")
            .value(r.recognised)
            .key("action")
            .value(r.action)
            .key("main")
            .value(r.main)
            .endObject();
    j.key("segmentation")
        .beginObject()
        .key("mean_iou")
        .value(s.meanIoU(), 4)
        .key("true_objects")
        .value((long long)s.trueObjects);
    j.key("over_segmented").value((long long)s.overSegmented).key("under_segmented").value((long long)s.underSegmented);
    j.key("segments").value((long long)s.segments).endObject().endObject();
    std::printf("%s\n", j.str().c_str());
}

int run(int argc, char** argv) {
    if (argc == 1) {
        std::cerr << kUsage;
        return 2;
    }
    const Args args = Args::fromNames(argc, argv, {"--gt", "--est", "--view", "--ontology", "--min-share"}, {"--json"});
    if (args.helpRequested()) {
        std::cout << kUsage;
        return 0;
    }
    const Result r = evaluate(args);
    if (r.emptyEstimate) {
        std::printf(args.flag("--json") ? "{\"status\": \"no_keyframe\"}\n" : "the estimate holds no keyframe\n");
        return 1;
    }
    if (args.flag("--json"))
        printJson(r);
    else
        printText(r);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return rv::cli::runMain("secperc_eval", [&] { return run(argc, argv); });
}

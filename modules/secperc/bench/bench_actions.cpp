// Perception benchmark on generated action sequences: SEC equality, action recognition, touching F1,
// spurious keyframes and the per-step timing of SecPerception on 640x480 frames. Prints Markdown.
//   secperc_bench_actions [--sequences N] [--seed S] [--frames-per-phase F] [--threads T] [--action NAME]
#include "robovision/cli.hpp"
#include "bench_machine.hpp"
#include <opencv2/secperc.hpp>
#include <opencv2/sec/ontology.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <cstdio>
#include <algorithm>
#include <cstring>
#include <fstream>
#include <map>
#include <string>

using namespace cv::secperc;

namespace {

struct Tally {
    int sequences = 0, equal = 0, recognised = 0, noSpurious = 0;
    long tp = 0, fp = 0, fn = 0;
    double offset = 0;
    int offsetCount = 0;
    SegmentationScore segmentation;
};

double f1(long tp, long fp, long fn) { return tp ? 2.0 * tp / (2.0 * tp + fp + fn) : (fp + fn ? 0.0 : 1.0); }

}  // namespace

static int run(int argc, char** argv) {
    int sequences = 60, framesPerPhase = 4, threads = 2, verbose = 0;
    unsigned long long seed = 1000;
    const rv::cli::Args args = rv::cli::Args::fromNames(
        argc, argv, {"--sequences", "--seed", "--frames-per-phase", "--threads", "--verbose", "--action"}, {});
    sequences = (int)args.integer("--sequences", sequences, 1, 100000);
    seed = (uint64_t)args.integer("--seed", (long)seed, 0, 1000000000L);
    framesPerPhase = (int)args.integer("--frames-per-phase", framesPerPhase, 1, 100);
    threads = (int)args.integer("--threads", threads, 1, 256);
    verbose = (int)args.integer("--verbose", verbose, 0, 2);
    cv::setNumThreads(threads);
    cv::sec::Ontology ontology = cv::sec::Ontology::load(std::string(SECPERC_DEFAULT_DATA_DIR) + "/sec/ontology.yml");
    std::vector<std::string> actions = scriptedActions();
    // --action NAME: every sequence of that type (for inspecting one action; the table uses all types)
    int only = -1;
    if (args.has("--action")) {
        auto it = std::find(actions.begin(), actions.end(), args.str("--action"));
        if (it == actions.end()) throw rv::cli::BadInput{"unknown --action '" + args.str("--action") + "'"};
        only = (int)(it - actions.begin());
    }
    std::map<std::string, Tally> tally;
    StepTiming sum;
    long frames = 0;
    RenderView view = RenderView::lookAt(cv::Vec3d(0.05, -0.85, 0.75), cv::Vec3d(0, 0.02, 0.05));
    for (int s = 0; s < sequences; ++s) {
        ActionSequence seq = randomActionSequence(seed + s, only >= 0 ? only : s % (int)actions.size(), framesPerPhase);
        SecPerception perception;
        ObjectMatcher matcher;
        std::vector<cv::sec::SemanticEventMatrix> estimated;
        for (size_t f = 0; f < seq.frames.size(); ++f) {
            RenderedFrame r = renderFrame(seq.frames[f].primitives(), view, DepthNoise(), (seed + s) * 1000 + f);
            RgbdFrame frame;
            frame.points = depthToPoints(r.depth, view.camera);
            frame.colour = r.colour;
            FrameResult res = perception.process(frame);
            if (verbose) {
                std::string line;
                for (const std::string& row : seq.relations[f].rows()) line += row + " | ";
                line += "  est: ";
                for (const std::string& row : res.sem.rows()) line += row + " | ";
                std::fprintf(stderr, "frame %zu: %s\n", f, line.c_str());
                if (verbose > 1) {
                    cv::Mat vis;
                    res.objects.convertTo(vis, CV_8U, 40);
                    cv::imwrite("/tmp/secperc_dbg_" + std::to_string(f) + ".png", vis);
                    cv::imwrite("/tmp/secperc_dbg_colour_" + std::to_string(f) + ".png", r.colour);
                }
            }
            matcher.add(res.objects, r.labels);
            tally[seq.action].segmentation.add(res.objects, r.labels);
            estimated.push_back(res.sem);
            sum.plane += res.timing.plane;
            sum.segmentation += res.timing.segmentation;
            sum.tracking += res.timing.tracking;
            sum.relations += res.timing.relations;
            sum.total += res.timing.total;
            ++frames;
        }
        // per-frame estimates are re-dated by the chain builder; score frames on the final chain instead
        cv::sec::SemanticEventChain est = perception.chain();
        std::vector<int> estKeys = perception.keyframes();
        std::vector<cv::sec::SemanticEventMatrix> final = chainFrames(est, estKeys, (int)seq.frames.size());
        std::vector<int> trueIdOf = matcher.assignment((int)perception.objectNames().size());
        if (verbose) {
            for (size_t e = 0; e < trueIdOf.size(); ++e)
                std::fprintf(stderr, "  %s -> %d\n", perception.objectNames()[e].c_str(), trueIdOf[e]);
            for (int k = 0; k < est.length(); ++k) {
                std::string line;
                for (const std::string& row : est.sem(k).rows()) line += row + " | ";
                std::fprintf(stderr, "  keyframe %d: %s\n", estKeys[k], line.c_str());
            }
        }
        ChainScore score = compareChains(seq.chain(), seq.keyframes(), seq.relations, est, estKeys, final, trueIdOf);
        Tally& t = tally[seq.action];
        ++t.sequences;
        t.equal += score.equal;
        t.noSpurious += score.estimatedKeyframes <= score.trueKeyframes;
        t.tp += score.truePositives;
        t.fp += score.falsePositives;
        t.fn += score.falseNegatives;
        if (score.equal) {
            t.offset += score.meanKeyframeOffset;
            ++t.offsetCount;
        }
        bool correct = false;
        if (perception.hand() >= 0) {
            std::vector<Recognition> rec = recogniseAction(est, perception.objectNames(), perception.supports(),
                                                           perception.hand(), ontology, actions);
            correct = !rec.empty() && rec[0].action == seq.action && trueIdOf[rec[0].roles.main] == seq.roles.main;
        }
        t.recognised += correct;
        std::fprintf(stderr, "seq %d %s: equal %d keyframes %d/%d recognised %d\n", s, seq.action.c_str(), score.equal,
                     score.estimatedKeyframes, score.trueKeyframes, correct);
    }
    std::printf(
        "| action | sequences | SEC equal | action recognised | touching F1 | no spurious keyframe | mean keyframe "
        "offset (frames) |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    Tally all;
    for (const std::string& a : actions) {
        const Tally& t = tally[a];
        if (!t.sequences) continue;
        std::printf("| %s | %d | %.1f %% | %.1f %% | %.3f | %.1f %% | %.2f |\n", a.c_str(), t.sequences,
                    100.0 * t.equal / t.sequences, 100.0 * t.recognised / t.sequences, f1(t.tp, t.fp, t.fn),
                    100.0 * t.noSpurious / t.sequences, t.offsetCount ? t.offset / t.offsetCount : 0.0);
        all.sequences += t.sequences;
        all.equal += t.equal;
        all.recognised += t.recognised;
        all.noSpurious += t.noSpurious;
        all.tp += t.tp;
        all.fp += t.fp;
        all.fn += t.fn;
        all.offset += t.offset;
        all.offsetCount += t.offsetCount;
    }
    std::printf("| **all** | %d | %.1f %% | %.1f %% | %.3f | %.1f %% | %.2f |\n\n", all.sequences,
                100.0 * all.equal / all.sequences, 100.0 * all.recognised / all.sequences, f1(all.tp, all.fp, all.fn),
                100.0 * all.noSpurious / all.sequences, all.offsetCount ? all.offset / all.offsetCount : 0.0);
    std::printf("Touching over all frames and true pairs: TP %ld, FP %ld, FN %ld, F1 %.5f.\n\n", all.tp, all.fp, all.fn,
                f1(all.tp, all.fp, all.fn));
    std::printf(
        "| action | (frame, object) instances | mean best IoU | over-segmented objects | under-segmented segments "
        "|\n|---|---|---|---|---|\n");
    SegmentationScore allSeg;
    for (const std::string& a : actions) {
        const SegmentationScore& g = tally[a].segmentation;
        if (!g.trueObjects) continue;
        std::printf("| %s | %ld | %.3f | %.1f %% | %.1f %% |\n", a.c_str(), g.trueObjects, g.meanIoU(),
                    100.0 * g.overSegmented / g.trueObjects, 100.0 * g.underSegmented / std::max(1L, g.segments));
        allSeg.trueObjects += g.trueObjects;
        allSeg.iouSum += g.iouSum;
        allSeg.overSegmented += g.overSegmented;
        allSeg.underSegmented += g.underSegmented;
        allSeg.segments += g.segments;
    }
    std::printf("| **all** | %ld | %.3f | %.1f %% | %.1f %% |\n\n", allSeg.trueObjects, allSeg.meanIoU(),
                100.0 * allSeg.overSegmented / std::max(1L, allSeg.trueObjects),
                100.0 * allSeg.underSegmented / std::max(1L, allSeg.segments));
    std::printf("| step (640x480, %d threads) | mean ms / frame |\n|---|---|\n", threads);
    std::printf("| support plane (RANSAC + depth band) | %.1f |\n", sum.plane / frames);
    std::printf("| segmentation (supervoxels + LCCP) | %.1f |\n", sum.segmentation / frames);
    std::printf("| segment statistics + tracking | %.1f |\n", sum.tracking / frames);
    std::printf("| touching relations + SEM | %.1f |\n", sum.relations / frames);
    std::printf("| **total per frame** | %.1f |\n\n", sum.total / frames);
    std::printf(
        "%ld frames. Command: `secperc_bench_actions --sequences %d --seed %llu --frames-per-phase %d --threads %d%s`; "
        "machine: %d cores (cv::getNumberOfCPUs), %s, OpenCV %s.\n",
        frames, sequences, seed, framesPerPhase, threads, only >= 0 ? (" --action " + actions[only]).c_str() : "",
        cv::getNumberOfCPUs(), cpuModel().c_str(), CV_VERSION);
    return 0;
}

int main(int argc, char** argv) {
    return rv::cli::runMain("secperc_bench_actions", [&] { return run(argc, argv); });
}

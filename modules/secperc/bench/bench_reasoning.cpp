// Geometric reasoning benchmark on the copies of the three Fig. 3.13 scenes, 10 front views each (3.3.1):
// strict success (the computed largest free cone lies entirely in the swept-collision free set), relaxed
// success (its centre is free), directions called free that collide, per ordered object pair within reach,
// for the thesis mode and the improved mode (single view, and 3 views fused). Prints Markdown.
//   secperc_bench_reasoning [--views N] [--radius R]
#include "robovision/cli.hpp"
#include "bench_machine.hpp"
#include <opencv2/secperc.hpp>
#include <opencv2/core/utility.hpp>
#include <cstdio>
#include <fstream>
#include <string>

using namespace cv::secperc;

namespace {

struct Score {
    int pairs = 0, strict = 0, relaxed = 0, touchingPairs = 0, touchingWrongFree = 0;
    long calledFree = 0, wrongFree = 0;
    double ms = 0;
};

/** World-frame points of every object, from the renderer's labels (segmentation is not under test here). */
std::vector<std::vector<cv::Vec3f>> objectPoints(const TabletopScene& s, const RenderView& view, uint64 seed) {
    return worldPointsByLabel(renderFrame(s.primitives(), view, DepthNoise(), seed), view, (int)s.objects.size());
}

void score(const DirectionSet& set, const std::vector<cv::Vec3d>& dirs, const std::vector<bool>& truth,
           const Primitive& a, const Primitive& b, double reach, bool touching, Score& s) {
    double half = 0;
    cv::Vec3d centre = set.largestFreeCone(&half, 3000);
    bool strict = half > 0, relaxed = half > 0 && sweptFreeDirections(a, b, {centre}, reach)[0];
    long free = 0, wrong = 0;
    for (size_t i = 0; i < dirs.size(); ++i) {
        bool inCone = half > 0 && std::acos(std::max(-1.0, std::min(1.0, centre.dot(dirs[i])))) <= half;
        if (inCone && !truth[i]) strict = false;
        if (set.isFree(dirs[i])) {
            ++free;
            wrong += !truth[i];
        }
    }
    ++s.pairs;
    s.strict += strict;
    s.relaxed += relaxed;
    s.calledFree += free;
    s.wrongFree += wrong;
    if (touching) {
        ++s.touchingPairs;
        s.touchingWrongFree += wrong > 0;
    }
}

}  // namespace

static int run(int argc, char** argv) {
    int views = 10;
    double radius = 0.12, reach = 0.3;
    const rv::cli::Args args = rv::cli::Args::fromNames(argc, argv, {"--views", "--radius"}, {});
    views = (int)args.integer("--views", views, 1, 10000);
    radius = args.real("--radius", radius, 1e-6, 1e3);
    std::vector<cv::Vec3d> dirs = sphereDirections(1000);
    std::printf(
        "| scene | mode | ordered pairs x views | strict success | relaxed success | free but colliding (of called "
        "free) | touching pairs with a colliding free direction | ms / pair |\n");
    std::printf("|---|---|---|---|---|---|---|---|\n");
    for (const char* name : {"scene1", "scene2", "scene3"}) {
        TabletopScene s = makeTabletopScene(name);
        cv::sec::SemanticEventMatrix rel = s.relations();
        Score thesis, single, fused;
        for (int v = 0; v < views; ++v) {
            std::vector<std::vector<std::vector<cv::Vec3f>>> seen;
            std::vector<RenderView> vs;
            for (int k = 0; k < 3; ++k) {
                vs.push_back(frontView((v + 3 * k) % 10));
                seen.push_back(objectPoints(s, vs.back(), 100 + v * 3 + k));
            }
            for (int a = 0; a < (int)s.objects.size(); ++a)
                for (int b = 0; b < (int)s.objects.size(); ++b) {
                    const SceneObject &A = s.objects[a], &B = s.objects[b];
                    if (a == b || A.support || B.support || A.hand || B.hand) continue;
                    if (primitiveDistance(A.solid, B.solid, 600) > radius || seen[0][a].size() < 20 ||
                        seen[0][b].size() < 20)
                        continue;
                    bool touching = rel.at(a, b) == cv::sec::REL_TOUCHING;
                    bool onSupport = rel.at(a, 0) == cv::sec::REL_TOUCHING;
                    std::vector<bool> truth = sweptFreeDirections(A.solid, B.solid, dirs, reach);
                    ReasoningParams tp;
                    tp.mode = REASON_THESIS;
                    tp.viewpoint = vs[0].position;
                    int64 t0 = cv::getTickCount();
                    DirectionSet ts = reasonDirections(seen[0][a], seen[0][b], tp);
                    thesis.ms += (cv::getTickCount() - t0) * 1000.0 / cv::getTickFrequency();
                    score(ts, dirs, truth, A.solid, B.solid, reach, touching, thesis);
                    ReasoningParams ip;
                    ip.viewpoint = vs[0].position;
                    t0 = cv::getTickCount();
                    DirectionSet is = reasonDirections(seen[0][a], seen[0][b], ip);
                    single.ms += (cv::getTickCount() - t0) * 1000.0 / cv::getTickFrequency();
                    if (onSupport) is.addSupport(cv::Vec3d(0, 0, -1));
                    score(is, dirs, truth, A.solid, B.solid, reach, touching, single);
                    // three views fused: each view's forbidden cones (with its own rays) united
                    DirectionSet fs;
                    t0 = cv::getTickCount();
                    for (int k = 0; k < 3; ++k) {
                        if (seen[k][a].size() < 20 || seen[k][b].size() < 20) continue;
                        ReasoningParams fp = ip;
                        fp.viewpoint = vs[k].position;
                        fs.merge(reasonDirections(seen[k][a], seen[k][b], fp));
                    }
                    fused.ms += (cv::getTickCount() - t0) * 1000.0 / cv::getTickFrequency();
                    if (onSupport) fs.addSupport(cv::Vec3d(0, 0, -1));
                    score(fs, dirs, truth, A.solid, B.solid, reach, touching, fused);
                }
        }
        const char* modes[] = {"thesis (3.2.3 as written)", "improved, 1 view", "improved, 3 views fused"};
        Score* all[] = {&thesis, &single, &fused};
        for (int m = 0; m < 3; ++m) {
            const Score& r = *all[m];
            std::printf("| %s | %s | %d | %.1f %% | %.1f %% | %.2f %% | %d of %d | %.2f |\n", name, modes[m], r.pairs,
                        100.0 * r.strict / std::max(1, r.pairs), 100.0 * r.relaxed / std::max(1, r.pairs),
                        100.0 * r.wrongFree / std::max(1L, r.calledFree), r.touchingWrongFree, r.touchingPairs,
                        r.ms / std::max(1, r.pairs));
        }
    }
    std::printf(
        "\nCommand: `secperc_bench_reasoning --views %d --radius %.2f`; reach %.2f m, 1000 sphere directions; "
        "machine: %d cores, %s, OpenCV %s (timing with cv::getNumThreads() = %d).\n",
        views, radius, reach, cv::getNumberOfCPUs(), cpuModel().c_str(), CV_VERSION, cv::getNumThreads());
    return 0;
}

int main(int argc, char** argv) {
    return rv::cli::runMain("secperc_bench_reasoning", [&] { return run(argc, argv); });
}

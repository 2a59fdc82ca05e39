// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// ScenePerceiver: SecPerception on one frame, segments named by colour (see perceiver.hpp).
#include "arm/perceiver.hpp"

#include <opencv2/secperc/camera.hpp>

#include <algorithm>
#include <cmath>
#include <set>

namespace rv {
namespace arm {

cv::Vec3d chromaticity(const cv::Vec3d& bgr) {
    const double sum = bgr[0] + bgr[1] + bgr[2];
    return sum > 1e-9 ? bgr / sum : cv::Vec3d(1.0 / 3, 1.0 / 3, 1.0 / 3);
}

double dropoutSpeckle(const cv::secperc::RgbdFrame& frame) {
    cv::secperc::checkOrganizedFrame(frame, "dropoutSpeckle: frame");
    const cv::Mat& pts = frame.points;
    if (pts.rows < 3 || pts.cols < 3) return 0;
    auto valid = [&](int v, int u) { return std::isfinite(pts.at<cv::Vec3f>(v, u)[2]); };
    long isolated = 0;
    for (int v = 1; v + 1 < pts.rows; ++v)
        for (int u = 1; u + 1 < pts.cols; ++u)
            isolated += !valid(v, u) && valid(v - 1, u) && valid(v + 1, u) && valid(v, u - 1) && valid(v, u + 1);
    return (double)isolated / ((double)(pts.rows - 2) * (pts.cols - 2));
}

cv::secperc::PerceptionParams armPerceptionParams() {
    cv::secperc::PerceptionParams p;
    p.touching.minGap = 0.02;
    return p;
}

cv::secperc::RgbdFrame frameOf(const cv::secperc::RenderedFrame& rendered, const cv::secperc::PinholeCamera& camera) {
    cv::secperc::RgbdFrame f;
    f.points = cv::secperc::depthToPoints(rendered.depth, camera);
    f.colour = rendered.colour;
    return f;
}

ScenePerceiver::ScenePerceiver(const std::vector<ObjectModel>& models, const cv::secperc::PerceptionParams& params,
                               double chromaTolerance, int minPixels, bool pixelColours)
    : models_(models),
      params_(params),
      chromaTolerance_(chromaTolerance),
      minPixels_(minPixels),
      pixelColours_(pixelColours) {
    if (models_.empty()) CV_Error(cv::Error::StsBadArg, "ScenePerceiver: models is empty (the support comes first)");
    CV_CheckGT(chromaTolerance, 0.0, "ScenePerceiver: chromaTolerance");
    CV_CheckGE(minPixels, 1, "ScenePerceiver: minPixels");
    // one static frame per call: an object is confirmed and its relations accepted in that frame
    params_.tracker.confirmFrames = 1;
    params_.touching.minDuration = 1;
    std::set<std::string> names;
    for (size_t i = 0; i < models_.size(); ++i) {
        if (!names.insert(models_[i].name).second)
            CV_Error(cv::Error::StsBadArg, "ScenePerceiver: models: '" + models_[i].name + "' is given twice");
        for (size_t j = 1; j < i; ++j)
            if (i > 0 && cv::norm(chromaticity(models_[i].colour) - chromaticity(models_[j].colour)) < chromaTolerance_)
                CV_Error(cv::Error::StsBadArg, "ScenePerceiver: models '" + models_[i].name + "' and '" +
                                                   models_[j].name + "' have colours too alike to tell apart");
    }
}

int ScenePerceiver::model(const std::string& name) const {
    for (size_t i = 0; i < models_.size(); ++i)
        if (models_[i].name == name) return (int)i;
    return -1;
}

namespace {

/** Mean BGR colour of the pixels of every pipeline object (index = pipeline id). */
std::vector<cv::Vec3d> meanColours(const cv::Mat& objects, const cv::Mat& colour, int count, std::vector<int>& pixels) {
    std::vector<cv::Vec3d> sum(count, cv::Vec3d(0, 0, 0));
    pixels.assign(count, 0);
    for (int v = 0; v < objects.rows; ++v)
        for (int u = 0; u < objects.cols; ++u) {
            const int id = objects.at<int>(v, u) - 1;
            if (id < 0 || id >= count) continue;
            const cv::Vec3b c = colour.at<cv::Vec3b>(v, u);
            sum[id] += cv::Vec3d(c[0], c[1], c[2]);
            ++pixels[id];
        }
    for (int i = 0; i < count; ++i)
        if (pixels[i] > 0) sum[i] /= pixels[i];
    return sum;
}

void describeGeometry(PerceivedObject& o) {
    if (o.points.empty()) return;
    cv::Vec3d sum(0, 0, 0);
    double zMax = -1e9;
    for (const cv::Vec3f& p : o.points) {
        sum += cv::Vec3d(p);
        zMax = std::max(zMax, (double)p[2]);
    }
    o.centroid = sum / (double)o.points.size();
    cv::Vec3d top(0, 0, 0);
    int n = 0;
    for (const cv::Vec3f& p : o.points) {
        o.radius = std::max(o.radius, std::hypot(p[0] - o.centroid[0], p[1] - o.centroid[1]));
        if (p[2] > zMax - 0.01) {
            top += cv::Vec3d(p);
            ++n;
        }
    }
    o.top = top / std::max(1, n);
}

}  // namespace

int ScenePerceiver::nearestObject(const cv::Vec3d& colour, const std::vector<int>& modelOf) const {
    const cv::Vec3d c = chromaticity(colour);
    int nearest = -1;
    double best = chromaTolerance_;
    for (size_t s = 1; s < modelOf.size(); ++s) {
        if (modelOf[s] < 0) continue;
        const double d = cv::norm(c - chromaticity(models_[modelOf[s]].colour));
        if (d < best) {
            best = d;
            nearest = (int)s;
        }
    }
    return nearest;
}

void ScenePerceiver::nameByPixelMajority(const cv::Mat& objects, const cv::Mat& colour, const std::vector<int>& modelOf,
                                         const std::vector<bool>& mixed, const std::vector<int>& pixels,
                                         std::vector<int>& sceneOf) const {
    // votes[id][s]: pixels of mixed segment id whose own colour is that of scene object s
    std::vector<std::vector<int>> votes(mixed.size());
    for (size_t id = 0; id < mixed.size(); ++id)
        if (mixed[id]) votes[id].assign(modelOf.size(), 0);
    for (int v = 0; v < objects.rows; ++v)
        for (int u = 0; u < objects.cols; ++u) {
            const int id = objects.at<int>(v, u) - 1;
            if (id < 0 || id >= (int)mixed.size() || !mixed[id]) continue;
            const cv::Vec3b c = colour.at<cv::Vec3b>(v, u);
            const int s = nearestObject(cv::Vec3d(c[0], c[1], c[2]), modelOf);
            if (s > 0) ++votes[id][s];
        }
    for (size_t id = 0; id < mixed.size(); ++id)
        if (mixed[id]) {
            const auto most = std::max_element(votes[id].begin(), votes[id].end());
            if (*most > 0.5 * pixels[id]) sceneOf[id] = (int)(most - votes[id].begin());
        }
}

int ScenePerceiver::touchingOfNearestColour(int id, const std::vector<int>& sceneOf, const std::vector<int>& modelOf,
                                            const std::vector<cv::Vec3d>& colours,
                                            const cv::sec::SemanticEventMatrix& sem) const {
    int part = -1;
    double best = 1e9;
    for (int other = 1; other < (int)sceneOf.size(); ++other) {
        if (sceneOf[other] <= 0 || sem.at(id, other) != cv::sec::REL_TOUCHING) continue;
        const double d = cv::norm(chromaticity(colours[id]) - chromaticity(models_[modelOf[sceneOf[other]]].colour));
        if (d < best) {
            best = d;
            part = sceneOf[other];
        }
    }
    return part;
}

Perception ScenePerceiver::perceive(const cv::secperc::RgbdFrame& frame, const cv::secperc::RenderView& view,
                                    const std::vector<std::string>& names, const cv::sec::Scene* expected) const {
    const int64 start = cv::getTickCount();
    if (names.empty() || model(names[0]) != 0)
        CV_Error(cv::Error::StsBadArg,
                 "ScenePerceiver::perceive: names must start with the support '" + models_[0].name + "'");
    std::vector<int> modelOf;  // scene object -> model, -1: no model (never matched, so never seen)
    for (const std::string& n : names) modelOf.push_back(model(n));
    cv::secperc::SecPerception pipeline(params_);
    const cv::secperc::FrameResult fr = pipeline.process(frame);
    Perception out;
    out.raw = fr.sem;
    out.timing = fr.timing;
    const int count = fr.sem.size();
    std::vector<int> pixels;
    const std::vector<cv::Vec3d> colours = meanColours(fr.objects, frame.colour, count, pixels);

    // pipeline id -> scene object (-1: the hand or no requested model of that colour)
    std::vector<int> sceneOf(count, -1);
    sceneOf[0] = 0;
    std::vector<bool> mixed(count, false);  // matched by no mean colour: its pixels go by their own colours
    for (int id = 1; id < count; ++id) {
        if (id == pipeline.hand() || pixels[id] < minPixels_)
            continue;  // the hand, or a sliver at an object's border whose mixed colour could match a model
        sceneOf[id] = nearestObject(colours[id], modelOf);
        mixed[id] = pixelColours_ && sceneOf[id] < 0;
    }
    if (pixelColours_) nameByPixelMajority(fr.objects, frame.colour, modelOf, mixed, pixels, sceneOf);
    for (int id = 1; id < count; ++id)
        out.unmatchedSegments += id != pipeline.hand() && pixels[id] >= minPixels_ && sceneOf[id] < 0;
    std::vector<bool> named(names.size(), false);  // objects some segment was named as
    for (int id = 1; id < count; ++id)
        if (sceneOf[id] > 0) named[sceneOf[id]] = true;

    const int n = (int)names.size();
    out.objects.assign(n, PerceivedObject());
    out.labels = cv::Mat::zeros(fr.objects.size(), CV_32SC1);
    std::vector<int> unmatchedOf(count, -1);  // pipeline id -> entry of out.unmatched
    for (int id = 1; id < count; ++id)
        if (sceneOf[id] < 0 && id != pipeline.hand() && pixels[id] >= minPixels_) {
            unmatchedOf[id] = (int)out.unmatched.size();
            out.unmatched.emplace_back();
        }
    for (int v = 0; v < fr.objects.rows; ++v)
        for (int u = 0; u < fr.objects.cols; ++u) {
            const int id = fr.objects.at<int>(v, u) - 1;
            if (id < 0 || id >= count || (sceneOf[id] < 0 && unmatchedOf[id] < 0)) continue;
            int s = sceneOf[id];
            if (mixed[id]) {  // a pixel of a segment that holds several objects: the object of its own colour
                const cv::Vec3b c = frame.colour.at<cv::Vec3b>(v, u);
                const int own = nearestObject(cv::Vec3d(c[0], c[1], c[2]), modelOf);
                if (own > 0 && named[own]) s = own;
            }
            if (s >= 0) out.labels.at<int>(v, u) = s + 1;
            PerceivedObject& o = s >= 0 ? out.objects[s] : out.unmatched[unmatchedOf[id]];
            ++o.pixels;
            if (s == 0) continue;  // the support's points: most of the frame, used by no one (see PerceivedObject)
            const cv::Vec3f& p = frame.points.at<cv::Vec3f>(v, u);
            if (std::isfinite(p[2])) o.points.push_back(cv::Vec3f(view.rotation * cv::Vec3d(p) + view.position));
        }
    for (int id = 1; id < count; ++id)
        if (unmatchedOf[id] >= 0)
            out.unmatched[unmatchedOf[id]].partOf = touchingOfNearestColour(id, sceneOf, modelOf, colours, fr.sem);
    for (std::vector<PerceivedObject>* list : {&out.objects, &out.unmatched})
        for (PerceivedObject& o : *list) {
            o.seen = !o.points.empty();
            describeGeometry(o);
        }

    out.scene.sem = cv::sec::SemanticEventMatrix(n, cv::sec::REL_NOT_TOUCHING);
    for (int s = 0; s < n; ++s) {
        cv::sec::Object o;
        o.id = s;
        o.name = names[s];
        if (modelOf[s] >= 0) o.properties = models_[modelOf[s]].properties;
        out.scene.objects.push_back(o);
    }
    out.scene.supports = {0};
    out.objects[0].seen = true;
    for (int a = 0; a < count; ++a)
        for (int b = a + 1; b < count; ++b)
            if (sceneOf[a] >= 0 && sceneOf[b] >= 0 && sceneOf[a] != sceneOf[b] &&
                fr.sem.at(a, b) == cv::sec::REL_TOUCHING)
                out.scene.sem.set(sceneOf[a], sceneOf[b], cv::sec::REL_TOUCHING);
    if (expected && expected->size() != n)
        CV_Error(cv::Error::StsBadArg, "ScenePerceiver::perceive: expected has " + std::to_string(expected->size()) +
                                           " objects, names " + std::to_string(n));
    for (int s = 1; s < n; ++s) {
        if (out.objects[s].seen) continue;
        const bool occluded = expected && !expected->isAbsent(s);
        out.occluded += occluded;
        for (int t = 0; t < n; ++t)
            if (t != s)
                out.scene.sem.set(s, t,
                                  occluded && (t == 0 || out.objects[t].seen || !expected->isAbsent(t))
                                      ? expected->sem.at(s, t)
                                      : cv::sec::REL_ABSENT);
    }
    out.scene.touchingList = false;
    out.milliseconds = (cv::getTickCount() - start) * 1000.0 / cv::getTickFrequency();
    return out;
}

}  // namespace arm
}  // namespace rv

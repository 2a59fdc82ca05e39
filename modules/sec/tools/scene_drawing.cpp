#include "scene_drawing.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <map>

using namespace cv::sec;

namespace sectool {
namespace {

const int kFont = cv::FONT_HERSHEY_SIMPLEX;
const double kFontScale = 0.45;
const int kBoxHeight = 26;
const int kMargin = 14;
const cv::Scalar kInk(40, 40, 40);
const cv::Scalar kSupportFill(205, 205, 205);
const cv::Scalar kObjectFill(215, 245, 255);
const cv::Scalar kMainFill(120, 185, 255);
const cv::Scalar kSideFill(250, 205, 160);
const cv::Scalar kTowerFill(175, 230, 175);

int textWidth(const std::string& text) {
    int baseline = 0;
    return cv::getTextSize(text, kFont, kFontScale, 1, &baseline).width;
}

/** Box centres of every drawn object: supports share the bottom row, level k sits k rows above. */
struct Layout {
    std::map<int, cv::Rect> boxes;  // object id -> box
};

/** x of every object of one level: near the mean x of the objects it touches below, kept apart. */
void placeRow(const std::vector<std::pair<double, int>>& wanted, int y, int width, Layout& layout, const Scene& scene) {
    std::vector<int> widths;
    for (const auto& w : wanted) widths.push_back(textWidth(scene.name(w.second)) + 16);
    std::vector<double> left(wanted.size());
    double x = kMargin;
    for (size_t i = 0; i < wanted.size(); ++i) {
        left[i] = std::max(x, wanted[i].first - widths[i] / 2.0);
        x = left[i] + widths[i] + 10;
    }
    const double overflow = x - 10 - (width - kMargin);
    for (size_t i = 0; i < wanted.size(); ++i) {
        const double shifted = overflow > 0 ? left[i] - overflow : left[i];
        layout.boxes[wanted[i].second] =
            cv::Rect(cvRound(std::max<double>(kMargin, shifted)), y, widths[i], kBoxHeight);
    }
}

Layout layoutScene(const Scene& scene, cv::Size size, int top) {
    const std::vector<int> levels = objectLevels(scene);
    const int maxLevel = std::max(0, *std::max_element(levels.begin(), levels.end()));
    const int rowStep = std::max(kBoxHeight + 8, std::min(70, (size.height - top - 2 * kMargin) / (maxLevel + 2)));
    Layout layout;
    // supports: equal bars over the width of the bottom row
    const int nSupports = std::max<int>(1, (int)scene.supports.size());
    const int barWidth = (size.width - 2 * kMargin - 10 * (nSupports - 1)) / nSupports;
    const int bottom = size.height - kMargin - kBoxHeight;
    for (size_t s = 0; s < scene.supports.size(); ++s)
        layout.boxes[scene.supports[s]] = cv::Rect(kMargin + (int)s * (barWidth + 10), bottom, barWidth, kBoxHeight);
    // every further level above, each object near the objects it stands on; hanging ones (-1) on top
    for (int level = 1; level <= maxLevel + 1; ++level) {
        const int wantLevel = level <= maxLevel ? level : -1;
        std::vector<std::pair<double, int>> wanted;
        for (int id = 0; id < scene.size(); ++id) {
            if (levels[id] != wantLevel || scene.isAbsent(id) || scene.isSupport(id)) continue;
            double sum = 0;
            int n = 0;
            for (int other = 0; other < scene.size(); ++other) {
                auto it = layout.boxes.find(other);
                if (it == layout.boxes.end() || scene.sem.at(id, other) != REL_TOUCHING || levels[other] >= level)
                    continue;
                sum += scene.isSupport(other) ? it->second.x + it->second.width * (0.2 + 0.6 * (id % 5) / 4.0)
                                              : it->second.x + it->second.width / 2.0;
                ++n;
            }
            wanted.push_back({n ? sum / n : size.width / 2.0, id});
        }
        std::stable_sort(wanted.begin(), wanted.end());
        placeRow(wanted, bottom - level * rowStep, size.width, layout, scene);
    }
    return layout;
}

cv::Scalar fillOf(int id, int main, const Scene& scene, const std::vector<Subgraph>& subgraphs) {
    if (scene.isSupport(id)) return kSupportFill;
    if (id == main) return kMainFill;
    for (const Subgraph& g : subgraphs)
        if (g.primary == id) return g.type == STRUCT_TOWER ? kTowerFill : kSideFill;
    return kObjectFill;
}

cv::Point centreOf(const cv::Rect& r) { return {r.x + r.width / 2, r.y + r.height / 2}; }

void drawEdges(cv::Mat& canvas, const Scene& scene, const Layout& layout) {
    for (const auto& a : layout.boxes)
        for (const auto& b : layout.boxes) {
            if (a.first >= b.first || scene.sem.at(a.first, b.first) != REL_TOUCHING) continue;
            cv::Point pa = centreOf(a.second), pb = centreOf(b.second);
            // an object on a support bar touches it straight below itself
            if (scene.isSupport(a.first))
                pa.x = pb.x;
            else if (scene.isSupport(b.first))
                pb.x = pa.x;
            cv::line(canvas, pa, pb, kInk, 2, cv::LINE_AA);
        }
}

void drawBoxes(cv::Mat& canvas, const Scene& scene, const Layout& layout, int main) {
    const std::vector<Subgraph> subgraphs =
        main >= 0 && !scene.isSupport(main) ? decomposeAround(scene, main) : std::vector<Subgraph>();
    for (const auto& entry : layout.boxes) {
        const cv::Rect& r = entry.second;
        cv::rectangle(canvas, r, fillOf(entry.first, main, scene, subgraphs), cv::FILLED);
        cv::rectangle(canvas, r, kInk, entry.first == main ? 2 : 1);
        const std::string& name = scene.name(entry.first);
        cv::putText(canvas, name, cv::Point(r.x + (r.width - textWidth(name)) / 2, r.y + 18), kFont, kFontScale, kInk,
                    1, cv::LINE_AA);
    }
}

}  // namespace

cv::Mat drawScene(const Scene& scene, int main, const std::string& title, cv::Size size) {
    CV_CheckGE(size.width, 200, "drawScene: panel width");
    CV_CheckGE(size.height, 150, "drawScene: panel height");
    cv::Mat canvas(size, CV_8UC3, cv::Scalar::all(255));
    int top = kMargin;
    if (!title.empty()) {
        cv::putText(canvas, title, cv::Point(kMargin, kMargin + 12), kFont, 0.5, kInk, 1, cv::LINE_AA);
        top += 24;
    }
    const Layout layout = layoutScene(scene, size, top);
    drawEdges(canvas, scene, layout);
    drawBoxes(canvas, scene, layout, main);
    cv::rectangle(canvas, cv::Rect(0, 0, size.width, size.height), cv::Scalar::all(180), 1);
    return canvas;
}

cv::Mat concatPanels(const std::vector<cv::Mat>& panels) {
    CV_Assert(!panels.empty());
    cv::Mat strip;
    cv::hconcat(panels, strip);
    return strip;
}

}  // namespace sectool

// Plot of the 1-D example of thesis Fig. 2.6 / 2.10 / 2.11: a 100-sample signal with low Gaussian noise
// (variance 1, Fig. 2.6), an outlier at sample 10 and a step edge at sample 50, filtered with several
// window sizes (Fig. 2.10: N = 3, 9, 15, 29 at tau = 10) and thresholds (Fig. 2.11: tau = 10, 15, 30 at
// N = 9), in thesis mode (top row) and default mode (bottom row). Drawn with cv:: drawing into one PNG
// with axes, labels and legends; a Markdown table of what happens at the outlier and at the edge is
// printed to stdout.
//
// The thesis gives no amplitudes; here the signal is 5 before the edge and 25 from sample 50 on (a step
// of 20: tau = 10 keeps it, tau = 30 "by far bigger than any data point" smooths it, as in 2.3.2) and the
// outlier is +15 (value 20). Borders: the filter's default (mirrored, Fig. 2.5), not the periodic
// borders of Fig. 2.10c.
//
// Options:
//   --out FILE.png   output picture (required; parent folders are created)
//   --seed N         noise seed (default 7)
//   --edge N --outlier N   positions (default 50, 10)
//   --step H --outlier-height H   step height and outlier height (default 20, 15)
#include "bench_util.hpp"

#include <opencv2/epf/edge_preserving_filter.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <iostream>

namespace fs = std::filesystem;
using namespace epf_bench;

namespace {

constexpr int kSamples = 100;
constexpr int kPanelW = 760, kPanelH = 480;
constexpr int kLeft = 70, kRight = 20, kTop = 40, kBottom = 55;  // plot area margins inside a panel

struct Example {
    cv::Mat clean, noisy;  // 1 x kSamples CV_32F
    int edge, outlier;
    double step;
};

Example makeExample(uint64_t seed, int edge, int outlier, double step, double outlierHeight) {
    Example e{cv::Mat(1, kSamples, CV_32F), cv::Mat(), edge, outlier, step};
    for (int x = 0; x < kSamples; ++x) e.clean.at<float>(x) = float(x < edge ? 5.0 : 5.0 + step);
    cv::RNG rng(seed);
    e.noisy = e.clean.clone();
    for (int x = 0; x < kSamples; ++x) e.noisy.at<float>(x) += float(rng.gaussian(1.0));
    e.noisy.at<float>(outlier) += float(outlierHeight);
    return e;
}

struct Curve {
    std::string label;
    cv::Mat values;
    cv::Scalar colour;
};

cv::Mat filtered(const cv::Mat& noisy, int mode, int d, double tau) {
    cv::epf::EdgePreservingParams p;
    p.mode = mode;
    p.windowSize = {d};
    p.threshold = tau;
    cv::Mat out;
    cv::epf::edgePreservingFilter(noisy, out, p);
    return out;
}

/** Maps data coordinates to pixels of one panel's plot area. */
struct Axes {
    cv::Rect area;
    double yMin, yMax;
    cv::Point map(double x, double y) const {
        const double px = area.x + (x / (kSamples - 1)) * area.width;
        const double py = area.y + area.height * (1.0 - (y - yMin) / (yMax - yMin));
        return {cvRound(px), cvRound(py)};
    }
};

void putLabel(cv::Mat& img, const std::string& text, cv::Point at, double scale = 0.5, int thickness = 1) {
    cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, {0, 0, 0}, thickness, cv::LINE_AA);
}

/** Text rotated by 90 degrees (cv::putText draws horizontally only). */
void putVerticalLabel(cv::Mat& img, const std::string& text, cv::Point centre) {
    int base = 0;
    const cv::Size s = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, 0.5, 1, &base);
    cv::Mat t(s.height + base + 4, s.width + 4, CV_8UC3, cv::Scalar::all(255));
    putLabel(t, text, {2, s.height + 2});
    cv::rotate(t, t, cv::ROTATE_90_COUNTERCLOCKWISE);
    const cv::Rect dst(centre.x - t.cols / 2, centre.y - t.rows / 2, t.cols, t.rows);
    if ((dst & cv::Rect(0, 0, img.cols, img.rows)) == dst) t.copyTo(img(dst));
}

void drawAxes(cv::Mat& panel, const Axes& ax, const std::string& title) {
    cv::rectangle(panel, ax.area, {0, 0, 0}, 1);
    for (int x = 0; x < kSamples; x += 10) {
        const cv::Point p = ax.map(x, ax.yMin);
        cv::line(panel, p, p + cv::Point(0, 5), {0, 0, 0}, 1);
        cv::line(panel, {p.x, ax.area.y}, {p.x, ax.area.y + ax.area.height}, {225, 225, 225}, 1);
        putLabel(panel, std::to_string(x), p + cv::Point(-8, 20), 0.4);
    }
    const double tick = ax.yMax - ax.yMin > 80 ? 20 : ax.yMax - ax.yMin > 40 ? 10 : 5;
    for (double y = std::ceil(ax.yMin / tick) * tick; y <= ax.yMax; y += tick) {
        const cv::Point p = ax.map(0, y);
        cv::line(panel, p, p - cv::Point(5, 0), {0, 0, 0}, 1);
        cv::line(panel, p, {ax.area.x + ax.area.width, p.y}, {225, 225, 225}, 1);
        putLabel(panel, fmt(y, 0), p + cv::Point(-32, 5), 0.4);
    }
    cv::rectangle(panel, ax.area, {0, 0, 0}, 1);
    putLabel(panel, title, {ax.area.x, 25}, 0.55);
    putLabel(panel, "sample", {ax.area.x + ax.area.width / 2 - 25, panel.rows - 12}, 0.5);
    putVerticalLabel(panel, "value", {16, ax.area.y + ax.area.height / 2});
}

void drawPolyline(cv::Mat& panel, const Axes& ax, const cv::Mat& v, const cv::Scalar& colour, int thickness) {
    std::vector<cv::Point> pts;
    for (int x = 0; x < kSamples; ++x) pts.push_back(ax.map(x, v.at<float>(x)));
    cv::polylines(panel, pts, false, colour, thickness, cv::LINE_AA);
}

void drawLegend(cv::Mat& panel, const Axes& ax, const std::vector<Curve>& curves) {
    // Upper left of the plot area lies above the low plateau and left of the edge: free of data.
    const int x0 = ax.area.x + 12, rowH = 20;
    const cv::Rect box(x0 - 6, ax.area.y + 8, 175, rowH * int(curves.size() + 1) + 6);
    cv::rectangle(panel, box, {255, 255, 255}, cv::FILLED);
    cv::rectangle(panel, box, {120, 120, 120}, 1);
    int y = ax.area.y + 8 + rowH;
    cv::circle(panel, {x0 + 12, y - 5}, 3, {120, 120, 120}, cv::FILLED, cv::LINE_AA);
    putLabel(panel, "noisy input", {x0 + 32, y}, 0.45);
    for (const Curve& c : curves) {
        y += rowH;
        cv::line(panel, {x0, y - 5}, {x0 + 24, y - 5}, c.colour, 2, cv::LINE_AA);
        putLabel(panel, c.label, {x0 + 32, y}, 0.45);
    }
}

cv::Mat drawPanel(const Example& e, const std::vector<Curve>& curves, const std::string& title) {
    cv::Mat panel(kPanelH, kPanelW, CV_8UC3, cv::Scalar::all(255));
    double lo = 0, hi = 0;
    cv::minMaxLoc(e.noisy, &lo, &hi);
    for (const Curve& c : curves) {
        double a = 0, b = 0;
        cv::minMaxLoc(c.values, &a, &b);
        lo = std::min(lo, a), hi = std::max(hi, b);
    }
    const Axes ax{cv::Rect(kLeft, kTop, kPanelW - kLeft - kRight, kPanelH - kTop - kBottom),
                  5.0 * std::floor(lo / 5.0 - 0.5), 5.0 * std::ceil(hi / 5.0 + 0.8)};  // room for the legend
    drawAxes(panel, ax, title);
    drawPolyline(panel, ax, e.clean, {200, 200, 200}, 1);
    for (int x = 0; x < kSamples; ++x)
        cv::circle(panel, ax.map(x, e.noisy.at<float>(x)), 3, {120, 120, 120}, cv::FILLED, cv::LINE_AA);
    for (const Curve& c : curves) drawPolyline(panel, ax, c.values, c.colour, 2);
    drawLegend(panel, ax, curves);
    return panel;
}

const std::vector<cv::Scalar> kColours = {{200, 80, 0}, {0, 140, 0}, {0, 0, 220}, {160, 0, 160}};  // BGR

std::vector<Curve> windowCurves(const Example& e, int mode, const std::vector<int>& sizes, double tau) {
    std::vector<Curve> curves;
    for (size_t i = 0; i < sizes.size(); ++i)
        curves.push_back({"N = " + std::to_string(sizes[i]) + ", tau = " + fmt(tau, 0),
                          filtered(e.noisy, mode, sizes[i], tau), kColours[i % kColours.size()]});
    return curves;
}

std::vector<Curve> thresholdCurves(const Example& e, int mode, int d, const std::vector<double>& taus) {
    std::vector<Curve> curves;
    for (size_t i = 0; i < taus.size(); ++i)
        curves.push_back({"N = " + std::to_string(d) + ", tau = " + fmt(taus[i], 0),
                          filtered(e.noisy, mode, d, taus[i]), kColours[i % kColours.size()]});
    return curves;
}

/** What a reader checks in the picture: outlier left over, edge height kept, RMSE. */
void addRows(Table& table, const std::string& mode, const Example& e, const std::vector<Curve>& curves) {
    for (const Curve& c : curves) {
        const float* v = c.values.ptr<float>();
        const double outlierLeft = v[e.outlier] - e.clean.at<float>(e.outlier);
        const double edgeStep = v[e.edge] - v[e.edge - 1];
        const double rmse = cv::norm(c.values, e.clean, cv::NORM_L2) / std::sqrt(double(kSamples));
        table.add({mode, c.label, fmt(outlierLeft, 2), fmt(edgeStep, 2), fmt(rmse, 2)});
    }
}

int run(int argc, char** argv) {
    const Options o(argc, argv, {"--out", "--seed", "--edge", "--outlier", "--step", "--outlier-height"}, {});
    const std::string out = o.str("--out", "");
    if (out.empty()) throw UsageError{"option --out FILE.png is required"};
    const int edge = o.integer("--edge", 50), outlier = o.integer("--outlier", 10);
    if (edge < 1 || edge >= kSamples) throw UsageError{"option --edge: must be in 1..99, got " + std::to_string(edge)};
    if (outlier < 0 || outlier >= kSamples)
        throw UsageError{"option --outlier: must be in 0..99, got " + std::to_string(outlier)};
    const Example e = makeExample(uint64_t(o.integer("--seed", 7)), edge, outlier, o.real("--step", 20.0),
                                  o.real("--outlier-height", 15.0));

    const std::vector<int> sizes = {3, 9, 15, 29};
    const std::vector<double> taus = {10, 15, 30};
    Table table({"mode", "setting", "outlier residue at " + std::to_string(outlier),
                 "step at " + std::to_string(edge) + " (true " + fmt(e.step, 1) + ")", "RMSE vs clean"});
    addRows(table, "noisy input", e, {{"-", e.noisy, {}}});
    std::vector<cv::Mat> rows;
    for (int mode : {cv::epf::EPF_MODE_THESIS, cv::epf::EPF_MODE_DEFAULT}) {
        const std::string name = mode == cv::epf::EPF_MODE_THESIS ? "thesis mode" : "default mode";
        const std::vector<Curve> bySize = windowCurves(e, mode, sizes, 10);
        const std::vector<Curve> byTau = thresholdCurves(e, mode, 9, taus);
        addRows(table, name, e, bySize);
        addRows(table, name, e, byTau);
        cv::Mat row;
        cv::hconcat(drawPanel(e, bySize, name + ": window size N (Fig. 2.10)"),
                    drawPanel(e, byTau, name + ": threshold tau (Fig. 2.11)"), row);
        rows.push_back(row);
    }
    cv::Mat picture;
    cv::vconcat(rows, picture);

    const fs::path path(out);
    if (path.has_parent_path()) fs::create_directories(path.parent_path());
    if (!cv::imwrite(out, picture)) {
        std::cerr << "epf_plot_1d: cannot write '" << out << "'\n";
        return 1;
    }
    printPreamble(std::cout, o);
    std::cout << "### 1-D example of thesis Fig. 2.6/2.10/2.11 (step 5 -> " << fmt(5 + e.step, 1) << " at " << edge
              << ", outlier +" << fmt(o.real("--outlier-height", 15.0), 1) << " at " << outlier
              << ", noise sigma 1), written to " << out << "\n\n";
    table.print(std::cout);
    return 0;
}

}  // namespace

int main(int argc, char** argv) { return runMain("epf_plot_1d", argc, argv, run); }

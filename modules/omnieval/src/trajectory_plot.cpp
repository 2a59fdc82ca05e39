// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Trajectory plots like thesis Fig. 2.17 (x-y trajectories) and Fig. 2.18-2.19 (x, y, z error over time),
// drawn with imgproc so no plotting library is needed.
#include "precomp.hpp"

namespace cv {
namespace omnieval {

namespace {

const Scalar kGtColor(0, 0, 0);
const Scalar kColors[] = {Scalar(0, 140, 0), Scalar(200, 60, 0), Scalar(0, 0, 220), Scalar(160, 0, 160),
                          Scalar(0, 150, 200)};

Scalar estimateColor(size_t i) { return kColors[i % (sizeof(kColors) / sizeof(kColors[0]))]; }

/** One plot panel: a data rectangle mapped onto a pixel rectangle, with frame, ticks and labels. */
class Panel {
public:
    Panel(Mat& canvas, Rect area, Rect2d data, const std::string& xlabel, const std::string& ylabel, bool equalAxes)
        : canvas_(canvas), inner_(area.x + 60, area.y + 20, area.width - 80, area.height - 60), data_(data) {
        if (data_.width <= 0) {
            data_.x -= 0.5;
            data_.width = 1;
        }
        if (data_.height <= 0) {
            data_.y -= 0.5;
            data_.height = 1;
        }
        if (equalAxes) equalise();
        // 5 % margin so curves do not touch the frame.
        data_ =
            Rect2d(data_.x - 0.05 * data_.width, data_.y - 0.05 * data_.height, 1.1 * data_.width, 1.1 * data_.height);
        rectangle(canvas_, inner_, Scalar(90, 90, 90), 1);
        for (int k = 0; k <= 4; ++k) {
            const double xv = data_.x + data_.width * k / 4, yv = data_.y + data_.height * k / 4;
            const Point px = toPixel(Point2d(xv, data_.y)), py = toPixel(Point2d(data_.x, yv));
            line(canvas_, Point(px.x, inner_.br().y), Point(px.x, inner_.br().y + 4), Scalar(90, 90, 90));
            line(canvas_, Point(inner_.x - 4, py.y), Point(inner_.x, py.y), Scalar(90, 90, 90));
            putText(canvas_, format("%.3g", xv), Point(px.x - 15, inner_.br().y + 18), FONT_HERSHEY_PLAIN, 0.9,
                    Scalar(0, 0, 0));
            putText(canvas_, format("%.3g", yv), Point(area.x + 2, py.y + 4), FONT_HERSHEY_PLAIN, 0.9, Scalar(0, 0, 0));
        }
        putText(canvas_, xlabel, Point(inner_.x + inner_.width / 2 - 20, inner_.br().y + 36), FONT_HERSHEY_PLAIN, 1.1,
                Scalar(0, 0, 0));
        putText(canvas_, ylabel, Point(inner_.x + 4, inner_.y - 5), FONT_HERSHEY_PLAIN, 1.1, Scalar(0, 0, 0));
    }

    Point toPixel(const Point2d& p) const {
        return Point(cvRound(inner_.x + (p.x - data_.x) / data_.width * inner_.width),
                     cvRound(inner_.br().y - (p.y - data_.y) / data_.height * inner_.height));
    }

    void curve(const std::vector<Point2d>& pts, const Scalar& color, int thickness = 1) {
        std::vector<Point> px;
        for (const Point2d& p : pts) px.push_back(toPixel(p));
        if (px.size() > 1) polylines(canvas_, px, false, color, thickness, LINE_AA);
    }

private:
    void equalise() {
        const double sx = data_.width / inner_.width, sy = data_.height / inner_.height, s = std::max(sx, sy);
        const Point2d c(data_.x + data_.width / 2, data_.y + data_.height / 2);
        data_ = Rect2d(c.x - s * inner_.width / 2, c.y - s * inner_.height / 2, s * inner_.width, s * inner_.height);
    }
    Mat& canvas_;
    Rect inner_;
    Rect2d data_;
};

Rect2d bounds(const std::vector<Point2d>& pts) {
    double x0 = DBL_MAX, y0 = DBL_MAX, x1 = -DBL_MAX, y1 = -DBL_MAX;
    for (const Point2d& p : pts) {
        x0 = std::min(x0, p.x);
        y0 = std::min(y0, p.y);
        x1 = std::max(x1, p.x);
        y1 = std::max(y1, p.y);
    }
    return Rect2d(x0, y0, x1 - x0, y1 - y0);
}

void checkPlotInput(const char* name, const std::vector<TrajectoryErrors>& results,
                    const std::vector<std::string>& labels, Size size) {
    if (results.empty()) CV_Error_(Error::StsBadArg, ("%s: no results to plot", name));
    if (labels.size() != results.size())
        CV_Error_(Error::StsBadArg, ("%s: %d labels for %d results", name, (int)labels.size(), (int)results.size()));
    if (size.width < 400 || size.height < 300)
        CV_Error_(Error::StsBadArg, ("%s: size must be at least 400x300, got %dx%d", name, size.width, size.height));
}

void drawLegend(Mat& canvas, const std::vector<std::string>& labels, bool withGroundTruth) {
    int y = 40;
    if (withGroundTruth) {
        putText(canvas, "ground truth", Point(70, y), FONT_HERSHEY_PLAIN, 1.1, kGtColor);
        y += 18;
    }
    for (size_t k = 0; k < labels.size(); ++k, y += 18)
        putText(canvas, labels[k], Point(70, y), FONT_HERSHEY_PLAIN, 1.1, estimateColor(k));
}

}  // namespace

Mat plotTrajectories(const std::vector<TrajectoryErrors>& results, const std::vector<std::string>& labels, Size size) {
    checkPlotInput("plotTrajectories", results, labels, size);
    Mat canvas(size, CV_8UC3, Scalar(255, 255, 255));
    const int half = size.width / 2;

    // Left: x-y trajectories (ground truth of the first result, all estimates after alignment).
    std::vector<Point2d> all, gtXY;
    for (const Vec3d& p : results[0].gtPositions) gtXY.push_back(Point2d(p[0], p[1]));
    all = gtXY;
    std::vector<std::vector<Point2d>> estXY(results.size());
    for (size_t k = 0; k < results.size(); ++k)
        for (const Vec3d& p : results[k].estAligned) {
            estXY[k].push_back(Point2d(p[0], p[1]));
            all.push_back(estXY[k].back());
        }
    Panel xy(canvas, Rect(0, 0, half, size.height), bounds(all), "x [m]", "y [m]", true);
    xy.curve(gtXY, kGtColor, 2);
    for (size_t k = 0; k < results.size(); ++k) xy.curve(estXY[k], estimateColor(k), 1);
    drawLegend(canvas, labels, true);

    // Right: x, y, z error over time, one panel per axis.
    const char* axisNames[] = {"x error [m]", "y error [m]", "z error [m]"};
    const int h3 = size.height / 3;
    for (int axis = 0; axis < 3; ++axis) {
        std::vector<std::vector<Point2d>> err(results.size());
        std::vector<Point2d> allErr;
        for (size_t k = 0; k < results.size(); ++k)
            for (size_t i = 0; i < results[k].times.size(); ++i) {
                err[k].push_back(
                    Point2d(results[k].times[i], results[k].estAligned[i][axis] - results[k].gtPositions[i][axis]));
                allErr.push_back(err[k].back());
            }
        Panel p(canvas, Rect(half, axis * h3, size.width - half, h3), bounds(allErr), axis == 2 ? "t [s]" : "",
                axisNames[axis], false);
        for (size_t k = 0; k < results.size(); ++k) p.curve(err[k], estimateColor(k), 1);
    }
    return canvas;
}

std::vector<Point2d> errorOverDistance(const TrajectoryErrors& e) {
    std::vector<Point2d> curve;
    double travelled = 0;
    for (size_t i = 0; i < e.gtPositions.size() && i < e.estAligned.size(); ++i) {
        if (i > 0) travelled += cv::norm(e.gtPositions[i] - e.gtPositions[i - 1]);
        curve.push_back(Point2d(travelled, cv::norm(e.estAligned[i] - e.gtPositions[i])));
    }
    return curve;
}

Mat plotErrorOverDistance(const std::vector<TrajectoryErrors>& results, const std::vector<std::string>& labels,
                          Size size) {
    checkPlotInput("plotErrorOverDistance", results, labels, size);
    Mat canvas(size, CV_8UC3, Scalar(255, 255, 255));
    std::vector<std::vector<Point2d>> curves;
    std::vector<Point2d> all{Point2d(0, 0)};  // the error axis starts at zero
    for (const TrajectoryErrors& e : results) {
        curves.push_back(errorOverDistance(e));
        all.insert(all.end(), curves.back().begin(), curves.back().end());
    }
    Panel panel(canvas, Rect(0, 0, size.width, size.height), bounds(all), "distance travelled [m]",
                "position error after alignment [m]", false);
    for (size_t k = 0; k < curves.size(); ++k) panel.curve(curves[k], estimateColor(k), 2);
    drawLegend(canvas, labels, false);
    return canvas;
}

}  // namespace omnieval
}  // namespace cv

// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Calibration of the polynomial model (thesis Eq. 2.11) from planar target views, after Scaramuzza et al.,
// IROS 2006 (OCamCalib): linear extrinsics, linear polynomial, then non-linear refinement.
#include "precomp.hpp"

namespace cv {
namespace omnicam {

namespace {

const double kRadiusScale = 240.0;  // polynomial in p / 240 keeps the least-squares problems well scaled

struct View {
    std::vector<Point2d> xy;  // target points (z = 0); y negated when the detector's ordering mirrors the target
    std::vector<Point2d> px;  // detected pixels
};

struct Extrinsic {
    Vec3d r1, r2;  // first two rotation columns
    double t1 = 0, t2 = 0;
};

/** Step 1: the third row of (u, v, f) x (R P + t) = 0 is linear in r11, r12, r21, r22, t1, t2 and free of f.
Returns both completions of r31, r32 (the sign is only fixed by step 2). */
std::vector<Extrinsic> linearExtrinsics(const View& v, Point2d c) {
    const int n = (int)v.xy.size();
    Mat M(n, 6, CV_64F);
    for (int i = 0; i < n; ++i) {
        const double X = v.xy[i].x, Y = v.xy[i].y, u = v.px[i].x - c.x, w = v.px[i].y - c.y;
        double* m = M.ptr<double>(i);
        m[0] = -w * X;
        m[1] = -w * Y;
        m[2] = u * X;
        m[3] = u * Y;
        m[4] = -w;
        m[5] = u;
    }
    Mat h;
    SVD::solveZ(M, h);
    const double r11 = h.at<double>(0), r12 = h.at<double>(1), r21 = h.at<double>(2), r22 = h.at<double>(3);
    // Orthonormal columns: r31 r32 = -B and r31^2 - r32^2 = C.
    const double B = r11 * r12 + r21 * r22, C = r12 * r12 + r22 * r22 - r11 * r11 - r21 * r21;
    const double x = 0.5 * (C + std::sqrt(C * C + 4 * B * B));
    const double r31 = std::sqrt(std::max(0.0, x)), r32 = r31 > 1e-12 ? -B / r31 : std::sqrt(std::max(0.0, -C));
    std::vector<Extrinsic> out;
    for (int s = -1; s <= 1; s += 2) {
        Extrinsic e;
        e.r1 = Vec3d(r11, r21, s * r31);
        e.r2 = Vec3d(r12, r22, s * r32);
        double lambda = 1.0 / norm(e.r1);
        // Sign: the projected x, y of R P + t point the same way as the centred pixels.
        double agree = 0;
        for (int i = 0; i < n; ++i) {
            const double X = v.xy[i].x, Y = v.xy[i].y;
            agree += (v.px[i].x - c.x) * (r11 * X + r12 * Y + h.at<double>(4)) +
                     (v.px[i].y - c.y) * (r21 * X + r22 * Y + h.at<double>(5));
        }
        if (agree < 0) lambda = -lambda;
        e.r1 *= lambda;
        e.r2 *= lambda;
        e.t1 = lambda * h.at<double>(4);
        e.t2 = lambda * h.at<double>(5);
        out.push_back(e);
    }
    return out;
}

/** Step 2: rows v (C' + t3) = f A and u (C' + t3) = f B' are linear in the coefficients and t3.
Solves for the given views (one t3 each); returns the relative residual. */
double linearPolynomial(const std::vector<View>& views, const std::vector<Extrinsic>& ext, Point2d c, int degree,
                        std::vector<double>& coeffs, std::vector<double>& t3) {
    const int nv = (int)views.size(), nc = degree;  // c0, c2..c_degree
    int rows = 0;
    for (const View& v : views) rows += 2 * (int)v.xy.size();
    Mat A(rows, nc + nv, CV_64F, Scalar(0)), b(rows, 1, CV_64F);
    int r = 0;
    for (int k = 0; k < nv; ++k) {
        const Extrinsic& e = ext[k];
        for (size_t i = 0; i < views[k].xy.size(); ++i) {
            const double X = views[k].xy[i].x, Y = views[k].xy[i].y;
            const double u = views[k].px[i].x - c.x, w = views[k].px[i].y - c.y;
            const double rho = std::hypot(u, w) / kRadiusScale;
            const double Px = e.r1[0] * X + e.r2[0] * Y + e.t1, Py = e.r1[1] * X + e.r2[1] * Y + e.t2;
            const double Cz = e.r1[2] * X + e.r2[2] * Y;
            for (int row = 0; row < 2; ++row, ++r) {
                const double lateral = row == 0 ? Py : Px, pix = row == 0 ? w : u;
                double* a = A.ptr<double>(r);
                a[0] = lateral;
                for (int j = 1; j < nc; ++j) a[j] = lateral * std::pow(rho, j + 1);
                a[nc + k] = -pix;
                b.at<double>(r) = pix * Cz;
            }
        }
    }
    Mat x;
    solve(A, b, x, DECOMP_SVD);
    coeffs.assign(x.begin<double>(), x.begin<double>() + nc);
    t3.assign(x.begin<double>() + nc, x.end<double>());
    return cv::norm(A * x - b) / std::max(cv::norm(b), 1e-12);
}

double polyNormalised(const std::vector<double>& c, double rho) {
    double f = c[0];
    for (size_t j = 1; j < c.size(); ++j) f += c[j] * std::pow(rho, (double)j + 1);
    return f;
}

/** Bearing residuals of all corners for parameters [c0 c2..cn | cx cy | rvec t per view]. */
class RayResiduals : public LMSolver::Callback {
public:
    RayResiduals(const std::vector<View>& views, int degree, bool fixCenter)
        : views_(views), degree_(degree), fixCenter_(fixCenter) {
        for (const View& v : views) n_ += (int)v.xy.size();
    }
    void residuals(const double* p, double* err) const {
        const std::vector<double> c(p, p + degree_);
        const Point2d centre(p[degree_], p[degree_ + 1]);
        int r = 0;
        for (size_t k = 0; k < views_.size(); ++k) {
            const double* q = p + degree_ + 2 + 6 * k;
            Matx33d R;
            Rodrigues(Vec3d(q[0], q[1], q[2]), R);
            const Vec3d t(q[3], q[4], q[5]);
            for (size_t i = 0; i < views_[k].xy.size(); ++i, r += 3) {
                const double u = views_[k].px[i].x - centre.x, w = views_[k].px[i].y - centre.y;
                Vec3d measured(u, w, polyNormalised(c, std::hypot(u, w) / kRadiusScale));
                measured /= norm(measured);
                Vec3d predicted = R * Vec3d(views_[k].xy[i].x, views_[k].xy[i].y, 0) + t;
                predicted /= norm(predicted);
                for (int j = 0; j < 3; ++j) err[r + j] = measured[j] - predicted[j];
            }
        }
    }
    bool compute(InputArray param, OutputArray err, OutputArray J) const override {
        Mat p = param.getMat().clone();
        const int np = (int)p.total();
        err.create(3 * n_, 1, CV_64F);
        Mat e = err.getMat();
        residuals(p.ptr<double>(), e.ptr<double>());
        if (J.needed()) {
            J.create(3 * n_, np, CV_64F);
            Mat Jm = J.getMat(), e2(3 * n_, 1, CV_64F);
            for (int j = 0; j < np; ++j) {
                if (fixCenter_ && (j == degree_ || j == degree_ + 1)) {
                    Jm.col(j).setTo(Scalar(0));  // centre held fixed
                    continue;
                }
                const double h = 1e-7 * std::max(1.0, std::abs(p.at<double>(j)));
                const double keep = p.at<double>(j);
                p.at<double>(j) = keep + h;
                residuals(p.ptr<double>(), e2.ptr<double>());
                p.at<double>(j) = keep;
                Mat col = (e2 - e) / h;
                col.copyTo(Jm.col(j));
            }
        }
        return true;
    }

private:
    const std::vector<View>& views_;
    int degree_;
    bool fixCenter_;
    int n_ = 0;
};

}  // namespace

PolynomialCalibration calibratePolynomialCamera(const std::vector<std::vector<Point3f>>& objectPoints,
                                                const std::vector<std::vector<Point2f>>& imagePoints, Size imageSize,
                                                Point2d centerGuess, int degree, Vec2d validRadius, bool fixCenter) {
    if (objectPoints.size() != imagePoints.size())
        CV_Error_(Error::StsBadArg, ("calibratePolynomialCamera: %d object views but %d image views",
                                     (int)objectPoints.size(), (int)imagePoints.size()));
    if (objectPoints.size() < 2)
        CV_Error_(Error::StsBadArg, ("calibratePolynomialCamera: need >= 2 views, got %d", (int)objectPoints.size()));
    if (degree < 2 || degree > 8)
        CV_Error_(Error::StsBadArg, ("calibratePolynomialCamera: degree must be in [2, 8], got %d", degree));
    std::vector<View> views(objectPoints.size());
    for (size_t k = 0; k < views.size(); ++k) {
        if (objectPoints[k].size() != imagePoints[k].size() || objectPoints[k].size() < 6)
            CV_Error_(Error::StsBadArg, ("calibratePolynomialCamera: view %d has %d object and %d image points (need "
                                         ">= 6, equal)",
                                         (int)k, (int)objectPoints[k].size(), (int)imagePoints[k].size()));
        for (size_t i = 0; i < objectPoints[k].size(); ++i) {
            if (objectPoints[k][i].z != 0)
                CV_Error_(Error::StsBadArg, ("calibratePolynomialCamera: view %d point %d has z=%g, the target must be "
                                             "planar (z = 0)",
                                             (int)k, (int)i, objectPoints[k][i].z));
            views[k].xy.push_back(Point2d(objectPoints[k][i].x, objectPoints[k][i].y));
            views[k].px.push_back(Point2d(imagePoints[k][i]));
        }
    }
    // Per view: pick the target handedness and r31 sign that make the single-view polynomial fit consistent.
    std::vector<Extrinsic> ext(views.size());
    for (size_t k = 0; k < views.size(); ++k) {
        double best = DBL_MAX;
        View chosen;
        for (int flip = 0; flip < 2; ++flip) {
            View v = views[k];
            if (flip)
                for (Point2d& p : v.xy) p.y = -p.y;
            for (const Extrinsic& e : linearExtrinsics(v, centerGuess)) {
                std::vector<double> c, t3;
                const double res = linearPolynomial({v}, {e}, centerGuess, degree, c, t3);
                if (t3.empty() || c[0] >= 0 || res >= best) continue;  // a0 < 0: the centre sees the camera
                best = res;
                ext[k] = e;
                chosen = v;
            }
        }
        if (best == DBL_MAX)
            CV_Error_(Error::StsBadArg,
                      ("calibratePolynomialCamera: view %d gives no consistent linear solution", (int)k));
        views[k] = chosen;
    }
    std::vector<double> coeffs, t3;
    linearPolynomial(views, ext, centerGuess, degree, coeffs, t3);

    // Non-linear refinement of polynomial, centre and poses.
    Mat params(degree + 2 + 6 * (int)views.size(), 1, CV_64F);
    for (int j = 0; j < degree; ++j) params.at<double>(j) = coeffs[j];
    params.at<double>(degree) = centerGuess.x;
    params.at<double>(degree + 1) = centerGuess.y;
    for (size_t k = 0; k < views.size(); ++k) {
        const Vec3d r3 = ext[k].r1.cross(ext[k].r2);
        const Matx33d Rraw(ext[k].r1[0], ext[k].r2[0], r3[0], ext[k].r1[1], ext[k].r2[1], r3[1], ext[k].r1[2],
                           ext[k].r2[2], r3[2]);
        SVD svd(Mat(Rraw), SVD::FULL_UV);
        Mat R = svd.u * svd.vt;
        Vec3d rvec;
        Rodrigues(R, rvec);
        double* q = params.ptr<double>(degree + 2 + 6 * (int)k);
        q[0] = rvec[0];
        q[1] = rvec[1];
        q[2] = rvec[2];
        q[3] = ext[k].t1;
        q[4] = ext[k].t2;
        q[5] = t3[k];
    }
    Ptr<RayResiduals> cb = makePtr<RayResiduals>(views, degree, fixCenter);
    Ptr<LMSolver> lm = LMSolver::create(cb, 200, 1e-14);
    lm->run(params);

    PolynomialCalibration result;
    std::vector<double> pol(degree + 1, 0.0);
    pol[0] = params.at<double>(0);
    for (int j = 1; j < degree; ++j) pol[j + 1] = params.at<double>(j) / std::pow(kRadiusScale, j + 1);
    const Point2d centre(params.at<double>(degree), params.at<double>(degree + 1));
    result.camera =
        makePtr<PolynomialCamera>(pol, std::vector<double>(), centre, Vec3d(1, 0, 0), imageSize, validRadius);
    result.camera->fitInversePolynomialAuto(0.04);
    double sum2 = 0;
    int n = 0;
    for (size_t k = 0; k < views.size(); ++k) {
        const double* q = params.ptr<double>(degree + 2 + 6 * (int)k);
        Matx33d R;
        Rodrigues(Vec3d(q[0], q[1], q[2]), R);
        const Vec3d t(q[3], q[4], q[5]);
        result.R.push_back(R);
        result.t.push_back(t);
        double view2 = 0;
        for (size_t i = 0; i < views[k].xy.size(); ++i) {
            Point2d px;
            result.camera->project(R * Vec3d(views[k].xy[i].x, views[k].xy[i].y, 0) + t, px);
            const double e = norm(px - views[k].px[i]);
            sum2 += e * e;
            view2 += e * e;
            result.maxPx = std::max(result.maxPx, e);
            ++n;
        }
        result.viewRmsPx.push_back(std::sqrt(view2 / views[k].xy.size()));
    }
    result.rmsPx = std::sqrt(sum2 / n);
    result.views = (int)views.size();
    return result;
}

}  // namespace omnicam
}  // namespace cv

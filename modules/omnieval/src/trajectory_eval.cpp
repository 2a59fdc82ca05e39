// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Trajectory alignment (Umeyama 1991) and errors: ATE, relative errors, scale error, final displacement
// (thesis 2.3.6, Table 2.4).
#include "precomp.hpp"
#include <iomanip>

namespace cv {
namespace omnieval {

Alignment parseAlignment(const std::string& name) {
    if (name == "sim3") return Alignment::SIM3;
    if (name == "se3") return Alignment::SE3;
    if (name == "posyaw") return Alignment::POSYAW;
    if (name == "none") return Alignment::NONE;
    CV_Error_(Error::StsBadArg, ("alignment must be sim3, se3, posyaw or none, got '%s'", name.c_str()));
}

std::string alignmentName(Alignment a) {
    switch (a) {
        case Alignment::SIM3:
            return "sim3";
        case Alignment::SE3:
            return "se3";
        case Alignment::POSYAW:
            return "posyaw";
        default:
            return "none";
    }
}

namespace {

Vec3d mean(const std::vector<Vec3d>& v) {
    Vec3d m;
    for (const Vec3d& x : v) m += x;
    return m * (1.0 / v.size());
}

Matx33d rotZ(double yaw) {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return Matx33d(c, -s, 0, s, c, 0, 0, 0, 1);
}

double rotationAngleDeg(const Matx33d& R) {
    const double c = std::max(-1.0, std::min(1.0, 0.5 * (trace(R) - 1)));
    return std::acos(c) * 180.0 / CV_PI;
}

}  // namespace

Similarity alignPositions(const std::vector<Vec3d>& est, const std::vector<Vec3d>& gt, Alignment alignment) {
    if (est.size() != gt.size())
        CV_Error_(Error::StsBadArg, ("alignPositions: est has %d points, gt %d", (int)est.size(), (int)gt.size()));
    Similarity S;
    if (alignment == Alignment::NONE) return S;
    const size_t need = alignment == Alignment::POSYAW ? 2 : 3;
    if (est.size() < need)
        CV_Error_(Error::StsBadArg, ("alignPositions: %s needs >= %d points, got %d", alignmentName(alignment).c_str(),
                                     (int)need, (int)est.size()));
    const Vec3d mx = mean(est), my = mean(gt);
    if (alignment == Alignment::POSYAW) {
        // Yaw maximising sum y_c . Rz x_c in the horizontal plane, then the translation of the means.
        double sn = 0, cs = 0;
        for (size_t i = 0; i < est.size(); ++i) {
            const Vec3d x = est[i] - mx, y = gt[i] - my;
            sn += x[0] * y[1] - x[1] * y[0];
            cs += x[0] * y[0] + x[1] * y[1];
        }
        S.R = rotZ(std::atan2(sn, cs));
        S.t = my - S.R * mx;
        return S;
    }
    // Umeyama: Sigma = 1/n sum (y - my)(x - mx)^T = U D V^T, R = U W V^T with W fixing reflections.
    Matx33d sigma = Matx33d::zeros();
    double varX = 0;
    for (size_t i = 0; i < est.size(); ++i) {
        const Vec3d x = est[i] - mx, y = gt[i] - my;
        sigma += Matx33d(y * x.t());
        varX += x.dot(x);
    }
    sigma *= 1.0 / est.size();
    varX /= est.size();
    Matx33d U, Vt;
    Matx31d D;
    SVD::compute(sigma, D, U, Vt);
    Matx33d W = Matx33d::eye();
    if (determinant(U) * determinant(Vt) < 0) W(2, 2) = -1;
    S.R = U * W * Vt;
    if (alignment == Alignment::SIM3) {
        if (!(varX > 0)) CV_Error(Error::StsBadArg, "alignPositions: estimated positions are all identical");
        S.scale = (D(0) * W(0, 0) + D(1) * W(1, 1) + D(2) * W(2, 2)) / varX;
    }
    S.t = my - S.scale * (S.R * mx);
    return S;
}

namespace {

/** Relative errors over sub-trajectories of a given length (rpg_trajectory_evaluation's definition). */
RelativeError relativeError(const Trajectory& gt, const Trajectory& est, double scale, double fraction,
                            const std::vector<double>& distance) {
    RelativeError r;
    r.fraction = fraction;
    r.length_m = fraction * distance.back();
    double sumT2 = 0, sumT = 0, sumR2 = 0, sumPct = 0;
    for (size_t i = 0; i < gt.size(); ++i) {
        const auto it = std::lower_bound(distance.begin() + i, distance.end(), distance[i] + r.length_m);
        if (it == distance.end()) break;
        const size_t j = it - distance.begin();
        const Matx33d Rg = gt[i].rotation().t() * gt[j].rotation(), Re = est[i].rotation().t() * est[j].rotation();
        const Vec3d tg = gt[i].rotation().t() * (gt[j].position - gt[i].position);
        const Vec3d te = scale * (est[i].rotation().t() * (est[j].position - est[i].position));
        const double et = norm(Rg.t() * (te - tg));
        const double er = rotationAngleDeg(Rg.t() * Re);
        sumT2 += et * et;
        sumT += et;
        sumR2 += er * er;
        if (r.length_m > 0) sumPct += 100.0 * et / r.length_m;
        ++r.pairs;
    }
    if (r.pairs > 0) {
        r.trans_rmse_m = std::sqrt(sumT2 / r.pairs);
        r.trans_mean_m = sumT / r.pairs;
        r.trans_mean_pct = sumPct / r.pairs;
        r.rot_rmse_deg = std::sqrt(sumR2 / r.pairs);
    }
    return r;
}

}  // namespace

TrajectoryErrors evaluateTrajectory(const Trajectory& gtIn, const Trajectory& estIn, Alignment alignment,
                                    double maxDt) {
    Trajectory gt, est;
    associate(gtIn, estIn, maxDt, gt, est);
    if (gt.size() < 3)
        CV_Error_(Error::StsBadArg,
                  ("evaluateTrajectory: only %d poses match in time (maxDt=%g s); need >= 3", (int)gt.size(), maxDt));
    TrajectoryErrors r;
    r.alignment = alignment;
    r.matched = (int)gt.size();
    std::vector<Vec3d> pg, pe;
    for (size_t i = 0; i < gt.size(); ++i) {
        pg.push_back(gt[i].position);
        pe.push_back(est[i].position);
        r.times.push_back(gt[i].t);
    }
    r.transform = alignPositions(pe, pg, alignment);
    double sumT2 = 0, sumR2 = 0;
    for (size_t i = 0; i < gt.size(); ++i) {
        const Vec3d a = r.transform.apply(pe[i]);
        r.estAligned.push_back(a);
        sumT2 += (a - pg[i]).dot(a - pg[i]);
        const double er = rotationAngleDeg(gt[i].rotation().t() * r.transform.R * est[i].rotation());
        sumR2 += er * er;
    }
    r.gtPositions = pg;
    r.ate_rmse_m = std::sqrt(sumT2 / gt.size());
    r.ate_rot_rmse_deg = std::sqrt(sumR2 / gt.size());
    r.path_length_m = pathLength(gt);
    // Scale error from a sim3 fit whatever the chosen alignment: s maps the estimate onto ground truth.
    const double s = alignPositions(pe, pg, Alignment::SIM3).scale;
    r.scale_error = 1.0 / s - 1.0;
    // Final displacement: align on the first pose (its rotation and position), scaled as the alignment.
    const Matx33d R0 = gt[0].rotation() * est[0].rotation().t();
    const double s0 = alignment == Alignment::SIM3 ? r.transform.scale : 1.0;
    const Vec3d endAligned = pg[0] + s0 * (R0 * (pe.back() - pe[0]));
    r.final_displacement_m = norm(endAligned - pg.back());
    std::vector<double> distance(gt.size(), 0.0);
    for (size_t i = 1; i < gt.size(); ++i) distance[i] = distance[i - 1] + norm(pg[i] - pg[i - 1]);
    for (double fraction : {0.1, 0.2, 0.3, 0.4, 0.5})
        r.rpe.push_back(relativeError(gt, est, r.transform.scale, fraction, distance));
    return r;
}

std::string toJson(const TrajectoryErrors& r, int indent) {
    const std::string pad(indent, ' ');
    std::ostringstream o;
    o << std::setprecision(9);
    o << pad << "{\n"
      << pad << "  \"align\": \"" << alignmentName(r.alignment) << "\",\n"
      << pad << "  \"matched_poses\": " << r.matched << ",\n"
      << pad << "  \"ate_rmse_m\": " << r.ate_rmse_m << ",\n"
      << pad << "  \"ate_rot_rmse_deg\": " << r.ate_rot_rmse_deg << ",\n"
      << pad << "  \"final_displacement_m\": " << r.final_displacement_m << ",\n"
      << pad << "  \"final_displacement_pct\": "
      << (r.path_length_m > 0 ? 100.0 * r.final_displacement_m / r.path_length_m : 0.0) << ",\n"
      << pad << "  \"path_length_m\": " << r.path_length_m << ",\n"
      << pad << "  \"scale_error\": " << r.scale_error << ",\n"
      << pad << "  \"alignment_scale\": " << r.transform.scale << ",\n"
      << pad << "  \"rpe\": [";
    for (size_t i = 0; i < r.rpe.size(); ++i) {
        const RelativeError& e = r.rpe[i];
        o << (i ? "," : "") << "\n"
          << pad << "    {\"fraction\": " << e.fraction << ", \"length_m\": " << e.length_m
          << ", \"pairs\": " << e.pairs << ", \"trans_rmse_m\": " << e.trans_rmse_m
          << ", \"trans_mean_m\": " << e.trans_mean_m << ", \"trans_mean_pct\": " << e.trans_mean_pct
          << ", \"rot_rmse_deg\": " << e.rot_rmse_deg << "}";
    }
    o << "\n" << pad << "  ]\n" << pad << "}";
    return o.str();
}

}  // namespace omnieval
}  // namespace cv

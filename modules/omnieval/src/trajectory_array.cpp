// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Trajectories and position lists as arrays: the forms OpenCV's binding generator and the robovision package wrap.
#include "precomp.hpp"

namespace cv {
namespace omnieval {

namespace {

/** An (N, k) array as N x k CV_64F: N x k one-channel, or N x 1 / 1 x N k-channel input, CV_32F or CV_64F, every
 *  entry finite; empty input gives N = 0. Throws StsBadArg naming the argument and what it got otherwise. */
Mat rowsOf(InputArray input, int k, const std::string& name) {
    Mat m = input.getMat();
    if (m.empty()) return Mat(0, k, CV_64F);
    if (m.dims == 2 && m.channels() == k && (m.cols == 1 || m.rows == 1)) m = m.reshape(1, (int)m.total());
    if (m.dims != 2 || m.channels() != 1 || m.cols != k || (m.depth() != CV_32F && m.depth() != CV_64F))
        CV_Error_(Error::StsBadArg, ("%s must be an (N, %d) array of CV_32F or CV_64F, got %s of %d x %d", name.c_str(),
                                     k, typeToString(m.type()).c_str(), m.rows, m.cols));
    Mat rows;
    m.convertTo(rows, CV_64F);
    if (!checkRange(rows)) CV_Error_(Error::StsBadArg, ("%s has a non-finite entry", name.c_str()));
    return rows;
}

std::vector<Vec3d> positionsOf(InputArray input, const std::string& name) {
    const Mat rows = rowsOf(input, 3, name);
    std::vector<Vec3d> positions(rows.rows);
    for (int i = 0; i < rows.rows; ++i) positions[i] = rows.at<Vec3d>(i);
    return positions;
}

Mat matOfPositions(const std::vector<Vec3d>& positions) {
    return Mat((int)positions.size(), 3, CV_64F, (void*)positions.data()).clone();
}

}  // namespace

Mat trajectoryToMat(const Trajectory& trajectory) {
    Mat m((int)trajectory.size(), 8, CV_64F);
    for (int i = 0; i < m.rows; ++i) {
        const StampedPose& p = trajectory[i];
        const Quatd& q = p.orientation;
        const double row[8] = {p.t, p.position[0], p.position[1], p.position[2], q.x, q.y, q.z, q.w};
        std::copy(row, row + 8, m.ptr<double>(i));
    }
    return m;
}

Trajectory trajectoryFromMat(InputArray trajectory, const std::string& name) {
    const Mat rows = rowsOf(trajectory, 8, name);
    Trajectory out(rows.rows);
    for (int i = 0; i < rows.rows; ++i) {
        const double* r = rows.ptr<double>(i);
        const Quatd q(r[7], r[4], r[5], r[6]);  // stored x y z w, Quatd takes w first
        if (q.norm() < 1e-9)
            CV_Error_(Error::StsBadArg, ("%s: quaternion (qx qy qz qw) of row %d is zero", name.c_str(), i));
        if (i > 0 && !(r[0] > out[i - 1].t))
            CV_Error_(Error::StsBadArg, ("%s: timestamp %.9f of row %d does not increase (previous %.9f)", name.c_str(),
                                         r[0], i, out[i - 1].t));
        out[i].t = r[0];
        out[i].position = Vec3d(r[1], r[2], r[3]);
        out[i].orientation = q.normalize();
    }
    return out;
}

void readTrajectoryArray(const String& path, OutputArray trajectory) {
    trajectoryToMat(readTrajectory(path)).copyTo(trajectory);
}

void writeTrajectoryArray(const String& path, InputArray trajectory, const String& header) {
    const Trajectory t = trajectoryFromMat(trajectory);
    if (t.empty()) CV_Error(Error::StsBadArg, "writeTrajectory: trajectory has no poses");
    writeTrajectory(path, t, header);
}

double pathLengthArray(InputArray trajectory) { return pathLength(trajectoryFromMat(trajectory)); }

Similarity alignPositionsArray(InputArray est, InputArray gt, const String& alignment) {
    return alignPositions(positionsOf(est, "est"), positionsOf(gt, "gt"), parseAlignment(alignment));
}

TrajectoryErrors evaluateTrajectoryArray(InputArray gt, InputArray est, const String& alignment, double maxDt) {
    return evaluateTrajectory(trajectoryFromMat(gt, "gt"), trajectoryFromMat(est, "est"), parseAlignment(alignment),
                              maxDt);
}

void matchedPositions(const TrajectoryErrors& errors, OutputArray gtPositions, OutputArray estAligned) {
    matOfPositions(errors.gtPositions).copyTo(gtPositions);
    matOfPositions(errors.estAligned).copyTo(estAligned);
}

}  // namespace omnieval
}  // namespace cv

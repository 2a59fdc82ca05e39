// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The array form of the trajectory functions (what cv2.omnieval and the robovision package call): the (N, 8)
// layout, agreement with the native forms, a similarity-transformed copy aligning to zero error, bad input.
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

/** A helix with a turning orientation, 10 Hz, as an (N, 8) array written column by column. */
Mat helixArray(int n = 60) {
    Mat m(n, 8, CV_64F);
    for (int i = 0; i < n; ++i) {
        const double s = 0.1 * i, half = 0.15 * s;  // yaw 0.3 s about z: quaternion (0, 0, sin, cos) of half of it
        const double row[8] = {s, 2 * std::cos(s), 2 * std::sin(s), 0.3 * s, 0, 0, std::sin(half), std::cos(half)};
        std::copy(row, row + 8, m.ptr<double>(i));
    }
    return m;
}

/** x -> scale R x + t applied to every row's position, and R to its orientation (a plain loop on the array). */
Mat transformedArray(const Mat& in, double scale, const Matx33d& R, const Vec3d& t) {
    Mat out = in.clone();
    const Quatd qR = Quatd::createFromRotMat(R);
    for (int i = 0; i < in.rows; ++i) {
        double* r = out.ptr<double>(i);
        const Vec3d p = scale * (R * Vec3d(r[1], r[2], r[3])) + t;
        const Quatd q = qR * Quatd(r[7], r[4], r[5], r[6]);
        const double row[7] = {p[0], p[1], p[2], q.x, q.y, q.z, q.w};
        std::copy(row, row + 7, r + 1);
    }
    return out;
}

Matx33d rotationAbout(const Vec3d& axisAngle) {
    Matx33d R;
    Rodrigues(axisAngle, R);
    return R;
}

TEST(Omnieval_TrajectoryArray, rows_are_t_x_y_z_qx_qy_qz_qw) {
    Trajectory t(2);
    t[0].t = 1.5;
    t[0].position = Vec3d(1, 2, 3);
    t[1].t = 2.5;
    t[1].orientation = Quatd(0.5, 0.5, 0.5, 0.5);  // w x y z
    const Mat m = trajectoryToMat(t);
    ASSERT_EQ(m.type(), CV_64F);
    ASSERT_EQ(m.size(), Size(8, 2));
    const double expected[16] = {1.5, 1, 2, 3, 0, 0, 0, 1, 2.5, 0, 0, 0, 0.5, 0.5, 0.5, 0.5};
    EXPECT_EQ(cv::norm(m, Mat(2, 8, CV_64F, (void*)expected), NORM_INF), 0);
    const Trajectory back = trajectoryFromMat(m);
    ASSERT_EQ(back.size(), 2u);
    EXPECT_EQ(back[1].orientation.x, 0.5);
    EXPECT_EQ(back[0].position, Vec3d(1, 2, 3));
    EXPECT_TRUE(trajectoryFromMat(Mat()).empty());
}

TEST(Omnieval_TrajectoryArray, float_and_eight_channel_forms_read_the_same) {
    const Mat m = helixArray();
    Mat f32;
    m.convertTo(f32, CV_32F);
    const Trajectory ref = trajectoryFromMat(m), fromF32 = trajectoryFromMat(f32);
    const Trajectory fromChannels = trajectoryFromMat(m.reshape(8, m.rows));
    ASSERT_EQ(fromF32.size(), ref.size());
    ASSERT_EQ(fromChannels.size(), ref.size());
    for (size_t i = 0; i < ref.size(); ++i) {
        EXPECT_LT(cv::norm(fromF32[i].position - ref[i].position), 1e-5);
        EXPECT_EQ(fromChannels[i].position, ref[i].position);
        EXPECT_EQ(fromChannels[i].t, ref[i].t);
    }
}

TEST(Omnieval_TrajectoryArray, a_similarity_transformed_copy_aligns_to_zero_error) {
    const Mat gt = helixArray();
    const Matx33d R = rotationAbout(Vec3d(0.3, -0.2, 1.1));
    const Vec3d t(4, -1, 2);
    // est = S^-1(gt), so aligning est onto gt must recover S = (scale 2, R, t) and leave no error
    const Mat est = transformedArray(transformedArray(gt, 1.0, Matx33d::eye(), -t), 0.5, R.t(), Vec3d());
    const TrajectoryErrors e = evaluateTrajectoryArray(gt, est, "sim3");
    EXPECT_EQ(e.matched, gt.rows);
    EXPECT_LT(e.ate_rmse_m, 1e-9);
    EXPECT_LT(e.ate_rot_rmse_deg, 1e-4);
    EXPECT_NEAR(e.transform.scale, 2.0, 1e-9);
    EXPECT_LE(cvtest::norm(Mat(e.transform.R), Mat(R), NORM_INF), 1e-9);
    EXPECT_LT(cv::norm(e.transform.t - t), 1e-9);
    // se3 cannot remove the scale: the same numbers as the native form on the same poses
    const TrajectoryErrors rigid = evaluateTrajectoryArray(gt, est, "se3");
    const TrajectoryErrors native = evaluateTrajectory(trajectoryFromMat(gt), trajectoryFromMat(est), Alignment::SE3);
    EXPECT_GT(rigid.ate_rmse_m, 0.1);
    EXPECT_EQ(rigid.ate_rmse_m, native.ate_rmse_m);
    EXPECT_EQ(rigid.final_displacement_m, native.final_displacement_m);
    ASSERT_EQ(rigid.rpe.size(), native.rpe.size());
    // the positions alone, through alignPositions
    Mat gtPositions, estAligned;
    matchedPositions(e, gtPositions, estAligned);
    ASSERT_EQ(gtPositions.size(), Size(3, gt.rows));
    EXPECT_LT(cvtest::norm(gtPositions, gt.colRange(1, 4), NORM_INF), 1e-12);
    EXPECT_LT(cvtest::norm(estAligned, gtPositions, NORM_INF), 1e-9);
    const Similarity S = alignPositionsArray(est.colRange(1, 4), gt.colRange(1, 4), "sim3");
    EXPECT_NEAR(S.scale, 2.0, 1e-9);
}

TEST(Omnieval_TrajectoryArray, file_and_path_length_match_the_native_forms) {
    const Mat m = helixArray();
    const std::string path = cv::tempfile(".txt");
    writeTrajectoryArray(path, m, "helix");
    Mat back;
    readTrajectoryArray(path, back);
    std::remove(path.c_str());
    // the writer's shortest round-trip text: exact but for the reader's renormalisation of the quaternions
    EXPECT_LE(cvtest::norm(back, m, NORM_INF), 1e-15);
    // 59 equal chords of a helix of radius 2 rising 0.03 per 0.1 rad: sqrt((2 * 2 sin 0.05)^2 + 0.03^2) each
    EXPECT_NEAR(pathLengthArray(m), pathLength(trajectoryFromMat(m)), 1e-12);
    EXPECT_NEAR(pathLengthArray(m), 59 * std::sqrt(std::pow(4 * std::sin(0.05), 2) + 0.03 * 0.03), 1e-9);
}

TEST(Omnieval_TrajectoryArray, rejects_bad_arrays_naming_them) {
    const Mat gt = helixArray();
    EXPECT_TRUE(throwsCvErrorNaming([&] { evaluateTrajectoryArray(gt.colRange(0, 7), gt); }, "gt must be an (N, 8)",
                                    Error::StsBadArg));
    EXPECT_TRUE(throwsCvErrorNaming([&] { evaluateTrajectoryArray(gt, Mat(gt.rows, 8, CV_8U)); }, "est must be"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { evaluateTrajectoryArray(gt, gt, "sim4"); }, "sim4"));
    Mat zeroQ = gt.clone();
    zeroQ.row(3).colRange(4, 8).setTo(0);
    EXPECT_TRUE(
        throwsCvErrorNaming([&] { trajectoryFromMat(zeroQ, "est"); }, "est: quaternion (qx qy qz qw) of row 3"));
    Mat late = gt.clone();
    late.at<double>(5, 0) = late.at<double>(4, 0);
    EXPECT_TRUE(throwsCvErrorNaming([&] { trajectoryFromMat(late); }, "of row 5 does not increase"));
    Mat nan = gt.clone();
    nan.at<double>(2, 1) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(throwsCvErrorNaming([&] { pathLengthArray(nan); }, "trajectory has a non-finite entry"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { writeTrajectoryArray(cv::tempfile(".txt"), Mat()); }, "has no poses"));
    EXPECT_TRUE(throwsCvErrorNaming([&] { alignPositionsArray(gt.colRange(1, 3), gt.colRange(1, 4)); },
                                    "est must be an (N, 3)"));
    Mat none;
    EXPECT_TRUE(
        throwsCvErrorNaming([&] { readTrajectoryArray("no_such_trajectory.txt", none); }, "no_such_trajectory"));
}

}  // namespace
}  // namespace opencv_test

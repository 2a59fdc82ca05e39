// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Trajectory files, Umeyama alignment, ATE / relative error / scale error / final displacement.
#include "test_precomp.hpp"
#include <cstdio>
#include <fstream>
#include "robovision/random_draws.hpp"

namespace opencv_test {
namespace {

Matx33d randomRotation(RNG& rng) {
    Vec3d r = rv::uniformVec3(rng, -2.0, 2.0);
    Matx33d R;
    Rodrigues(r, R);
    return R;
}

// A wavy 3-D flight with changing orientation, 10 Hz.
Trajectory makeFlight(int n = 200) {
    Trajectory t;
    for (int i = 0; i < n; ++i) {
        const double s = i * 0.1;
        Matx33d R;
        Rodrigues(Vec3d(0.1 * std::sin(s), 0.05 * std::cos(0.7 * s), 0.3 * s), R);
        t.push_back(StampedPose::fromRotation(s, Vec3d(3 * std::cos(0.3 * s), 2 * std::sin(0.5 * s), 1 + 0.2 * s), R));
    }
    return t;
}

Trajectory transformed(const Trajectory& in, double scale, const Matx33d& R, const Vec3d& t) {
    Trajectory out;
    for (const StampedPose& p : in)
        out.push_back(StampedPose::fromRotation(p.t, scale * (R * p.position) + t, R * p.rotation()));
    return out;
}

TEST(Omnieval_TrajectoryEval, umeyama_recovers_known_similarity) {
    RNG rng(11);
    for (int trial = 0; trial < 5; ++trial) {
        std::vector<Vec3d> x, y;
        const Matx33d R = randomRotation(rng);
        const double s = rng.uniform(0.2, 5.0);
        const Vec3d t = rv::uniformVec3(rng, -10.0, 10.0);
        for (int i = 0; i < 50; ++i) {
            x.push_back(rv::uniformVec3(rng, -5.0, 5.0));
            y.push_back(s * (R * x.back()) + t);
        }
        const Similarity S = alignPositions(x, y, Alignment::SIM3);
        EXPECT_NEAR(S.scale, s, 1e-9);
        EXPECT_LE(cvtest::norm(Mat(S.R), Mat(R), cv::NORM_INF), 1e-9);
        EXPECT_LT(cv::norm(S.t - t), 1e-8);
        // Rigid data: se3 gives the same rotation, scale 1.
        std::vector<Vec3d> yr;
        for (const Vec3d& p : x) yr.push_back(R * p + t);
        const Similarity E = alignPositions(x, yr, Alignment::SE3);
        EXPECT_DOUBLE_EQ(E.scale, 1.0);
        EXPECT_LE(cvtest::norm(Mat(E.R), Mat(R), cv::NORM_INF), 1e-9);
        // Yaw-only data: posyaw finds the yaw.
        const double yaw = rng.uniform(-3.0, 3.0);
        const Matx33d Rz(std::cos(yaw), -std::sin(yaw), 0, std::sin(yaw), std::cos(yaw), 0, 0, 0, 1);
        std::vector<Vec3d> yz;
        for (const Vec3d& p : x) yz.push_back(Rz * p + t);
        const Similarity P = alignPositions(x, yz, Alignment::POSYAW);
        EXPECT_LE(cvtest::norm(Mat(P.R), Mat(Rz), cv::NORM_INF), 1e-9);
        EXPECT_LT(cv::norm(P.t - t), 1e-8);
    }
    // A reflection is not a rotation: Umeyama must still return det(R) = +1.
    std::vector<Vec3d> x = {Vec3d(1, 0, 0), Vec3d(0, 1, 0), Vec3d(0, 0, 1), Vec3d(1, 1, 1)}, y;
    for (const Vec3d& p : x) y.push_back(Vec3d(-p[0], p[1], p[2]));
    EXPECT_NEAR(determinant(alignPositions(x, y, Alignment::SE3).R), 1.0, 1e-12);
}

TEST(Omnieval_TrajectoryEval, trajectory_against_itself_has_no_error) {
    const Trajectory gt = makeFlight();
    for (Alignment a : {Alignment::SIM3, Alignment::SE3, Alignment::POSYAW, Alignment::NONE}) {
        const TrajectoryErrors e = evaluateTrajectory(gt, gt, a);
        EXPECT_EQ(e.matched, (int)gt.size());
        EXPECT_NEAR(e.ate_rmse_m, 0, 1e-9);
        EXPECT_NEAR(e.ate_rot_rmse_deg, 0, 1e-4);
        EXPECT_NEAR(e.final_displacement_m, 0, 1e-9);
        EXPECT_NEAR(e.scale_error, 0, 1e-9);
        ASSERT_EQ(e.rpe.size(), 5u);
        for (const RelativeError& r : e.rpe) {
            EXPECT_GT(r.pairs, 0);
            EXPECT_NEAR(r.trans_rmse_m, 0, 1e-9);
        }
        EXPECT_NEAR(e.path_length_m, pathLength(gt), 1e-12);
    }
    // A similarity-transformed copy is error-free after sim3 alignment, and its scale error is known.
    RNG rng(5);
    const Trajectory est = transformed(gt, 1.0 / 1.25, randomRotation(rng), Vec3d(4, -2, 7));
    const TrajectoryErrors e = evaluateTrajectory(gt, est, Alignment::SIM3);
    EXPECT_NEAR(e.ate_rmse_m, 0, 1e-8);
    EXPECT_NEAR(e.ate_rot_rmse_deg, 0, 1e-4);
    EXPECT_NEAR(e.scale_error, 1.0 / 1.25 - 1.0, 1e-9);
    EXPECT_NEAR(e.final_displacement_m, 0, 1e-8);
}

TEST(Omnieval_TrajectoryEval, analytic_straight_line_with_drift) {
    // Ground truth: 10 m along x. Estimate: same start, drifting sideways y = 0.1 x, same orientation.
    Trajectory gt, est;
    // Steps of 0.125 m are exact in binary, so the 1 m sub-trajectories span exactly 8 steps.
    for (int i = 0; i <= 80; ++i) {
        StampedPose g;
        g.t = i * 0.1;
        g.position = Vec3d(0.125 * i, 0, 0);
        gt.push_back(g);
        StampedPose e = g;
        e.position[1] = 0.0125 * i;
        est.push_back(e);
    }
    const TrajectoryErrors none = evaluateTrajectory(gt, est, Alignment::NONE);
    EXPECT_NEAR(none.final_displacement_m, 1.0, 1e-12);  // end at (10, 1, 0) vs (10, 0, 0)
    double sum = 0;
    for (int i = 0; i <= 80; ++i) sum += 0.0125 * 0.0125 * i * i;
    EXPECT_NEAR(none.ate_rmse_m, std::sqrt(sum / 81), 1e-12);
    EXPECT_NEAR(none.path_length_m, 10.0, 1e-9);
    // Relative error over 10 % of the path (1 m): sideways drift 0.1 m, i.e. 10 %.
    EXPECT_NEAR(none.rpe[0].length_m, 1.0, 1e-9);
    EXPECT_NEAR(none.rpe[0].trans_mean_m, 0.1, 1e-6);
    EXPECT_NEAR(none.rpe[0].trans_mean_pct, 10.0, 1e-4);
    // Same start pose: aligning on the first pose changes nothing for se3's final displacement.
    EXPECT_NEAR(evaluateTrajectory(gt, est, Alignment::SE3).final_displacement_m, 1.0, 1e-12);
    // A constant offset is invisible after se3 alignment but is the ATE without alignment.
    Trajectory shifted = gt;
    for (StampedPose& p : shifted) p.position += Vec3d(0, 0.3, 0.4);
    EXPECT_NEAR(evaluateTrajectory(gt, shifted, Alignment::NONE).ate_rmse_m, 0.5, 1e-12);
    EXPECT_NEAR(evaluateTrajectory(gt, shifted, Alignment::SE3).ate_rmse_m, 0.0, 1e-9);
    EXPECT_NEAR(evaluateTrajectory(gt, shifted, Alignment::NONE).final_displacement_m, 0.0, 1e-12);
}

TEST(Omnieval_TrajectoryEval, association_by_timestamp) {
    const Trajectory gt = makeFlight(50);
    Trajectory est;
    for (size_t i = 0; i < gt.size(); i += 2) {
        StampedPose p = gt[i];
        p.t += 0.004;  // small clock offset
        est.push_back(p);
    }
    Trajectory g, e;
    associate(gt, est, 0.01, g, e);
    ASSERT_EQ(g.size(), est.size());
    for (size_t i = 0; i < g.size(); ++i) EXPECT_DOUBLE_EQ(g[i].t, gt[2 * i].t);
    associate(gt, est, 0.001, g, e);
    EXPECT_TRUE(g.empty());
    EXPECT_THROW(evaluateTrajectory(gt, est, Alignment::SE3, 0.001), cv::Exception);
    EXPECT_THROW(associate(gt, est, 0.0, g, e), cv::Exception);
}

std::string writeTemp(const std::string& text) {
    const std::string path = cv::tempfile("_traj.txt");
    std::ofstream(path) << text;
    return path;
}

TEST(Omnieval_TrajectoryEval, file_round_trip) {
    const Trajectory gt = makeFlight(30);
    const std::string path = cv::tempfile("_traj_rt.txt");
    writeTrajectory(path, gt, "test trajectory");
    const Trajectory back = readTrajectory(path);
    ASSERT_EQ(back.size(), gt.size());
    for (size_t i = 0; i < gt.size(); ++i) {
        EXPECT_NEAR(back[i].t, gt[i].t, 1e-6);
        EXPECT_LT(cv::norm(back[i].position - gt[i].position), 1e-9);
        EXPECT_LE(cvtest::norm(Mat(back[i].rotation()), Mat(gt[i].rotation()), cv::NORM_INF), 1e-9);
    }
    std::remove(path.c_str());
}

// Found by fuzz/fuzz_omnieval_trajectory.cpp: timestamps were written with 6 decimals, so poses less than 1 us
// apart came back with equal times and readTrajectory refused the file it had just been given.
TEST(Omnieval_Trajectory, write_back_is_exact_for_poses_under_a_microsecond_apart) {
    Trajectory traj(3);
    traj[0].t = 0.0000001, traj[1].t = 0.0000002, traj[2].t = 1403636579.7635555;
    traj[1].position = Vec3d(0.1, 1e-300, -123456.789012345678);
    traj[2].orientation = Quatd(0.5, 0.5, 0.5, 0.5);
    const std::string path = cv::tempfile("_traj_close.txt");
    writeTrajectory(path, traj);
    const Trajectory back = readTrajectory(path);
    std::remove(path.c_str());
    ASSERT_EQ(back.size(), traj.size());
    for (size_t i = 0; i < traj.size(); ++i) {
        EXPECT_EQ(back[i].t, traj[i].t);
        EXPECT_EQ(back[i].position, traj[i].position);
    }
}

TEST(Omnieval_TrajectoryEval, bad_input_gives_clear_errors) {
    EXPECT_THROW(readTrajectory("/nonexistent/traj.txt"), cv::Exception);
    EXPECT_THROW(readTrajectory("/"), cv::Exception);               // a folder
    const char* bad[] = {"0 1 2 3 0 0 0 1\n1 1 2 3 0 0 1\n",        // 7 columns
                         "0 1 2 3 0 0 0 1\n0.5 1 2 3 0 0 0 1 9\n",  // 9 columns
                         "1 1 2 3 0 0 0 1\n0.5 1 2 3 0 0 0 1\n",    // unsorted timestamps
                         "1 1 2 3 0 0 0 1\n1 1 2 3 0 0 0 1\n",      // duplicate timestamp
                         "0 1 2 x 0 0 0 1\n",                       // not a number
                         "0 1 2 3 0 0 0 0\n",                       // zero quaternion
                         "0 1 2 nan 0 0 0 1\n",                     // not finite
                         "# only a comment\n\n"};                   // no poses
    for (const char* text : bad) {
        const std::string path = writeTemp(text);
        EXPECT_TRUE(throwsCvErrorNaming([&] { readTrajectory(path); }, path)) << text;
        std::remove(path.c_str());
    }
    EXPECT_THROW(parseAlignment("sim4"), cv::Exception);
    EXPECT_EQ(parseAlignment("posyaw"), Alignment::POSYAW);
    EXPECT_THROW(alignPositions({Vec3d(1, 0, 0)}, {Vec3d(1, 0, 0), Vec3d(2, 0, 0)}, Alignment::SE3), cv::Exception);
    EXPECT_THROW(alignPositions({Vec3d(1, 0, 0), Vec3d(2, 0, 0)}, {Vec3d(1, 0, 0), Vec3d(2, 0, 0)}, Alignment::SIM3),
                 cv::Exception);
}

TEST(Omnieval_TrajectoryEval, json_and_plot) {
    const Trajectory gt = makeFlight();
    Trajectory est = gt;
    for (size_t i = 0; i < est.size(); ++i) est[i].position += Vec3d(0.002 * i, 0, 0);
    const TrajectoryErrors e = evaluateTrajectory(gt, est, Alignment::SE3);
    const std::string json = toJson(e);
    for (const char* key :
         {"\"ate_rmse_m\"", "\"final_displacement_m\"", "\"path_length_m\"", "\"scale_error\"", "\"rpe\""})
        EXPECT_NE(json.find(key), std::string::npos) << key;
    const Mat plot = plotTrajectories({e, evaluateTrajectory(gt, gt, Alignment::SE3)}, {"drift", "perfect"});
    ASSERT_EQ(plot.size(), Size(1200, 600));
    // Ground truth (black) and the first estimate (green) are drawn.
    Mat black, green;
    inRange(plot, Scalar(0, 0, 0), Scalar(40, 40, 40), black);
    inRange(plot, Scalar(0, 100, 0), Scalar(60, 180, 60), green);
    EXPECT_GT(countNonZero(black), 500);
    EXPECT_GT(countNonZero(green), 200);
    EXPECT_THROW(plotTrajectories({e}, {"a", "b"}), cv::Exception);
}

// Straight-line case with an analytic answer: ground truth along x at 1 m per pose, the estimate 0.1 m off in y
// and not aligned (alignment NONE), so the error is 0.1 m everywhere and the distance is the index.
TEST(Omnieval_TrajectoryEval, error_over_distance_on_a_straight_line) {
    Trajectory gt, est;
    for (int i = 0; i < 10; ++i) {
        StampedPose p;
        p.t = i;
        p.position = Vec3d(i, 0, 0);
        gt.push_back(p);
        p.position = Vec3d(i, 0.1, 0);
        est.push_back(p);
    }
    const TrajectoryErrors e = evaluateTrajectory(gt, est, Alignment::NONE);
    const std::vector<Point2d> curve = errorOverDistance(e);
    ASSERT_EQ(curve.size(), 10u);
    for (int i = 0; i < 10; ++i) {
        EXPECT_NEAR(curve[i].x, i, 1e-12);
        EXPECT_NEAR(curve[i].y, 0.1, 1e-12);
    }
    const Mat plot = plotErrorOverDistance({e}, {"offset"});
    EXPECT_EQ(plot.size(), Size(900, 450));
    Mat green;
    inRange(plot, Scalar(0, 100, 0), Scalar(60, 180, 60), green);
    EXPECT_GT(countNonZero(green), 200);
    EXPECT_THROW(plotErrorOverDistance({}, {}), cv::Exception);
    EXPECT_THROW(plotErrorOverDistance({e}, {"a", "b"}), cv::Exception);
    EXPECT_THROW(plotErrorOverDistance({e}, {"a"}, Size(100, 100)), cv::Exception);
}

}  // namespace
}  // namespace opencv_test

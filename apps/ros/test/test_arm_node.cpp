// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// End-to-end tests of arm_node + arm_sim_node under CTest with the ros_fixture.sh master: scenario 2 of thesis
// 3.3.3 performed through topics (checked against the simulator's true scene and the thesis plan, planned here
// by cv::sec on data/sec/scenario2_pick_and_place.yml, independently of the nodes), the disconnected sensor, a
// dropped object (fault file) recovered by a replan, and the execution timeout.
//   env: RV_ROS_ARM_NODE, RV_ROS_ARM_SIM_NODE (binaries), RV_SEC_DATA (data/sec), RV_ARM_DATA (data/apps/arm)
#include "ros_test_support.hpp"

#include "rv_ros/arm_messages.hpp"
#include "rv_ros/image_conversion.hpp"
#include "rv_ros/rgbd_conversion.hpp"

#include "opencv2/ts.hpp"
#include <opencv2/sec/planner.hpp>
#include <sensor_msgs/image_encodings.h>
#include <std_msgs/String.h>

#include <thread>

namespace opencv_test {
namespace {

using namespace rv_ros_test;
using StringRecorder = Recorder<std_msgs::String>;

bool finalStatus(const std::string& s) {
    return s == "done" || s.rfind("stopped", 0) == 0 || s.rfind("rejected", 0) == 0;
}

std::string lastText(const StringRecorder& r) {
    const auto e = r.entries();
    return e.empty() ? std::string() : e.back().msg.data;
}

/** Waits until @p done() or @p seconds passed; returns the seconds waited. */
double waitFor(const std::function<bool()>& done, double seconds) {
    const auto start = std::chrono::steady_clock::now();
    while (!done() && secondsBetween(start, std::chrono::steady_clock::now()) < seconds)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    return secondsBetween(start, std::chrono::steady_clock::now());
}

/** The two nodes in namespace @p ns and the topics a test watches. */
struct ArmRun {
    ros::NodeHandle nh;
    StringRecorder status, plan, truth, commands, sec;
    Recorder<sensor_msgs::PointCloud2> labelled;
    Recorder<geometry_msgs::PoseArray> poses;
    Recorder<visualization_msgs::MarkerArray> markers;
    std::vector<ros::Subscriber> subs;
    ros::Publisher goal;
    std::unique_ptr<ChildProcess> sim, arm;
    std::string armLog, simLog;

    ArmRun(const std::string& ns, const std::vector<std::string>& simArgs, const std::vector<std::string>& armArgs)
        : nh(ns), armLog(ns.substr(1) + "_arm_node.log"), simLog(ns.substr(1) + "_arm_sim_node.log") {
        subs.push_back(nh.subscribe("status", 100, &StringRecorder::callback, &status));
        subs.push_back(nh.subscribe("plan", 100, &StringRecorder::callback, &plan));
        subs.push_back(nh.subscribe("true_scene", 100, &StringRecorder::callback, &truth));
        subs.push_back(nh.subscribe("commands", 100, &StringRecorder::callback, &commands));
        subs.push_back(nh.subscribe("sec", 100, &StringRecorder::callback, &sec));
        subs.push_back(nh.subscribe("labelled_cloud", 10, &Recorder<sensor_msgs::PointCloud2>::callback, &labelled));
        subs.push_back(nh.subscribe("object_poses", 10, &Recorder<geometry_msgs::PoseArray>::callback, &poses));
        subs.push_back(
            nh.subscribe("forbidden_directions", 10, &Recorder<visualization_msgs::MarkerArray>::callback, &markers));
        goal = nh.advertise<std_msgs::String>("goal", 1, true);
        std::vector<std::string> s = {requiredEnv("RV_ROS_ARM_SIM_NODE"), "__ns:=" + ns, "_scenario:=2"};
        s.insert(s.end(), simArgs.begin(), simArgs.end());
        std::vector<std::string> a = {requiredEnv("RV_ROS_ARM_NODE"), "__ns:=" + ns, "_scenario:=2"};
        a.insert(a.end(), armArgs.begin(), armArgs.end());
        sim.reset(new ChildProcess(s, simLog));
        arm.reset(new ChildProcess(a, armLog));
    }

    /** Publishes the goal once arm_node listens; returns the seconds until a final status (or the timeout). */
    double perform(const std::string& text, double timeout) {
        EXPECT_LT(waitFor([&] { return goal.getNumSubscribers() > 0; }, 20), 20) << "arm_node did not subscribe";
        std_msgs::String g;
        g.data = text;
        goal.publish(g);
        return waitFor([&] { return finalStatus(lastText(status)); }, timeout);
    }
};

/** The thesis plan of scenario 2 and the scene it ends in, planned by cv::sec on the thesis scene. */
struct ThesisPlan {
    cv::sec::Ontology ontology = cv::sec::Ontology::load(requiredEnv("RV_SEC_DATA") + "/ontology.yml");
    cv::sec::Scene start = cv::sec::readScene(requiredEnv("RV_SEC_DATA") + "/scenario2_pick_and_place.yml");
    cv::sec::Plan plan;
    std::vector<std::string> steps;
    cv::sec::Scene end;

    explicit ThesisPlan(const std::string& goal) {
        const cv::sec::PlanResult r = cv::sec::planSec(start, ontology, cv::sec::parseGoal(goal, start, ontology));
        CV_Assert(r.found());
        plan = r.plans[0];
        steps = cv::sec::formatPlan(start, ontology, plan);
        end = cv::sec::predictScenes(start, ontology, plan).back();
    }
};

/** The steps of the first plan in arm_node's plan JSON, as "action main [primary] secondary". */
std::vector<std::string> initialPlanSteps(const std::string& json) {
    cv::FileStorage fs(json, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_JSON);
    std::vector<std::string> out;
    const cv::FileNode steps = fs["plans"][0]["steps"];
    for (int i = 0; i < (int)steps.size(); ++i) {
        std::string s = (std::string)steps[i]["action"] + " " + (std::string)steps[i]["main"];
        const cv::FileNode primary = steps[i]["primary"];
        if (!primary.empty() && primary.isString()) s += " " + (std::string)primary;
        if (!((std::string)steps[i]["secondary"]).empty()) s += " " + (std::string)steps[i]["secondary"];
        out.push_back(s);
    }
    return out;
}

/** Every relation of the thesis' final scene holds, by name, in the simulator's true scene @p trueSceneYaml. */
void expectThesisEnd(const ThesisPlan& thesis, const std::string& trueSceneYaml) {
    const cv::sec::Scene truth = cv::sec::parseScene(trueSceneYaml, "true_scene");
    for (int i = 0; i < thesis.end.size(); ++i)
        for (int j = i + 1; j < thesis.end.size(); ++j) {
            const int ti = truth.require(thesis.end.name(i), "true scene"),
                      tj = truth.require(thesis.end.name(j), "true scene");
            EXPECT_EQ(thesis.end.sem.at(i, j), truth.sem.at(ti, tj))
                << thesis.end.name(i) << " - " << thesis.end.name(j);
        }
}

/** The "after_step" of every plan in arm_node's plan JSON (0: the initial plan). */
std::vector<int> planAfterSteps(const std::string& json) {
    cv::FileStorage fs(json, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_JSON);
    std::vector<int> out;
    for (const cv::FileNode& p : fs["plans"]) out.push_back((int)p["after_step"]);
    return out;
}

TEST(Ros_ArmNode, scenario2_is_performed_end_to_end_through_topics) {
    ros::AsyncSpinner spinner(2);
    spinner.start();
    const std::string goal = "pick_and_place cutting_board plate";
    ArmRun run("/arm_e2e", {"_rate:=5"}, {});
    const double seconds = run.perform(goal, 90);
    std::cout << "scenario 2 through topics: " << seconds << " s from the goal to '" << lastText(run.status) << "'"
              << std::endl;
    ASSERT_EQ("done", lastText(run.status)) << readText(run.armLog);

    // the plan is the thesis plan
    const ThesisPlan thesis(goal);
    ASSERT_EQ(3u, thesis.steps.size());
    ASSERT_GE(run.plan.size(), 1u);
    EXPECT_EQ(thesis.steps, initialPlanSteps(run.plan.entries().front().msg.data));
    EXPECT_EQ(1u, run.plan.size()) << "replanned: " << lastText(run.plan);

    // one command batch per step, in order, each the step of the thesis plan
    const auto batches = run.commands.entries();
    ASSERT_EQ(3u, batches.size());
    for (size_t k = 0; k < 3; ++k) {
        const rv::ros_bridge::ArmCommandBatch b = rv::ros_bridge::commandsFromJson(batches[k].msg.data);
        EXPECT_EQ((int)k + 1, b.step);
        EXPECT_EQ(thesis.steps[k], b.action);
        EXPECT_EQ(4u, b.commands.size());  // grasp, lift, move, place
    }

    // the goal holds in the simulator's true scene
    ASSERT_GE(run.truth.size(), 4u);  // the start and after each of the three steps
    expectThesisEnd(thesis, lastText(run.truth));

    // the other outputs: labelled cloud, object poses, markers, the SEC
    ASSERT_GE(run.labelled.size(), 1u);
    const cv::Mat labels = rv::ros_bridge::labelsOfCloudMsg(run.labelled.entries().back().msg);
    EXPECT_GT(cv::countNonZero(labels), 1000);
    ASSERT_GE(run.poses.size(), 1u);
    EXPECT_GE(run.poses.entries().back().msg.poses.size(), 3u);  // the apples, the board (it may hide the plate)
    ASSERT_GE(run.markers.size(), 1u);
    const visualization_msgs::MarkerArray m = run.markers.entries().back().msg;
    ASSERT_GE(m.markers.size(), 2u);
    EXPECT_EQ(visualization_msgs::Marker::DELETEALL, m.markers[0].action);
    EXPECT_EQ("approach", m.markers.back().ns);
    cv::FileStorage sec(lastText(run.sec), cv::FileStorage::READ | cv::FileStorage::MEMORY);
    EXPECT_EQ(4u, sec["keyframes"].size());
    EXPECT_EQ(0, run.arm->terminate());
    EXPECT_EQ(0, run.sim->terminate());
}

TEST(Ros_ArmNode, a_disconnected_sensor_stops_the_node_with_a_reason_and_no_more_commands) {
    ros::AsyncSpinner spinner(2);
    spinner.start();
    ArmRun run("/arm_lost", {"_rate:=5", "_disconnect_after_step:=1"}, {"_input:=images", "_frame_timeout:=1.0"});
    // a depth image of the wrong encoding: logged and dropped, the node goes on
    ros::Publisher depth = run.nh.advertise<sensor_msgs::Image>("camera/depth_registered/image", 1);
    ASSERT_LT(waitFor([&] { return depth.getNumSubscribers() > 0; }, 20), 20);
    depth.publish(rv::ros_bridge::toImageMsg(cv::Mat(480, 640, CV_8UC1, cv::Scalar(9)), ros::Time::now(), "x"));
    const double seconds = run.perform("pick_and_place cutting_board plate", 60);
    std::cout << "disconnected after step 1: '" << lastText(run.status) << "' after " << seconds << " s" << std::endl;
    EXPECT_EQ("stopped: no RGB-D frame for 1.0 s", lastText(run.status)) << readText(run.armLog);
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // nothing more comes after the stop
    EXPECT_EQ(1u, run.commands.size());
    EXPECT_EQ("stopped: no RGB-D frame for 1.0 s", lastText(run.status));
    EXPECT_EQ(0, run.arm->terminate());
    EXPECT_EQ(0, run.sim->terminate());
    EXPECT_PRED_FORMAT2(testing::IsSubstring, "dropped a bad depth message", readText(run.armLog));
}

TEST(Ros_ArmSimNode, a_dropped_object_of_the_fault_file_is_picked_up_again_after_a_replan) {
    ros::AsyncSpinner spinner(2);
    spinner.start();
    const std::string goal = "pick_and_place cutting_board plate";
    // the same fault file as `arm --simulate --faults`: the object carried in step 2 falls half way
    ArmRun run("/arm_drop", {"_rate:=5", "_faults:=" + requiredEnv("RV_ARM_DATA") + "/faults_drop.yml"}, {});
    const double seconds = run.perform(goal, 120);
    std::cout << "scenario 2 with a drop in step 2: " << seconds << " s from the goal to '" << lastText(run.status)
              << "'" << std::endl;
    ASSERT_EQ("done", lastText(run.status)) << readText(run.armLog);
    const std::vector<int> plans = planAfterSteps(lastText(run.plan));
    ASSERT_GE(plans.size(), 2u) << lastText(run.plan);  // the initial plan and the replan after the drop
    EXPECT_EQ(0, plans[0]);
    EXPECT_EQ(2, plans[1]);
    // step 2's batch was cut short by the drop; at least one more batch carried the object again
    const auto batches = run.commands.entries();
    ASSERT_GE(batches.size(), 4u);
    EXPECT_EQ(rv::ros_bridge::commandsFromJson(batches[1].msg.data).action,
              rv::ros_bridge::commandsFromJson(batches[2].msg.data).action);
    expectThesisEnd(ThesisPlan(goal), lastText(run.truth));
    EXPECT_EQ(0, run.arm->terminate());
    EXPECT_EQ(0, run.sim->terminate());
    EXPECT_PRED_FORMAT2(testing::IsSubstring, "fault drop", readText(run.simLog));  // flushed at exit
}

TEST(Ros_ArmNode, a_robot_that_does_not_answer_stops_the_node_after_the_execution_timeout) {
    ros::AsyncSpinner spinner(2);
    spinner.start();
    // the simulator listens elsewhere: the commands reach no robot, no execution result comes (frames still do)
    ArmRun run("/arm_mute", {"_rate:=5", "commands:=commands_to_nobody"}, {"_execution_timeout:=1.0"});
    const double seconds = run.perform("pick_and_place cutting_board plate", 60);
    const std::string stopped =
        "stopped: no execution result for 1.0 s after the commands of step 1 (pick_and_place red_apple table)";
    std::cout << "no execution result: '" << lastText(run.status) << "' after " << seconds << " s" << std::endl;
    EXPECT_EQ(stopped, lastText(run.status)) << readText(run.armLog);
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // nothing more comes after the stop
    EXPECT_EQ(1u, run.commands.size());
    EXPECT_EQ(stopped, lastText(run.status));
    cv::FileStorage sec(lastText(run.sec), cv::FileStorage::READ | cv::FileStorage::MEMORY);
    EXPECT_EQ(1u, sec["keyframes"].size());  // the start only: step 1 was never observed
    EXPECT_EQ(0, run.arm->terminate());
    EXPECT_EQ(0, run.sim->terminate());
}

}  // namespace
}  // namespace opencv_test

CV_TEST_MAIN("", ros::init(argc, argv, "test_arm_node", ros::init_options::AnonymousName); ros::start())

// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The closed loop on rendered frames: the thesis scenarios end with the thesis plans; faults are recovered by
// replanning; impossible goals stop with a reason.
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

struct Fixture {
    cv::sec::Ontology ontology = cv::sec::Ontology::load(std::string(RV_SEC_DATA_DIR) + "/ontology.yml");
    cv::sec::SymbolicRules rules = cv::sec::SymbolicRules::load(std::string(RV_SEC_DATA_DIR) + "/rules.yml");

    SimulationResult run(int scenario, const FaultPlan& faults = FaultPlan(), bool reasoning = true, int view = 0) {
        LoopParams params;
        params.executor.reasoning = reasoning;
        SimulationOptions options;
        options.view = view;
        options.keyframes = false;
        return runSimulation(scenarioTask(scenario, RV_ARM_DATA_DIR), ontology, rules, params, faults, options);
    }
};

std::string describe(const SimulationResult& r) {
    std::string s = r.reason + "\n";
    for (const std::string& e : r.events) s += "  " + e + "\n";
    return s;
}

/** The thesis' plan of a scenario: planned on the data/sec scene (3.3.3), independent of perception. */
std::vector<std::string> thesisPlan(const Fixture& f, int scenario) {
    const char* files[] = {"scenario1_push.yml", "scenario2_pick_and_place.yml", "scenario3_pour.yml",
                           "scenario4_cut.yml"};
    const cv::sec::Scene s = cv::sec::readScene(std::string(RV_SEC_DATA_DIR) + "/" + files[scenario - 1]);
    const ArmTask task = scenarioTask(scenario, RV_ARM_DATA_DIR);
    const cv::sec::Goal goal = cv::sec::parseGoal(task.goal, s, f.ontology);
    std::vector<cv::sec::Goal> goals{goal};
    std::string why;
    if (task.symbolic) EXPECT_TRUE(f.rules.expand(s, f.ontology, goal, goals, why)) << why;
    return cv::sec::formatPlan(s, f.ontology, cv::sec::planSequence(s, f.ontology, goals).plans.at(0));
}

TEST(Arm_Loop, scenarios_reach_the_goal_with_the_thesis_plans) {
    Fixture f;
    for (int n = 1; n <= 4; ++n) {
        SCOPED_TRACE(n);
        const SimulationResult r = f.run(n);
        EXPECT_EQ(ArmLoop::DONE, r.state) << describe(r);
        EXPECT_TRUE(r.goalReached) << describe(r);
        EXPECT_EQ(0, r.collisions);
        ASSERT_FALSE(r.plans.empty());
        EXPECT_EQ(thesisPlan(f, n), cv::sec::formatPlan(r.plans[0].scene, f.ontology, r.plans[0].plan));
        EXPECT_EQ(1u, r.plans.size()) << describe(r);
    }
}

}  // namespace
}  // namespace opencv_test

namespace opencv_test {
namespace {

FaultPlan faultFile(const std::string& name) {
    return FaultPlan::load(std::string(RV_ARM_DATA_DIR) + "/" + name, scenarioTask(2, RV_ARM_DATA_DIR));
}

TEST(Arm_Loop, a_dropped_object_is_picked_up_again_after_a_replan) {
    Fixture f;
    const SimulationResult r = f.run(2, faultFile("faults_drop.yml"));
    EXPECT_TRUE(r.goalReached) << describe(r);
    ASSERT_GE(r.plans.size(), 2u);
    EXPECT_EQ(2, r.plans[1].afterStep);
    ASSERT_GE(r.cycles.size(), 2u);
    EXPECT_EQ("replanned", r.cycles[1].status);
    EXPECT_EQ(1u, r.cycles[1].faults.size());
}

TEST(Arm_Loop, a_slipping_grasp_is_seen_and_repeated) {
    Fixture f;
    const SimulationResult r = f.run(2, faultFile("faults_slip.yml"));
    EXPECT_TRUE(r.goalReached) << describe(r);
    ASSERT_GE(r.cycles.size(), 4u);
    EXPECT_EQ("replanned", r.cycles[0].status);
    EXPECT_EQ(r.cycles[0].action, r.cycles[1].action);  // the same pick and place again
}

TEST(Arm_Loop, a_missing_tool_stops_with_a_reason) {
    Fixture f;
    const FaultPlan missing =
        FaultPlan::load(std::string(RV_ARM_DATA_DIR) + "/faults_missing_knife.yml", scenarioTask(4, RV_ARM_DATA_DIR));
    const SimulationResult r = f.run(4, missing);
    EXPECT_EQ(ArmLoop::FAILED, r.state);
    EXPECT_PRED2(contains, r.reason, "knife is not seen");
    EXPECT_TRUE(r.cycles.empty());
}

TEST(Arm_Loop, a_disconnected_sensor_stops_with_the_reason_and_no_commands) {
    Fixture f;
    const SimulationResult r = f.run(2, faultFile("faults_disconnect.yml"));
    EXPECT_EQ(ArmLoop::FAILED, r.state);
    EXPECT_EQ("no RGB-D frame for 2.0 s", r.reason);
    ASSERT_EQ(1u, r.cycles.size()) << describe(r);  // step 1 ran, its frame never came
    EXPECT_EQ("stopped", r.cycles[0].status);
    EXPECT_FALSE(r.cycles[0].results.empty());
    ASSERT_EQ(1, r.frames);  // the first one; one loop iteration per frame
    ASSERT_EQ(1u, r.frameCycleMs.size());
    EXPECT_GT(r.frameCycleMs[0], 0.0);
    EXPECT_FALSE(r.goalReached);

    // before the first frame: nothing was planned or commanded
    FaultPlan before;
    Fault lost;
    lost.kind = Fault::DISCONNECT;
    lost.step = 0;
    before.faults.push_back(lost);
    const SimulationResult r0 = f.run(2, before);
    EXPECT_EQ(ArmLoop::FAILED, r0.state);
    EXPECT_EQ("no RGB-D frame for 2.0 s", r0.reason);
    EXPECT_TRUE(r0.plans.empty());
    EXPECT_EQ(0, r0.frames);
}

TEST(Arm_Loop, sensor_lost_clears_the_commands_and_rejects_a_bad_duration) {
    Fixture f;
    const ArmTask task = scenarioTask(2, RV_ARM_DATA_DIR);
    ArmLoop loop(f.ontology, f.rules, objectModels(task), task.goal, false);
    EXPECT_THROW(loop.sensorLost(-1), cv::Exception);
    EXPECT_THROW(loop.sensorLost(std::nan("")), cv::Exception);
    EXPECT_EQ(ArmLoop::NEED_FRAME, loop.state());
    loop.sensorLost(3.0);
    EXPECT_EQ(ArmLoop::FAILED, loop.state());
    EXPECT_EQ("no RGB-D frame for 3.0 s", loop.reason());
    EXPECT_TRUE(loop.commands().commands.empty());
}

TEST(Arm_Loop, execution_timeout_stops_with_the_step_and_rejects_a_bad_duration) {
    Fixture f;
    const ArmTask task = scenarioTask(2, RV_ARM_DATA_DIR);
    ArmLoop loop(f.ontology, f.rules, objectModels(task), task.goal, false);
    EXPECT_THROW(loop.executionTimedOut(1.0), cv::Exception);  // nothing was commanded yet
    const cv::secperc::RenderView view = cv::secperc::frontView(0);
    const cv::secperc::RenderedFrame r =
        cv::secperc::renderFrame(task.scene.primitives(), view, cv::secperc::DepthNoise(), 7);
    loop.feed(frameOf(r, view.camera), view);
    ASSERT_EQ(ArmLoop::EXECUTE, loop.state()) << loop.reason();
    ASSERT_FALSE(loop.commands().commands.empty());
    EXPECT_THROW(loop.executionTimedOut(-0.5), cv::Exception);
    EXPECT_THROW(loop.executionTimedOut(std::numeric_limits<double>::infinity()), cv::Exception);
    EXPECT_EQ(ArmLoop::EXECUTE, loop.state());
    loop.executionTimedOut(1.5);
    EXPECT_EQ(ArmLoop::FAILED, loop.state());
    EXPECT_EQ("no execution result for 1.5 s after the commands of step 1 (pick_and_place red_apple table)",
              loop.reason());
    EXPECT_TRUE(loop.commands().commands.empty());
    ASSERT_EQ(1u, loop.cycles().size());  // the commanded step is kept, its outcome unknown
    EXPECT_EQ("stopped", loop.cycles()[0].status);
    EXPECT_TRUE(loop.cycles()[0].results.empty());
    EXPECT_FALSE(loop.cycles()[0].commands.empty());
}

TEST(Arm_Loop, a_step_without_primitives_takes_fresh_looks_before_it_counts_as_failed) {
    // secperc's 3 cm hidden depth makes the knife in its holder solid into the holder in most frames: then no
    // approach is free and the cut has no primitives (seeded: the same frames every run)
    Fixture f;
    LoopParams params;
    params.executor.reasoningParams.hiddenDepth = 0.03;
    SimulationOptions options;
    options.keyframes = false;
    const SimulationResult r =
        runSimulation(scenarioTask(4, RV_ARM_DATA_DIR), f.ontology, f.rules, params, FaultPlan(), options);
    int withoutPrimitives = 0, executed = 0;
    for (const CycleRecord& c : r.cycles) (c.noCommands.empty() ? executed : withoutPrimitives)++;
    ASSERT_GE(withoutPrimitives, 1) << describe(r);
    // frames: the first; one observing each executed step; for a step counted without primitives `relooks` fresh
    // looks after the frame that gave none, then the look that observes it (counted as failed, no change). Without
    // the fresh looks it would be one frame per such step.
    EXPECT_LE(1 + executed + withoutPrimitives * (params.relooks + 1), r.frames) << describe(r);
}

/** The free half-angle of the first cut step of @p r (-1 if none ran). */
double cutHalfAngle(const SimulationResult& r) {
    for (const CycleRecord& c : r.cycles)
        if (c.action.rfind("cut", 0) == 0 && c.noCommands.empty()) return c.approachHalfAngleDeg;
    return -1;
}

/** Frames of @p r perceived before its first cut ran: the number of the frame that observed it (the event log
    logs that frame only) less the looks that observation took. */
int framesBeforeTheCut(const SimulationResult& r) {
    int looks = 0;
    for (const CycleRecord& c : r.cycles)
        if (c.action.rfind("cut", 0) == 0 && c.noCommands.empty()) {
            looks = c.looks;
            break;
        }
    bool cut = false;
    for (const std::string& e : r.events) {
        cut = cut || e.find(": cut ") != std::string::npos;
        if (cut && e.rfind("frame ", 0) == 0) return std::atoi(e.c_str() + 6) - looks;
    }
    return -1;
}

TEST(Arm_Loop, a_narrow_approach_cone_is_looked_at_again_before_it_is_trusted) {
    // scenario 4 seed 138 (an arm_bench run) had a first look at the knife in its holder with a 0.8 degree free
    // cone whose centre lifted the knife into the holder. Since the touching half-sphere is centred on the
    // touching face's normal (secperc) that case no longer occurs, so the rule is checked on the file's scenario
    // 4 with a threshold above the cone the first look gives: the loop takes its fresh looks of the unchanged
    // scene (the frames are seeded by their count: the same first look) and executes the widest cone seen
    Fixture f;
    SimulationOptions options;
    options.keyframes = false;
    const ArmTask task = scenarioTask(4, RV_ARM_DATA_DIR);
    LoopParams trusting;
    trusting.executor.minFreeHalfAngleDeg = 0;  // every free cone executed as seen
    const SimulationResult first = runSimulation(task, f.ontology, f.rules, trusting, FaultPlan(), options);
    const double firstCone = cutHalfAngle(first);
    ASSERT_GT(firstCone, 0) << describe(first);
    LoopParams wary;
    wary.executor.minFreeHalfAngleDeg = std::min(89.0, firstCone + 1);
    const SimulationResult r = runSimulation(task, f.ontology, f.rules, wary, FaultPlan(), options);
    EXPECT_TRUE(r.goalReached) << describe(r);
    EXPECT_EQ(0, r.collisions) << describe(r);
    EXPECT_GT(framesBeforeTheCut(r), framesBeforeTheCut(first)) << describe(r);  // fresh looks were taken
    EXPECT_GE(cutHalfAngle(r), firstCone) << describe(r);                        // the widest cone of the looks
    LoopParams bad;
    bad.executor.minFreeHalfAngleDeg = 90;
    EXPECT_PRED2(contains, cvErrorMessage([&] {
                     ArmLoop(f.ontology, f.rules, objectModels(task), task.goal, task.symbolic, bad);
                 }),
                 "minFreeHalfAngleDeg");
}

TEST(Arm_Loop, a_segment_of_no_known_colour_is_an_obstacle_for_the_approach) {
    // scenario 4, placement / view / noise seed 317 (an arm_bench run on unseen seeds): in one look the shaded top
    // of the holder is a segment of no model's colour, the holder seems to end 5 cm up, and the centre of the
    // largest free cone lifts the knife into the holder's top
    Fixture f;
    SimulationOptions options;
    options.view = 317 % 10;
    options.seed = 317;
    options.keyframes = false;
    const ArmTask task = randomPlacement(scenarioTask(4, RV_ARM_DATA_DIR), 317);
    LoopParams namedOnly;
    namedOnly.executor.unmatchedAreObstacles = false;
    namedOnly.executor.faceContacts = false;  // the face cones guard this case too: the rule alone, as it was added
    namedOnly.executor.sweptCheck = false;
    namedOnly.pixelColours = false;  // so do the pixels' own colours (the top's pixels go to the holder)
    const SimulationResult before = runSimulation(task, f.ontology, f.rules, namedOnly, FaultPlan(), options);
    ASSERT_GE(before.collisions, 1) << describe(before);  // the case still happens without the rule
    const SimulationResult r = runSimulation(task, f.ontology, f.rules, LoopParams(), FaultPlan(), options);
    EXPECT_EQ(0, r.collisions) << describe(r);
    EXPECT_TRUE(r.goalReached) << describe(r);
}

/** The bench's run of @p scenario with seed @p seed (placement, view seed mod 10, noise) and @p faults. */
SimulationResult benchRun(const Fixture& f, int scenario, uint64 seed, const FaultPlan& faults,
                          const LoopParams& params) {
    SimulationOptions options;
    options.view = (int)(seed % 10);
    options.seed = seed;
    options.keyframes = false;
    const ArmTask task = randomPlacement(scenarioTask(scenario, RV_ARM_DATA_DIR), seed);
    return runSimulation(task, f.ontology, f.rules, params, faults, options);
}

bool anyEventHas(const SimulationResult& r, const std::string& part) {
    for (const std::string& e : r.events)
        if (contains(e, part)) return true;
    return false;
}

TEST(Arm_Loop, a_degraded_frame_is_set_aside_before_the_arm_acts) {
    // scenario 2 seed 427 (an arm_bench run on unseen seeds) with heavy noise in the first frame: that frame shows
    // neither apple, and planned from it the arm grasps the board at once and hits the red apple
    Fixture f;
    FaultPlan noisy;
    noisy.faults.resize(1);
    noisy.faults[0].kind = Fault::NOISE;
    noisy.faults[0].step = 0;
    LoopParams trusting;
    trusting.degradedLooks = 0;  // every frame used as it comes
    // the board's parts of no known colour moving with it and the side contacts of its solid turn its approach
    // away from where the unseen apple happens to lie: the rule tested here alone, as it was added
    trusting.executor.solidContacts = false;
    trusting.executor.partsMoveAlong = false;
    trusting.pixelColours = false;
    const SimulationResult before = benchRun(f, 2, 427, noisy, trusting);
    ASSERT_GE(before.collisions, 1) << describe(before);  // the case still happens without the rule
    const SimulationResult r = benchRun(f, 2, 427, noisy, LoopParams());
    EXPECT_EQ(0, r.collisions) << describe(r);
    EXPECT_TRUE(r.goalReached) << describe(r);
    EXPECT_TRUE(anyEventHas(r, "frame 1: degraded")) << describe(r);
    ASSERT_FALSE(r.plans.empty());
    EXPECT_EQ(thesisPlan(f, 2), cv::sec::formatPlan(r.plans[0].scene, f.ontology, r.plans[0].plan));
}

TEST(Arm_Loop, a_hidden_push_contact_is_accepted_when_felt_and_nothing_else_is_ahead) {
    // scenario 1 seed 435: the pedestal is moved after the push; the renewed push touches it (the world says so)
    // but the contact is hidden from the fixed camera, and the monitor saw N three times and asked the human. With
    // the push aimed at the pedestal's centroid, as then (the turned push happens to make this contact visible)
    Fixture f;
    const FaultPlan displaced = FaultPlan::random(435, 1);
    ASSERT_EQ(Fault::DISPLACE, displaced.faults.at(0).kind);
    LoopParams straight;
    straight.executor.pushTurnDeg = 0;
    LoopParams seenOnly = straight;
    seenOnly.feltContactGap = 0;
    const SimulationResult before = benchRun(f, 1, 435, displaced, seenOnly);
    ASSERT_FALSE(before.goalReached) << describe(before);
    const SimulationResult r = benchRun(f, 1, 435, displaced, straight);
    EXPECT_TRUE(r.goalReached) << describe(r);
    bool felt = false;
    for (const CycleRecord& c : r.cycles) felt |= c.contactFelt;
    EXPECT_TRUE(felt) << describe(r);
}

TEST(Arm_Loop, a_push_turns_to_a_free_way_in_that_meets_the_target_first) {
    // scenario 1 seed 413: the green apple is put behind the red one after the push, the way in from behind the red
    // apple towards the pedestal's centroid is blocked in every look, and the loop asked the human
    Fixture f;
    const FaultPlan displaced = FaultPlan::random(413, 1);
    LoopParams straight;
    straight.executor.pushTurnDeg = 0;
    straight.executor.relocatePush = false;  // with it, the blocked push is relocated to the free side and reached
    const SimulationResult before = benchRun(f, 1, 413, displaced, straight);
    EXPECT_FALSE(before.goalReached) << describe(before);
    const SimulationResult r = benchRun(f, 1, 413, displaced, LoopParams());
    EXPECT_TRUE(r.goalReached) << describe(r);
}

TEST(Arm_Loop, a_push_blocked_on_every_path_becomes_a_pick_and_place_to_the_free_side) {
    // scenario 1 with the red apple put straight behind the green one (x 0.30): every push path towards the
    // pedestal, turned up to 40 degrees, meets the green apple first or misses the pedestal
    Fixture f;
    ArmTask task = scenarioTask(1, RV_ARM_DATA_DIR);
    task.scene.objects[task.scene.find("red_apple")].solid.centre = cv::Vec3d(0.30, 0.02, 0.035);
    SimulationOptions options;
    options.keyframes = false;
    LoopParams pushOnly;
    pushOnly.executor.relocatePush = false;
    const SimulationResult before = runSimulation(task, f.ontology, f.rules, pushOnly, FaultPlan(), options);
    EXPECT_FALSE(before.goalReached) << describe(before);
    const SimulationResult r = runSimulation(task, f.ontology, f.rules, LoopParams(), FaultPlan(), options);
    EXPECT_TRUE(r.goalReached) << describe(r);
    EXPECT_EQ(0, r.collisions) << describe(r);
    ASSERT_FALSE(r.cycles.empty());
    const std::vector<std::string>& c = r.cycles[0].commands;
    ASSERT_EQ(5u, c.size()) << describe(r);
    EXPECT_PRED2(contains, c[3], "place red_apple on table");
    EXPECT_PRED2(contains, c[4], "push red_apple");
    EXPECT_PRED2(contains, c[4], "towards yellow_pedestal");
}

/** A collision case from a bench run: with @p without (a rule off) the run collides, with the defaults it reaches
    the goal without collision. */
void expectTheRuleAvoidsTheCollision(const Fixture& f, int scenario, uint64 seed, const FaultPlan& faults,
                                     const LoopParams& without) {
    const SimulationResult before = benchRun(f, scenario, seed, faults, without);
    ASSERT_GE(before.collisions, 1) << describe(before);  // the case still happens without the rule
    const SimulationResult r = benchRun(f, scenario, seed, faults, LoopParams());
    EXPECT_EQ(0, r.collisions) << describe(r);
    EXPECT_TRUE(r.goalReached) << describe(r);
}

/** The same with the bench's one-fault variant of @p seed (scenario 4's three planned steps), of kind @p kind. */
void expectTheRuleAvoidsTheCollision(const Fixture& f, uint64 seed, Fault::Kind kind, const LoopParams& without) {
    const FaultPlan fault = FaultPlan::random(seed, 3);
    ASSERT_EQ(kind, fault.faults.at(0).kind);
    expectTheRuleAvoidsTheCollision(f, 4, seed, fault, without);
}

TEST(Arm_Loop, a_tool_flush_against_a_face_is_not_lifted_into_it) {
    // scenario 4 seed 403 with a drop in step 1 (an arm_bench run on unseen seeds): the knife hangs flush against
    // its holder's front face; secperc's contact normal came out sideways and the knife was lifted along
    // (0.73, 0.42, 0.54), half a centimetre into the face hidden behind it. The face's own normal forbids that.
    Fixture f;
    LoopParams oneNormal;
    oneNormal.executor.faceContacts = false;
    oneNormal.executor.solidContacts = false;  // the holder's solid forbids that way as well
    oneNormal.pixelColours = false;            // and so does the holder's face split from the knife by colour
    expectTheRuleAvoidsTheCollision(f, 403, Fault::DROP, oneNormal);
}

TEST(Arm_Loop, a_tool_is_not_lifted_into_the_hidden_face_of_the_solid_it_touches) {
    // scenario 4 seed 517 without fault (an arm_bench run on never-run seeds): after the green apple was put down
    // beside the holder, too little of the holder's face beside the knife was seen for a face cone, and the knife
    // was lifted along (0.75, 0.50, 0.44) into the face hidden behind it. The holder taken as a solid (the box of
    // its points) forbids the way towards its inside.
    Fixture f;
    LoopParams points;
    points.executor.solidContacts = false;
    points.pixelColours = false;  // the pixels' own colours avoid it as well
    expectTheRuleAvoidsTheCollision(f, 4, 517, FaultPlan(), points);
}

TEST(Arm_Loop, a_tool_moves_with_its_parts_of_no_known_colour) {
    // scenario 4 seed 415 with the noise fault after step 2 (an arm_bench tuning run): in one look the knife's lower
    // half and the holder's face behind it were one segment of no model's colour, part of the knife; the knife's
    // own points seemed 12 mm from the holder, nothing touched, and the widest cone of the looks lifted it along
    // (0.09, 0.03, 1.00) into the holder. With its parts the knife touches the holder's solid.
    Fixture f;
    LoopParams alone;
    alone.executor.partsMoveAlong = false;
    alone.pixelColours = false;               // the segment split by its pixels' colours avoids it as well
    alone.executor.believedContacts = false;  // and so does the believed contact with the holder
    expectTheRuleAvoidsTheCollision(f, 415, Fault::NOISE, alone);
}

TEST(Arm_Loop, a_tool_merged_with_its_holder_is_split_by_the_pixels_colours) {
    // scenario 4 seed 605 without fault (an arm_bench run on never-run seeds, now tuning): at the cut, segments
    // of no model's colour held about as many pixels of the holder's face as of the knife's lower half; joined to
    // the knife as its parts they put the holder's face inside the knife, nothing was free in six looks, the arm
    // asked the human. Their pixels split by their own colours, the knife is pulled away from its holder.
    Fixture f;
    LoopParams whole;
    whole.pixelColours = false;
    const SimulationResult before = benchRun(f, 4, 605, FaultPlan(), whole);
    ASSERT_FALSE(before.goalReached) << describe(before);  // the case still happens without the rule
    EXPECT_PRED2(contains, before.reason, "no free approach direction for knife");
    const SimulationResult r = benchRun(f, 4, 605, FaultPlan(), LoopParams());
    EXPECT_TRUE(r.goalReached) << describe(r);
    EXPECT_EQ(0, r.collisions) << describe(r);
}

TEST(Arm_Loop, a_believed_contact_hidden_in_a_look_still_forbids_the_way_into_the_holder) {
    // scenario 4 seed 635 with a drop in step 1 (an arm_bench tuning run): in the look before the cut the knife's
    // lower half and the holder's top were segments too small to name, the knife's points seemed to float above
    // the holder's, no contact, and the knife was lifted along (0.09, 0.03, 1.00) into the holder. The believed
    // scene has the knife touching the holder: its side contact is kept.
    Fixture f;
    LoopParams seenOnly;
    seenOnly.executor.believedContacts = false;
    expectTheRuleAvoidsTheCollision(f, 635, Fault::DROP, seenOnly);
}

TEST(Arm_Loop, repeated_collisions_stop_the_loop) {
    // the naive approach from the robot's side grasps the knife through its holder, every time
    Fixture f;
    LoopParams params;
    params.executor.reasoning = false;
    params.maxFailures = 2;
    ArmTask task = scenarioTask(4, RV_ARM_DATA_DIR);
    task.symbolic = false;
    task.goal = "cut cucumber knife";
    SimulationOptions options;
    options.keyframes = false;
    const SimulationResult r = runSimulation(task, f.ontology, f.rules, params, FaultPlan(), options);
    EXPECT_EQ(ArmLoop::FAILED, r.state) << describe(r);
    EXPECT_GE(r.collisions, 1);
    EXPECT_PRED2(contains, r.reason, "ask the human");
    EXPECT_LE((int)r.cycles.size(), 2 + 1);
}

TEST(Arm_Loop, unknown_goal_words_are_rejected_before_anything_runs) {
    Fixture f;
    const ArmTask task = scenarioTask(2, RV_ARM_DATA_DIR);
    EXPECT_PRED2(contains, cvErrorMessage([&] {
                     ArmLoop(f.ontology, f.rules, objectModels(task), "pick_and_place spoon plate", false);
                 }),
                 "spoon");
    EXPECT_PRED2(contains, cvErrorMessage([&] {
                     ArmLoop(f.ontology, f.rules, objectModels(task), "fly cutting_board plate", false);
                 }),
                 "fly");
}

TEST(Arm_Faults, bad_fault_files_are_rejected_naming_the_key) {
    const ArmTask task = scenarioTask(2, RV_ARM_DATA_DIR);
    auto error = [&](const std::string& entries) {
        return cvErrorMessage(
            [&] { FaultPlan::load(writeTempFile(".yml", "%YAML:1.0\n---\nfaults:\n" + entries), task); });
    };
    EXPECT_EQ("",
              error("  - { kind: drop, step: 2 }\n  - { kind: displace, step: 1, object: plate, x: 0.1, y: 0.1 }\n"));
    EXPECT_PRED2(contains, error("  - { kind: explode, step: 2 }\n"), "faults[0].kind': 'explode'");
    EXPECT_PRED2(contains, error("  - { kind: drop, step: 0 }\n"), "faults[0].step'");
    EXPECT_PRED2(contains, error("  - { kind: missing, object: knife }\n"), "'knife' is not an object");
    EXPECT_PRED2(contains, error("  - { kind: displace, step: 1, object: plate, x: 0.1 }\n"), "faults[0].y'");
    EXPECT_PRED2(contains, error("  - { kind: displace, step: 1, object: plate, x: 3, y: 0 }\n"), "faults[0].x'");
    EXPECT_PRED2(contains, error("  - { kind: slip, step: 1, object: plate }\n"), "faults[0].object'");
    EXPECT_EQ("", error("  - { kind: disconnect, step: 0 }\n"));
    EXPECT_PRED2(contains, error("  - { kind: disconnect, step: -1 }\n"), "faults[0].step'");
    EXPECT_PRED2(contains,
                 cvErrorMessage([&] { FaultPlan::load(writeTempFile(".yml", "%YAML:1.0\n---\nfault: []\n"), task); }),
                 "'faults'");
    const FaultPlan r = FaultPlan::random(5, 3);
    ASSERT_EQ(1u, r.faults.size());
    EXPECT_NE(Fault::MISSING, r.faults[0].kind);
    EXPECT_LE(r.faults[0].step, 3);
}

}  // namespace
}  // namespace opencv_test

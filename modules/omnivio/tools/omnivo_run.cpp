// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// omnivo_run: visual odometry (optionally fused with the IMU) on a sequence in the Multi-FoV layout.
//   omnivo_run --sequence DIR [--imu] [--method inverse|forward|frame-to-frame] [--out DIR] [--eval]
//              [--align sim3|se3|posyaw|none] [--window L] [--features N] [--frames N] [--hand-on-anchors]
//              [--absolute-vision-updates] [--imu-time-offset S|auto] [--online-time-offset] [--refine-keyframes K]
//              [--vi-init on|off]
//              [--anchor-ray exact|measured-on-refine|measured]
//              [--degrade CASE [--degrade-seed K] [--degrade-start S] [--degrade-duration S] [--degrade-rate P]]
//              [--quiet] [--force]
// Writes stamped_traj_estimate.txt (rpg format), timing.csv (stages of thesis Table 2.6), status.csv (what was
// done with each frame), segments.txt (the VO segment of each pose), cloud.ply and, with --eval, eval.json,
// segments.json and trajectory.png against the sequence's ground truth; with --imu fusion.json (the EKF's final
// camera-IMU time offset and scale).
// Exit codes: 0 success, 1 the odometry never initialised (no estimate), 2 bad input.
#include "opencv2/omnidata.hpp"
#include "opencv2/omnieval.hpp"
#include "opencv2/omnisim/flight.hpp"                // omni_sim's camera rig, the fallback without cam0/sensor.yaml
#include "opencv2/omnisim/sequence_degradation.hpp"  // --degrade: the sensor failures of issue #17
#include "opencv2/omnivio.hpp"
#include "robovision/image_output.hpp"
#include "robovision/json_writer.hpp"
#include "../../omnieval/tools/segment_report.hpp"  // segments.json, as traj_eval --segments writes it
#include "sequence_rig.hpp"                         // --imu-noise, --camera-imu and the sequence's sensor.yaml files
#include <opencv2/core/utils/filesystem.hpp>
#include <opencv2/imgcodecs.hpp>
#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>

using namespace cv;
using namespace cv::omnicam;
using namespace cv::omnieval;
using namespace cv::omnidata;
using namespace cv::omnivio;
using cv::omnisim::DegradationOptions;
using cv::omnisim::Flight;
using cv::omnisim::SequenceDegradation;
using rv::cli::BadInput;

namespace {

const char* kUsage =
    "usage: omnivo_run --sequence DIR [--imu] [--method inverse|forward|frame-to-frame] [--out DIR] [--eval]\n"
    "                  [--align sim3|se3|posyaw|none] [--window L] [--features N] [--keyframe-parallax DEG] [--frames "
    "N]\n"
    "                  [--imu-noise ideal|good|cheap|FILE] [--camera-imu FILE] [--hand-on-anchors]\n"
    "                  [--absolute-vision-updates] [--imu-time-offset S|auto] [--online-time-offset]\n"
    "                  [--vi-init on|off] [--vi-init-max-scale-sigma X]\n"
    "                  [--refine-keyframes K] [--anchor-ray exact|measured-on-refine|measured] [--quiet] [--force]\n"
    "                  [--degrade CASE [--degrade-seed K] [--degrade-start S] [--degrade-duration S]\n"
    "                   [--degrade-rate P]]\n"
    "  --imu-noise   IMU noise densities for the EKF: a preset or a EuRoC sensor.yaml (default: the sequence's\n"
    "                imu0/sensor.yaml, else the 'good' preset)\n"
    "  --camera-imu  EuRoC sensor.yaml whose T_BS is the camera-to-IMU transform (default: the sequence's\n"
    "                cam0/sensor.yaml, else omni_sim's rig)\n"
    "  --hand-on-anchors  a feature whose first frame leaves the window is re-anchored on its next observation\n"
    "                (OmniVoOptions::keepAnchors = false; the default keeps the first frame as its anchor)\n"
    "  --absolute-vision-updates  with --imu, every VO pose enters the EKF absolute in its segment with a drift\n"
    "                allowance (OmniVoOptions::relativeVisionUpdates = false; the default: relative to cloned "
    "keyframes)\n"
    "  --imu-time-offset  with --imu, seconds the IMU clock runs ahead of the camera's (subtracted from the IMU\n"
    "                stamps), or 'auto': estimated from the gyro and a vision-only pass over the first 20 s\n"
    "                (estimateImuTimeOffset, searched within +-0.1 s)\n"
    "  --online-time-offset  with --imu, the EKF estimates the (remaining) offset as a state\n"
    "                (ImuEkfOptions::estimateTimeOffset); the IMU is fed up to each frame's stamp plus the estimate\n"
    "  --vi-init     with --imu, each VO segment's scale, gravity, velocity and biases from a visual-inertial\n"
    "                alignment of its first seconds (OmniVoOptions::visualInertialInit; default: that option's)\n"
    "  --vi-init-max-scale-sigma  the alignment is used once its scale's relative sigma is below X\n"
    "                (OmniVoOptions::viInit.maxScaleSigma)\n"
    "  --refine-keyframes  vision only: free the window poses on the frame after every K-th new keyframe\n"
    "                (OmniVoOptions::refineKeyframeInterval, default 1; 0: the thesis' N + 6 problem on every frame)\n"
    "  --anchor-ray  the anchor ray of a feature whose first frame left the window: exact, or a measurement after\n"
    "                the refinement solves (measured-on-refine, default) or after every solve (measured)\n"
    "  --degrade     degrade the sensor data while running (cv::omnisim::SequenceDegradation): black, blank,\n"
    "                overexposed, lens-covered, dropped, duplicate-timestamps, nonmonotonic-timestamps, imu-gap,\n"
    "                imu-spikes, imu-saturation, clock-jump; in the window [start, start + duration) seconds of\n"
    "                the sequence clock (default 3, 2), per frame or IMU sample with probability P (default 0.2)";

struct Options {
    std::string sequence, out = "omnivo_out", method = "inverse", align;
    bool imu = false, eval = false, quiet = false, force = false, handOnAnchors = false, absoluteVisionUpdates = false;
    bool onlineTimeOffset = false;
    std::string viInit;              // "on", "off" or "" (the OmniVoOptions default)
    double viInitMaxScaleSigma = 0;  // 0: the OmniVoOptions default
    long window = -1, features = -1, frames = -1;
    double keyframeParallax = -1;
    std::string imuNoise, cameraImu;
    std::string imuTimeOffset;  // empty, a number of seconds or "auto"
    long refineKeyframes = -1;
    std::string anchorRay;
    DegradationOptions degrade;
};

Options parse(const rv::cli::Args& a) {
    Options o;
    o.sequence = a.required("--sequence");
    o.imu = a.flag("--imu");
    o.imuNoise = a.str("--imu-noise");
    o.cameraImu = a.str("--camera-imu");
    o.method = a.choice("--method", {"inverse", "forward", "frame-to-frame"}, o.method);
    o.out = a.str("--out", o.out);
    o.eval = a.flag("--eval");
    o.align = a.str("--align");
    o.window = a.integer("--window", -1, 2, kMaxWindow);
    o.features = a.integer("--features", -1, 10, 5000);
    o.frames = a.integer("--frames", -1, 1, 1000000000L);
    o.keyframeParallax = a.real("--keyframe-parallax", -1, 1e-6, 30);
    o.handOnAnchors = a.flag("--hand-on-anchors");
    o.absoluteVisionUpdates = a.flag("--absolute-vision-updates");
    o.imuTimeOffset = a.str("--imu-time-offset");
    o.onlineTimeOffset = a.flag("--online-time-offset");
    o.viInit = a.has("--vi-init") ? a.choice("--vi-init", {"on", "off"}, "on") : "";
    if (!o.viInit.empty() && !o.imu) throw BadInput{"--vi-init needs --imu"};
    o.viInitMaxScaleSigma = a.real("--vi-init-max-scale-sigma", 0, 1e-6, 10);
    if (o.onlineTimeOffset && !o.imu) throw BadInput{"--online-time-offset needs --imu"};
    o.refineKeyframes = a.integer("--refine-keyframes", -1, 0, 1000);
    o.anchorRay = a.choice("--anchor-ray", {"exact", "measured-on-refine", "measured"}, "");
    o.quiet = a.flag("--quiet");
    o.force = a.flag("--force");
    try {
        o.degrade.kind = cv::omnisim::parseDegradationCase(a.str("--degrade", "none"));
    } catch (const cv::Exception& e) {
        throw BadInput{"--degrade: " + e.err};
    }
    o.degrade.seed = (uint64)a.integer("--degrade-seed", 0, 0, 1000000000L);
    o.degrade.start = a.real("--degrade-start", o.degrade.start, 0, 1e9);
    o.degrade.duration = a.real("--degrade-duration", o.degrade.duration, 1e-6, 1e9);
    o.degrade.rate = a.real("--degrade-rate", o.degrade.rate, 1e-9, 1);
    if (!o.imuTimeOffset.empty()) {
        if (!o.imu) throw BadInput{"--imu-time-offset needs --imu"};
        if (o.imuTimeOffset != "auto") {
            char* end = nullptr;
            const double s = std::strtod(o.imuTimeOffset.c_str(), &end);
            if (end == o.imuTimeOffset.c_str() || *end != '\0' || !(std::abs(s) <= 1))
                throw BadInput{"--imu-time-offset must be 'auto' or seconds within [-1, 1], got '" + o.imuTimeOffset +
                               "'"};
        }
    }
    if (o.align.empty()) o.align = o.imu ? "se3" : "sim3";
    parseAlignment(o.align);  // throws a cv::Exception naming the value
    return o;
}

OmniVoOptions voOptions(const Options& o) {
    OmniVoOptions v;
    if (o.method == "frame-to-frame")
        v.method = VoMethod::FRAME_TO_FRAME;
    else
        v.window.method = parseMotionMethod(o.method);
    if (o.window > 0) {
        v.window.windowLength = (int)o.window;
        v.window.minObservations = std::min(v.window.minObservations, v.window.windowLength);
    }
    if (o.features > 0) v.tracker.maxFeatures = (int)o.features;
    if (o.keyframeParallax > 0) v.keyframeParallaxDeg = o.keyframeParallax;
    if (o.handOnAnchors) v.keepAnchors = false;
    if (o.absoluteVisionUpdates) v.relativeVisionUpdates = false;
    if (o.onlineTimeOffset) v.ekf.estimateTimeOffset = true;
    if (!o.viInit.empty()) v.visualInertialInit = o.viInit == "on";
    if (o.viInitMaxScaleSigma > 0) v.viInit.maxScaleSigma = o.viInitMaxScaleSigma;
    if (o.refineKeyframes >= 0) v.refineKeyframeInterval = (int)o.refineKeyframes;
    if (o.anchorRay == "exact") v.window.anchorRay = AnchorRay::EXACT;
    if (o.anchorRay == "measured-on-refine") v.window.anchorRay = AnchorRay::MEASURED_ON_REFINE;
    if (o.anchorRay == "measured") v.window.anchorRay = AnchorRay::MEASURED;
    v.useImu = o.imu;
    return v;
}

/** The EKF's IMU noise and camera-to-IMU transform: command line, else the sequence's sensor.yaml files, else
omni_sim's defaults (said on stderr, since a real rig needs its own). */
void setRig(const Options& o, const OmniSequence& seq, OmniVoOptions& v) {
    const rv::omnitools::SequenceRig found = rv::omnitools::setSequenceRig(o.imuNoise, o.cameraImu, seq, v);
    if (!found.noiseFound && o.imu)
        std::cerr << "omnivo_run: no imu0/sensor.yaml and no --imu-noise: using the 'good' IMU preset\n";
    if (!found.transformFound) {
        if (o.imu) std::cerr << "omnivo_run: no cam0/sensor.yaml and no --camera-imu: using omni_sim's camera rig\n";
        Flight::cameraToBody(v.ekf.R_BC, v.ekf.t_BC);
    }
}

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, (size_t)std::ceil(p / 100.0 * v.size()) - (p > 0 ? 1 : 0))];
}

/** A CSV field: quoted when it holds a comma or a quote (the event messages have commas). */
std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

/** The frame's event types (voEventTypeName) joined by ';', for status.csv. */
std::string eventTypes(const VoFrameResult& r) {
    std::string names;
    for (const VoEvent& e : r.events) names += (names.empty() ? "" : ";") + voEventTypeName(e.type);
    return names;
}

/** segments.json: each VO segment aligned on its own (--align), and a line per segment on stdout. */
void writeSegmentEval(const Options& o, const Trajectory& gt, const Trajectory& estimate,
                      const std::vector<SegmentLabel>& labels) {
    const std::vector<SegmentErrors> segs = evaluateSegments(gt, estimate, labels, parseAlignment(o.align));
    for (const SegmentErrors& s : segs) std::printf("%s\n", rv::omnitools::segmentSummary(s).c_str());
    rv::cli::writeFileAtomic(utils::fs::join(o.out, "segments.json"),
                             rv::omnitools::segmentErrorsJson(o.align, segs) + "\n");
}

/** Camera poses of a vision-only pass over the first `seconds` of the sequence (for the time-offset estimate). */
Trajectory visionOnlyPoses(const OmniSequence& seq, OmniVoOptions v, double seconds) {
    v.useImu = false;
    OmniVisualOdometry vo(*seq.camera, v, seq.mask);
    Trajectory poses;
    for (size_t i = 0; i < seq.frames.size() && seq.frames[i].t - seq.frames.front().t <= seconds; ++i) {
        const VoFrameResult& r = vo.feedImage(seq.frames[i].t, seq.image(i));
        if (r.poseValid && r.state == VoState::TRACKING) poses.push_back(r.pose);
    }
    return poses;
}

/** Applies --imu-time-offset to the IMU stamps; returns the offset used (s). */
double correctImuClock(const Options& o, const OmniSequence& seq, const OmniVoOptions& v, std::vector<ImuSample>& imu) {
    if (o.imuTimeOffset.empty()) return 0;
    double offset = 0;
    if (o.imuTimeOffset == "auto") {
        const Trajectory poses = visionOnlyPoses(seq, v, 20.0);
        const ImuTimeOffset e = estimateImuTimeOffset(poses, imu, v.ekf.R_BC, 0.1);
        std::fprintf(stderr,
                     "omnivo_run: IMU time offset %.2f ms (from %d intervals of %zu vision-only poses; rate "
                     "residual %.3f rad/s, camera rate RMS %.3f rad/s)\n",
                     1e3 * e.offset, e.intervals, poses.size(), e.residualRms, e.rotationRateRms);
        offset = e.offset;
    } else {
        offset = std::strtod(o.imuTimeOffset.c_str(), nullptr);
    }
    for (ImuSample& s : imu) s.t -= offset;
    return offset;
}

/** fusion.json and a stdout line: the EKF's camera-IMU time offset (the --imu-time-offset correction plus the
    online state) and scale at the end. */
void writeFusionSummary(const Options& o, const ImuEkf& ekf, double clockCorrection) {
    const double total = clockCorrection + ekf.timeOffset();
    std::printf("imu time offset: %.3f ms (%s%s, sigma %.3f ms), scale %.6g\n", 1e3 * total,
                o.onlineTimeOffset ? "EKF state" : "fixed",
                o.imuTimeOffset.empty() ? "" : format(" + clock correction %.3f ms", 1e3 * clockCorrection).c_str(),
                1e3 * ekf.timeOffsetSigma(), ekf.hasVisionFrame() ? ekf.state().scale : 1.0);
    rv::JsonWriter js;
    js.beginObject();
    js.key("online_time_offset").value(o.onlineTimeOffset);
    js.key("vi_init").value(o.viInit.empty() ? std::string("default") : o.viInit);
    js.key("time_offset_s").value(total, 9);
    js.key("time_offset_state_s").value(ekf.timeOffset(), 9);
    js.key("time_offset_sigma_s").value(ekf.timeOffsetSigma(), 9);
    js.key("clock_correction_s").value(clockCorrection, 9);
    js.key("ekf_initialized").value(ekf.isInitialized());
    js.key("scale").value(ekf.hasVisionFrame() ? ekf.state().scale : 1.0);
    js.endObject();
    rv::cli::writeFileAtomic(utils::fs::join(o.out, "fusion.json"), js.str() + "\n");
}

int run(const Options& o) {
    const OmniSequence seq = OmniSequence::open(o.sequence);
    if (!seq.camera) throw BadInput{"sequence '" + o.sequence + "' has no info/intrinsics.txt (the calibration)"};
    if (!seq.layoutNote.empty()) std::cerr << "omnivo_run: " << seq.layoutNote << "\n";
    if (o.imu && seq.imuCsv.empty()) throw BadInput{"--imu: sequence '" + o.sequence + "' has no imu0/data.csv"};
    if (seq.frames.empty() || seq.frames.front().image.empty())
        throw BadInput{"sequence '" + o.sequence + "' lists no images (info/images.txt)"};
    if (o.eval && seq.groundTruth().size() < 3) throw BadInput{"--eval: the sequence has no ground truth"};
    std::vector<ImuSample> imu = o.imu ? readImuCsv(seq.imuCsv) : std::vector<ImuSample>();
    OmniVoOptions vopt = voOptions(o);
    setRig(o, seq, vopt);  // before the output folder: a bad rig file creates nothing
    setNumThreads(1);      // the odometry is single-threaded by design (one core of the target)
    const double imuOffset = correctImuClock(o, seq, vopt, imu);  // likewise: an offset it cannot estimate
    rv::cli::prepareOutputDir("--out", o.out, o.force, {o.sequence});

    OmniVisualOdometry vo(*seq.camera, vopt, seq.mask);
    const size_t n = o.frames > 0 ? std::min(seq.frames.size(), (size_t)o.frames) : seq.frames.size();
    const SequenceDegradation degradation(o.degrade);
    std::vector<double> originalTimes;
    for (const SequenceFrame& f : seq.frames) originalTimes.push_back(f.t);
    const std::vector<double> frameTimes = degradation.frameTimes(originalTimes);
    if (o.imu) imu = degradation.imu(imu);
    Trajectory estimate;
    std::vector<SegmentLabel> segments;  // of each pose of the estimate
    std::ostringstream timing, status;   // written with the other results at the end, atomically
    timing << "frame,t,state,tracks,in_window,outliers,rms_px,scale,features_ms,flow_ms,motion_ms,depth_ms,fusion_ms,"
              "total_ms,event\n";
    status << "frame,t,status,segment,pose_valid,event_types,events\n";
    std::vector<double> totals;
    size_t imuNext = 0, tracked = 0, lost = 0, done = 0;
    rv::cli::stopOnSignals();  // Ctrl-C: the results of the frames done so far are written, exit 130
    for (size_t i = 0; i < n && !rv::cli::stopRequested(); ++i, ++done) {
        if (!degradation.keepFrame((int)i, originalTimes[i])) continue;
        const double t = frameTimes[i];
        // The frame shows the IMU-clock time t + offset: with a positive offset the IMU up to there first, so
        // the EKF does not extrapolate its pose to the frame (ImuEkf::updateVisionPose).
        const double imuUntil = t + std::max(0.0, vo.ekf().timeOffset());
        for (; imuNext < imu.size() && imu[imuNext].t <= imuUntil; ++imuNext)
            vo.feedImu(imu[imuNext].t, imu[imuNext].gyro, imu[imuNext].acc);
        Mat image = seq.image(i);
        degradation.degradeImage((int)i, originalTimes[i], image);
        const VoFrameResult& r = vo.feedImage(t, image);
        const size_t posesBefore = estimate.size();
        appendFramePoses(r, estimate);
        for (size_t k = posesBefore; k < estimate.size(); ++k)
            segments.push_back(SegmentLabel{estimate[k].t, r.segment});
        status << format("%lld,%.6f,%s,%d,%d,%s,", (long long)r.frame, t, voTrackingStatusName(r.status).c_str(),
                         r.segment, r.poseValid ? 1 : 0, eventTypes(r).c_str())
               << csvField(r.eventText()) << "\n";
        tracked += r.state == VoState::TRACKING;
        lost += r.state == VoState::LOST;
        totals.push_back(r.timing.totalMs);
        timing << format("%lld,%.6f,%s,%d,%d,%d,%.3f,%.6g,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,", (long long)r.frame, t,
                         voStateName(r.state).c_str(), r.tracks, r.inWindow, r.outliers, r.rmsPx, r.scale,
                         r.timing.featuresMs, r.timing.flowMs, r.timing.motionMs, r.timing.depthMs, r.timing.fusionMs,
                         r.timing.totalMs)
               << csvField(r.eventText()) << "\n";
        if (!o.quiet && (i % 50 == 0 || i + 1 == n))
            std::fprintf(stderr, "\romnivo_run: frame %zu/%zu  %-12s tracks %3d  %.2f ms   ", i + 1, n,
                         voStateName(r.state).c_str(), r.tracks, r.timing.totalMs);
    }
    if (!o.quiet) std::fprintf(stderr, "\n");
    const std::string trajPath = utils::fs::join(o.out, "stamped_traj_estimate.txt");
    rv::cli::writeFileAtomic(utils::fs::join(o.out, "timing.csv"), timing.str());
    rv::cli::writeFileAtomic(utils::fs::join(o.out, "status.csv"), status.str());
    rv::cli::writeViaAtomic(utils::fs::join(o.out, "cloud.ply"),
                            [&](const std::string& tmp) { vo.cloud().writePly(tmp); });
    double mean = 0;
    for (double x : totals) mean += x / totals.size();
    std::printf("frames %zu, tracking %zu, lost %zu, poses %zu, cloud %d points\n", done, tracked, lost,
                estimate.size(), vo.cloud().size());
    std::printf("time per frame: mean %.2f ms, p99 %.2f ms, max %.2f ms\n", mean, percentile(totals, 99),
                percentile(totals, 100));
    if (o.imu) writeFusionSummary(o, vo.ekf(), imuOffset);
    if (estimate.empty()) {
        std::cerr << "omnivo_run: the odometry never initialised: no trajectory written\n";
        return rv::cli::kNoResult;
    }
    rv::cli::writeViaAtomic(utils::fs::join(o.out, "segments.txt"),
                            [&](const std::string& tmp) { writeSegmentLabels(tmp, segments); });
    const std::string header =
        format("omnivo_run --method %s%s%s", o.method.c_str(), o.imu ? " --imu" : "",
               o.imuTimeOffset.empty() ? "" : format(" (IMU clock corrected by %.6f s)", imuOffset).c_str());
    rv::cli::writeViaAtomic(trajPath, [&](const std::string& tmp) { writeTrajectory(tmp, estimate, header); });
    if (o.eval) {
        const TrajectoryErrors e = evaluateTrajectory(seq.groundTruth(), estimate, parseAlignment(o.align));
        rv::cli::writeFileAtomic(utils::fs::join(o.out, "eval.json"), toJson(e, 2) + "\n");
        rv::cli::writeImageAtomic(utils::fs::join(o.out, "trajectory.png"),
                                  plotTrajectories({e}, {o.method + (o.imu ? "+imu" : "")}));
        std::printf("eval (%s): ATE %.4f m, final displacement %.4f m (%.3f %% of %.2f m), scale error %+.4f\n",
                    o.align.c_str(), e.ate_rmse_m, e.final_displacement_m,
                    100 * e.final_displacement_m / e.path_length_m, e.path_length_m, e.scale_error);
        writeSegmentEval(o, seq.groundTruth(), estimate, segments);
    }
    if (done < n) {
        std::fprintf(stderr, "omnivo_run: interrupted after %zu of %zu frames (their results are written)\n", done, n);
        return rv::cli::kInterrupted;
    }
    return rv::cli::kOk;
}

}  // namespace

int main(int argc, char** argv) {
    return rv::cli::runMain("omnivo_run", [&] {
        const rv::cli::Args args = rv::cli::Args::fromNames(
            argc, argv,
            {"--sequence",        "--imu-noise",        "--camera-imu",   "--method",  "--out",
             "--align",           "--window",           "--features",     "--frames",  "--keyframe-parallax",
             "--imu-time-offset", "--refine-keyframes", "--anchor-ray",   "--degrade", "--degrade-seed",
             "--degrade-start",   "--degrade-duration", "--degrade-rate", "--vi-init", "--vi-init-max-scale-sigma"},
            {"--imu", "--eval", "--hand-on-anchors", "--absolute-vision-updates", "--online-time-offset", "--quiet",
             "--force"});
        if (args.helpRequested()) {
            std::cout << kUsage << "\n";
            return int(rv::cli::kOk);
        }
        return run(parse(args));
    });
}

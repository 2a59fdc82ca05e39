// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// omni_degrade: writes a degraded copy of a sequence in the Multi-FoV layout (issue #17), rendered or recorded.
//   omni_degrade --in SEQ --out DIR --case CASE [--seed K] [--start S] [--duration S] [--rate P] [--force]
// Cases: black, blank, overexposed, lens-covered, dropped, imu-gap, imu-spikes, imu-saturation, clock-jump
// (cv::omnisim::SequenceDegradation). duplicate-timestamps and nonmonotonic-timestamps are refused: the layout's
// reader rejects such files; omnivo_run --degrade applies them while running. Exit codes: 0 success, 2 bad input.
#include "opencv2/omnidata.hpp"
#include "opencv2/omnisim/sequence_degradation.hpp"
#include "robovision/cli.hpp"
#include <opencv2/core/utils/filesystem.hpp>
#include <opencv2/imgcodecs.hpp>
#include <fstream>
#include <iostream>
#include <iterator>

using namespace cv;
using namespace cv::omnidata;
using namespace cv::omnisim;
using rv::cli::BadInput;

namespace {

const char* kUsage =
    "usage: omni_degrade --in SEQ --out DIR --case CASE [--seed K] [--start S] [--duration S] [--rate P] [--force]\n"
    "  CASE: black, blank, overexposed, lens-covered, dropped (camera), imu-gap, imu-spikes, imu-saturation,\n"
    "        clock-jump (IMU); acting on [start, start + duration) seconds of the sequence clock (default 3, 2),\n"
    "        per frame or IMU sample with probability P (default 0.2); deterministic from --seed (default 0)\n"
    "  duplicate-timestamps and nonmonotonic-timestamps cannot be stored (the Multi-FoV reader rejects them):\n"
    "        use omnivo_run --degrade CASE on the clean sequence";

struct Options {
    std::string in, out;
    DegradationOptions degrade;
    bool force = false;
};

Options parse(const rv::cli::Args& a) {
    Options o;
    o.in = a.required("--in");
    o.out = a.required("--out");
    try {
        o.degrade.kind = parseDegradationCase(a.required("--case"));
    } catch (const cv::Exception& e) {
        throw BadInput{"--case: " + e.err};
    }
    o.degrade.seed = (uint64)a.integer("--seed", 0, 0, 1000000000L);
    o.degrade.start = a.real("--start", o.degrade.start, 0, 1e9);
    o.degrade.duration = a.real("--duration", o.degrade.duration, 1e-6, 1e9);
    o.degrade.rate = a.real("--rate", o.degrade.rate, 1e-9, 1);
    o.force = a.flag("--force");
    if (SequenceDegradation(o.degrade).breaksTimestampOrder())
        throw BadInput{"--case " + degradationCaseName(o.degrade.kind) +
                       ": a sequence folder cannot hold timestamps that do not increase; use omnivo_run --degrade"};
    return o;
}

std::string readWhole(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw BadInput{"cannot read '" + path + "'"};
    return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

/** Copies the files the degradation does not touch (calibration, mask, rig), if the input has them. */
void copyUnchanged(const std::string& in, SequenceWriter& writer) {
    for (const char* f : {"calib_results.txt", "info/intrinsics.txt", "info/mask.png", "info/camera.yml",
                          "imu0/sensor.yaml", "cam0/sensor.yaml", "summary.json"}) {
        const std::string src = utils::fs::join(in, f);
        if (!utils::fs::exists(src)) continue;
        utils::fs::createDirectories(utils::fs::getParent(writer.path(f)));
        rv::cli::writeFileAtomic(writer.path(f), readWhole(src));
    }
}

int run(const Options& o) {
    const OmniSequence seq = OmniSequence::open(o.in);
    if (seq.frames.empty() || seq.frames.front().image.empty())
        throw BadInput{"sequence '" + o.in + "' lists no images (info/images.txt)"};
    const std::vector<ImuSample> imu = seq.imuCsv.empty() ? std::vector<ImuSample>() : readImuCsv(seq.imuCsv);
    rv::cli::prepareOutputDir("--out", o.out, o.force, {o.in});
    const SequenceDegradation degradation(o.degrade);
    SequenceWriter writer(o.out);
    copyUnchanged(seq.folder, writer);
    int written = 0, degraded = 0;
    for (size_t i = 0; i < seq.frames.size(); ++i) {
        const SequenceFrame& f = seq.frames[i];
        // The layout's writer stores a ground-truth pose per frame; inventing one would be a wrong answer.
        if (!f.hasPose) throw BadInput{format("frame %d of '%s' has no ground-truth pose", f.id, o.in.c_str())};
        if (!degradation.keepFrame((int)i, f.t)) continue;
        Mat image = seq.image(i, IMREAD_UNCHANGED);
        degraded += degradation.degradeImage((int)i, f.t, image);
        writer.addFrame(f.id, f.t, f.pose, image);
        ++written;
    }
    writer.finish();
    if (!imu.empty()) {
        utils::fs::createDirectories(writer.path("imu0"));
        writeImuCsv(writer.path("imu0/data.csv"), degradation.imu(imu));
    }
    std::printf("omni_degrade: %s: wrote %d of %zu frames (%d degraded images) to %s\n",
                degradationCaseName(o.degrade.kind).c_str(), written, seq.frames.size(), degraded, o.out.c_str());
    return rv::cli::kOk;
}

}  // namespace

int main(int argc, char** argv) {
    return rv::cli::runMain("omni_degrade", [&] {
        const rv::cli::Args args = rv::cli::Args::fromNames(
            argc, argv, {"--in", "--out", "--case", "--seed", "--start", "--duration", "--rate"}, {"--force"});
        if (args.helpRequested()) {
            std::cout << kUsage << "\n";
            return int(rv::cli::kOk);
        }
        return run(parse(args));
    });
}

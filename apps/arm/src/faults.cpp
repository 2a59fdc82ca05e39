// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Fault files and random faults (see faults.hpp).
#include "arm/faults.hpp"

#include "robovision/apps/config_reader.hpp"

#include <sstream>

namespace rv {
namespace arm {

namespace {

const char* kKinds[] = {"drop", "displace", "slip", "missing", "noise", "disconnect"};
const int kKindCount = 6;

Fault readFault(const rv::apps::ConfigReader& entry, const ArmTask& task) {
    Fault f;
    const std::string kind = entry.text("kind");
    int k = 0;
    while (k < kKindCount && kind != kKinds[k]) ++k;
    if (k == kKindCount) entry.fail("kind", "'" + kind + "' is not drop, displace, slip, missing, noise or disconnect");
    f.kind = (Fault::Kind)k;
    const bool needsObject = f.kind == Fault::DISPLACE || f.kind == Fault::MISSING;
    const int first = f.kind == Fault::NOISE || f.kind == Fault::DISCONNECT ? 0 : 1;
    f.step = f.kind == Fault::MISSING ? 0 : entry.integer("step", first, 50);
    if (needsObject) {
        f.object = entry.text("object");
        const int i = task.scene.find(f.object);
        if (i <= 0 || task.scene.objects[i].hand)
            entry.fail("object", "'" + f.object + "' is not an object of the world");
    } else if (entry.has("object")) {
        entry.fail("object", "only displace and missing take an object");
    }
    if (entry.has("x") != entry.has("y")) entry.fail(entry.has("x") ? "y" : "x", "missing (give both x and y)");
    if (entry.has("x")) {
        if (f.kind != Fault::DISPLACE) entry.fail("x", "only displace takes a place");
        f.hasPlace = true;
        f.place = cv::Vec2d(entry.real("x", -0.55, 0.55), entry.real("y", -0.35, 0.35));
    }
    return f;
}

}  // namespace

std::string faultName(Fault::Kind kind) { return kKinds[(int)kind]; }

std::string describeFault(const Fault& f) {
    std::ostringstream s;
    s << faultName(f.kind);
    switch (f.kind) {
        case Fault::DROP:
            s << ": the object carried in step " << f.step << " falls half way";
            break;
        case Fault::DISPLACE:
            s << ": someone moves " << (f.object.empty() ? std::string("an object") : f.object) << " after step "
              << f.step;
            if (f.hasPlace) s << " to (" << f.place[0] << ", " << f.place[1] << ")";
            break;
        case Fault::SLIP:
            s << ": the grasp of step " << f.step << " slips";
            break;
        case Fault::MISSING:
            s << ": " << f.object << " is taken away before the start";
            break;
        case Fault::NOISE:
            s << ": heavy sensor noise in the first frame after step " << f.step;
            break;
        default:
            s << ": no RGB-D frame arrives after step " << f.step;
            break;
    }
    return s.str();
}

FaultPlan FaultPlan::load(const std::string& file, const ArmTask& task) {
    const rv::apps::ConfigReader cfg = rv::apps::ConfigReader::open(file);
    const cv::FileNode list = cfg.node()["faults"];
    if (!list.isSeq()) cfg.fail("faults", "expected a list of faults");
    FaultPlan plan;
    for (int i = 0; i < (int)list.size(); ++i) plan.faults.push_back(readFault(cfg.element("faults", i), task));
    return plan;
}

FaultPlan FaultPlan::random(uint64 seed, int steps) {
    CV_CheckGE(steps, 1, "FaultPlan::random: steps");
    cv::RNG rng(seed * 0x2545F4914F6CDD1DULL + 3);
    const Fault::Kind kinds[] = {Fault::DROP, Fault::DISPLACE, Fault::SLIP, Fault::NOISE};
    Fault f;
    f.kind = kinds[rng.uniform(0, 4)];
    f.step = f.kind == Fault::NOISE ? rng.uniform(0, steps) : rng.uniform(1, steps + 1);
    FaultPlan plan;
    plan.faults.push_back(f);
    return plan;
}

std::vector<Fault> FaultPlan::at(Fault::Kind kind, int step) const {
    std::vector<Fault> out;
    for (const Fault& f : faults)
        if (f.kind == kind && f.step == step) out.push_back(f);
    return out;
}

cv::secperc::DepthNoise heavyNoise() {
    cv::secperc::DepthNoise n;
    n.sigma0 *= 12;
    n.sigma2 *= 12;
    n.dropoutRate = 0.25;
    n.colourSigma = 40;
    return n;
}

}  // namespace arm
}  // namespace rv

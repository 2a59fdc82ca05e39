// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Faults made to happen in the world (see fault_injector.hpp).
#include "arm/fault_injector.hpp"
#include "robovision/random_draws.hpp"

namespace rv {
namespace arm {

namespace {

/** A random place on the table at least 4 cm from every other object (for a DISPLACE fault without one). */
cv::Vec2d randomFreePlace(const ArmWorld& world, int object, cv::RNG& rng) {
    const cv::secperc::TabletopScene& s = world.scene();
    const double r = footprintRadius(s.objects[object].solid);
    for (int attempt = 0; attempt < 500; ++attempt) {
        const cv::Vec2d c = rv::uniformVec(rng, cv::Vec2d(-0.3, -0.15), cv::Vec2d(0.3, 0.2));
        bool free = true;
        for (int i = 1; i < (int)s.objects.size() && free; ++i) {
            const cv::secperc::SceneObject& o = s.objects[i];
            if (i == object || o.hand || !o.solid.visible) continue;
            free = std::hypot(o.solid.centre[0] - c[0], o.solid.centre[1] - c[1]) > r + footprintRadius(o.solid) + 0.04;
        }
        if (free) return c;
    }
    const cv::Vec3d c = s.objects[object].solid.centre;
    return cv::Vec2d(c[0], c[1]);
}

/** A visible object that is neither the support nor the hand, at random. */
int randomObject(const ArmWorld& world, cv::RNG& rng) {
    std::vector<int> candidates;
    for (int i = 1; i < (int)world.scene().objects.size(); ++i)
        if (!world.scene().objects[i].hand && world.scene().objects[i].solid.visible) candidates.push_back(i);
    return candidates[rng.uniform(0, (int)candidates.size())];
}

}  // namespace

FaultInjector::FaultInjector(ArmWorld& world, const FaultPlan& plan, uint64 seed, const Fired& fired)
    : world_(world), plan_(plan), rng_(seed * 6364136223846793005ULL + 1), fired_(fired) {
    for (const Fault& f : plan_.faults)
        if (f.kind == Fault::MISSING) {
            world_.remove(world_.require(f.object));
            fire(f);
        }
}

void FaultInjector::fire(const Fault& f) {
    if (fired_) fired_(f);
}

cv::secperc::DepthNoise FaultInjector::frameNoise(int executedSteps, const cv::secperc::DepthNoise& normal) {
    const std::vector<Fault> noisy = plan_.at(Fault::NOISE, executedSteps);
    if (noisy.empty() || noiseFired_[executedSteps]) return normal;
    noiseFired_[executedSteps] = true;
    for (const Fault& f : noisy) fire(f);
    return heavyNoise();
}

bool FaultInjector::disconnected(int executedSteps) {
    for (const Fault& f : plan_.faults)
        if (f.kind == Fault::DISCONNECT && f.step <= executedSteps) {
            if (!disconnectFired_) fire(f);
            disconnectFired_ = true;
            return true;
        }
    return false;
}

void FaultInjector::displace(Fault f) {
    const int object = f.object.empty() ? randomObject(world_, rng_) : world_.require(f.object);
    f.object = world_.scene().objects[object].name;
    if (!f.hasPlace) {
        f.place = randomFreePlace(world_, object, rng_);
        f.hasPlace = true;
    }
    world_.displace(object, f.place);
    fire(f);
}

std::vector<PrimitiveResult> FaultInjector::execute(int step, const std::vector<PrimitiveCommand>& commands,
                                                    const Executed& executed) {
    for (const Fault& f : plan_.at(Fault::SLIP, step)) {
        world_.slipNextGrasp();
        fire(f);
    }
    const std::vector<Fault> drops = plan_.at(Fault::DROP, step);
    std::vector<PrimitiveResult> results;
    for (const PrimitiveCommand& c : commands) {
        if (c.kind == PrimitiveCommand::MOVE && world_.holding() >= 0 && !drops.empty()) {
            // half way along the transfer the object falls: the gripper feels it, so the step reports it (a
            // collision on the way there comes first)
            const cv::Vec3d from = world_.scene().objects[world_.holding()].solid.centre;
            const cv::Vec3d half = 0.5 * (from + c.target);
            const PrimitiveResult r = world_.move(cv::Vec3d(half[0], half[1], c.at[2]), c.at[2]);
            if (!r.ok) {
                results.push_back(r);
                if (executed) executed(c, r);
                break;
            }
            world_.dropHeld();
            fire(drops.front());
            results.push_back(PrimitiveResult::failure("the object fell from the gripper while it was carried"));
            break;
        }
        const PrimitiveResult r = executeCommand(world_, c);
        results.push_back(r);
        if (executed) executed(c, r);
        if (!r.ok) break;
    }
    for (const Fault& f : plan_.at(Fault::DISPLACE, step)) displace(f);
    return results;
}

}  // namespace arm
}  // namespace rv

// The planner on fuzzed scenes: for a scene that parses, a bounded plan search (node budget 2000, three
// actions) for a goal picked from the input's hash; only cv::Exception may come out, and a plan that is found
// must replay step by step through predictScenes.
#include "fuzz_util.hpp"

#include <opencv2/sec.hpp>

#include <functional>

namespace {

const cv::sec::Ontology& shippedOntology() {
    static const cv::sec::Ontology ontology = cv::sec::Ontology::load(RV_FUZZ_DATA_DIR "/sec/ontology.yml");
    return ontology;
}

void planGoalPickedBy(size_t hash, const cv::sec::Scene& scene, const cv::sec::Ontology& ontology) {
    if (scene.size() == 0) return;
    cv::sec::Goal goal;
    goal.action = (int)(hash % ontology.actions().size());
    const cv::sec::ActionDefinition& action = ontology.actions()[goal.action];
    goal.roles.main = (int)((hash / 101) % scene.size());
    if (action.needsSecondary) goal.roles.secondary = (int)((hash / 10007) % scene.size());
    if (action.needsPrimary) goal.roles.primary = (int)((hash / 1000003) % scene.size());
    cv::sec::PlannerOptions options;
    options.maxNodes = 2000;
    options.maxLength = 3;
    const cv::sec::PlanResult r = cv::sec::planSec(scene, ontology, goal, options);
    if (r.found() && cv::sec::predictScenes(scene, ontology, r.plans[0]).size() != r.plans[0].steps.size())
        rvfuzz::fail("plan replay", cv::sec::formatScene(scene));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text = rvfuzz::asText(data, size);
    return rvfuzz::expectOnlyCvErrors([&] {
        const cv::sec::Scene scene = cv::sec::parseScene(text, "fuzz");
        planGoalPickedBy(std::hash<std::string>()(text), scene, shippedOntology());
    });
}

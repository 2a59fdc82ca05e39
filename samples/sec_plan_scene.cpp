// Sample: plan a manipulation from a scene file with cv::sec (semantic event chains, thesis 3.2.6).
//   sec_plan_scene --scene=data/sec/scenario2_pick_and_place.yml --goal="pick_and_place red_apple plate"
//                  [--ontology=data/sec/ontology.yml] [--max-length=5]
// Prints the best plan, one step per line, and each step's predicted scene. The full tool (affordance, all
// plans, the symbolic layer, PDDL, drawings, JSON) is modules/sec/tools/sec.
#include <opencv2/core.hpp>
#include <opencv2/sec.hpp>
#include <iostream>

int main(int argc, char** argv) {
    const cv::String keys =
        "{help h     |                       | print this help}"
        "{scene      |                       | scene file (objects, supports, sem: the SEM of relations)}"
        "{goal       |                       | \"<action> <main> [<secondary>]\", e.g. \"put_on_top red_apple plate\"}"
        "{ontology   | data/sec/ontology.yml | action ontology (thesis Table 3.1)}"
        "{max-length | 5                     | most actions in a plan, the goal action included}";
    cv::CommandLineParser parser(argc, argv, keys);
    if (parser.has("help")) return parser.printMessage(), 0;
    const std::string sceneFile = parser.get<std::string>("scene"), goalText = parser.get<std::string>("goal");
    const std::string ontologyFile = parser.get<std::string>("ontology");
    const int maxLength = parser.get<int>("max-length");
    if (!parser.check() || sceneFile.empty() || goalText.empty()) {
        std::cerr << "sec_plan_scene: --scene and --goal are required (see --help)\n";
        return 2;
    }
    try {
        const cv::sec::Ontology ontology = cv::sec::Ontology::load(ontologyFile);
        const cv::sec::Scene scene = cv::sec::readScene(sceneFile);  // validated: errors name file and line
        const cv::sec::Goal goal = cv::sec::parseGoal(goalText, scene, ontology);  // names must be in the scene
        cv::sec::PlannerOptions options;
        options.maxLength = maxLength;
        const cv::sec::PlanResult result = cv::sec::planSec(scene, ontology, goal, options);
        if (!result.found()) {
            std::cout << "no plan within " << maxLength << " actions (" << result.expandedNodes << " nodes expanded)\n";
            return 1;
        }
        const cv::sec::Plan& plan = result.plans.front();
        const std::vector<cv::sec::Scene> after = cv::sec::predictScenes(scene, ontology, plan);
        std::cout << "plan of " << plan.steps.size() << " step(s), " << result.expandedNodes << " nodes expanded, "
                  << result.timeMs << " ms\n";
        for (size_t i = 0; i < plan.steps.size(); ++i) {
            std::cout << i + 1 << ". " << cv::sec::formatStep(plan.steps[i], scene, ontology) << "\n";
            for (const std::string& row : after[i].sem.rows()) std::cout << "     " << row << "\n";
        }
    } catch (const cv::Exception& e) {
        std::cerr << "sec_plan_scene: " << e.err << "\n";
        return 2;
    }
    return 0;
}

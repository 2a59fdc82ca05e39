// Symbolic layer above the SEC planner (thesis 3.4.3, Fig. 3.22): rules over object properties expand a
// user goal into SEC-level goals.
#include "precomp.hpp"

namespace cv {
namespace sec {

namespace {

std::string field(const detail::YamlNode& node, const std::string& key, const std::string& where, bool required) {
    const detail::YamlNode& f = node[key];
    if (f.isNone()) {
        if (required) CV_Error(cv::Error::StsBadArg, where + " field '" + key + "': missing");
        return "";
    }
    if (!f.isString()) CV_Error(cv::Error::StsBadArg, where + " field '" + key + "': expected a word");
    return f.text;
}

int roleObject(const Goal& goal, const std::string& role) {
    return role == "main" ? goal.roles.main : goal.roles.secondary;
}

}  // namespace

SymbolicRules SymbolicRules::parse(const std::string& yamlText, const std::string& source) {
    const detail::YamlNode root = detail::openYaml(yamlText, source);
    const detail::YamlNode& list = root["rules"];
    if (!list.isSeq()) CV_Error(cv::Error::StsBadArg, source + ": key 'rules': missing or not a list");
    SymbolicRules rules;
    for (int entry = 0; entry < (int)list.size(); ++entry) {
        const detail::YamlNode& item = list.items[entry];
        std::string where = cv::format("%s: key 'rules' entry %d (line %d)", source.c_str(), entry, item.line);
        if (!item.isMap()) CV_Error(cv::Error::StsBadArg, where + ": expected a map");
        SymbolicRule r;
        r.action = field(item, "action", where, true);
        r.role = field(item, "role", where, true);
        if (r.role != "main" && r.role != "secondary")
            CV_Error(cv::Error::StsBadArg, where + " field 'role': '" + r.role + "' is not main or secondary");
        std::string on = field(item, "on", where, false), is = field(item, "is", where, false);
        if (on.empty() == is.empty()) CV_Error(cv::Error::StsBadArg, where + ": give exactly one of 'on' and 'is'");
        r.kind = on.empty() ? SymbolicRule::IS : SymbolicRule::ON;
        r.property = on.empty() ? is : on;
        std::string via = field(item, "via", where, false);
        if (!via.empty()) r.via = via;
        rules.rules_.push_back(r);
    }
    return rules;
}

SymbolicRules SymbolicRules::load(const std::string& filename) {
    return parse(detail::readTextFile(filename, "rules"), filename);
}

bool SymbolicRules::expand(const Scene& scene, const Ontology& ontology, const Goal& goal, std::vector<Goal>& goals,
                           std::string& failure) const {
    goals.clear();
    failure.clear();
    const std::string& action = ontology.actions().at(goal.action).name;
    std::vector<int> levels = objectLevels(scene);
    for (const SymbolicRule& r : rules_) {
        if (r.action != action) continue;
        int object = roleObject(goal, r.role);
        if (object < 0) {
            failure = "rule for '" + action + "' needs a " + r.role + " object";
            return false;
        }
        if (r.kind == SymbolicRule::IS) {
            if (!scene.objects[object].hasProperty(r.property)) {
                failure = "'" + action + "' needs the " + r.role + " to be " + r.property + ", '" + scene.name(object) +
                          "' is not";
                return false;
            }
            continue;
        }
        // ON: is the object already lying on something with the property?
        bool satisfied = false;
        int target = -1;
        for (int j = 0; j < scene.size(); ++j) {
            if (j == object || !scene.objects[j].hasProperty(r.property)) continue;
            if (target < 0) target = j;
            satisfied = satisfied || (scene.sem.at(object, j) == REL_TOUCHING && levels[j] < levels[object]);
        }
        if (satisfied) continue;
        if (target < 0) {
            failure = "'" + action + "' must happen on a " + r.property + ", the scene has none";
            return false;
        }
        int via = ontology.find(r.via);
        if (via < 0) {
            failure = "rule for '" + action + "' uses the unknown action '" + r.via + "'";
            return false;
        }
        Goal sub;
        sub.action = via;
        sub.roles.main = object;
        sub.roles.secondary = target;
        goals.push_back(sub);
    }
    goals.push_back(goal);
    return true;
}

PlanResult planSequence(const Scene& scene, const Ontology& ontology, const std::vector<Goal>& goals,
                        const PlannerOptions& options, std::vector<int>* stepsPerGoal) {
    if (stepsPerGoal) stepsPerGoal->clear();
    PlanResult total;
    Plan plan;
    Scene current = scene;
    PlannerOptions single = options;
    single.listAll = false;
    for (const Goal& g : goals) {
        PlanResult r = planSec(current, ontology, g, single);
        total.expandedNodes += r.expandedNodes;
        total.storedNodes += r.storedNodes;
        total.timeMs += r.timeMs;
        total.budgetExhausted = total.budgetExhausted || r.budgetExhausted;
        if (!r.found()) return total;
        const Plan& best = r.plans.front();
        std::vector<Scene> predicted = predictScenes(current, ontology, best);
        plan.steps.insert(plan.steps.end(), best.steps.begin(), best.steps.end());
        plan.relationChanges += best.relationChanges;
        if (stepsPerGoal) stepsPerGoal->push_back((int)best.steps.size());
        current = predicted.back();
    }
    total.plans.push_back(plan);
    return total;
}

}  // namespace sec
}  // namespace cv

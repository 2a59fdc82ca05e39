// PDDL export (thesis 3.4.3): the SEC task in a domain definition language, for comparison with
// planners of the PDDL world (Debian ships none; see README).
#include "precomp.hpp"

namespace cv {
namespace sec {

namespace {

std::string touching(const std::string& a, const std::string& b) {
    return "(or (on " + a + " " + b + ") (on " + b + " " + a + ") (side " + a + " " + b + "))";
}

// Fig. 3.9 structures of Table 3.3 as quantified preconditions on ?x.
std::string structures(const std::string& x, StructureSet allowed) {
    std::string out = " (exists (?u - object) (on " + x + " ?u))";
    if (!(allowed & structureBit(STRUCT_TOWER))) out += " (forall (?o - object) (not (on ?o " + x + ")))";
    if (!(allowed & structureBit(STRUCT_SIDE))) out += " (forall (?o - object) (not (side " + x + " ?o)))";
    if (!(allowed & structureBit(STRUCT_ALONE)))
        out += " (exists (?o - object) (or (on ?o " + x + ") (side " + x + " ?o)))";
    return out;
}

std::string parameters(const ActionDefinition& a) {
    std::string p = "?m - object";
    if (a.needsPrimary) p += " ?p - object";
    if (a.needsSecondary) p += " ?s - object";
    return p;
}

std::string precondition(const ActionDefinition& a) {
    std::string pre = "(and (not (support ?m))" + structures("?m", a.preMain);
    if (a.needsPrimary) pre += " (not (= ?m ?p)) " + touching("?m", "?p");
    if (a.needsSecondary) {
        pre += " (not (= ?m ?s)) (not " + touching("?m", "?s") + ")";
        if (a.secondaryRelevant) pre += " (or (support ?s) (and" + structures("?s", a.preSecondary) + "))";
        if (a.sameSupport) pre += " (exists (?x - object) (and (on ?m ?x) (on ?s ?x)))";
    }
    return pre + ")";
}

std::string effect(const ActionDefinition& a) {
    const ActionEffect& e = a.effect;
    std::string eff = "(and";
    if (e.detach == ActionEffect::DETACH_ALL)
        eff +=
            " (forall (?o - object) (when (on ?m ?o) (not (on ?m ?o))))"
            " (forall (?o - object) (when (side ?m ?o) (and (not (side ?m ?o)) (not (side ?o ?m)))))";
    else if (e.detach == ActionEffect::DETACH_PRIMARY)
        eff += " (not (on ?m ?p)) (not (on ?p ?m)) (not (side ?m ?p)) (not (side ?p ?m))";
    if (e.attachSecondary) eff += e.detach == ActionEffect::DETACH_ALL ? " (on ?m ?s)" : " (side ?m ?s) (side ?s ?m)";
    return eff + ")";
}

bool exportable(const ActionDefinition& a) {
    const ActionEffect& e = a.effect;
    return a.changesStructure && !a.needsHighLevel && !e.createPiece && !e.loadToSecondary;
}

}  // namespace

void writePddl(const Scene& scene, const Ontology& ontology, const Goal& goal, std::string& domain,
               std::string& problem) {
    if (goal.action < 0 || goal.action >= (int)ontology.actions().size() || goal.roles.main < 0 ||
        goal.roles.main >= scene.size())
        CV_Error(cv::Error::StsBadArg, "writePddl: goal action or main out of range");
    const ActionDefinition& g = ontology.actions()[goal.action];
    std::ostringstream d;
    d << "; SEC planning domain exported by cv::sec (thesis 3.2.6); structures of Fig. 3.9 as quantified\n"
         "; preconditions, relations as (on x y) / (side x y).\n"
         "(define (domain sec)\n"
         "  (:requirements :strips :typing :equality :negative-preconditions :disjunctive-preconditions\n"
         "                 :universal-preconditions :existential-preconditions :conditional-effects)\n"
         "  (:types object)\n"
         "  (:predicates (on ?x - object ?y - object) (side ?x - object ?y - object) (support ?x - object)\n"
         "               (goal-main ?x - object) (goal-primary ?x - object) (goal-secondary ?x - object)\n"
         "               (goal-reached))\n";
    for (const ActionDefinition& a : ontology.actions())
        if (exportable(a))
            d << "  (:action " << a.name << "\n    :parameters (" << parameters(a) << ")\n    :precondition "
              << precondition(a) << "\n    :effect " << effect(a) << ")\n";
    std::string goalPre = precondition(g);
    goalPre = goalPre.substr(0, goalPre.size() - 1) + " (goal-main ?m)" + (g.needsPrimary ? " (goal-primary ?p)" : "") +
              (g.needsSecondary ? " (goal-secondary ?s)" : "") + ")";
    if (g.needsPrimary && goal.roles.primary < 0) goalPre.replace(goalPre.find(" (goal-primary ?p)"), 18, "");
    d << "  (:action goal-" << g.name << "\n    :parameters (" << parameters(g) << ")\n    :precondition " << goalPre
      << "\n    :effect (goal-reached)))\n";
    domain = d.str();

    std::vector<int> levels = objectLevels(scene);
    std::ostringstream p;
    p << "(define (problem sec-task) (:domain sec)\n  (:objects";
    for (const Object& o : scene.objects)
        if (!scene.isAbsent(o.id)) p << " " << o.name;
    p << " - object)\n  (:init";
    for (int s : scene.supports) p << " (support " << scene.name(s) << ")";
    for (int i = 0; i < scene.size(); ++i)
        for (int j = 0; j < scene.size(); ++j)
            if (i != j && scene.sem.at(i, j) == REL_TOUCHING) {
                if (levels[i] > levels[j])
                    p << "\n    (on " << scene.name(i) << " " << scene.name(j) << ")";
                else if (levels[i] == levels[j])
                    p << "\n    (side " << scene.name(i) << " " << scene.name(j) << ")";
            }
    p << "\n    (goal-main " << scene.name(goal.roles.main) << ")";
    if (goal.roles.primary >= 0) p << " (goal-primary " << scene.name(goal.roles.primary) << ")";
    if (goal.roles.secondary >= 0) p << " (goal-secondary " << scene.name(goal.roles.secondary) << ")";
    p << ")\n  (:goal (goal-reached)))\n";
    problem = p.str();
}

}  // namespace sec
}  // namespace cv

// robovision.sec: scenes, ontology and the planner under the names of the in-tree cv2.sec bindings.
#include "bindings.hpp"

#include <opencv2/sec.hpp>
#include <pybind11/stl.h>

namespace py = pybind11;
using namespace cv::sec;

namespace robovision {
namespace python {

namespace {

void addScene(py::module_& m) {
    m.attr("REL_NOT_TOUCHING") = (int)REL_NOT_TOUCHING;
    m.attr("REL_TOUCHING") = (int)REL_TOUCHING;
    m.attr("REL_ABSENT") = (int)REL_ABSENT;
    py::class_<Object>(m, "Object", "One object of a scene (cv::sec::Object).")
        .def(py::init<>())
        .def_readwrite("id", &Object::id)
        .def_readwrite("name", &Object::name)
        .def_readwrite("properties", &Object::properties)
        .def("hasProperty", &Object::hasProperty, py::arg("word"));
    py::class_<SemanticEventMatrix>(m, "SemanticEventMatrix",
                                    "Symmetric n x n relation matrix (cv::sec::SemanticEventMatrix).")
        .def(py::init<>())
        .def(py::init([](int n, int fill) { return SemanticEventMatrix(n, (Relation)fill); }), py::arg("n"),
             py::arg("fill") = (int)REL_NOT_TOUCHING)
        .def("size", &SemanticEventMatrix::size)
        .def(
            "at", [](const SemanticEventMatrix& s, int i, int j) { return (int)s.at(i, j); }, py::arg("i"),
            py::arg("j"))
        .def(
            "set", [](SemanticEventMatrix& s, int i, int j, int r) { s.set(i, j, (Relation)r); }, py::arg("i"),
            py::arg("j"), py::arg("r"))
        .def("countChanges", &SemanticEventMatrix::countChanges, py::arg("other"))
        .def("rows", &SemanticEventMatrix::rows);
    py::class_<Scene>(m, "Scene", "Objects, supports and the current SEM (cv::sec::Scene).")
        .def(py::init<>())
        .def_readwrite("objects", &Scene::objects)
        .def_readwrite("supports", &Scene::supports)
        .def_readwrite("sem", &Scene::sem)
        .def_readwrite("touchingList", &Scene::touchingList)
        .def("size", &Scene::size)
        .def("find", &Scene::find, py::arg("name"))
        .def("require", &Scene::require, py::arg("name"), py::arg("what"))
        .def("isSupport", &Scene::isSupport, py::arg("id"))
        .def("isAbsent", &Scene::isAbsent, py::arg("id"))
        .def("name", &Scene::name, py::arg("id"))
        .def("validate", &Scene::validate, py::arg("source") = "scene");
    m.def("readScene", &readScene, py::arg("filename"));
    m.def("parseScene", &parseScene, py::arg("yamlText"), py::arg("source"));
    m.def("writeScene", &writeScene, py::arg("filename"), py::arg("scene"));
    m.def("formatScene", &formatScene, py::arg("scene"));
}

void addOntology(py::module_& m) {
    py::class_<Ontology>(m, "Ontology", "The action ontology read from YAML (cv::sec::Ontology).")
        .def_static("load", &Ontology::load, py::arg("filename"))
        .def_static("parse", &Ontology::parse, py::arg("yamlText"), py::arg("source"))
        .def("find", &Ontology::find, py::arg("name"));
    // cv2 also exposes static methods as <Class>_<method>
    m.attr("Ontology_load") = m.attr("Ontology").attr("load");
    m.attr("Ontology_parse") = m.attr("Ontology").attr("parse");
}

void addPlanner(py::module_& m) {
    py::class_<RoleBinding>(m, "RoleBinding", "Object ids bound to main / primary / secondary (-1: none).")
        .def(py::init<int, int, int>(), py::arg("main_") = -1, py::arg("primary_") = -1, py::arg("secondary_") = -1)
        .def_readwrite("main", &RoleBinding::main)
        .def_readwrite("primary", &RoleBinding::primary)
        .def_readwrite("secondary", &RoleBinding::secondary);
    py::class_<PlanStep>(m, "PlanStep", "An action index with its role objects.")
        .def(py::init<int, const RoleBinding&>(), py::arg("action_") = -1, py::arg("roles_") = RoleBinding())
        .def_readwrite("action", &PlanStep::action)
        .def_readwrite("roles", &PlanStep::roles);
    py::class_<Goal>(m, "Goal", "The goal action with its objects.")
        .def(py::init<int, const RoleBinding&>(), py::arg("action_") = -1, py::arg("roles_") = RoleBinding())
        .def_readwrite("action", &Goal::action)
        .def_readwrite("roles", &Goal::roles);
    py::class_<PlannerOptions>(m, "PlannerOptions", "Planner limits (cv::sec::PlannerOptions).")
        .def(py::init<>())
        .def_readwrite("maxLength", &PlannerOptions::maxLength)
        .def_readwrite("listAll", &PlannerOptions::listAll)
        .def_readwrite("maxNodes", &PlannerOptions::maxNodes)
        .def_readwrite("maxMemoryBytes", &PlannerOptions::maxMemoryBytes);
    py::class_<Plan>(m, "Plan", "Preparation steps followed by the goal action.")
        .def(py::init<>())
        .def_readwrite("steps", &Plan::steps)
        .def_readwrite("relationChanges", &Plan::relationChanges);
    py::class_<PlanResult>(m, "PlanResult", "Plans (best first) and search statistics.")
        .def(py::init<>())
        .def_readwrite("plans", &PlanResult::plans)
        .def_readwrite("expandedNodes", &PlanResult::expandedNodes)
        .def_readwrite("storedNodes", &PlanResult::storedNodes)
        .def_readwrite("timeMs", &PlanResult::timeMs)
        .def_readwrite("budgetExhausted", &PlanResult::budgetExhausted)
        .def("found", &PlanResult::found);
    m.def("parseGoal", &parseGoal, py::arg("text"), py::arg("scene"), py::arg("ontology"));
    m.def("formatGoal", &formatGoal, py::arg("goal"), py::arg("scene"), py::arg("ontology"));
    m.def("planSec", &planSec, py::arg("scene"), py::arg("ontology"), py::arg("goal"),
          py::arg("options") = PlannerOptions(), py::call_guard<py::gil_scoped_release>());
    m.def("predictScenes", &predictScenes, py::arg("scene"), py::arg("ontology"), py::arg("plan"));
    m.def("formatStep", &formatStep, py::arg("step"), py::arg("scene"), py::arg("ontology"));
    m.def("formatPlan", &formatPlan, py::arg("scene"), py::arg("ontology"), py::arg("plan"));
}

}  // namespace

void addSec(py::module_& parent) {
    py::module_ m = parent.def_submodule("sec", "Semantic Event Chains, ontology and planner (cv::sec)");
    addScene(m);
    addOntology(m);
    addPlanner(m);
}

}  // namespace python
}  // namespace robovision

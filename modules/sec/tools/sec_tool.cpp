// `sec`: command-line front end of cv::sec (issue 3). Subcommands show / afford / plan / pddl / draw / table38.
// Exit codes: 0 success, 1 ran but no plan, 2 bad input (one line on stderr).
#include "sec_tool.hpp"

#include "robovision/image_output.hpp"
#include "robovision/json_writer.hpp"
#include "scene_drawing.hpp"
#include <opencv2/imgcodecs.hpp>
#include <opencv2/sec.hpp>
#include <opencv2/sec/yaml_reader.hpp>

#include <dirent.h>
#include <sys/stat.h>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <set>

using namespace cv::sec;
using rv::JsonWriter;

namespace {

const char* kUsage =
    "usage: sec show    --scene FILE [--main A] [--json]\n"
    "       sec afford  --scene FILE --main A [--primary B] [--secondary C] [--json]\n"
    "       sec plan    --scene FILE --goal \"<action> <main> [<secondary>]\" [--max-length N] [--all]\n"
    "                   [--symbolic] [--rules FILE] [--max-nodes N] [--json]\n"
    "       sec pddl    --scene FILE --goal \"...\" --out DIR [--force]\n"
    "       sec draw    --scene FILE --out PNG [--main A] [--goal \"...\" [--symbolic]] [--force]\n"
    "       sec table38 [--table FILE]\n"
    "common: --ontology FILE (default <data>/ontology.yml); <data> is $SEC_DATA_DIR or the installed data/sec\n";

using rv::cli::BadInput;

/** The subcommand word and its options (rv::cli: every option declared, each once). */
struct Args : rv::cli::Args {
    std::string command;
    Args(int argc, char** argv, const std::string& cmd)
        : rv::cli::Args(
              rv::cli::Args::fromNames(argc, argv,
                                       {"--scene", "--main", "--primary", "--secondary", "--goal", "--max-length",
                                        "--rules", "--ontology", "--out", "--max-nodes", "--table"},
                                       {"--json", "--all", "--symbolic", "--force"}, 2)),
          command(cmd) {}
};

Args parseArgs(int argc, char** argv) {
    static const std::set<std::string> commands{"show", "afford", "plan", "pddl", "draw", "table38"};
    if (argc < 2) throw BadInput{"missing subcommand (show, afford, plan, pddl, draw, table38); run 'sec --help'"};
    if (!commands.count(argv[1])) throw BadInput{"unknown subcommand '" + std::string(argv[1]) + "'"};
    return Args(argc, argv, argv[1]);
}

bool isFile(const std::string& path) {
    struct stat st;
    return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string dataDir() {
    if (const char* env = std::getenv("SEC_DATA_DIR")) return env;
    if (isFile(std::string(SEC_DEFAULT_DATA_DIR) + "/ontology.yml")) return SEC_DEFAULT_DATA_DIR;
    return SEC_INSTALL_DATA_DIR;
}

Ontology loadOntology(const Args& a) { return Ontology::load(a.str("--ontology", dataDir() + "/ontology.yml")); }

int optionalObject(const Scene& scene, const Args& a, const std::string& key) {
    return a.has("--" + key) ? scene.require(a.str("--" + key), "--" + key) : -1;
}

std::string subgraphLine(const Scene& scene, const Subgraph& g) {
    std::string line =
        std::string(structureName(g.type)) + " (Fig. 3.9" + char('a' + (int)g.type) + "): main " + scene.name(g.main);
    if (g.primary >= 0) line += ", primary " + scene.name(g.primary);
    line += ", supports";
    for (int s : g.supports) line += " " + scene.name(s);
    return line;
}

int cmdShow(const Args& a) {
    Scene scene = readScene(a.required("--scene"));
    int main = optionalObject(scene, a, "main");
    std::vector<Subgraph> subgraphs;
    if (main >= 0) subgraphs = decomposeAround(scene, main);
    if (a.flag("--json")) {
        JsonWriter j;
        j.beginObject().key("objects").beginArray();
        for (const Object& o : scene.objects) j.value(o.name);
        j.endArray().key("supports").beginArray();
        for (int s : scene.supports) j.value(scene.name(s));
        j.endArray().key("sem").beginArray();
        for (const std::string& row : scene.sem.rows()) j.value(row);
        j.endArray();
        if (main >= 0) {
            j.key("subgraphs").beginArray();
            for (const Subgraph& g : subgraphs) {
                j.beginObject().key("type").value(structureName(g.type)).key("main").value(scene.name(g.main));
                j.key("primary").value(g.primary >= 0 ? scene.name(g.primary) : std::string());
                j.key("supports").beginArray();
                for (int s : g.supports) j.value(scene.name(s));
                j.endArray().endObject();
            }
            j.endArray();
        }
        j.endObject();
        std::cout << j.str() << "\n";
        return 0;
    }
    std::cout << "objects:";
    for (const Object& o : scene.objects) std::cout << " " << o.id << "=" << o.name;
    std::cout << "\nsupports:";
    for (int s : scene.supports) std::cout << " " << scene.name(s);
    std::cout << "\nSEM:\n";
    for (const std::string& row : scene.sem.rows()) std::cout << "  " << row << "\n";
    if (main >= 0) {
        std::cout << "subgraphs around " << scene.name(main) << ":\n";
        if (subgraphs.empty()) std::cout << "  none (a support, absent or not standing on a support)\n";
        for (const Subgraph& g : subgraphs) std::cout << "  " << subgraphLine(scene, g) << "\n";
    }
    return 0;
}

int cmdAfford(const Args& a) {
    Scene scene = readScene(a.required("--scene"));
    Ontology ontology = loadOntology(a);
    RoleBinding roles;
    roles.main = scene.require(a.required("--main"), "--main");
    roles.primary = optionalObject(scene, a, "primary");
    roles.secondary = optionalObject(scene, a, "secondary");
    std::vector<Affordance> result = affordAll(scene, ontology, roles);
    if (a.flag("--json")) {
        JsonWriter j;
        j.beginObject().key("actions").beginObject();
        for (size_t i = 0; i < result.size(); ++i)
            j.key(ontology.actions()[i].name)
                .beginObject()
                .key("status")
                .value(affordanceName(result[i].status))
                .key("reason")
                .value(result[i].reason)
                .endObject();
        j.endObject().endObject();
        std::cout << j.str() << "\n";
        return 0;
    }
    for (size_t i = 0; i < result.size(); ++i)
        std::cout << ontology.actions()[i].name << ": " << affordanceName(result[i].status) << " - " << result[i].reason
                  << "\n";
    return 0;
}

void writePlanJson(const Scene& scene, const Ontology& ontology, const PlanResult& r) {
    JsonWriter j;
    j.beginObject().key("status").value(r.found() ? "ok" : "no_plan").key("plans").beginArray();
    for (const Plan& p : r.plans) {
        std::vector<Scene> before{scene};
        std::vector<Scene> after = predictScenes(scene, ontology, p);
        before.insert(before.end(), after.begin(), after.end() - 1);
        j.beginObject().key("steps").beginArray();
        for (size_t k = 0; k < p.steps.size(); ++k) {
            const PlanStep& s = p.steps[k];
            const ActionDefinition& def = ontology.actions()[s.action];
            j.beginObject().key("action").value(def.name).key("main").value(before[k].name(s.roles.main));
            if (def.needsPrimary && s.roles.primary >= 0) j.key("primary").value(before[k].name(s.roles.primary));
            j.key("secondary").value(s.roles.secondary >= 0 ? before[k].name(s.roles.secondary) : std::string());
            j.endObject();
        }
        j.endArray().key("actions").value(p.steps.size()).key("relation_changes").value(p.relationChanges).endObject();
    }
    j.endArray().key("expanded_nodes").value(r.expandedNodes).key("time_ms").value(r.timeMs).endObject();
    std::cout << j.str() << "\n";
}

void writePlanText(const Scene& scene, const Ontology& ontology, const PlanResult& r, const std::string& why) {
    std::cout << "status: " << (r.found() ? "ok" : "no_plan") << "\n";
    if (!why.empty()) std::cout << "reason: " << why << "\n";
    for (size_t i = 0; i < r.plans.size(); ++i) {
        const Plan& p = r.plans[i];
        std::cout << "plan " << i + 1 << ": " << p.steps.size() << " actions, " << p.relationChanges
                  << " relation changes\n";
        Scene current = scene;
        for (size_t k = 0; k < p.steps.size(); ++k) {
            std::cout << "  " << k + 1 << ". " << formatStep(p.steps[k], current, ontology) << "\n";
            current = simulateAction(current, ontology.actions()[p.steps[k].action], p.steps[k].roles);
        }
    }
    std::cout << "expanded nodes: " << r.expandedNodes << ", time: " << r.timeMs << " ms"
              << (r.budgetExhausted ? " (node budget exhausted)" : "") << "\n";
}

// The plan of --goal with the planner options and the symbolic layer as the arguments ask; @p why says why
// there is none.
PlanResult planFromArgs(const Args& a, const Scene& scene, const Ontology& ontology, std::string& why) {
    Goal goal = parseGoal(a.required("--goal"), scene, ontology);
    PlannerOptions options;
    options.maxLength = (int)a.integer("--max-length", options.maxLength, 1, kMaxPlanLength);
    options.maxNodes = (size_t)(int)a.integer("--max-nodes", (int)options.maxNodes, 1);
    options.listAll = a.flag("--all");
    if (a.flag("--symbolic") && a.has("--rules"))
        throw BadInput{"give either --symbolic (shipped rules) or --rules FILE"};
    PlanResult r;
    if (a.flag("--symbolic") || a.has("--rules")) {
        if (options.listAll)
            throw BadInput{"--all is not available with the symbolic layer (one plan per SEC-level goal)"};
        SymbolicRules rules = SymbolicRules::load(a.str("--rules", dataDir() + "/rules.yml"));
        std::vector<Goal> goals;
        if (rules.expand(scene, ontology, goal, goals, why)) r = planSequence(scene, ontology, goals, options);
    } else {
        r = planSec(scene, ontology, goal, options);
    }
    if (!r.found() && why.empty())
        why = r.budgetExhausted ? "node budget exhausted" : "no plan within the maximum length";
    return r;
}

int cmdPlan(const Args& a) {
    Scene scene = readScene(a.required("--scene"));
    Ontology ontology = loadOntology(a);
    std::string why;
    PlanResult r = planFromArgs(a, scene, ontology, why);
    if (a.flag("--json"))
        writePlanJson(scene, ontology, r);
    else
        writePlanText(scene, ontology, r, r.found() ? std::string() : why);
    if (!r.found()) std::cerr << "sec: no plan: " << why << "\n";
    return r.found() ? 0 : 1;
}

// Tools refuse non-empty output folders unless --force (house rules).
bool dirIsEmptyOrMissing(const std::string& dir, bool& exists) {
    struct stat st;
    exists = stat(dir.c_str(), &st) == 0;
    if (!exists) return true;
    if (!S_ISDIR(st.st_mode)) throw BadInput{"--out '" + dir + "' is not a folder"};
    DIR* d = opendir(dir.c_str());
    if (!d) throw BadInput{"--out '" + dir + "' cannot be read"};
    bool empty = true;
    while (dirent* e = readdir(d)) {
        std::string name = e->d_name;
        if (name != "." && name != "..") empty = false;
    }
    closedir(d);
    return empty;
}

int cmdPddl(const Args& a) {
    std::string scenePath = a.required("--scene");
    Scene scene = readScene(scenePath);
    Ontology ontology = loadOntology(a);
    Goal goal = parseGoal(a.required("--goal"), scene, ontology);
    std::string out = a.required("--out");
    bool exists = false;
    if (!dirIsEmptyOrMissing(out, exists) && !a.flag("--force"))
        throw BadInput{"--out '" + out + "' is not empty (use --force)"};
    if (!exists && mkdir(out.c_str(), 0777) != 0) throw BadInput{"cannot create --out folder '" + out + "'"};
    std::string domain, problem;
    writePddl(scene, ontology, goal, domain, problem);
    for (const auto& file :
         {std::make_pair(out + "/domain.pddl", domain), std::make_pair(out + "/problem.pddl", problem)}) {
        if (file.first == scenePath) throw BadInput{"refusing to overwrite the input '" + scenePath + "'"};
        rv::cli::writeOptionFile("--out", file.first, file.second);
    }
    std::cout << "wrote " << out << "/domain.pddl and " << out << "/problem.pddl\n";
    return 0;
}

std::vector<std::string> splitCells(const std::string& text) {
    std::vector<std::string> out;
    std::string w;
    for (char c : text) {
        if (c == ' ') {
            if (!w.empty()) out.push_back(w);
            w.clear();
        } else {
            w += c;
        }
    }
    if (!w.empty()) out.push_back(w);
    return out;
}

char cell(AffordanceStatus s) { return s == AFFORD_ALLOWED ? 'y' : s == AFFORD_UNDECIDABLE ? 'n' : '-'; }

// sec draw: the scene graph (Fig. 3.9 colours around --main), or with --goal the plan as a strip of the
// scenes predicted after every step. Writes one PNG; an existing file only with --force.
int cmdDraw(const Args& a) {
    Scene scene = readScene(a.required("--scene"));
    const std::string out = a.required("--out");
    if (out.size() < 5 || out.compare(out.size() - 4, 4, ".png") != 0)
        throw BadInput{"--out must name a .png file, got '" + out + "'"};
    if (isFile(out) && !a.flag("--force")) throw BadInput{"--out '" + out + "' exists (use --force)"};
    const int main = optionalObject(scene, a, "main");
    const cv::Size panel(420, 300);
    std::vector<cv::Mat> panels{sectool::drawScene(scene, main, "start", panel)};
    std::string why;
    PlanResult r;
    if (a.has("--goal")) {
        Ontology ontology = loadOntology(a);
        r = planFromArgs(a, scene, ontology, why);
        if (r.found()) {
            const Plan& plan = r.plans.front();
            const std::vector<Scene> after = predictScenes(scene, ontology, plan);
            for (size_t i = 0; i < after.size(); ++i)
                panels.push_back(sectool::drawScene(
                    after[i], -1, std::to_string(i + 1) + ". " + formatStep(plan.steps[i], scene, ontology), panel));
        }
    }
    rv::cli::writeOptionImage("--out", out, sectool::concatPanels(panels));
    std::cout << "wrote " << out << " (" << panels.size() << " panel" << (panels.size() > 1 ? "s" : "") << ")\n";
    if (a.has("--goal") && !r.found()) {
        std::cerr << "sec: no plan: " << why << "\n";
        return 1;
    }
    return 0;
}

using cv::sec::detail::YamlNode;

/** Field @p key of entry @p entry of the table (a scalar; an integer if @p integer): BadInput naming the
    table, the entry's line and the key otherwise. */
std::string tableField(const YamlNode& entry, const std::string& key, const std::string& table, bool integer = false) {
    const YamlNode& v = entry[key];
    if (v.kind != YamlNode::SCALAR || (integer && !v.isInt()))
        throw BadInput{table + ": line " + std::to_string(entry.line) + ": '" + key + "' missing or not " +
                       (integer ? "an integer" : "a scalar")};
    return v.text;
}

/** The entries of the top-level list @p key of the table, each a map. */
const std::vector<YamlNode>& tableList(const YamlNode& root, const std::string& key, const std::string& table) {
    const YamlNode& list = root[key];
    if (!list.isSeq()) throw BadInput{table + ": '" + key + "' missing or not a list"};
    for (const YamlNode& entry : list.items)
        if (!entry.isMap())
            throw BadInput{table + ": line " + std::to_string(entry.line) + ": entry of '" + key + "' is not a map"};
    return list.items;
}

// The table is read with the sec YAML reader, not cv::FileStorage: OpenCV 4.6's parser hangs on some
// malformed text (issue #17, fuzz/regressions/sec_*; the fuzz target fuzz_sec_table reads this file).
int cmdTable38(const Args& a) {
    std::string tablePath = a.str("--table", dataDir() + "/table_3_8.yml");
    Ontology ontology = loadOntology(a);
    const YamlNode root = cv::sec::detail::openYaml(cv::sec::detail::readTextFile(tablePath, "table"), tablePath);
    std::string dir = tablePath.substr(0, tablePath.find_last_of('/') + 1);
    struct Column {
        Scene scene;
        RoleBinding roles;
        std::string title;
    };
    std::vector<Column> columns;
    for (const YamlNode& entry : tableList(root, "scenarios", tablePath)) {
        Column c;
        c.scene = readScene(dir + tableField(entry, "scene", tablePath));
        const std::string main = tableField(entry, "main", tablePath),
                          primary = tableField(entry, "primary", tablePath),
                          secondary = tableField(entry, "secondary", tablePath);
        c.roles.main = c.scene.require(main, tablePath + " main");
        c.roles.primary = c.scene.require(primary, tablePath + " primary");
        c.roles.secondary = c.scene.require(secondary, tablePath + " secondary");
        c.title = main + "/" + primary + "/" + secondary;
        columns.push_back(c);
    }
    const std::vector<YamlNode>& rows = tableList(root, "rows", tablePath);
    std::cout << "| row | thesis action | ours (action) |";
    for (const Column& c : columns) std::cout << " " << c.title << " |";
    std::cout << "\n|---|---|---|";
    for (size_t c = 0; c < columns.size(); ++c) std::cout << "---|";
    std::cout << "\n";
    std::vector<std::string> diffs;
    int cells = 0, same = 0;
    for (const YamlNode& entry : rows) {
        const std::string row = tableField(entry, "row", tablePath, true);
        std::string action = tableField(entry, "action", tablePath);
        const ActionDefinition& def = ontology.get(action);
        std::vector<std::string> thesis = splitCells(tableField(entry, "cells", tablePath));
        if (thesis.size() != columns.size())
            throw BadInput{tablePath + ": row " + row + " has the wrong number of cells"};
        std::cout << "| " << row << " | " << tableField(entry, "thesis", tablePath) << " | " << action << " |";
        for (size_t c = 0; c < columns.size(); ++c) {
            Affordance af = evaluateAffordance(columns[c].scene, def, columns[c].roles);
            char ours = cell(af.status);
            ++cells;
            bool agree = thesis[c].size() == 1 && thesis[c][0] == ours;
            same += agree;
            std::cout << " " << ours << (agree ? "" : std::string(" (thesis ") + thesis[c] + ")") << " |";
            if (!agree)
                diffs.push_back("row " + row + " " + action + ", " + columns[c].title + ": ours " + ours + ", thesis " +
                                thesis[c] + " - " + af.reason);
        }
        std::cout << "\n";
    }
    std::cout << "\n" << same << " of " << cells << " cells agree; differing cells:\n";
    for (const std::string& d : diffs) std::cout << "- " << d << "\n";
    return 0;
}

}  // namespace

int runSecTool(int argc, char** argv) {
    if (argc >= 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
        std::cout << kUsage;
        return 0;
    }
    return rv::cli::runMain("sec", [&] {
        Args a = parseArgs(argc, argv);
        if (a.command == "show") return cmdShow(a);
        if (a.command == "afford") return cmdAfford(a);
        if (a.command == "plan") return cmdPlan(a);
        if (a.command == "pddl") return cmdPddl(a);
        if (a.command == "draw") return cmdDraw(a);
        return cmdTable38(a);
    });
}

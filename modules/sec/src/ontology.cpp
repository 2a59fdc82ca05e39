// Action ontology read from YAML (thesis 3.2.1, Tables 3.1-3.4, 3.2.6).
#include "precomp.hpp"

namespace cv {
namespace sec {

namespace {

struct Where {
    std::string source;
    int entry;
    int line;  // of the entry in the file
    std::string name;
    std::string at(const std::string& key) const {
        return cv::format("%s: key 'actions' entry %d ('%s', line %d) field '%s'", source.c_str(), entry, name.c_str(),
                          line, key.c_str());
    }
};

bool readFlag(const detail::YamlNode& node, const Where& w, const std::string& key, bool fallback) {
    const detail::YamlNode& f = node[key];
    if (f.isNone()) return fallback;
    if (f.isInt()) return f.toInt() != 0;
    if (f.isString()) {
        const std::string& s = f.text;
        if (s == "true" || s == "yes") return true;
        if (s == "false" || s == "no") return false;
    }
    CV_Error(cv::Error::StsBadArg, w.at(key) + ": expected true or false");
}

int readInt(const detail::YamlNode& node, const Where& w, const std::string& key, int fallback) {
    const detail::YamlNode& f = node[key];
    if (f.isNone()) return fallback;
    if (!f.isInt()) CV_Error(cv::Error::StsBadArg, w.at(key) + ": expected an integer");
    return f.toInt();
}

std::string readWord(const detail::YamlNode& node, const Where& w, const std::string& key,
                     const std::string& fallback) {
    const detail::YamlNode& f = node[key];
    if (f.isNone()) return fallback;
    if (f.isInt()) return std::to_string(f.toInt());
    if (!f.isString()) CV_Error(cv::Error::StsBadArg, w.at(key) + ": expected a word");
    return f.text;
}

// A structure set is a list of Fig. 3.9 names (alone/side/tower or a/b/c), or the word `n`
// (not relevant) where @p allowN.
StructureSet readStructures(const detail::YamlNode& node, const Where& w, const std::string& key, bool allowN,
                            bool& relevant) {
    const detail::YamlNode& f = node[key];
    relevant = true;
    if (f.isNone())
        CV_Error(cv::Error::StsBadArg,
                 w.at(key) + ": missing (list of alone/side/tower" + std::string(allowN ? ", or n" : "") + ")");
    if (f.isString() && f.text == "n" && allowN) {
        relevant = false;
        return 0;
    }
    StructureSet set = 0;
    std::vector<std::string> words = detail::readStringList(f, w.source, w.at(key));
    for (const std::string& word : words) {
        int t = parseStructure(word);
        if (t < 0) CV_Error(cv::Error::StsBadArg, w.at(key) + ": '" + word + "' is not alone, side or tower");
        set |= structureBit((StructureType)t);
    }
    return set;
}

ActionEffect readEffect(const detail::YamlNode& node, const Where& w) {
    ActionEffect e;
    const detail::YamlNode& f = node["effect"];
    if (f.isNone()) return e;
    if (!f.isMap()) CV_Error(cv::Error::StsBadArg, w.at("effect") + ": expected a map");
    std::string detach = readWord(f, w, "detach", "none");
    if (detach == "none")
        e.detach = ActionEffect::DETACH_NONE;
    else if (detach == "all")
        e.detach = ActionEffect::DETACH_ALL;
    else if (detach == "primary")
        e.detach = ActionEffect::DETACH_PRIMARY;
    else
        CV_Error(cv::Error::StsBadArg, w.at("effect/detach") + ": '" + detach + "' is not none, all or primary");
    std::string attach = readWord(f, w, "attach", "none");
    if (attach != "none" && attach != "secondary")
        CV_Error(cv::Error::StsBadArg, w.at("effect/attach") + ": '" + attach + "' is not none or secondary");
    e.attachSecondary = attach == "secondary";
    e.createPiece = readFlag(f, w, "piece", false);
    e.loadToSecondary = readFlag(f, w, "load", false);
    return e;
}

ActionDefinition readAction(const detail::YamlNode& node, const Where& w) {
    ActionDefinition a;
    a.name = w.name;
    a.number = readInt(node, w, "number", 0);
    a.type = readInt(node, w, "type", 0);
    a.goal = readWord(node, w, "goal", "");
    a.category = readWord(node, w, "category", "");
    static const char* categories[] = {"with_main_support", "without_main_support", "load_container"};
    if (std::find(std::begin(categories), std::end(categories), a.category) == std::end(categories))
        CV_Error(cv::Error::StsBadArg, w.at("category") + ": '" + a.category +
                                           "' is not with_main_support, without_main_support or load_container");
    for (const std::string& role : detail::readStringList(node["roles"], w.source, w.at("roles"))) {
        if (role == "primary")
            a.needsPrimary = true;
        else if (role == "secondary")
            a.needsSecondary = true;
        else if (role != "main")
            CV_Error(cv::Error::StsBadArg, w.at("roles") + ": '" + role + "' is not main, primary or secondary");
    }
    bool relevant = true;
    a.preMain = readStructures(node, w, "pre_main", false, relevant);
    a.preSecondary = readStructures(node, w, "pre_secondary", true, a.secondaryRelevant);
    a.postMain = readStructures(node, w, "post_main", false, relevant);
    a.changesStructure = readFlag(node, w, "changes_structure", false);
    a.needsHighLevel = readFlag(node, w, "high_level", false);
    a.sameSupport = readFlag(node, w, "same_support", false);
    a.priority = readInt(node, w, "priority", 100);
    a.effect = readEffect(node, w);
    if ((a.effect.attachSecondary || a.effect.loadToSecondary || a.sameSupport) && !a.needsSecondary)
        CV_Error(cv::Error::StsBadArg, w.at("effect") + ": uses the secondary but 'roles' has no secondary");
    if (a.effect.detach == ActionEffect::DETACH_PRIMARY && !a.needsPrimary)
        CV_Error(cv::Error::StsBadArg, w.at("effect") + ": detaches the primary but 'roles' has no primary");
    return a;
}

}  // namespace

Ontology Ontology::parse(const std::string& yamlText, const std::string& source) {
    const detail::YamlNode root = detail::openYaml(yamlText, source);
    const detail::YamlNode& list = root["actions"];
    if (!list.isSeq() || list.size() == 0)
        CV_Error(cv::Error::StsBadArg, source + ": key 'actions': missing or not a list");
    Ontology ontology;
    for (int entry = 0; entry < (int)list.size(); ++entry) {
        const detail::YamlNode& item = list.items[entry];
        Where w{source, entry, item.line, ""};
        if (!item.isMap())
            CV_Error(cv::Error::StsBadArg, cv::format("%s: key 'actions' entry %d (line %d): expected a map",
                                                      source.c_str(), entry, item.line));
        w.name = readWord(item, w, "name", "");
        if (w.name.empty()) CV_Error(cv::Error::StsBadArg, w.at("name") + ": missing");
        if (ontology.find(w.name) >= 0) CV_Error(cv::Error::StsBadArg, w.at("name") + ": duplicated action name");
        ontology.actions_.push_back(readAction(item, w));
    }
    return ontology;
}

Ontology Ontology::load(const std::string& filename) {
    return parse(detail::readTextFile(filename, "ontology"), filename);
}

int Ontology::find(const std::string& name) const {
    for (size_t i = 0; i < actions_.size(); ++i)
        if (actions_[i].name == name) return (int)i;
    return -1;
}

const ActionDefinition& Ontology::get(const std::string& name) const {
    int i = find(name);
    if (i < 0) CV_Error(cv::Error::StsBadArg, "Ontology: unknown action '" + name + "'");
    return actions_[i];
}

void Ontology::add(const ActionDefinition& action) {
    if (action.name.empty() || find(action.name) >= 0)
        CV_Error(cv::Error::StsBadArg, "Ontology::add: empty or duplicated action name '" + action.name + "'");
    actions_.push_back(action);
}

}  // namespace sec
}  // namespace cv

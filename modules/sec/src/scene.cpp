// Scene graph and its YAML file format (thesis 3.2.2, 3.3.3 for the printed matrices).
#include "precomp.hpp"
#include <fstream>
#include <set>

namespace cv {
namespace sec {

bool Object::hasProperty(const std::string& word) const {
    return std::find(properties.begin(), properties.end(), word) != properties.end();
}

int Scene::find(const std::string& objectName) const {
    for (const Object& o : objects)
        if (o.name == objectName) return o.id;
    return -1;
}

int Scene::require(const std::string& objectName, const std::string& what) const {
    int id = find(objectName);
    if (id < 0) CV_Error(cv::Error::StsBadArg, what + ": unknown object '" + objectName + "'");
    return id;
}

bool Scene::isSupport(int id) const { return std::binary_search(supports.begin(), supports.end(), id); }

bool Scene::isAbsent(int id) const {
    for (int j = 0; j < size(); ++j)
        if (j != id && sem.at(id, j) != REL_ABSENT) return false;
    return size() > 1;
}

const std::string& Scene::name(int id) const {
    if (id < 0 || id >= size())
        CV_Error(cv::Error::StsOutOfRange, cv::format("Scene::name: object id %d out of range [0, %d)", id, size()));
    return objects[id].name;
}

int Scene::addObject(const std::string& objectName, const std::vector<std::string>& properties) {
    Object o;
    o.id = size();
    o.name = objectName;
    o.properties = properties;
    objects.push_back(o);
    sem.addObject(REL_ABSENT);
    return o.id;
}

void Scene::validate(const std::string& source) const {
    CV_CheckEQ(sem.size(), size(), "Scene: SEM size must equal the number of objects");
    std::set<std::string> names;
    for (int i = 0; i < size(); ++i) {
        if (objects[i].id != i)
            CV_Error(cv::Error::StsBadArg, cv::format("%s: object '%s' has id %d at position %d", source.c_str(),
                                                      objects[i].name.c_str(), objects[i].id, i));
        if (!names.insert(objects[i].name).second)
            CV_Error(cv::Error::StsBadArg, source + ": key 'objects': duplicated name '" + objects[i].name + "'");
    }
    if (supports.empty()) CV_Error(cv::Error::StsBadArg, source + ": key 'supports': no support object given");
}

namespace {

Relation parseRelationToken(const std::string& token, const std::string& where) {
    if (token == "T") return REL_TOUCHING;
    if (token == "N") return REL_NOT_TOUCHING;
    if (token == "A") return REL_ABSENT;
    CV_Error(cv::Error::StsBadArg, where + ": '" + token + "' is not T, N or A");
}

/** Names and property words are single words: no blanks or line breaks, and no leading quote (cv::FileStorage,
    which writes the scene back, would write a word like 'a' without quotes and it would read back as a). */
void requireWord(const std::string& word, const std::string& source, const std::string& key, int entry) {
    if (word.empty() || word.find_first_of(" \t\r\n") != std::string::npos || word[0] == '"' || word[0] == '\'')
        CV_Error(cv::Error::StsBadArg, cv::format("%s: key '%s' entry %d: '%s' is not a single word", source.c_str(),
                                                  key.c_str(), entry, word.c_str()));
}

std::vector<Object> readObjects(const detail::YamlNode& root, const std::string& source) {
    std::vector<std::string> names = detail::readStringList(root["objects"], source, "objects");
    if (names.empty()) CV_Error(cv::Error::StsBadArg, source + ": key 'objects': missing or empty");
    std::vector<Object> objects;
    std::set<std::string> seen;
    for (size_t i = 0; i < names.size(); ++i) {
        requireWord(names[i], source, "objects", (int)i);
        if (!seen.insert(names[i]).second)
            CV_Error(cv::Error::StsBadArg, cv::format("%s: key 'objects' entry %d: duplicated name '%s'",
                                                      source.c_str(), (int)i, names[i].c_str()));
        Object o;
        o.id = (int)i;
        o.name = names[i];
        objects.push_back(o);
    }
    return objects;
}

int requireName(const Scene& scene, const std::string& name, const std::string& source, const std::string& key,
                int entry) {
    int id = scene.find(name);
    if (id < 0)
        CV_Error(cv::Error::StsBadArg, cv::format("%s: key '%s' entry %d: unknown name '%s'", source.c_str(),
                                                  key.c_str(), entry, name.c_str()));
    return id;
}

// `sem`: one string per row, "T"/"N"/"A" off the diagonal and the row's id on it (thesis 3.3.3).
SemanticEventMatrix readSemRows(const detail::YamlNode& node, int n, const std::string& source) {
    std::vector<std::string> rows = detail::readStringList(node, source, "sem");
    if ((int)rows.size() != n)
        CV_Error(cv::Error::StsBadArg,
                 cv::format("%s: key 'sem': %d rows for %d objects", source.c_str(), (int)rows.size(), n));
    std::vector<std::vector<std::string>> cells;
    for (int i = 0; i < n; ++i) {
        cells.push_back(detail::splitWords(rows[i]));
        if ((int)cells[i].size() != n)
            CV_Error(cv::Error::StsBadArg, cv::format("%s: key 'sem' entry %d: %d entries, expected %d", source.c_str(),
                                                      i, (int)cells[i].size(), n));
        if (cells[i][i] != std::to_string(i))
            CV_Error(cv::Error::StsBadArg, cv::format("%s: key 'sem' entry %d: diagonal holds '%s', expected the id %d",
                                                      source.c_str(), i, cells[i][i].c_str(), i));
    }
    SemanticEventMatrix sem(n);
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) {
            std::string where = cv::format("%s: key 'sem' entry %d column %d", source.c_str(), i, j);
            Relation rij = parseRelationToken(cells[i][j], where);
            Relation rji =
                parseRelationToken(cells[j][i], cv::format("%s: key 'sem' entry %d column %d", source.c_str(), j, i));
            if (rij != rji)
                CV_Error(cv::Error::StsBadArg,
                         cv::format("%s: key 'sem' entry %d column %d: matrix not symmetric "
                                    "(%s at (%d,%d) but %s at (%d,%d))",
                                    source.c_str(), i, j, cells[i][j].c_str(), i, j, cells[j][i].c_str(), j, i));
            sem.set(i, j, rij);
        }
    return sem;
}

// `touching`: a list of name pairs ("a b" strings or two-element lists); every other relation is N.
SemanticEventMatrix readTouchingPairs(const detail::YamlNode& node, const Scene& scene, const std::string& source) {
    SemanticEventMatrix sem(scene.size());
    if (!node.isSeq()) CV_Error(cv::Error::StsBadArg, source + ": key 'touching': expected a list of name pairs");
    for (int entry = 0; entry < (int)node.size(); ++entry) {
        const detail::YamlNode& item = node.items[entry];
        std::vector<std::string> pair =
            item.isString() ? detail::splitWords(item.text) : detail::readStringList(item, source, "touching");
        if (pair.size() != 2)
            CV_Error(cv::Error::StsBadArg,
                     cv::format("%s: key 'touching' entry %d: expected two names", source.c_str(), entry));
        int a = requireName(scene, pair[0], source, "touching", entry);
        int b = requireName(scene, pair[1], source, "touching", entry);
        if (a == b)
            CV_Error(cv::Error::StsBadArg, cv::format("%s: key 'touching' entry %d: '%s' cannot touch itself",
                                                      source.c_str(), entry, pair[0].c_str()));
        sem.set(a, b, REL_TOUCHING);
    }
    return sem;
}

void readProperties(const detail::YamlNode& node, Scene& scene, const std::string& source) {
    if (node.isNone()) return;
    if (!node.isMap())
        CV_Error(cv::Error::StsBadArg, source + ": key 'properties': expected a map name -> list of words");
    for (int entry = 0; entry < (int)node.size(); ++entry) {
        const detail::YamlNode& item = node.items[entry];
        int id = requireName(scene, item.key, source, "properties", entry);
        const std::string key = "properties/" + item.key;
        scene.objects[id].properties = detail::readStringList(item, source, key);
        for (size_t i = 0; i < scene.objects[id].properties.size(); ++i)
            requireWord(scene.objects[id].properties[i], source, key, (int)i);
    }
}

}  // namespace

Scene parseScene(const std::string& yamlText, const std::string& source) {
    const detail::YamlNode root = detail::openYaml(yamlText, source);
    Scene scene;
    scene.objects = readObjects(root, source);
    std::vector<std::string> supportNames = detail::readStringList(root["supports"], source, "supports");
    if (supportNames.empty())
        CV_Error(cv::Error::StsBadArg, source + ": key 'supports': missing or empty (a scene needs a support)");
    for (size_t i = 0; i < supportNames.size(); ++i)
        scene.supports.push_back(requireName(scene, supportNames[i], source, "supports", (int)i));
    std::sort(scene.supports.begin(), scene.supports.end());
    if (std::adjacent_find(scene.supports.begin(), scene.supports.end()) != scene.supports.end())
        CV_Error(cv::Error::StsBadArg, source + ": key 'supports': a support is listed twice");

    bool hasSem = !root["sem"].isNone();
    bool hasTouching = !root["touching"].isNone();
    if (hasSem == hasTouching)
        CV_Error(cv::Error::StsBadArg, source + ": exactly one of the keys 'sem' and 'touching' must be given");
    scene.touchingList = hasTouching;
    scene.sem =
        hasSem ? readSemRows(root["sem"], scene.size(), source) : readTouchingPairs(root["touching"], scene, source);
    readProperties(root["properties"], scene, source);
    scene.validate(source);
    return scene;
}

Scene readScene(const std::string& filename) { return parseScene(detail::readTextFile(filename, "scene"), filename); }

std::string formatScene(const Scene& scene) {
    scene.validate("formatScene");
    cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    fs << "objects"
       << "[";
    for (const Object& o : scene.objects) fs << o.name;
    fs << "]"
       << "supports"
       << "[";
    for (int s : scene.supports) fs << scene.name(s);
    fs << "]";
    if (scene.touchingList) {
        for (int i = 0; i < scene.size(); ++i)
            for (int j = i + 1; j < scene.size(); ++j)
                if (scene.sem.at(i, j) != REL_TOUCHING && scene.sem.at(i, j) != REL_NOT_TOUCHING)
                    CV_Error(cv::Error::StsBadArg, "formatScene: a `touching` list cannot hold the A relation of '" +
                                                       scene.name(i) + "' and '" + scene.name(j) + "'");
        fs << "touching"
           << "[";
        for (int i = 0; i < scene.size(); ++i)
            for (int j = i + 1; j < scene.size(); ++j)
                if (scene.sem.at(i, j) == REL_TOUCHING) fs << scene.name(i) + " " + scene.name(j);
        fs << "]";
    } else {
        fs << "sem"
           << "[";
        for (const std::string& row : scene.sem.rows()) fs << row;
        fs << "]";
    }
    bool anyProperties = false;
    for (const Object& o : scene.objects) anyProperties = anyProperties || !o.properties.empty();
    if (anyProperties) {
        fs << "properties"
           << "{";
        for (const Object& o : scene.objects)
            if (!o.properties.empty()) {
                fs << o.name << "[";
                for (const std::string& p : o.properties) fs << p;
                fs << "]";
            }
        fs << "}";
    }
    return fs.releaseAndGetString();
}

void writeScene(const std::string& filename, const Scene& scene) {
    std::string text = formatScene(scene);
    std::ofstream out(filename, std::ios::binary);
    if (!out) CV_Error(cv::Error::StsBadArg, "writeScene: cannot write '" + filename + "'");
    out << text;
    if (!out) CV_Error(cv::Error::StsBadArg, "writeScene: write to '" + filename + "' failed");
}

}  // namespace sec
}  // namespace cv

// Ground truth of secperc_sim and the perceived chain of `secperc sec`, read with the sec YAML reader.
#include "precomp.hpp"
#include "opencv_yaml_text.hpp"
#include "opencv2/secperc/sequence_files.hpp"
#include <opencv2/sec/yaml_reader.hpp>
#include <cctype>
#include <functional>
#include <sstream>

namespace cv {
namespace secperc {

namespace {

using cv::sec::detail::YamlNode;

std::string where(const std::string& file, const YamlNode& node, const std::string& key) {
    return file + ": key '" + key + "'" + (node.line > 0 ? " (line " + std::to_string(node.line) + ")" : "");
}

int requireInt(const YamlNode& node, const std::string& file, const std::string& key) {
    if (!node.isInt()) CV_Error(cv::Error::StsBadArg, where(file, node, key) + " missing or not an integer");
    return node.toInt();
}

const YamlNode& requireSeq(const YamlNode& node, const std::string& file, const std::string& key) {
    if (!node.isSeq()) CV_Error(cv::Error::StsBadArg, where(file, node, key) + " missing or not a list");
    return node;
}

std::string requireString(const YamlNode& node, const std::string& file, const std::string& key) {
    if (node.kind != YamlNode::SCALAR || node.text.empty())
        CV_Error(cv::Error::StsBadArg, where(file, node, key) + " missing or empty");
    return node.text;
}

/** A SEM from its rows, through the one reader of the `sem` rows (cv::sec::parseScene) on a scene of
    placeholder names: the rows are checked to hold only ids and relation letters first. */
sec::SemanticEventMatrix semFromRows(const YamlNode& rows, int n, const std::string& file, const std::string& key) {
    requireSeq(rows, file, key);
    std::ostringstream text;
    text << "objects: [";
    for (int i = 0; i < n; ++i) text << (i ? ", o" : "o") << i;
    text << "]\nsupports: [o0]\nsem: [";
    for (size_t r = 0; r < rows.size(); ++r) {
        const std::string row = requireString(rows.items[r], file, key);
        for (char c : row)
            if (!std::isalnum((unsigned char)c) && c != ' ')
                CV_Error(cv::Error::StsBadArg, where(file, rows.items[r], key) + ": not a SEM row: '" + row + "'");
        text << (r ? ", \"" : "\"") << row << "\"";
    }
    text << "]\n";
    return sec::parseScene(text.str(), where(file, rows, key)).sem;
}

YamlNode openOpenCvYaml(const std::string& filename, const std::string& what) {
    const YamlNode root =
        cv::sec::detail::openYaml(detail::withoutMatrixTag(cv::sec::detail::readTextFile(filename, what)), filename);
    if (!root.isMap()) CV_Error(cv::Error::StsBadArg, filename + ": " + what + " file is not a YAML map");
    return root;
}

/** Keyframes: increasing frame indices in [0, frames) (frames < 0: no upper bound). */
std::vector<int> readKeyframes(const YamlNode& list, int frames, const std::string& file, const std::string& key,
                               const std::function<const YamlNode&(const YamlNode&)>& frameOf) {
    std::vector<int> k;
    for (const YamlNode& item : requireSeq(list, file, key).items) {
        const int f = requireInt(frameOf(item), file, key);
        if (f < 0 || (frames >= 0 && f >= frames) || (!k.empty() && f <= k.back()))
            CV_Error(cv::Error::StsBadArg, where(file, item, key) + ": keyframe " + std::to_string(f) +
                                               " not increasing within [0, " + std::to_string(frames) + ")");
        k.push_back(f);
    }
    return k;
}

}  // namespace

sec::SemanticEventChain GroundTruthSequence::chain() const {
    sec::SemanticEventChain c(names);
    for (int k : keyframes) c.append(relations[k], k);
    return c;
}

GroundTruthSequence readGroundTruth(const std::string& filename) {
    const YamlNode root = openOpenCvYaml(filename, "ground truth");
    GroundTruthSequence g;
    for (const YamlNode& o : requireSeq(root["objects"], filename, "objects").items) {
        const int id = (int)g.names.size();
        g.names.push_back(requireString(o["name"], filename, "objects.name"));
        if (requireInt(o["support"], filename, "objects.support")) g.supports.push_back(id);
        if (requireInt(o["hand"], filename, "objects.hand")) g.hand = id;
    }
    const int n = (int)g.names.size();
    if (n == 0 || g.supports.empty())
        CV_Error(cv::Error::StsBadArg, filename + ": key 'objects': no objects or no support");
    for (const YamlNode& f : requireSeq(root["frames"], filename, "frames").items)
        g.relations.push_back(semFromRows(f["sem"], n, filename, "frames.sem"));
    if (g.relations.empty()) CV_Error(cv::Error::StsBadArg, filename + ": key 'frames': no frames");
    g.keyframes = readKeyframes(root["keyframes"], (int)g.relations.size(), filename, "keyframes",
                                [](const YamlNode& item) -> const YamlNode& { return item; });
    if (g.keyframes.empty() || g.keyframes[0] != 0)
        CV_Error(cv::Error::StsBadArg, filename + ": key 'keyframes': must start with frame 0");
    if (!root["action"].isNone()) {
        g.action = requireString(root["action"], filename, "action");
        const YamlNode& r = root["roles"];
        int* roles[] = {&g.roles.main, &g.roles.primary, &g.roles.secondary};
        const char* keys[] = {"main", "primary", "secondary"};
        for (int i = 0; i < 3; ++i) {
            *roles[i] = requireInt(r[keys[i]], filename, std::string("roles.") + keys[i]);
            if (*roles[i] < -1 || *roles[i] >= n)
                CV_Error(cv::Error::StsBadArg, where(filename, r[keys[i]], std::string("roles.") + keys[i]) +
                                                   ": object id " + std::to_string(*roles[i]) + " out of range");
        }
    }
    return g;
}

int PerceivedChain::hand() const {
    auto it = std::find(names.begin(), names.end(), "hand");
    return it == names.end() ? -1 : (int)(it - names.begin());
}

std::string formatPerceivedChain(const std::vector<std::string>& names, const sec::SemanticEventChain& chain,
                                 const std::vector<int>& keyframes) {
    CV_CheckEQ((int)keyframes.size(), chain.length(), "formatPerceivedChain: keyframes");
    std::ostringstream out;
    out << "chain_objects:\n";
    for (const std::string& n : names) out << "   - " << n << "\n";
    out << "chain:\n";
    for (int k = 0; k < chain.length(); ++k) {
        out << "   - { frame: " << keyframes[k] << ", sem: [";
        std::vector<std::string> rows = chain.sem(k).rows();
        for (size_t r = 0; r < rows.size(); ++r) out << (r ? ", " : " ") << "\"" << rows[r] << "\"";
        out << " ] }\n";
    }
    return out.str();
}

PerceivedChain readPerceivedChain(const std::string& filename) {
    const YamlNode root = openOpenCvYaml(filename, "perceived chain");
    PerceivedChain p;
    for (const YamlNode& n : requireSeq(root["chain_objects"], filename, "chain_objects").items)
        p.names.push_back(requireString(n, filename, "chain_objects"));
    if (p.names.empty()) CV_Error(cv::Error::StsBadArg, filename + ": key 'chain_objects': empty");
    p.chain = sec::SemanticEventChain(p.names);
    const YamlNode& chain = root["chain"];
    p.keyframes = readKeyframes(chain, -1, filename, "chain.frame",
                                [](const YamlNode& item) -> const YamlNode& { return item["frame"]; });
    for (size_t k = 0; k < chain.size(); ++k)
        p.chain.append(semFromRows(chain.items[k]["sem"], (int)p.names.size(), filename, "chain.sem"), p.keyframes[k]);
    return p;
}

}  // namespace secperc
}  // namespace cv

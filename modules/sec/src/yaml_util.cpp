// Small helpers shared by the three YAML readers (scene, ontology, rules): one way to open, one way to
// read a list of words, so every parser reports errors the same way (file, key, entry).
#include "precomp.hpp"
#include <fstream>

namespace cv {
namespace sec {
namespace detail {

cv::FileStorage openYaml(const std::string& yamlText, const std::string& source)
{
    // cv::FileStorage wants the %YAML header; accept files written without it.
    std::string text = yamlText;
    if (text.compare(0, 5, "%YAML") != 0)
        text = "%YAML:1.0\n---\n" + text;
    cv::FileStorage fs;
    try {
        fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    } catch (const cv::Exception& e) {
        CV_Error(cv::Error::StsBadArg, source + ": not valid YAML: " + e.err);
    }
    if (!fs.isOpened())
        CV_Error(cv::Error::StsBadArg, source + ": not valid YAML");
    return fs;
}

std::string readTextFile(const std::string& filename, const std::string& what)
{
    std::ifstream in(filename, std::ios::binary);
    if (!in)
        CV_Error(cv::Error::StsBadArg, what + " file '" + filename + "' cannot be read");
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::vector<std::string> readStringList(const cv::FileNode& node, const std::string& source, const std::string& key)
{
    std::vector<std::string> out;
    if (node.empty() || node.isNone())
        return out;
    if (node.isString()) {
        out.push_back((std::string)node);
        return out;
    }
    if (!node.isSeq())
        CV_Error(cv::Error::StsBadArg, source + ": key '" + key + "': expected a list of names");
    int index = 0;
    for (cv::FileNodeIterator it = node.begin(); it != node.end(); ++it, ++index) {
        if (!(*it).isString())
            CV_Error(cv::Error::StsBadArg, cv::format("%s: key '%s' entry %d: expected a name", source.c_str(),
                                                      key.c_str(), index));
        out.push_back((std::string)(*it));
    }
    return out;
}

std::vector<std::string> splitWords(const std::string& text)
{
    std::istringstream ss(text);
    std::vector<std::string> words;
    std::string w;
    while (ss >> w)
        words.push_back(w);
    return words;
}

}  // namespace detail
}  // namespace sec
}  // namespace cv

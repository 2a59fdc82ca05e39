// Small helpers shared by the three YAML readers (scene, ontology, rules): one way to open, one way to
// read a list of words, so every parser reports errors the same way (file, key, entry).
#include "precomp.hpp"
#include <fstream>
#include <sys/stat.h>

namespace cv {
namespace sec {
namespace detail {

namespace {

/** Length of the UTF-8 sequence starting at text[i] (1-4), or 0 if it is not valid UTF-8 there. */
size_t utf8Length(const std::string& text, size_t i) {
    const unsigned char lead = (unsigned char)text[i];
    const size_t n = lead < 0x80                    ? 1
                     : lead >= 0xC2 && lead <= 0xDF ? 2
                     : lead >= 0xE0 && lead <= 0xEF ? 3
                     : lead >= 0xF0 && lead <= 0xF4 ? 4
                                                    : 0;
    if (n == 0 || i + n > text.size()) return 0;
    for (size_t k = 1; k < n; ++k)
        if (((unsigned char)text[i + k] & 0xC0) != 0x80) return 0;
    return n;
}

/** YAML is UTF-8 text: every reader rejects NUL and other control bytes and malformed UTF-8 first, naming
    the line (binary input made OpenCV 4.6's parser hang, fuzz/regressions/sec_*). */
void requireText(const std::string& text, const std::string& source) {
    int line = 1;
    for (size_t i = 0; i < text.size();) {
        const unsigned char c = (unsigned char)text[i];
        const size_t n = utf8Length(text, i);
        if (n == 0 || (c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F)
            CV_Error(cv::Error::StsBadArg, cv::format("%s: line %d: byte 0x%02X is not YAML text (UTF-8 without "
                                                      "control characters)",
                                                      source.c_str(), line, c));
        line += c == '\n';
        i += n;
    }
}

}  // namespace

YamlNode openYaml(const std::string& yamlText, const std::string& source) {
    // Not cv::FileStorage: OpenCV 4.6's parser hangs on small malformed text (fuzz/regressions/, issue #17).
    if (yamlText.size() <= YamlLimits::maxBytes)  // else parseYaml names the limit without a scan
        requireText(yamlText, source);
    return parseYaml(yamlText, source);
}

std::string readTextFile(const std::string& filename, const std::string& what) {
    // a regular file of at most YamlLimits::maxBytes: a path to /dev/zero or a FIFO must not read forever
    struct stat st;
    if (::stat(filename.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
        CV_Error(cv::Error::StsBadArg, what + " file '" + filename + "' cannot be read (not a regular file)");
    if ((size_t)st.st_size > YamlLimits::maxBytes)
        CV_Error(cv::Error::StsBadArg,
                 cv::format("%s file '%s': %lld bytes, more than the %zu a YAML file may have", what.c_str(),
                            filename.c_str(), (long long)st.st_size, YamlLimits::maxBytes));
    std::ifstream in(filename, std::ios::binary);
    if (!in) CV_Error(cv::Error::StsBadArg, what + " file '" + filename + "' cannot be read");
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::vector<std::string> readStringList(const YamlNode& node, const std::string& source, const std::string& key) {
    std::vector<std::string> out;
    if (node.isNone()) return out;
    if (node.isString()) {
        out.push_back(node.text);
        return out;
    }
    if (!node.isSeq())
        CV_Error(cv::Error::StsBadArg, cv::format("%s: key '%s' (line %d): expected a list of names", source.c_str(),
                                                  key.c_str(), node.line));
    for (size_t i = 0; i < node.size(); ++i) {
        if (!node.items[i].isString())
            CV_Error(cv::Error::StsBadArg, cv::format("%s: key '%s' entry %d (line %d): expected a name",
                                                      source.c_str(), key.c_str(), (int)i, node.items[i].line));
        out.push_back(node.items[i].text);
    }
    return out;
}

std::vector<std::string> splitWords(const std::string& text) {
    std::istringstream ss(text);
    std::vector<std::string> words;
    std::string w;
    while (ss >> w) words.push_back(w);
    return words;
}

}  // namespace detail
}  // namespace sec
}  // namespace cv

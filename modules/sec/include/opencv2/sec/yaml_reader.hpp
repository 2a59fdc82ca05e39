// The YAML subset of the sec files, read without cv::FileStorage (issue #17: OpenCV 4.6's parser hangs on
// small malformed text). One tree type for the scene, ontology and rules readers, the `sec table38` table and
// secperc's intrinsics file (exported for those two; not a general YAML API, hence namespace detail).
#ifndef OPENCV_SEC_YAML_READER_HPP
#define OPENCV_SEC_YAML_READER_HPP

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace cv {
namespace sec {
namespace detail {

/** Limits of parseYaml(): deeper nesting, more nodes or a longer text is rejected, never recursed into. */
struct YamlLimits {
    static constexpr int maxDepth = 64;            ///< nested collections (the sec files use 4)
    static constexpr size_t maxNodes = 1000000;    ///< scalars plus collections
    static constexpr size_t maxBytes = 64u << 20;  ///< input text
};

/** One node of a parsed YAML document: a scalar, a sequence, a map (entries in file order) or none (an
    empty value, or a key that is not there). Scalars keep whether they were written plain, because a plain
    `12` is a number and a quoted `"12"` a string, as in cv::FileNode. */
struct CV_EXPORTS YamlNode {
    enum Kind { NONE, SCALAR, SEQ, MAP };
    Kind kind = NONE;
    int line = 0;                 ///< 1-based line where the node starts (0: not in the file)
    std::string key;              ///< the node's key in its parent map
    std::string text;             ///< scalar value, quotes and escapes resolved
    bool plain = false;           ///< scalar written without quotes
    std::vector<YamlNode> items;  ///< sequence entries or map values (each with its key)

    bool isNone() const { return kind == NONE; }
    bool isSeq() const { return kind == SEQ; }
    bool isMap() const { return kind == MAP; }
    /** A scalar that is not a plain number (cv::FileNode::isString). */
    bool isString() const;
    /** A plain scalar that is a decimal integer in int range (cv::FileNode::isInt). */
    bool isInt() const;
    /** The value of an isInt() scalar. */
    int toInt() const;
    size_t size() const { return items.size(); }
    /** The value at @p name of a map; a NONE node if this is not a map or has no such key. */
    const YamlNode& operator[](const std::string& name) const;
};

/** Parses one YAML document of the subset: block maps and sequences (indented with spaces), flow `[...]` and
    `{...}`, plain, 'single' and "double" quoted scalars (single line), `#` comments, leading `%` directive
    lines (`%YAML:1.0` as cv::FileStorage writes it) and `---` / `...` markers. Anchors, aliases, tags,
    block scalars (`|`, `>`), complex keys and a second document are rejected. Any error is
    CV_Error(StsBadArg) "<source>: line <n>: not valid YAML: <what>" plus the key path where it happened. */
CV_EXPORTS YamlNode parseYaml(const std::string& text, const std::string& source);

/** Parses untrusted YAML text (parseYaml) after checking it is UTF-8 text without control characters; any
    error is StsBadArg naming @p source and the line. */
CV_EXPORTS YamlNode openYaml(const std::string& yamlText, const std::string& source);
/** Reads a whole text file; CV_Error(StsBadArg) naming @p what and the file if it cannot be read. */
CV_EXPORTS std::string readTextFile(const std::string& filename, const std::string& what);

}  // namespace detail
}  // namespace sec
}  // namespace cv

#endif

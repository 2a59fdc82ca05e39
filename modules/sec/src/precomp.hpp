#ifndef OPENCV_SEC_PRECOMP_HPP
#define OPENCV_SEC_PRECOMP_HPP

#include "opencv2/sec.hpp"
#include "yaml_reader.hpp"
#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

namespace cv {
namespace sec {
namespace detail {

/** Parses untrusted YAML text (parseYaml) after checking it is UTF-8 text; any error is StsBadArg naming
    @p source and the line. */
YamlNode openYaml(const std::string& yamlText, const std::string& source);
/** Reads a whole text file; CV_Error(StsBadArg) naming @p what and the file if it cannot be read. */
std::string readTextFile(const std::string& filename, const std::string& what);
/** Reads a sequence of strings at @p key (a scalar string counts as a one-element list). */
std::vector<std::string> readStringList(const YamlNode& node, const std::string& source, const std::string& key);
/** Splits on white space. */
std::vector<std::string> splitWords(const std::string& text);

}  // namespace detail
}  // namespace sec
}  // namespace cv

#endif

namespace cv {
namespace sec {
namespace detail {
/** The relations after an action (ActionEffect on the SEM only; a created piece is appended). Used by
    simulateAction() and, without copying object names, by the planner's inner loop. */
SemanticEventMatrix applyEffect(const SemanticEventMatrix& sem, const std::vector<int>& levels,
                                const ActionEffect& effect, const RoleBinding& roles);
}  // namespace detail
}  // namespace sec
}  // namespace cv

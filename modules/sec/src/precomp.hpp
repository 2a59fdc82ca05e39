#ifndef OPENCV_SEC_PRECOMP_HPP
#define OPENCV_SEC_PRECOMP_HPP

#include "opencv2/sec.hpp"
#include "opencv2/sec/yaml_reader.hpp"
#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

namespace cv {
namespace sec {
namespace detail {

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

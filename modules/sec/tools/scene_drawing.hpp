// Pictures of SEC scenes for the `sec draw` subcommand: the touching graph laid out by height above the
// supports (Fig. 3.9 style), and a plan as a strip of the predicted scenes after every step.
#ifndef SEC_TOOL_SCENE_DRAWING_HPP
#define SEC_TOOL_SCENE_DRAWING_HPP

#include <opencv2/core.hpp>
#include <opencv2/sec.hpp>

#include <string>
#include <vector>

namespace sectool {

/** One panel: @p scene's objects as boxes in rows by objectLevels() (supports at the bottom), T relations
as lines; with @p main >= 0 the object is highlighted and the objects of its Fig. 3.9 subgraphs are coloured
by type (side blue, tower green). @p title is written above the graph. */
cv::Mat drawScene(const cv::sec::Scene& scene, int main, const std::string& title, cv::Size size);

/** Panels side by side (the same size each) on a white canvas. */
cv::Mat concatPanels(const std::vector<cv::Mat>& panels);

}  // namespace sectool

#endif

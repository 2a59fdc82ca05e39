// A cv::sec scene from relations, names and supports with one object (the hand) left out; used wherever
// this module hands a scene to cv::sec (simulator ground truth, the pipeline, recognition).
#ifndef OPENCV_SECPERC_SCENE_VIEW_HPP
#define OPENCV_SECPERC_SCENE_VIEW_HPP

#include "precomp.hpp"

namespace cv {
namespace secperc {
namespace detail {

/** The scene of @p all (names @p names, supports @p supports) without object @p leaveOut (-1: keep all);
    ids above leaveOut shift down by one. */
inline sec::Scene sceneWithout(const sec::SemanticEventMatrix& all, const std::vector<std::string>& names,
                               const std::vector<int>& supports, int leaveOut) {
    std::vector<int> keep;
    for (int i = 0; i < all.size(); ++i)
        if (i != leaveOut) keep.push_back(i);
    sec::Scene s;
    s.sem = sec::SemanticEventMatrix((int)keep.size());
    for (int a = 0; a < (int)keep.size(); ++a) {
        sec::Object o;
        o.id = a;
        o.name = names[keep[a]];
        s.objects.push_back(o);
        if (std::find(supports.begin(), supports.end(), keep[a]) != supports.end()) s.supports.push_back(a);
        for (int b = a + 1; b < (int)keep.size(); ++b) s.sem.set(a, b, all.at(keep[a], keep[b]));
    }
    // the `touching` list form cannot hold A (an object lost or not yet seen): write `sem` rows then
    s.touchingList = true;
    for (int a = 0; a < s.sem.size(); ++a)
        for (int b = a + 1; b < s.sem.size(); ++b) s.touchingList &= s.sem.at(a, b) != sec::REL_ABSENT;
    return s;
}

}  // namespace detail
}  // namespace secperc
}  // namespace cv

#endif

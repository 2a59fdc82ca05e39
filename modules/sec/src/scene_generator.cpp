// Generated cluttered scenes (benchmark of the issue: 20 objects with towers, plan length 5).
#include "precomp.hpp"

namespace cv {
namespace sec {

Scene makeClutteredScene(int numObjects, int piledOnBoard, uint64 seed) {
    if (piledOnBoard < 0 || numObjects < 3 + piledOnBoard)
        CV_Error(cv::Error::StsBadArg, cv::format("makeClutteredScene: numObjects %d must be >= 3 + piledOnBoard %d",
                                                  numObjects, piledOnBoard));
    Scene s;
    auto add = [&s](const std::string& name) {
        Object o;
        o.id = s.size();
        o.name = name;
        s.objects.push_back(o);
        return o.id;
    };
    add("table");
    add("board");
    add("plate");
    for (int k = 0; k < piledOnBoard; ++k) add("pile_" + std::to_string(k));
    int firstClutter = s.size();
    for (int k = 0; s.size() < numObjects; ++k) add("clutter_" + std::to_string(k));
    s.supports = {0};
    s.sem = SemanticEventMatrix(s.size());
    s.sem.set(1, 0, REL_TOUCHING);
    s.sem.set(2, 0, REL_TOUCHING);
    for (int k = 0; k < piledOnBoard; ++k)
        s.sem.set(3 + k, k % 2 == 0 ? 1 : 3 + k - 1, REL_TOUCHING);  // towers of height two on the board
    cv::RNG rng(seed);
    for (int c = firstClutter; c < s.size(); ++c) {
        int kind = c == firstClutter ? 0 : rng.uniform(0, 3);
        int other = c == firstClutter ? 0 : rng.uniform(firstClutter, c);
        if (kind == 0) {
            s.sem.set(c, 0, REL_TOUCHING);  // on the table
        } else if (kind == 1) {
            s.sem.set(c, other, REL_TOUCHING);  // on top of an earlier clutter object
        } else {
            s.sem.set(c, 0, REL_TOUCHING);  // on the table, beside an earlier clutter object
            s.sem.set(c, other, REL_TOUCHING);
        }
    }
    s.validate("makeClutteredScene");
    return s;
}

}  // namespace sec
}  // namespace cv

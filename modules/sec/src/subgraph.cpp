// Subgraph decomposition around main (thesis 3.2.4, Fig. 3.9, Fig. 3.10).
#include "precomp.hpp"
#include <deque>

namespace cv {
namespace sec {

const char* structureName(StructureType t) {
    switch (t) {
        case STRUCT_ALONE:
            return "alone";
        case STRUCT_SIDE:
            return "side";
        default:
            return "tower";
    }
}

int parseStructure(const std::string& word) {
    if (word == "alone" || word == "a") return STRUCT_ALONE;
    if (word == "side" || word == "b") return STRUCT_SIDE;
    if (word == "tower" || word == "c") return STRUCT_TOWER;
    return -1;
}

std::vector<int> objectLevels(const Scene& scene) {
    // Supports are always below (3.2.4); an object's height is its touching distance to a support, so an
    // apple on a board on the table has height 2 and the board is the apple's support.
    int n = scene.size();
    std::vector<int> level(n, -1);
    std::deque<int> queue;
    for (int s : scene.supports) {
        level[s] = 0;
        queue.push_back(s);
    }
    while (!queue.empty()) {
        int i = queue.front();
        queue.pop_front();
        for (int j = 0; j < n; ++j)
            if (j != i && level[j] < 0 && scene.sem.at(i, j) == REL_TOUCHING) {
                level[j] = level[i] + 1;
                queue.push_back(j);
            }
    }
    return level;
}

std::vector<Subgraph> decomposeAround(const Scene& scene, int main, const std::vector<int>& levels) {
    if (main < 0 || main >= scene.size())
        CV_Error(cv::Error::StsBadArg,
                 cv::format("decomposeAround: main id %d out of range [0, %d)", main, scene.size()));
    std::vector<Subgraph> out;
    if (levels[main] <= 0) return out;  // a support, absent or hanging: no Fig. 3.9 structure applies
    Subgraph base;
    base.main = main;
    std::vector<int> others;
    for (int j = 0; j < scene.size(); ++j) {
        if (j == main || scene.sem.at(main, j) != REL_TOUCHING) continue;
        if (levels[j] < levels[main])
            base.supports.push_back(j);
        else
            others.push_back(j);
    }
    if (others.empty()) {
        out.push_back(base);  // Fig. 3.9a
        return out;
    }
    for (int j : others) {
        Subgraph g = base;
        g.primary = j;
        g.type = levels[j] == levels[main] ? STRUCT_SIDE : STRUCT_TOWER;  // Fig. 3.9b / 3.9c
        out.push_back(g);
    }
    return out;
}

std::vector<Subgraph> decomposeAround(const Scene& scene, int main) {
    return decomposeAround(scene, main, objectLevels(scene));
}

}  // namespace sec
}  // namespace cv

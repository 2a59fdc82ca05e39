// Semantic Event Chain (3.2.2) and Enriched SEC keyframe matrix (3.2.3, Eq. 3.2-3.5).
#include "precomp.hpp"

namespace cv {
namespace sec {

SemanticEventChain::SemanticEventChain(const std::vector<std::string>& objectNames) : names_(objectNames) {}

void SemanticEventChain::append(const SemanticEventMatrix& sem, int keyframe) {
    if (sem.size() != (int)names_.size())
        CV_Error(cv::Error::StsBadArg, cv::format("SemanticEventChain::append: SEM of size %d for %d objects",
                                                  sem.size(), (int)names_.size()));
    if (!keyframes_.empty() && keyframe <= keyframes_.back())
        CV_Error(cv::Error::StsBadArg, cv::format("SemanticEventChain::append: keyframe %d not after keyframe %d",
                                                  keyframe, keyframes_.back()));
    sems_.push_back(sem);
    keyframes_.push_back(keyframe);
}

const SemanticEventMatrix& SemanticEventChain::sem(int k) const {
    CV_CheckGE(k, 0, "SemanticEventChain::sem: k out of range");
    CV_CheckLT(k, length(), "SemanticEventChain::sem: k out of range");
    return sems_[k];
}

int SemanticEventChain::keyframe(int k) const {
    CV_CheckGE(k, 0, "SemanticEventChain::keyframe: k out of range");
    CV_CheckLT(k, length(), "SemanticEventChain::keyframe: k out of range");
    return keyframes_[k];
}

int SemanticEventChain::relationChanges() const {
    int total = 0;
    for (int k = 1; k < length(); ++k) total += sems_[k].countChanges(sems_[k - 1]);
    return total;
}

std::vector<std::string> SemanticEventChain::shortForm() const {
    // Fig. 3.5: drop the static relations, keep one line per pair that changes at least once.
    std::vector<std::string> lines;
    int n = (int)names_.size();
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) {
            bool changes = false;
            for (int k = 1; k < length(); ++k) changes = changes || sems_[k].at(i, j) != sems_[k - 1].at(i, j);
            if (!changes) continue;
            std::string line = names_[i] + " - " + names_[j] + ":";
            for (int k = 0; k < length(); ++k) line += std::string(" ") + relationLetter(sems_[k].at(i, j));
            lines.push_back(line);
        }
    return lines;
}

EnrichedSemanticEventMatrix::EnrichedSemanticEventMatrix(int n, int maxVectors)
    : maxVectors_(maxVectors), sem_(n), entries_((size_t)n * n) {
    CV_CheckGE(maxVectors, 1, "EnrichedSemanticEventMatrix: maxVectors (k of Eq. 3.5) must be >= 1");
}

void EnrichedSemanticEventMatrix::set(int i, int j, Relation r, const std::vector<cv::Vec3d>& directions) {
    if ((int)directions.size() > maxVectors_)
        CV_Error(cv::Error::StsBadArg, cv::format("EnrichedSemanticEventMatrix::set(%d, %d): %d pose vectors, "
                                                  "at most k = %d allowed",
                                                  i, j, (int)directions.size(), maxVectors_));
    for (size_t m = 0; m < directions.size(); ++m) {
        double len = cv::norm(directions[m]);
        if (std::abs(len - 1.0) > 1e-6)
            CV_Error(cv::Error::StsBadArg, cv::format("EnrichedSemanticEventMatrix::set(%d, %d): pose vector %d has "
                                                      "length %g, Eq. 3.5 needs unit vectors",
                                                      i, j, (int)m, len));
    }
    sem_.set(i, j, r);  // checks the indices
    int n = size();
    EnrichedRelation forward{r, directions}, backward{r, {}};
    for (const cv::Vec3d& d : directions)
        backward.directions.push_back(-d);  // Eq. 3.2: (j, i) holds the opposite directions
    entries_[(size_t)i * n + j] = forward;
    entries_[(size_t)j * n + i] = backward;
}

const EnrichedRelation& EnrichedSemanticEventMatrix::at(int i, int j) const {
    int n = size();
    if (i < 0 || j < 0 || i >= n || j >= n || i == j)
        CV_Error(cv::Error::StsOutOfRange, cv::format("EnrichedSemanticEventMatrix::at(%d, %d): not an "
                                                      "off-diagonal entry of a %d x %d matrix",
                                                      i, j, n, n));
    return entries_[(size_t)i * n + j];
}

EnrichedSemanticEventChain::EnrichedSemanticEventChain(const std::vector<std::string>& objectNames)
    : names_(objectNames) {}

void EnrichedSemanticEventChain::append(const EnrichedSemanticEventMatrix& k, int keyframe) {
    if (k.size() != (int)names_.size())
        CV_Error(cv::Error::StsBadArg,
                 cv::format("EnrichedSemanticEventChain::append: matrix of size %d for %d objects", k.size(),
                            (int)names_.size()));
    if (!keyframes_.empty() && keyframe <= keyframes_.back())
        CV_Error(cv::Error::StsBadArg,
                 cv::format("EnrichedSemanticEventChain::append: keyframe %d not after keyframe %d", keyframe,
                            keyframes_.back()));
    matrices_.push_back(k);
    keyframes_.push_back(keyframe);
}

const EnrichedSemanticEventMatrix& EnrichedSemanticEventChain::matrix(int k) const {
    CV_CheckGE(k, 0, "EnrichedSemanticEventChain::matrix: k out of range");
    CV_CheckLT(k, length(), "EnrichedSemanticEventChain::matrix: k out of range");
    return matrices_[k];
}

SemanticEventChain EnrichedSemanticEventChain::plain() const {
    SemanticEventChain chain(names_);
    for (int k = 0; k < length(); ++k) chain.append(matrices_[k].sem(), keyframes_[k]);
    return chain;
}

}  // namespace sec
}  // namespace cv

// Semantic Event Matrix (thesis 3.2.2): symmetric relation matrix, ids on the diagonal.
#include "precomp.hpp"

namespace cv {
namespace sec {

char relationLetter(Relation r) {
    switch (r) {
        case REL_TOUCHING:
            return 'T';
        case REL_ABSENT:
            return 'A';
        default:
            return 'N';
    }
}

SemanticEventMatrix::SemanticEventMatrix(int n, Relation fill) {
    CV_CheckGE(n, 0, "SemanticEventMatrix: object count n must not be negative");
    n_ = n;
    data_.assign((size_t)n * n, (uint8_t)fill);
    for (int i = 0; i < n; ++i) data_[(size_t)i * n + i] = 0;
}

Relation SemanticEventMatrix::at(int i, int j) const {
    if (i < 0 || j < 0 || i >= n_ || j >= n_)
        CV_Error(cv::Error::StsOutOfRange, cv::format("SemanticEventMatrix::at(%d, %d): size is %d", i, j, n_));
    return (Relation)data_[(size_t)i * n_ + j];
}

void SemanticEventMatrix::set(int i, int j, Relation r) {
    if (i < 0 || j < 0 || i >= n_ || j >= n_ || i == j)
        CV_Error(
            cv::Error::StsBadArg,
            cv::format("SemanticEventMatrix::set(%d, %d): not an off-diagonal entry of a %d x %d SEM", i, j, n_, n_));
    data_[(size_t)i * n_ + j] = (uint8_t)r;
    data_[(size_t)j * n_ + i] = (uint8_t)r;
}

int SemanticEventMatrix::addObject(Relation fill) {
    SemanticEventMatrix bigger(n_ + 1, fill);
    for (int i = 0; i < n_; ++i)
        for (int j = 0; j < n_; ++j)
            if (i != j) bigger.data_[(size_t)i * (n_ + 1) + j] = data_[(size_t)i * n_ + j];
    *this = bigger;
    return n_ - 1;
}

int SemanticEventMatrix::countChanges(const SemanticEventMatrix& other) const {
    CV_CheckEQ(n_, other.n_, "SemanticEventMatrix::countChanges: sizes differ");
    int changes = 0;
    for (int i = 0; i < n_; ++i)
        for (int j = i + 1; j < n_; ++j) changes += data_[(size_t)i * n_ + j] != other.data_[(size_t)i * n_ + j];
    return changes;
}

std::vector<std::string> SemanticEventMatrix::rows() const {
    std::vector<std::string> out;
    for (int i = 0; i < n_; ++i) {
        std::string row;
        for (int j = 0; j < n_; ++j) {
            if (j) row += ' ';
            row += i == j ? std::to_string(i) : std::string(1, relationLetter(at(i, j)));
        }
        out.push_back(row);
    }
    return out;
}

}  // namespace sec
}  // namespace cv

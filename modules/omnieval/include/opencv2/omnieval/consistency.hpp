// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIEVAL_CONSISTENCY_HPP
#define OPENCV_OMNIEVAL_CONSISTENCY_HPP

#include <opencv2/core.hpp>

namespace cv {
namespace omnieval {

//! @addtogroup omnieval
//! @{

/** @brief Quantile of the chi-square distribution: the x with P(X <= x) = p for X ~ chi2(dof).
The Wilson-Hilferty cube-root approximation gives the start, Newton steps on the regularised lower incomplete
gamma function P(dof / 2, x / 2) refine it to about 1e-10 relative (Wilson-Hilferty alone is 16 % off at dof 3,
p = 0.025). dof need not be an integer. Throws StsBadArg naming the parameter unless 0 < p < 1 and 0 < dof <= 1e7. */
CV_EXPORTS double chiSquareQuantile(double p, double dof);

/** @brief The regularised lower incomplete gamma function P(a, x) = gamma(a, x) / Gamma(a), the chi-square
distribution function at 2x for 2a degrees of freedom (series for x < a + 1, continued fraction above). Throws
StsBadArg unless a > 0 and x >= 0 (both finite). */
CV_EXPORTS double regularizedGammaP(double a, double x);

/** @brief Normalised squared error e^T C^{-1} e (NEES of an estimation error, NIS of an innovation). error: n x 1
or 1 x n, covariance n x n symmetric positive definite, both CV_64F or CV_32F. Throws StsBadArg naming the argument
for a size mismatch, a non-finite value or a covariance that is not symmetric positive definite. */
CV_EXPORTS double normalizedSquaredError(InputArray error, InputArray covariance);

/** @brief A two-sided interval of a chi-square statistic. */
struct CV_EXPORTS ChiSquareInterval {
    double lower = 0;  //!< lower bound
    double upper = 0;  //!< upper bound
    /** @brief lower <= value <= upper. */
    bool contains(double value) const { return value >= lower && value <= upper; }
};

/** @brief Where the mean of `count` independent chi-square values whose degrees of freedom sum to totalDof lies
with probability `confidence`: the sum is chi2(totalDof), so [q((1 - c) / 2), q((1 + c) / 2)] / count with q the
chiSquareQuantile() of totalDof. For the mean NEES of dimension n over N Monte Carlo runs: totalDof = n N,
count = N (Bar-Shalom, Li and Kirubarajan, "Estimation with Applications to Tracking and Navigation", 5.4). Throws
StsBadArg unless totalDof > 0, count >= 1 and 0 < confidence < 1. */
CV_EXPORTS ChiSquareInterval chiSquareMeanInterval(double totalDof, int count, double confidence = 0.95);

/** @brief Running mean of chi-square statistics (NEES or NIS values) with their degrees of freedom, and the
interval a consistent estimator's mean falls in (chiSquareMeanInterval() of the summed dof). Valid for
independent values: the NIS of a consistent filter over time (its innovations are white), or the NEES of one
time over independent runs, not the NEES of one run over time (its errors are correlated). */
struct CV_EXPORTS ChiSquareMean {
    int count = 0;   //!< values added
    double sum = 0;  //!< their sum
    double dof = 0;  //!< their summed degrees of freedom
    /** @brief Adds a value with its dof (value >= 0 and dof > 0, finite; StsBadArg naming the argument). */
    void add(double value, double valueDof);
    /** @brief sum / count (0 when empty). */
    double mean() const { return count > 0 ? sum / count : 0.0; }
    /** @brief dof / count: the mean's expectation for a consistent estimator (0 when empty). */
    double expectedMean() const { return count > 0 ? dof / count : 0.0; }
    /** @brief chiSquareMeanInterval(dof, count, confidence); StsBadArg when empty. */
    ChiSquareInterval interval(double confidence = 0.95) const;
};

//! @}

}  // namespace omnieval
}  // namespace cv

#endif

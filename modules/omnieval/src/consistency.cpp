// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Chi-square quantiles and normalised squared errors for filter consistency checks (NEES / NIS, issue #19).
// The incomplete gamma function follows its series and Legendre's continued fraction (Abramowitz and Stegun
// 6.5.29, 6.5.31), evaluated with Lentz's method.
#include "precomp.hpp"
#include "opencv2/omnieval/consistency.hpp"
#include <limits>

namespace cv {
namespace omnieval {

namespace {

constexpr double kEps = 1e-15;
constexpr int kMaxTerms = 100000;  // the series needs about sqrt(a) terms per digit; 1e7 dof fits
constexpr double kMaxDof = 1e7;

/** log of x^a e^-x / Gamma(a), the common factor of the series and the continued fraction. */
double logPrefactor(double a, double x) { return a * std::log(x) - x - std::lgamma(a); }

/** P(a, x) by its power series: e^-x x^a / Gamma(a + 1) * sum_n x^n / ((a + 1) ... (a + n)); for x < a + 1. */
double gammaPSeries(double a, double x) {
    double term = 1 / a, sum = term;
    for (int n = 1; n < kMaxTerms && std::abs(term) > std::abs(sum) * kEps; ++n) {
        term *= x / (a + n);
        sum += term;
    }
    return sum * std::exp(logPrefactor(a, x));
}

/** Q(a, x) = 1 - P(a, x) by Legendre's continued fraction (modified Lentz); for x >= a + 1. */
double gammaQFraction(double a, double x) {
    const double tiny = 1e-300;
    double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
    for (int i = 1; i < kMaxTerms; ++i) {
        const double an = -i * (i - a);
        b += 2;
        d = an * d + b;
        if (std::abs(d) < tiny) d = tiny;
        c = b + an / c;
        if (std::abs(c) < tiny) c = tiny;
        d = 1 / d;
        const double step = d * c;
        h *= step;
        if (std::abs(step - 1) < kEps) break;
    }
    return std::exp(logPrefactor(a, x)) * h;
}

/** Quantile of the standard normal: Newton on Phi(z) = p from 0 (Phi is concave on the side of the root, so the
    iterates approach it monotonically without overshooting). */
double normalQuantile(double p) {
    const double target = p > 0.5 ? p : 1 - p;
    double z = 0;
    for (int i = 0; i < 200; ++i) {
        const double f = 0.5 * std::erfc(-z / std::sqrt(2.0)) - target;
        const double step = f / (std::exp(-0.5 * z * z) / std::sqrt(2 * CV_PI));
        z -= step;
        if (std::abs(step) < 1e-12 * std::max(1.0, std::abs(z))) break;
    }
    return p > 0.5 ? z : -z;
}

/** The chi-square density at x > 0 for dof degrees of freedom. */
double chiSquareDensity(double x, double dof) {
    const double k = 0.5 * dof;
    return std::exp((k - 1) * std::log(x) - 0.5 * x - k * std::log(2.0) - std::lgamma(k));
}

void requireFinite(const Mat& m, const char* what) {
    if (!cv::checkRange(m)) CV_Error_(Error::StsBadArg, ("normalizedSquaredError: %s must be finite", what));
}

}  // namespace

double regularizedGammaP(double a, double x) {
    if (!(std::isfinite(a) && a > 0)) CV_Error_(Error::StsBadArg, ("regularizedGammaP: a must be > 0, got %g", a));
    if (!(std::isfinite(x) && x >= 0)) CV_Error_(Error::StsBadArg, ("regularizedGammaP: x must be >= 0, got %g", x));
    if (x == 0) return 0;
    return x < a + 1 ? gammaPSeries(a, x) : 1 - gammaQFraction(a, x);
}

double chiSquareQuantile(double p, double dof) {
    if (!(p > 0 && p < 1)) CV_Error_(Error::StsBadArg, ("chiSquareQuantile: p must be in (0, 1), got %g", p));
    if (!(dof > 0 && dof <= kMaxDof))
        CV_Error_(Error::StsBadArg, ("chiSquareQuantile: dof must be in (0, 1e7], got %g", dof));
    // Wilson-Hilferty: (X / dof)^(1/3) is nearly normal with mean 1 - 2 / (9 dof) and variance 2 / (9 dof).
    const double v = 2 / (9 * dof);
    const double cube = 1 - v + normalQuantile(p) * std::sqrt(v);
    double x = cube > 0 ? dof * cube * cube * cube : 1e-3 * dof;
    // Newton on the distribution function inside a bracket [lo, hi] that always holds the root (bisection
    // when a step leaves it: the density is steep near 0 for small dof).
    double lo = 0, hi = std::max(x, dof);
    while (regularizedGammaP(0.5 * dof, 0.5 * hi) < p) hi *= 2;
    for (int i = 0; i < 200; ++i) {
        const double f = regularizedGammaP(0.5 * dof, 0.5 * x) - p;
        if (f < 0)
            lo = x;
        else
            hi = x;
        double next = x - f / chiSquareDensity(x, dof);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (std::abs(next - x) <= 1e-12 * x) return next;
        x = next;
    }
    return x;
}

double normalizedSquaredError(InputArray error, InputArray covariance) {
    Mat e, C;
    if (error.empty() || error.channels() != 1 || (error.depth() != CV_64F && error.depth() != CV_32F))
        CV_Error(Error::StsBadArg, "normalizedSquaredError: error must be a non-empty CV_64F or CV_32F vector");
    if (covariance.empty() || covariance.channels() != 1 ||
        (covariance.depth() != CV_64F && covariance.depth() != CV_32F))
        CV_Error(Error::StsBadArg, "normalizedSquaredError: covariance must be a non-empty CV_64F or CV_32F matrix");
    error.getMat().convertTo(e, CV_64F);
    covariance.getMat().convertTo(C, CV_64F);
    if (e.rows != 1 && e.cols != 1)
        CV_Error_(Error::StsBadArg,
                  ("normalizedSquaredError: error must be n x 1 or 1 x n, got %d x %d", e.rows, e.cols));
    e = e.reshape(1, (int)e.total());
    const int n = e.rows;
    if (C.rows != n || C.cols != n)
        CV_Error_(Error::StsBadArg,
                  ("normalizedSquaredError: covariance must be %d x %d (the error's size), got %d x %d", n, n, C.rows,
                   C.cols));
    requireFinite(e, "error");
    requireFinite(C, "covariance");
    const double tol = 1e-9 * std::max(1.0, cv::norm(C, NORM_INF));
    if (cv::norm(C - C.t(), NORM_INF) > tol)
        CV_Error(Error::StsBadArg, "normalizedSquaredError: covariance must be symmetric");
    // Cholesky C = L L^T, then |L^-1 e|^2 = e^T C^-1 e.
    Mat L = Mat::zeros(n, n, CV_64F);
    for (int j = 0; j < n; ++j) {
        double d = C.at<double>(j, j);
        for (int k = 0; k < j; ++k) d -= L.at<double>(j, k) * L.at<double>(j, k);
        if (!(d > 0)) CV_Error(Error::StsBadArg, "normalizedSquaredError: covariance must be positive definite");
        L.at<double>(j, j) = std::sqrt(d);
        for (int i = j + 1; i < n; ++i) {
            double s = C.at<double>(i, j);
            for (int k = 0; k < j; ++k) s -= L.at<double>(i, k) * L.at<double>(j, k);
            L.at<double>(i, j) = s / L.at<double>(j, j);
        }
    }
    double sum = 0;
    std::vector<double> y(n);
    for (int i = 0; i < n; ++i) {
        double s = e.at<double>(i);
        for (int k = 0; k < i; ++k) s -= L.at<double>(i, k) * y[k];
        y[i] = s / L.at<double>(i, i);
        sum += y[i] * y[i];
    }
    return sum;
}

ChiSquareInterval chiSquareMeanInterval(double totalDof, int count, double confidence) {
    if (!(totalDof > 0 && totalDof <= kMaxDof))
        CV_Error_(Error::StsBadArg, ("chiSquareMeanInterval: totalDof must be in (0, 1e7], got %g", totalDof));
    if (count < 1) CV_Error_(Error::StsBadArg, ("chiSquareMeanInterval: count must be >= 1, got %d", count));
    if (!(confidence > 0 && confidence < 1))
        CV_Error_(Error::StsBadArg, ("chiSquareMeanInterval: confidence must be in (0, 1), got %g", confidence));
    ChiSquareInterval out;
    out.lower = chiSquareQuantile(0.5 * (1 - confidence), totalDof) / count;
    out.upper = chiSquareQuantile(0.5 * (1 + confidence), totalDof) / count;
    return out;
}

void ChiSquareMean::add(double value, double valueDof) {
    if (!(std::isfinite(value) && value >= 0))
        CV_Error_(Error::StsBadArg, ("ChiSquareMean::add: value must be finite and >= 0, got %g", value));
    if (!(std::isfinite(valueDof) && valueDof > 0))
        CV_Error_(Error::StsBadArg, ("ChiSquareMean::add: valueDof must be finite and > 0, got %g", valueDof));
    ++count;
    sum += value;
    dof += valueDof;
}

ChiSquareInterval ChiSquareMean::interval(double confidence) const {
    if (count == 0) CV_Error(Error::StsBadArg, "ChiSquareMean::interval: no values added (count is 0)");
    return chiSquareMeanInterval(dof, count, confidence);
}

}  // namespace omnieval
}  // namespace cv

// Noise and PSNR of thesis 2.3.3, shared by the tools and the bench/ programs so every table
// uses exactly the same corruption. Header-only on purpose: each tool stays one file plus headers.
#ifndef EPF_SAMPLES_NOISE_PROTOCOL_HPP
#define EPF_SAMPLES_NOISE_PROTOCOL_HPP

#include <opencv2/core.hpp>
#include <cmath>
#include <limits>

namespace epf_protocol {

/** clean8u in CV_32F plus Gaussian noise of standard deviation sigma on every value (none for sigma 0). */
inline cv::Mat withGaussianNoise(const cv::Mat& clean8u, cv::RNG& rng, double sigma) {
    CV_Assert(clean8u.depth() == CV_8U && clean8u.dims == 2);
    cv::Mat noisy;
    clean8u.convertTo(noisy, CV_MAKETYPE(CV_32F, clean8u.channels()));
    if (sigma > 0) {
        cv::Mat gauss(noisy.size(), noisy.type());
        rng.fill(gauss, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(sigma));
        noisy += gauss;
    }
    return noisy;
}

/** Gaussian noise of standard deviation sigma on every channel of every pixel, then, with probability
    spFraction per pixel, ONE uniformly chosen channel of that pixel set to 0 or 255 (equal odds).
    The result is saturated to CV_8U. Same seed -> same noise (cv::RNG is deterministic). */
inline cv::Mat addThesisNoise(const cv::Mat& clean8u, uint64_t seed, double sigma = 5.0, double spFraction = 0.04) {
    cv::RNG rng(seed);
    cv::Mat noisy = withGaussianNoise(clean8u, rng, sigma);
    const int cn = noisy.channels();
    if (spFraction > 0) {
        for (int y = 0; y < noisy.rows; ++y) {
            float* row = noisy.ptr<float>(y);
            for (int x = 0; x < noisy.cols; ++x) {
                if (rng.uniform(0.0, 1.0) >= spFraction) continue;
                const int channel = rng.uniform(0, cn);
                row[x * cn + channel] = rng.uniform(0, 2) ? 255.f : 0.f;
            }
        }
    }
    cv::Mat out;
    noisy.convertTo(out, clean8u.type());
    return out;
}

/** How impulses hit an image (addImpulseNoise). */
enum class Impulses {
    none,
    wholePixel,   //!< every channel of the pixel to 0, or every channel to 255 (dead / hot pixels, specks)
    perElement,   //!< each value independently to 0 or 255 (salt-and-pepper per channel)
    randomValued  //!< each value independently to a uniform random value in 0..255
};

/** Gaussian noise of standard deviation sigma on every value, then impulses: with probability `fraction`
    per pixel (wholePixel) or per value (perElement, randomValued), equal odds of 0 and 255 for
    salt-and-pepper. Saturated to CV_8U; same seed -> same noise. */
inline cv::Mat addImpulseNoise(const cv::Mat& clean8u, uint64_t seed, double sigma, Impulses kind, double fraction) {
    cv::RNG rng(seed);
    cv::Mat noisy = withGaussianNoise(clean8u, rng, sigma);
    const int cn = noisy.channels();
    for (int y = 0; y < noisy.rows && kind != Impulses::none; ++y) {
        float* row = noisy.ptr<float>(y);
        for (int x = 0; x < noisy.cols; ++x) {
            if (kind == Impulses::wholePixel) {
                if (rng.uniform(0.0, 1.0) >= fraction) continue;
                const float v = rng.uniform(0, 2) ? 255.f : 0.f;
                for (int c = 0; c < cn; ++c) row[x * cn + c] = v;
                continue;
            }
            for (int c = 0; c < cn; ++c) {
                if (rng.uniform(0.0, 1.0) >= fraction) continue;
                row[x * cn + c] = kind == Impulses::randomValued ? (float)rng.uniform(0, 256)
                                  : rng.uniform(0, 2)            ? 255.f
                                                                 : 0.f;
            }
        }
    }
    cv::Mat out;
    noisy.convertTo(out, clean8u.type());
    return out;
}

/** Root mean square error over all channels of all pixels. */
inline double rmse(const cv::Mat& a, const cv::Mat& b) {
    CV_Assert(a.size == b.size && a.type() == b.type());
    const double n = double(a.total()) * a.channels();
    return cv::norm(a, b, cv::NORM_L2) / std::sqrt(n);
}

/** PSNR = 20 log10(peak / RMSE) (thesis Eq. 2.15 with peak 255 for 8-bit images). */
inline double psnr(const cv::Mat& clean, const cv::Mat& test, double peak = 255.0) {
    const double e = rmse(clean, test);
    return e > 0 ? 20.0 * std::log10(peak / e) : std::numeric_limits<double>::infinity();
}

}  // namespace epf_protocol

#endif

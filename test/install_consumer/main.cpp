// Filters a synthetic step with an outlier through the installed library and checks the result.
#include <opencv2/epf.hpp>
#include <cstdio>

int main() {
    cv::Mat s(1, 64, CV_32F);
    for (int i = 0; i < 64; ++i) s.at<float>(i) = i < 32 ? 10.f : 90.f;
    s.at<float>(10) = 70.f;
    cv::Mat out;
    cv::epf::edgePreservingFilter(s, out, 9, 20);
    const bool ok = std::abs(out.at<float>(10) - 10.f) < 1.f && std::abs(out.at<float>(40) - 90.f) < 1.f;
    std::printf("consumer: outlier %.2f -> %.2f, %s\n", s.at<float>(10), out.at<float>(10), ok ? "ok" : "WRONG");
    return ok ? 0 : 1;
}

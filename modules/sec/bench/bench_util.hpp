// Helpers of the sec bench programs: the machine line and medians.
#ifndef SEC_BENCH_UTIL_HPP
#define SEC_BENCH_UTIL_HPP

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

namespace sec_bench {

/** The CPU model from /proc/cpuinfo ("unknown" elsewhere). */
inline std::string cpuModel() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.compare(0, 10, "model name") == 0) return line.substr(line.find(':') + 2);
    return "unknown";
}

/** Median (the mean of the two middle values for an even count); @p v must not be empty. */
inline double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    size_t h = v.size() / 2;
    return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

}  // namespace sec_bench

#endif

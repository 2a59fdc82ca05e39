// The machine line every bench table ends with.
#ifndef SECPERC_BENCH_MACHINE_HPP
#define SECPERC_BENCH_MACHINE_HPP

#include <fstream>
#include <string>

/** The CPU model from /proc/cpuinfo ("unknown" elsewhere). */
inline std::string cpuModel() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
    return "unknown";
}

#endif

// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The memory monitor of the soak programs (epf_soak, omnivo_soak; issue #17 "a soak run ... with memory flat"):
// samples the resident set (VmRSS) and its peak (VmHWM) from /proc/self/status every block of frames with the
// wall time per frame and program-specific columns, judges whether the resident set stayed flat after the
// warm-up, and prints the Markdown table with the command and the machine or writes it as JSON.
#ifndef ROBOVISION_BENCH_SOAK_MONITOR_HPP
#define ROBOVISION_BENCH_SOAK_MONITOR_HPP

#include "robovision/cli.hpp"
#include "robovision/json_writer.hpp"
#include <opencv2/core/utility.hpp>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace rv {
namespace soak {

/** A "Key: value kB" line of /proc/self/status in MiB, -1 if absent (not Linux). */
inline double procStatusMiB(const std::string& key) {
    std::ifstream in("/proc/self/status");
    for (std::string line; std::getline(in, line);)
        if (line.compare(0, key.size() + 1, key + ":") == 0) return std::atof(line.c_str() + key.size() + 1) / 1024.0;
    return -1;
}

/** The first line of a /proc file that starts with `prefix` (without it), "unknown" if none. */
inline std::string procLine(const char* file, const std::string& prefix) {
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);)
        if (line.compare(0, prefix.size(), prefix) == 0) return line.substr(prefix.size());
    return "unknown";
}

/** "nproc N, CPU, OpenCV x.y.z, load average a b c": the machine line of every soak report. */
inline std::string machineLine() {
    std::string cpu = procLine("/proc/cpuinfo", "model name");
    cpu = cpu.substr(std::min(cpu.size(), cpu.find(':') + 2));
    const std::string load = procLine("/proc/loadavg", "");
    return "nproc " + std::to_string(std::thread::hardware_concurrency()) + ", CPU \"" + cpu + "\", OpenCV " +
           CV_VERSION + ", load average " + load.substr(0, load.find(' ', load.find(' ', load.find(' ') + 1) + 1));
}

/** The options every soak program takes: --frames, --every (frames per sample), --threads, --out, --bound-mib,
    --warmup (fraction of the run before the baseline sample). */
struct SoakRun {
    long frames = 100000;
    long every = 1000;
    int threads = 1;
    std::string out;  // JSON report, "" = none
    double boundMiB = 2;
    double warmupFraction = 0.1;  // the baseline is the first sample from 10 % of the run on
    double boundFraction = 0.01;  // ... and the bound at least 1 % of it

    static SoakRun fromArgs(const rv::cli::Args& args) {
        SoakRun r;
        r.frames = args.integer("--frames", r.frames, 10, 100000000L);
        r.every = args.integer("--every", std::min(r.every, std::max(1L, r.frames / 10)), 1, r.frames);
        r.threads = (int)args.integer("--threads", r.threads, 1, 64);
        r.out = args.str("--out");
        r.boundMiB = args.real("--bound-mib", r.boundMiB, 0, 1e6);
        r.warmupFraction = args.real("--warmup", r.warmupFraction, 0, 0.9);
        return r;
    }
    /** The declared options above with their --help lines, then the program's own. */
    static std::vector<rv::cli::Option> options(const std::vector<rv::cli::Option>& programOptions) {
        std::vector<rv::cli::Option> all = {
            {"--frames", true, "frames to run (default 100000)"},
            {"--every", true, "frames per memory sample (default 1000, at most frames / 10)"},
            {"--threads", true, "cv::setNumThreads (default 1)"},
            {"--out", true, "also write the report as JSON to this file (atomic write)"},
            {"--bound-mib", true, "flat: growth after the warm-up below max(this, 1 % of the RSS); default 2"},
            {"--warmup", true, "fraction of the run before the baseline sample (default 0.1)"}};
        all.insert(all.end(), programOptions.begin(), programOptions.end());
        return all;
    }
    /** True (after printing the help text) if --help was given: the program then exits 0. */
    static bool printedHelp(const rv::cli::Args& args, const char* program) {
        if (args.helpRequested()) std::printf("%s", args.helpText(program).c_str());
        return args.helpRequested();
    }
};

/** One sample: after `frame` frames. */
struct MemorySample {
    long frame = 0;
    double rssMiB = 0, hwmMiB = 0;  // VmRSS, VmHWM
    double msPerFrame = 0;          // wall time of the block's frames, whole loop (input making included)
    std::vector<double> extra;      // the program's columns (SoakMonitor's extraColumns)
};

/** Whether the resident set stayed flat after the warm-up: growth = highest RSS from the baseline sample on minus
    the baseline, flat if below the bound; slope = least-squares RSS growth per frame over the same samples. */
struct MemoryVerdict {
    long baselineFrame = 0;  // -1: fewer than two samples after the warm-up, not judged
    double baselineMiB = 0, lastMiB = 0, growthMiB = 0, boundMiB = 0, bytesPerFrame = 0;
    bool flat = false;
};

/** The monitor: call frameDone(n) after every frame (n counted from 1). */
class SoakMonitor {
public:
    /** A program-specific column: its header and printf decimals. */
    struct Column {
        std::string name;
        int decimals;
    };
    SoakMonitor(long every, std::vector<Column> extraColumns) : every_(every), columns_(std::move(extraColumns)) {
        restartClock();
    }

    /** True when frame n (from 1) closes a block: then call sample(). */
    bool due(long n) const { return n % every_ == 0; }
    /** Records the sample after n frames; `extra` holds one value per extra column. */
    void sample(long n, std::vector<double> extra) {
        CV_Assert(extra.size() == columns_.size());
        MemorySample s;
        s.frame = n;
        s.rssMiB = procStatusMiB("VmRSS");
        s.hwmMiB = procStatusMiB("VmHWM");
        const long frames = n - lastFrame_;
        s.msPerFrame =
            frames > 0 ? (double)(cv::getTickCount() - blockStart_) * 1000. / cv::getTickFrequency() / frames : 0;
        s.extra = std::move(extra);
        samples_.push_back(s);
        std::fprintf(stderr, "frame %ld: RSS %.1f MiB, %.2f ms/frame\n", n, s.rssMiB, s.msPerFrame);  // progress
        lastFrame_ = n;
        restartClock();
    }
    /** Starts the block's clock again (after work that should not count, e.g. the program's own checks). */
    void restartClock() { blockStart_ = cv::getTickCount(); }
    const std::vector<MemorySample>& samples() const { return samples_; }

    /** The verdict with the baseline at the first sample at or after warmupFraction of `frames` and the bound
        max(boundMiB, boundFraction of the baseline). Needs two samples from the baseline on. */
    MemoryVerdict verdict(long frames, double warmupFraction, double boundMiB, double boundFraction) const {
        MemoryVerdict v;
        std::vector<const MemorySample*> after;
        for (const MemorySample& s : samples_)
            if (s.frame >= warmupFraction * frames) after.push_back(&s);
        v.baselineFrame = -1;
        if (after.size() < 2) return v;  // not judged (a run stopped early): not flat
        v.baselineFrame = after.front()->frame;
        v.baselineMiB = after.front()->rssMiB;
        v.lastMiB = after.back()->rssMiB;
        double highest = v.baselineMiB, sx = 0, sy = 0, sxx = 0, sxy = 0;
        for (const MemorySample* s : after) {
            highest = std::max(highest, s->rssMiB);
            sx += s->frame, sy += s->rssMiB, sxx += (double)s->frame * s->frame, sxy += s->frame * s->rssMiB;
        }
        const double m = (double)after.size();
        v.bytesPerFrame = (m * sxy - sx * sy) / (m * sxx - sx * sx) * 1048576.0;
        v.growthMiB = highest - v.baselineMiB;
        v.boundMiB = std::max(boundMiB, boundFraction * v.baselineMiB);
        v.flat = v.growthMiB < v.boundMiB;
        return v;
    }

    /** The Markdown table, one row per sample. */
    void printTable() const {
        std::printf("| frame | RSS MiB | peak RSS (VmHWM) MiB | wall ms/frame |");
        for (const Column& c : columns_) std::printf(" %s |", c.name.c_str());
        std::printf("\n|---|---|---|---|");
        for (size_t i = 0; i < columns_.size(); ++i) std::printf("---|");
        std::printf("\n");
        for (const MemorySample& s : samples_) {
            std::printf("| %ld | %.1f | %.1f | %.2f |", s.frame, s.rssMiB, s.hwmMiB, s.msPerFrame);
            for (size_t i = 0; i < columns_.size(); ++i) std::printf(" %.*f |", columns_[i].decimals, s.extra[i]);
            std::printf("\n");
        }
    }
    /** The verdict's line. */
    static void printVerdict(const MemoryVerdict& v) {
        if (v.baselineFrame < 0) {
            std::printf("Memory: not judged, fewer than two samples after the warm-up.\n");
            return;
        }
        std::printf(
            "Memory: %s. RSS %.1f MiB at frame %ld (end of the warm-up), %.1f MiB at the end; highest growth "
            "after the warm-up %.2f MiB (bound %.2f MiB); least-squares slope %.1f bytes/frame.\n",
            v.flat ? "flat" : "NOT flat", v.baselineMiB, v.baselineFrame, v.lastMiB, v.growthMiB, v.boundMiB,
            v.bytesPerFrame);
    }
    /** The samples and the verdict as JSON members of the object `json` is in. */
    void writeJson(rv::JsonWriter& json, const MemoryVerdict& v) const {
        json.key("memory").beginObject();
        json.key("flat").value(v.flat).key("baseline_frame").value((long long)v.baselineFrame);
        json.key("baseline_mib").value(v.baselineMiB, 2).key("last_mib").value(v.lastMiB, 2);
        json.key("growth_mib").value(v.growthMiB, 3).key("bound_mib").value(v.boundMiB, 3);
        json.key("slope_bytes_per_frame").value(v.bytesPerFrame, 2).endObject();
        json.key("samples").beginArray();
        for (const MemorySample& s : samples_) {
            json.beginObject().key("frame").value((long long)s.frame).key("rss_mib").value(s.rssMiB, 2);
            json.key("hwm_mib").value(s.hwmMiB, 2).key("wall_ms_per_frame").value(s.msPerFrame, 3);
            for (size_t i = 0; i < columns_.size(); ++i)
                json.key(columns_[i].name).value(s.extra[i], columns_[i].decimals);
            json.endObject();
        }
        json.endArray();
    }

private:
    long every_;
    std::vector<Column> columns_;
    std::vector<MemorySample> samples_;
    long lastFrame_ = 0;
    int64 blockStart_ = 0;
};

}  // namespace soak
}  // namespace rv

#endif

// Command-line plumbing shared by the epf samples: "--key value" / "--flag" options, path safety checks
// (never overwrite inputs) and the exit-code convention of the project (0 success, 1 ran but no result,
// 2 bad input, one line on stderr). Header-only so each sample stays a single file plus this header.
#ifndef EPF_SAMPLES_SAMPLE_CLI_HPP
#define EPF_SAMPLES_SAMPLE_CLI_HPP

#include <opencv2/core.hpp>
#include <opencv2/epf/noise_estimate.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <system_error>
#include <vector>

namespace epf_sample {

namespace fs = std::filesystem;

/** Bad input (command line, file contents, paths): main prints the message on one line and exits 2. */
struct BadInput {
    std::string message;
};

/** Parsed "--key value" and "--flag" options; every key must be declared, each given at most once. */
class Args {
public:
    Args(int argc, char** argv, const std::vector<std::string>& valueKeys, const std::vector<std::string>& flagKeys) {
        for (int i = 1; i < argc; ++i) {
            const std::string key = argv[i];
            const bool isValue = contains(valueKeys, key), isFlag = contains(flagKeys, key);
            if (!isValue && !isFlag) throw BadInput{"unknown option '" + key + "' (try --help)"};
            if (values_.count(key) || flags_.count(key)) throw BadInput{"option " + key + " given twice"};
            if (isFlag) {
                flags_[key] = true;
                continue;
            }
            if (i + 1 >= argc) throw BadInput{"option " + key + " needs a value"};
            values_[key] = argv[++i];
        }
    }

    bool flag(const std::string& key) const { return flags_.count(key) > 0; }
    bool has(const std::string& key) const { return values_.count(key) > 0; }

    std::string str(const std::string& key, const std::string& fallback = "") const {
        auto it = values_.find(key);
        return it == values_.end() ? fallback : it->second;
    }

    std::string required(const std::string& key) const {
        if (!has(key)) throw BadInput{"option " + key + " is required (try --help)"};
        if (str(key).empty()) throw BadInput{"option " + key + ": empty value"};
        return str(key);
    }

    int integer(const std::string& key, int fallback) const {
        if (!has(key)) return fallback;
        const std::string text = str(key);
        char* end = nullptr;
        errno = 0;
        const long v = std::strtol(text.c_str(), &end, 10);
        if (text.empty() || *end != '\0' || errno == ERANGE || v < -1000000000L || v > 1000000000L)
            throw BadInput{"option " + key + ": '" + text + "' is not an integer"};
        return int(v);
    }

    double real(const std::string& key, double fallback) const {
        if (!has(key)) return fallback;
        const std::string text = str(key);
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !std::isfinite(v))
            throw BadInput{"option " + key + ": '" + text + "' is not a finite number"};
        return v;
    }

private:
    static bool contains(const std::vector<std::string>& keys, const std::string& key) {
        for (const std::string& k : keys)
            if (k == key) return true;
        return false;
    }
    std::map<std::string, std::string> values_;
    std::map<std::string, bool> flags_;
};

/** Absolute, normalised path; symlinks of existing parts resolved. */
inline fs::path normalised(const fs::path& p) {
    std::error_code ec;
    fs::path n = fs::weakly_canonical(fs::absolute(p), ec);
    return ec ? fs::absolute(p).lexically_normal() : n;
}

/** True if `p` is `dir` or lies somewhere below it. */
inline bool isSameOrInside(const fs::path& p, const fs::path& dir) {
    const fs::path a = normalised(p), b = normalised(dir);
    auto ai = a.begin();
    for (auto bi = b.begin(); bi != b.end(); ++bi, ++ai) {
        if (bi->empty()) continue;  // trailing separator
        if (ai == a.end() || *ai != *bi) return false;
    }
    return true;
}

/** True if both paths name the same existing file (hard links and symlinks included). */
inline bool sameFile(const fs::path& a, const fs::path& b) {
    std::error_code ec;
    return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);
}

/** Odd window diameter >= 1, checked here so the user gets the option name rather than a library message. */
inline int checkedWindow(const Args& args, int fallback) {
    const int d = args.integer("--d", fallback);
    if (d < 1 || d % 2 == 0) throw BadInput{"option --d: window diameter must be odd and >= 1, got " + std::to_string(d)};
    return d;
}

inline double checkedThreshold(const Args& args, double fallback) {
    if (args.str("--threshold") == "auto") return cv::epf::EPF_THRESHOLD_AUTO;  // estimated from each input
    const double t = args.real("--threshold", fallback);
    if (t < 0) throw BadInput{"option --threshold: must be >= 0, got " + args.str("--threshold")};
    return t;
}

/** First line of an OpenCV error (its message without the file/function decoration). */
inline std::string oneLine(const cv::Exception& e) {
    std::string m = e.err.empty() ? std::string(e.what()) : e.err;
    const size_t nl = m.find('\n');
    return nl == std::string::npos ? m : m.substr(0, nl);
}

/** Runs body() with the project's exit-code convention; `name` prefixes every error line. */
inline int runMain(const char* name, const std::function<int()>& body) {
    try {
        return body();
    } catch (const BadInput& e) {
        std::cerr << name << ": " << e.message << "\n";
        return 2;
    } catch (const cv::Exception& e) {
        // The library rejects bad data (e.g. NaN, window larger than the signal) with StsBadArg.
        std::cerr << name << ": " << oneLine(e) << "\n";
        return e.code == cv::Error::StsBadArg || e.code == cv::Error::StsOutOfRange ? 2 : 1;
    } catch (const fs::filesystem_error& e) {
        std::cerr << name << ": " << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << name << ": " << e.what() << "\n";
        return 1;
    }
}

}  // namespace epf_sample

#endif

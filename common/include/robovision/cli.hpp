// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The one command-line helper of the project's programs (tools, samples, bench, apps; issue #15):
// declared "--key value" options and "--flag" switches, typed and range-checked values, output-folder and
// overwrite rules, atomic file writes, and the exit-code convention (0 success, 1 ran but no result,
// 2 bad input with one line on stderr). Header-only and internal: it is not installed with the modules.
#ifndef ROBOVISION_CLI_HPP
#define ROBOVISION_CLI_HPP

#include <opencv2/core.hpp>

#include <cerrno>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace rv {
namespace cli {

namespace fs = std::filesystem;

/** 130 = 128 + SIGINT, the shell's code for a run stopped by Ctrl-C: see stopOnSignals(). */
enum ExitCode { kOk = 0, kNoResult = 1, kBadInput = 2, kInterrupted = 130 };

/** Bad input (command line, file contents, paths): runMain() prints the message on one line and exits 2. */
struct BadInput {
    std::string message;
};

/** One declared option: "--name" with a value, or a switch. */
struct Option {
    std::string name;         //!< with the dashes, e.g. "--out"
    bool takesValue;          //!< false: a switch
    std::string help;         //!< one line for --help
    bool repeatable = false;  //!< may be given several times (values in order: Args::all)
};

/** Parsed command line. Every option must be declared; each may be given once (unless repeatable); positional arguments are
refused (programs take named options only). "--help" is always accepted: helpRequested() then says so. */
class Args {
public:
    /** Parses argv[first..argc) (first = 2 after a subcommand word). */
    Args(int argc, char** argv, std::vector<Option> options, std::string usage = "", int first = 1)
        : options_(std::move(options)), usage_(std::move(usage)) {
        for (int i = 0; i < argc; ++i) command_ += (i ? " " : "") + std::string(argv[i]);
        for (int i = first; i < argc; ++i) {
            const std::string key = argv[i];
            if (key == "--help" || key == "-h") {
                help_ = true;
                continue;
            }
            const Option* o = find(key);
            if (!o) throw BadInput{"unknown option '" + key + "' (try --help)"};
            if ((values_.count(key) && !o->repeatable) || flags_.count(key))
                throw BadInput{"option " + key + " given twice"};
            if (!o->takesValue) {
                flags_[key] = true;
                continue;
            }
            if (i + 1 >= argc) throw BadInput{"option " + key + " needs a value"};
            values_[key].push_back(argv[++i]);
        }
    }

    /** Shorthand for programs that print their own usage text: value options and switches by name. (A function, not a
    constructor: a brace list of two names would also convert to std::vector<Option> through its iterator-pair
    constructor, and the call would be ambiguous.) */
    static Args fromNames(int argc, char** argv, const std::vector<std::string>& valueKeys,
                          const std::vector<std::string>& switchKeys, int first = 1) {
        return Args(argc, argv, declare(valueKeys, switchKeys), "", first);
    }

    bool helpRequested() const { return help_; }
    /** Usage line and one line per option. */
    std::string helpText(const std::string& program) const {
        std::ostringstream s;
        s << "usage: " << program << " " << usage_ << "\n";
        for (const Option& o : options_)
            s << "  " << o.name << (o.takesValue ? " VALUE" : "") << "  " << o.help << "\n";
        return s.str();
    }

    bool flag(const std::string& key) const { return flags_.count(declared(key)) > 0; }
    bool has(const std::string& key) const { return values_.count(declared(key)) > 0; }

    std::string str(const std::string& key, const std::string& fallback = "") const {
        auto it = values_.find(declared(key));
        return it == values_.end() ? fallback : it->second.back();
    }

    /** Every value of a repeatable option, in command-line order (empty when absent). */
    std::vector<std::string> all(const std::string& key) const {
        auto it = values_.find(declared(key));
        return it == values_.end() ? std::vector<std::string>() : it->second;
    }

    std::string required(const std::string& key) const {
        if (!has(key)) throw BadInput{"option " + key + " is required (try --help)"};
        if (str(key).empty()) throw BadInput{"option " + key + ": empty value"};
        return str(key);
    }

    /** Integer in [lo, hi]; fallback when absent. */
    long integer(const std::string& key, long fallback, long lo = -1000000000L, long hi = 1000000000L) const {
        if (!has(key)) return fallback;
        const std::string text = str(key);
        char* end = nullptr;
        errno = 0;
        const long v = std::strtol(text.c_str(), &end, 10);
        if (text.empty() || *end != '\0' || errno == ERANGE)
            throw BadInput{"option " + key + ": '" + text + "' is not an integer"};
        if (v < lo || v > hi)
            throw BadInput{"option " + key + ": " + text + " is outside [" + std::to_string(lo) + ", " +
                           std::to_string(hi) + "]"};
        return v;
    }

    /** Finite number in [lo, hi]; fallback when absent. */
    double real(const std::string& key, double fallback, double lo = -HUGE_VAL, double hi = HUGE_VAL) const {
        if (!has(key)) return fallback;
        const std::string text = str(key);
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !std::isfinite(v))
            throw BadInput{"option " + key + ": '" + text + "' is not a finite number"};
        if (v < lo || v > hi) {
            std::ostringstream s;
            s << "option " << key << ": " << text << " is outside [" << lo << ", " << hi << "]";
            throw BadInput{s.str()};
        }
        return v;
    }

    /** Comma-separated integers ("3,5,9"), each in [lo, hi]; fallback when absent. */
    std::vector<long> integerList(const std::string& key, const std::vector<long>& fallback, long lo = -1000000000L,
                                  long hi = 1000000000L) const {
        return list<long>(key, fallback, [&](const Args& one) { return one.integer(key, 0, lo, hi); });
    }
    /** Comma-separated finite numbers, each in [lo, hi]; fallback when absent. */
    std::vector<double> realList(const std::string& key, const std::vector<double>& fallback, double lo = -HUGE_VAL,
                                 double hi = HUGE_VAL) const {
        return list<double>(key, fallback, [&](const Args& one) { return one.real(key, 0, lo, hi); });
    }

    /** The exact command line (for the header of a bench table). */
    const std::string& commandLine() const { return command_; }

    /** One of the listed words; fallback when absent. */
    std::string choice(const std::string& key, const std::vector<std::string>& words,
                       const std::string& fallback) const {
        if (!has(key)) return fallback;
        const std::string v = str(key);
        std::string all;
        for (const std::string& w : words) {
            if (w == v) return v;
            all += (all.empty() ? "" : ", ") + w;
        }
        throw BadInput{"option " + key + ": '" + v + "' is not one of " + all};
    }

private:
    Args() = default;
    // Each comma-separated part is checked by the single-value parser, so lists give the same messages.
    template <typename T, typename Parse>
    std::vector<T> list(const std::string& key, const std::vector<T>& fallback, Parse parseOne) const {
        if (!has(key)) return fallback;
        std::vector<T> out;
        std::stringstream parts(str(key));
        std::string part;
        while (std::getline(parts, part, ',')) {
            Args one;
            one.options_ = {{key, true, ""}};
            one.values_[key] = {part};
            out.push_back(parseOne(one));
        }
        if (out.empty()) throw BadInput{"option " + key + " needs at least one value"};
        return out;
    }
    static std::vector<Option> declare(const std::vector<std::string>& valueKeys,
                                       const std::vector<std::string>& switchKeys) {
        std::vector<Option> o;
        for (const std::string& k : valueKeys) o.push_back({k, true, ""});
        for (const std::string& k : switchKeys) o.push_back({k, false, ""});
        return o;
    }
    const Option* find(const std::string& key) const {
        for (const Option& o : options_)
            if (o.name == key) return &o;
        return nullptr;
    }
    // A typo in the program's own key is a programming error, not bad input.
    const std::string& declared(const std::string& key) const {
        CV_Assert(find(key) != nullptr);
        return key;
    }
    std::vector<Option> options_;
    std::string usage_;
    std::map<std::string, std::vector<std::string>> values_;
    std::map<std::string, bool> flags_;
    std::string command_;
    bool help_ = false;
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

/** Input folder that must exist. */
inline fs::path requireFolder(const std::string& option, const std::string& dir) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw BadInput{"option " + option + ": folder '" + dir + "' not found"};
    return fs::path(dir);
}

/** Input file that must exist and be a regular file. */
inline fs::path requireFile(const std::string& option, const std::string& file) {
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) throw BadInput{"option " + option + ": file '" + file + "' not found"};
    return fs::path(file);
}

/** Output folder rules: created if absent; an existing non-empty folder needs force; never an input folder
or a folder that contains one (so a run cannot write over its inputs). */
inline void prepareOutputDir(const std::string& option, const std::string& dir, bool force,
                             const std::vector<std::string>& inputs = {}) {
    std::error_code ec;
    for (const std::string& in : inputs)
        if (!in.empty() && (isSameOrInside(in, dir) || isSameOrInside(dir, in)))
            throw BadInput{"option " + option + ": '" + dir + "' overlaps the input '" + in + "'"};
    if (fs::exists(dir, ec)) {
        if (!fs::is_directory(dir, ec))
            throw BadInput{"option " + option + ": '" + dir + "' exists and is not a folder"};
        if (!fs::is_empty(dir, ec) && !force)
            throw BadInput{"option " + option + ": '" + dir + "' is not empty (use --force to write into it)"};
        return;
    }
    if (!fs::create_directories(dir, ec)) throw BadInput{"option " + option + ": cannot create '" + dir + "'"};
}

/** Name of the temporary file of an atomic write of `path`: same folder (so the rename is atomic), same extension
(writers that pick the format from it, like cv::imwrite, still do), ".part" before the extension. */
inline fs::path partialPathFor(const fs::path& path) {
    fs::path tmp = path;
    tmp.replace_filename(path.stem().string() + ".part" + path.extension().string());
    return tmp;
}

/** Atomic write through any writer: write(tmp) writes the file under partialPathFor(path), which is then renamed
over `path`. Readers never see half a file, and an interrupted or failed run leaves the old file (or none), not a
truncated one; the temporary file is removed on failure. Throws std::runtime_error (or what write throws). */
inline void writeViaAtomic(const fs::path& path, const std::function<void(const std::string&)>& write) {
    const fs::path tmp = partialPathFor(path);
    std::error_code ec;
    try {
        write(tmp.string());
    } catch (...) {
        fs::remove(tmp, ec);
        throw;
    }
    fs::rename(tmp, path, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string());
    }
}

/** Writes text atomically (writeViaAtomic). Throws std::runtime_error naming the file if the disk refuses. */
inline void writeFileAtomic(const fs::path& path, const std::string& text) {
    writeViaAtomic(path, [&](const std::string& tmp) {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        f << text;
        f.flush();
        if (!f) throw std::runtime_error("cannot write " + path.string());
    });
}

/** writeFileAtomic for a file the user named with `option`: a failure is bad input naming the option (exit 2). */
inline void writeOptionFile(const std::string& option, const fs::path& path, const std::string& text) {
    try {
        writeFileAtomic(path, text);
    } catch (const std::runtime_error&) {
        throw BadInput{"cannot write " + option + " '" + path.string() + "'"};
    }
}

/** Set by the handler stopOnSignals() installs: the number of the signal that asked the run to stop, else 0. */
inline volatile std::sig_atomic_t stopSignal = 0;

/** The handler: records the signal and restores the default action, so a second Ctrl-C ends the program at once. */
inline void recordStopSignal(int signal) {
    stopSignal = signal;
    std::signal(signal, SIG_DFL);
}

/** Long runs (a folder of images, a sequence of frames) call this first and stopRequested() between items: SIGINT
(Ctrl-C) and SIGTERM then stop the run after the current item, the program writes what is done so far (atomically,
so nothing is half-written) and exits with kInterrupted. */
inline void stopOnSignals() {
    std::signal(SIGINT, recordStopSignal);
    std::signal(SIGTERM, recordStopSignal);
}

/** True once SIGINT or SIGTERM arrived after stopOnSignals(). */
inline bool stopRequested() { return stopSignal != 0; }

/** First line of an OpenCV error (its message without the file/function decoration). */
inline std::string oneLine(const cv::Exception& e) {
    std::string m = e.err.empty() ? std::string(e.what()) : e.err;
    const size_t nl = m.find('\n');
    return nl == std::string::npos ? m : m.substr(0, nl);
}

/** Runs body() with the exit-code convention; `program` prefixes the one error line. A cv::Exception is bad
input (exit 2): the libraries throw StsBadArg & co for the data and options they reject; any other exception
means the run failed (exit 1). */
inline int runMain(const char* program, const std::function<int()>& body) {
    try {
        return body();
    } catch (const BadInput& e) {
        std::cerr << program << ": " << e.message << "\n";
        return kBadInput;
    } catch (const cv::Exception& e) {
        std::cerr << program << ": " << oneLine(e) << "\n";
        return kBadInput;
    } catch (const std::exception& e) {
        std::string m = e.what();
        for (char& c : m)
            if (c == '\n') c = ' ';
        std::cerr << program << ": " << m << "\n";
        return kNoResult;
    }
}

}  // namespace cli
}  // namespace rv

#endif

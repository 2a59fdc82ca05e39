// Shared by the secperc tools: argument parsing, the one-line bad-input exit, output folders, sequence files.
#ifndef SECPERC_TOOL_COMMON_HPP
#define SECPERC_TOOL_COMMON_HPP

#include <map>
#include <string>
#include <vector>

namespace secperc_tool {

/** Thrown for bad input: main prints the message on one line and exits 2. */
struct BadInput {
    std::string message;
};

/** `--key value` options and `--flag` switches after the subcommand. */
struct Args {
    std::map<std::string, std::string> values;
    std::vector<std::string> flags;
    Args(int argc, char** argv, int first, const std::vector<std::string>& switches);
    bool has(const std::string& k) const { return values.count(k) > 0; }
    bool flag(const std::string& f) const;
    std::string get(const std::string& k, const std::string& fallback = "") const;
    std::string require(const std::string& k, const std::string& command) const;
    int integer(const std::string& k, int fallback) const;
};

/** Creates @p dir, or accepts it if empty; a non-empty folder needs --force (BadInput otherwise). */
void prepareOutputFolder(const std::string& dir, bool force);
/** Refuses to overwrite an existing file without --force. */
void refuseExistingFile(const std::string& file, bool force);
/** "00012" style index. */
std::string frameName(int index);
/** Frame indices of a secperc_sim sequence folder (NNNNN_depth.png files), sorted; BadInput if none. */
std::vector<int> listSimFrames(const std::string& dir);
/** Runs @p run and turns BadInput and cv::Exception into one line "<tool>: message" on stderr and exit 2. */
int guardedMain(const char* tool, int (*run)(int, char**), int argc, char** argv);
/** JSON string literal. */
std::string quote(const std::string& s);

}  // namespace secperc_tool

#endif

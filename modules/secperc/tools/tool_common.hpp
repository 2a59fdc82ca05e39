// Shared by the secperc tools: the secperc_sim folder layout, on top of the project's one command-line helper
// (rv::cli: declared options, output-folder rules, exit codes).
#ifndef SECPERC_TOOL_COMMON_HPP
#define SECPERC_TOOL_COMMON_HPP

#include "robovision/cli.hpp"
#include <string>
#include <vector>

namespace secperc_tool {

using rv::cli::Args;
using rv::cli::BadInput;

/** Creates @p dir, or accepts it if empty; a non-empty folder needs --force (BadInput otherwise). */
inline void prepareOutputFolder(const std::string& dir, bool force) { rv::cli::prepareOutputDir("--out", dir, force); }
/** Refuses to overwrite an existing file without --force. */
void refuseExistingFile(const std::string& file, bool force);
/** "00012" style index. */
std::string frameName(int index);
/** Frame indices of a secperc_sim sequence folder (NNNNN_depth.png files), sorted; BadInput if none. */
std::vector<int> listSimFrames(const std::string& dir);

}  // namespace secperc_tool

#endif

// `sec`: command-line front end of cv::sec (sec_tool.cpp holds the subcommands).
#include "sec_tool.hpp"

int main(int argc, char** argv) { return runSecTool(argc, argv); }

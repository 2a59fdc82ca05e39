// The `sec` tool's whole command line as a function, so that a program other than the tool's own main() (the
// fuzz target fuzz/fuzz_sec_tool_args.cpp) runs it in-process with the same parsing, checks and exit codes.
#ifndef SEC_TOOLS_SEC_TOOL_HPP
#define SEC_TOOLS_SEC_TOOL_HPP

/** Runs `sec argv[1] ...` (argv[0] is the program name) and returns its exit code: 0 success, 1 ran but found
no plan, 2 bad input (one line on stderr). Prints the usage for --help / -h. */
int runSecTool(int argc, char** argv);

#endif

// cli/section_tool.hpp — `seastrip section`: 2-D coefficients of one Lewis section on stdout (CSV).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace seastrip::cli {

/// args: the words after "section". Writes CSV to out, diagnostics to err; returns the exit code
/// (0 ok, 2 bad command line, 5 numerical failure).
int run_section_tool(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace seastrip::cli

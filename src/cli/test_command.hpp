// `csmp test [PATH...]`: every deck with an expected output beside it, run and
// compared, in parallel, each in its own csmp child process with a time limit
// (docs/regression.md).
#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace csmp::cli {

struct TestArgs {
  std::vector<std::string> paths;  ///< files or folders; none: the current folder
  int jobs = 0;                    ///< 0: one per processor
  double timeout = 60;             ///< seconds per deck
  std::string junit;               ///< --junit FILE
  std::string filter;              ///< --filter REGEX on the deck's path
  bool bless = false, list = false, strict = false;
};

/// Adds the `test` subcommand to `app`, with its options when `with_options` (the command
/// line names it); returns it.
CLI::App* AddTestCommand(CLI::App& app, TestArgs& args, bool with_options);

/// Exit 0 all passed, 1 any failed, 2 an input file could not be read or parsed.
int RunTests(const TestArgs& args, const char* argv0);

}  // namespace csmp::cli

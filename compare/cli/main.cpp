// isotrace: the command line. Thin by design: each subcommand registers its flags and its run
// function (compare/cli/*_command.cpp), and the work happens in the libraries they call.
#include <CLI/CLI.hpp>
#include <iostream>
#include <sstream>

#include "common/error.h"
#include "common/interrupt/interrupt_cleanup.h"
#include "common/text/printable_text.h"
#include "compare/cli/commands.h"

int main(int argc, char** argv) {
  using namespace isotrace;
  // SIGINT and SIGTERM remove every temporary file and staged folder, then exit 130 or 143.
  install_interrupt_cleanup();
  CLI::App app{"isotrace: ray trace implicit surfaces on the GPU and compare the paths"};
  app.require_subcommand(1);
  const Subcommand commands[] = {
      add_check_command(app), add_render_command(app),      add_compare_command(app),
      add_bench_command(app), add_bench_merge_command(app), add_pareto_command(app),
      add_view_command(app),
  };
  try {
    app.parse(argc, argv);
    for (const Subcommand& c : commands)
      if (*c.app) return c.run();
  } catch (const CLI::ParseError& e) {
    // CLI11 quotes what it could not take (an option's value, an unknown argument) as given;
    // its text passes through the escaper like every other message. --help lands here too,
    // with exit code 0, which is why line breaks are kept.
    std::ostringstream out, err;
    const int code = app.exit(e, out, err);
    std::cout << printable_text(out.str(), /*keep_line_breaks=*/true);
    std::cerr << printable_text(err.str(), /*keep_line_breaks=*/true);
    return code;
  } catch (const Error& e) {
    std::cerr << "isotrace: " << e.format() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "isotrace: " << printable_text(e.what()) << "\n";
    return 1;
  }
  return 0;
}

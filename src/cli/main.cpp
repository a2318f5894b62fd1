// helicoseir: continuation and bifurcation analysis of the rotating heavy chain.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "cli/Commands.hpp"
#include "common/Errors.hpp"
#include "output/Figure.hpp"

namespace {

using namespace helicoseir;

// Results that never reached stdout (a full disk, a closed descriptor) must not pass for success: flush
// the stream and the C stdio buffer beneath it, and report a failure of either.
int with_stdout_checked(int code) {
  errno = 0;
  const bool flushed = static_cast<bool>(std::cout.flush());
  const bool written = std::fflush(stdout) == 0 && !std::ferror(stdout);
  if (flushed && written) return code;
  const int error = errno;
  std::cerr << "helicoseir: cannot write to standard output: "
            << (error != 0 ? std::strerror(error) : "an earlier write failed") << '\n';
  return code == 0 ? kExitInputError : code;
}

int run(int argc, char** argv) {
  CLI::App app{"helicoseir: equilibria, bifurcations, stability and dynamics of the rotating heavy chain "
               "(Yoo, Dmitrochenko, Pogorelov). Dimensionless alpha = omega^2 l / g or SI input."};
  app.set_version_flag("--version", std::string("helicoseir ") + HELICOSEIR_VERSION);
  app.require_subcommand(1);
  app.fallthrough();  // global flags may follow the subcommand
  bool no_figures = false;
  app.add_flag("--no-figures", no_figures, "write figure data and gnuplot scripts but do not render PNG/SVG");
  cli::Action action;
  cli::register_critical(app, action);
  cli::register_solve(app, action);
  cli::register_simulate(app, action);
  cli::register_stability(app, action);
  cli::register_diagram(app, action);
  cli::register_compare(app, action);
  cli::register_reproduce(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --help-all, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "helicoseir: " << e.what() << " (see --help)\n";
    return kExitInputError;
  }
  output::set_rendering(!no_figures);
  try {
    return action ? action() : kExitInputError;
  } catch (const InputError& e) {
    std::cerr << "helicoseir: " << e.what() << '\n';
    return kExitInputError;
  } catch (const ConvergenceError& e) {
    std::cerr << "helicoseir: " << e.what() << '\n';
    return kExitConvergenceError;
  }
}

}  // namespace

int main(int argc, char** argv) { return with_stdout_checked(run(argc, argv)); }

// helicoseir: continuation and bifurcation analysis of the rotating heavy chain.
#include <iostream>

#include "cli/Commands.hpp"
#include "common/Errors.hpp"
#include "output/Figure.hpp"

int main(int argc, char** argv) {
  using namespace helicoseir;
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
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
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

// The `infosched` program.

#include <iostream>

#include "commands.hpp"
#include "infosched/errors.hpp"
#include "infosched/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"infosched: information-driven scheduling and control of passive sensors"};
  app.require_subcommand(0, 1);
  bool version = false;
  app.add_flag("--version", version, "print the version and exit");
  infosched::cli::Command selected;
  infosched::cli::add_plugin_commands(app, selected);
  infosched::cli::add_validate_command(app, selected);
  infosched::cli::add_simulate_command(app, selected);
  infosched::cli::add_run_command(app, selected);
  infosched::cli::add_sweep_command(app, selected);
  infosched::cli::add_reward_command(app, selected);
  infosched::cli::add_track_command(app, selected);
  infosched::cli::add_reference_command(app, selected);
  infosched::cli::add_serve_command(app, selected);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  if (version) {
    std::cout << "infosched " << infosched::library_version() << "\n";
    return 0;
  }
  if (!selected) {
    std::cout << app.help();
    return 2;
  }
  try {
    return selected();
  } catch (const infosched::ConfigError& e) {
    std::cerr << "infosched: error: " << e.what() << "\n";
    return 2;
  } catch (const infosched::PluginError& e) {
    std::cerr << "infosched: error: " << e.what() << "\n";
    return 2;
  } catch (const infosched::ParameterError& e) {
    std::cerr << "infosched: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "infosched: failure: " << e.what() << "\n";
    return 1;
  }
}

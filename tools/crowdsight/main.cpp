// crowdsight — people-as-sensors occlusion prediction: simulate, predict, evaluate, report.
#include "commands.hpp"

#include <crowdsight/sim/atomic_file.hpp>
#include <crowdsight/sim/diagnostics.hpp>

#include <iostream>

int main(int argc, char** argv) {
  using namespace crowdsight;
  sim::remove_temporaries_on_signal("crowdsight");  // Ctrl-C leaves no *.tmp.* files
  CLI::App app{"crowdsight: predict obstacles hidden from a robot's LiDAR by watching people swerve"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("crowdsight 0.1.0"));
  cli::add_validate(app);
  cli::add_run(app);
  cli::add_predict(app);
  cli::add_replay(app, argc, argv);
  cli::add_batch(app, argc, argv);
  cli::add_merge(app, argc, argv);
  cli::add_report(app);
  cli::add_suite(app, argc, argv);
  cli::add_walkers(app, argc, argv);
  if (const int rc = cli::check_verb(app, argc, argv); rc != cli::kOk) return rc;
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::RuntimeError& e) {  // a verb's own failure, already reported
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    // An unknown option is named once, with the closest one; CLI11's "arguments were not expected" (which
    // lists the option's value too) only when there is nothing better to say.
    if (dynamic_cast<const CLI::ExtrasError*>(&e) == nullptr || cli::suggest_options(app, argc, argv) == 0) {
      app.exit(e);
      cli::suggest_options(app, argc, argv);
    } else {
      std::cerr << "Run with --help for more information.\n";
    }
    return cli::kBadInput;
  } catch (const sim::InputError& e) {
    std::cerr << e.what() << "\n";
    return cli::kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "crowdsight: error: " << e.what() << "\n";
    return cli::kFailure;
  }
  return cli::kOk;
}

// phri: the front-end command line. Each area adds its subcommands here.
#include "exit_codes.hpp"
#include "launch.hpp"
#include "list_option.hpp"
#include "topic.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>

namespace phri::kinematics_cli {
void addCommands(CLI::App& app, int& rc);
}
namespace phri::scenario_cli {
void addCommands(CLI::App& app, int& rc);
}
namespace phri::run_cli {
void addCommands(CLI::App& app, int& rc);
}
namespace phri::calibrate_cli {
void addCommands(CLI::App& app, int& rc);
}
namespace phri::params_cli {
void addCommands(CLI::App& app, int& rc);
}
namespace phri::campaign_cli {
void addCommands(CLI::App& app, int& rc);
}
namespace phri::task_cli {
void addCommands(CLI::App& app, int& rc);
}
namespace phri::estop_cli {
void addCommands(CLI::App& app, int& rc);
}
namespace phri::monitor_cli {
void addCommands(CLI::App& app, int& rc);
}
namespace phri::record_cli {
void addCommands(CLI::App& app, int& rc);
}
namespace phri::security_cli {
void addCommands(CLI::App& app, int& rc);
}
namespace phri::perception_cli {
void addCommands(CLI::App& app, int& rc);  // after calibrate_cli: adds `calibrate stereo`
}

int main(int argc, char** argv) {
  CLI::App app{"phri: physical human-robot interaction control for mobile manipulators"};
  app.require_subcommand(1);
  app.footer(phri::cli::kExitCodesHelp);
  int rc = 0;

  phri::launch::LaunchOptions launch;
  auto* l = app.add_subcommand("launch", "start a system's component processes (SYSTEM.yaml)");
  l->add_option("system", launch.system_file, "system file")->required()->check(CLI::ExistingFile);
  l->add_option("--duration", launch.duration_s, "stop everything after S seconds (0: run until Ctrl-C)")
      ->check(phri::cli::seconds(7 * 24 * 3600));
  l->add_option("--domain", launch.domain_id, "DDS domain id (default: the file's, else a fresh one)")
      ->check(phri::cli::domainId());
  l->add_option("--log-level", launch.log_level, "log level passed to every component");
  l->add_flag("--keep-going", launch.keep_going,
              "a component that fails does not stop the others (as under systemd without restarts); exit code 1");
  l->callback([&] {
    launch.self_dir = std::filesystem::canonical("/proc/self/exe").parent_path().string();
    rc = phri::cli::guarded("phri launch", [&] { return phri::launch::run(launch); });
  });

  phri::topic_cli::addCommands(app, rc);
  phri::kinematics_cli::addCommands(app, rc);
  phri::scenario_cli::addCommands(app, rc);
  phri::run_cli::addCommands(app, rc);
  phri::calibrate_cli::addCommands(app, rc);
  phri::params_cli::addCommands(app, rc);
  phri::campaign_cli::addCommands(app, rc);
  phri::perception_cli::addCommands(app, rc);
  phri::estop_cli::addCommands(app, rc);
  phri::task_cli::addCommands(app, rc);
  phri::monitor_cli::addCommands(app, rc);
  phri::record_cli::addCommands(app, rc);
  phri::security_cli::addCommands(app, rc);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? phri::cli::kExitOk : phri::cli::kExitUsage;
  } catch (const std::exception& e) {  // a verb's exceptions are mapped in its callback; this is set-up
    std::cerr << "phri: " << e.what() << "\n";
    return phri::cli::kExitUsage;
  }
  return rc;
}

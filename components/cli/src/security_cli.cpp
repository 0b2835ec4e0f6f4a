// phri security init DIR: the CA, one certificate per identity and the signed governance and
// permissions that DDS Security (PHRI_SECURITY_DIR=DIR) uses; phri security grants: who may
// publish what, from the topic table.
#include "exit_codes.hpp"

#include "phri/core/security.hpp"
#include "phri/core/security_init.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>

namespace phri::security_cli {
namespace {
struct InitArgs {
  std::string dir;
  dds::SecurityInitOptions options;
};
}  // namespace

void addCommands(CLI::App& app, int& rc) {
  auto* sec = app.add_subcommand("security", "DDS Security: certificates, governance and permissions");
  sec->require_subcommand(1);
  static InitArgs init;
  auto* i = sec->add_subcommand("init", "create a CA, one certificate per identity, signed governance and permissions");
  i->add_option("dir", init.dir, "directory to write (PHRI_SECURITY_DIR of every host)")->required();
  i->add_flag("--encrypt", init.options.encrypt, "encrypt every topic's data (default: signed only)");
  i->add_option("--validity-days", init.options.validity_days, "certificates' and grants' validity in days");
  i->add_flag("--force", init.options.force, "replace an existing CA and its files");
  i->callback([&rc] {
    rc = cli::guarded("phri security init", [] {
      const auto files = dds::initSecurityDirectory(init.dir, init.options);
      std::printf("wrote %zu files to %s: a CA, %zu identities, governance (data %s) and permissions, signed\n",
                  files.size(), init.dir.c_str(), dds::securityIdentities().size(),
                  init.options.encrypt ? "encrypted" : "signed");
      std::printf("turn it on with PHRI_SECURITY_DIR=%s (keep ca.key.pem off the robot)\n", init.dir.c_str());
      return cli::kExitOk;
    });
  });
  auto* g = sec->add_subcommand("grants", "print which identity may publish which topic");
  g->callback([&rc] {
    for (const auto& id : dds::securityIdentities()) {
      const auto topics = id == "phri-monitor" ? std::vector<std::string>{} : dds::publishableTopics(id);
      std::printf("%s:", id.c_str());
      if (topics.empty()) std::printf(" (publishes nothing)");
      for (const auto& t : topics) std::printf(" %s", t.c_str());
      std::printf("\n");
    }
    rc = cli::kExitOk;
  });
}

}  // namespace phri::security_cli

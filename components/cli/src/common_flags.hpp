#pragma once

#include "list_option.hpp"

#include "phri/core/dds.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace phri::cli {

// The flags every DDS-using subcommand shares with the component processes.
struct DdsFlags {
  int domain = -1;
  std::string profiles;
  std::string profile;  // empty: PHRI_PROFILE, else phri
  std::string log_level = "warn";
  void add(CLI::App* app) {
    app->add_option("--domain", domain, "DDS domain id (default: PHRI_DOMAIN_ID, else 0)")->check(domainId());
    app->add_option("--profiles", profiles, "Fast DDS XML profiles file");
    app->add_option("--profile", profile, "participant profile (default: PHRI_PROFILE, else phri)");
    app->add_option("--log-level", log_level, "log level");
  }
  dds::ParticipantOptions participant(const std::string& name) const {
    return {dds::resolveDomainId(domain), dds::resolveProfilesFile(profiles), profile, name};
  }
};

}  // namespace phri::cli

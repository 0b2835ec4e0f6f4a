#include "phri/core/security.hpp"

#include "phri/core/topics.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace phri::dds {
namespace {
const std::vector<std::string> kComponents = {"phri-sim",          "phri-arm-control", "phri-base-control",
                                              "phri-force-sensing", "phri-supervisor",  "phri-speech",
                                              "phri-perception"};

std::string trim(std::string s) {
  const auto a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// The identities one entry of a publishers column names.
std::vector<std::string> identitiesOf(std::string entry) {
  if (const auto paren = entry.find('('); paren != std::string::npos) entry = entry.substr(0, paren);
  entry = trim(entry);
  if (entry == "any component" || entry == "every component") return kComponents;
  if (entry == "operators" || entry.rfind("phri ", 0) == 0) return {"phri-operator"};
  if (entry.rfind("phri-", 0) == 0) return {entry.substr(0, entry.find(' '))};
  return {};  // a driver, tests: not phri identities
}
}  // namespace

const std::vector<std::string>& securityIdentities() {
  static const std::vector<std::string> all = [] {
    std::vector<std::string> v = kComponents;
    v.push_back("phri-operator");
    v.push_back("phri-monitor");
    return v;
  }();
  return all;
}

bool isComponentIdentity(const std::string& identity) {
  return std::find(kComponents.begin(), kComponents.end(), identity) != kComponents.end();
}

std::vector<std::string> publishableTopics(const std::string& identity) {
  std::vector<std::string> topics;
  for (const auto& t : topicTable()) {
    std::string col(t.publishers);
    bool allowed = false;
    for (std::size_t i = 0; i <= col.size();) {
      const std::size_t j = std::min(col.find(',', i), col.size());
      const auto ids = identitiesOf(col.substr(i, j - i));
      allowed = allowed || std::find(ids.begin(), ids.end(), identity) != ids.end();
      i = j + 1;
    }
    if (allowed) topics.emplace_back(t.name);
  }
  return topics;
}

std::string caCertificatePath(const std::string& dir) { return dir + "/ca.cert.pem"; }
std::string identityCertificatePath(const std::string& dir, const std::string& identity) {
  return dir + "/identities/" + identity + "/cert.pem";
}
std::string identityKeyPath(const std::string& dir, const std::string& identity) {
  return dir + "/identities/" + identity + "/key.pem";
}
std::string governancePath(const std::string& dir) { return dir + "/governance.p7s"; }
std::string permissionsPath(const std::string& dir) { return dir + "/permissions.p7s"; }

std::optional<SecuritySetup> resolveSecurity(const std::string& participant_name) {
  const char* env = std::getenv("PHRI_SECURITY_DIR");
  if (!env || !*env) return std::nullopt;
  SecuritySetup s;
  s.dir = env;
  const auto& ids = securityIdentities();
  if (const char* id = std::getenv("PHRI_SECURITY_IDENTITY"); id && *id) {
    s.identity = id;
  } else if (std::find(ids.begin(), ids.end(), participant_name) != ids.end()) {
    s.identity = participant_name;
  } else {
    // The tools that only read (phri run's own participant records and watches).
    static const std::vector<std::string> readers = {"phri-topic-watch", "phri-record", "phri-run"};
    const bool reads = std::find(readers.begin(), readers.end(), participant_name) != readers.end();
    s.identity = reads ? "phri-monitor" : "phri-operator";
  }
  const std::string where = "PHRI_SECURITY_DIR=" + s.dir;
  if (!std::filesystem::is_directory(s.dir)) throw std::invalid_argument(where + ": not a directory (make one with `phri security init`)");
  for (const std::string& f : {caCertificatePath(s.dir), identityCertificatePath(s.dir, s.identity),
                               identityKeyPath(s.dir, s.identity), governancePath(s.dir), permissionsPath(s.dir)})
    if (!std::filesystem::is_regular_file(f))
      throw std::invalid_argument(where + ": identity '" + s.identity + "': missing " + f);
  return s;
}

std::vector<std::pair<std::string, std::string>> securityProperties(const SecuritySetup& s) {
  const std::string dir = std::filesystem::absolute(s.dir).lexically_normal().string();
  auto file = [](const std::string& p) { return "file://" + p; };  // Fast DDS 2.9 takes file:// only
  return {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", file(caCertificatePath(dir))},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", file(identityCertificatePath(dir, s.identity))},
      {"dds.sec.auth.builtin.PKI-DH.private_key", file(identityKeyPath(dir, s.identity))},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", file(caCertificatePath(dir))},
      {"dds.sec.access.builtin.Access-Permissions.governance", file(governancePath(dir))},
      {"dds.sec.access.builtin.Access-Permissions.permissions", file(permissionsPath(dir))},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
}

}  // namespace phri::dds

// DDS Security for phri's participants: authentication (PKI-DH), access control (signed governance
// and permissions) and cryptography (AES-GCM-GMAC), Fast DDS's builtin plugins, from a directory
// that `phri security init` made. Off unless PHRI_SECURITY_DIR names one.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace phri::dds {

// The identities `phri security init` creates: one per component, an operator (the CLI verbs that
// command: estop, task, calibrate) and a read-only monitor (watch, record, monitor, phri run's recorder).
const std::vector<std::string>& securityIdentities();
bool isComponentIdentity(const std::string& identity);

// The topics an identity may publish, from the topic table's publishers column: "phri-x" names the
// component, "phri <verb>", "phri CLI" and "operators" the operator, "any component" and "every
// component" all components. Drivers and tests are not phri identities. ROS 2 names (no "rt/").
std::vector<std::string> publishableTopics(const std::string& identity);

struct SecuritySetup {
  std::string dir;       // made by `phri security init`
  std::string identity;  // one of securityIdentities()
};

// PHRI_SECURITY_DIR (unset or empty: security off) and the identity: PHRI_SECURITY_IDENTITY, else
// the participant's name when it is an identity, else phri-monitor for the tools that only read
// (phri topic watch, phri record, phri run's own participant), phri-operator for the others.
// Throws when the directory or the identity's files are missing, naming the file.
std::optional<SecuritySetup> resolveSecurity(const std::string& participant_name);

// The participant properties that turn the plugins on (file: URIs into the directory).
std::vector<std::pair<std::string, std::string>> securityProperties(const SecuritySetup& s);

// Paths inside a security directory.
std::string caCertificatePath(const std::string& dir);
std::string identityCertificatePath(const std::string& dir, const std::string& identity);
std::string identityKeyPath(const std::string& dir, const std::string& identity);
std::string governancePath(const std::string& dir);   // signed (S/MIME); the .xml beside it is the text
std::string permissionsPath(const std::string& dir);  // signed (S/MIME); the .xml beside it is the text

}  // namespace phri::dds

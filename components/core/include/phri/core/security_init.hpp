// `phri security init`: a certificate authority, one certificate per identity, and the governance
// and permissions documents signed by the CA (S/MIME), with OpenSSL. The permissions follow the
// topic table: each identity publishes only the topics the table names it a publisher of (only
// the owning component writes a command topic), every identity subscribes to every topic, the
// monitor publishes nothing.
#pragma once

#include <string>
#include <vector>

namespace phri::dds {

struct SecurityInitOptions {
  bool encrypt = false;       // data encrypted (AES-GCM); else signed (GMAC) only
  int validity_days = 3650;   // certificates and grants
  bool force = false;         // overwrite an existing directory's files
  std::vector<std::string> identities;  // empty: securityIdentities()
};

// Writes the directory; returns the files written. Throws with the path on any failure.
std::vector<std::string> initSecurityDirectory(const std::string& dir, const SecurityInitOptions& options);

// The documents before signing (tests read them).
std::string governanceXml(bool encrypt);
std::string permissionsXml(const std::vector<std::string>& identities, const std::string& not_before,
                           const std::string& not_after);

}  // namespace phri::dds

#include "phri/core/security_init.hpp"

#include "phri/core/security.hpp"
#include "phri/core/topics.hpp"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace phri::dds {
namespace {
namespace fs = std::filesystem;

std::string sslError(const std::string& what) {
  char buf[256] = "no OpenSSL error";
  if (const unsigned long e = ERR_get_error()) ERR_error_string_n(e, buf, sizeof buf);
  return what + ": " + buf;
}

struct KeyFree { void operator()(EVP_PKEY* k) const { EVP_PKEY_free(k); } };
struct CertFree { void operator()(X509* x) const { X509_free(x); } };
struct BioFree { void operator()(BIO* b) const { BIO_free(b); } };
struct P7Free { void operator()(PKCS7* p) const { PKCS7_free(p); } };
using Key = std::unique_ptr<EVP_PKEY, KeyFree>;
using Cert = std::unique_ptr<X509, CertFree>;
using Bio = std::unique_ptr<BIO, BioFree>;

Key newKey() {
  Key k(EVP_EC_gen("P-256"));
  if (!k) throw std::runtime_error(sslError("EC P-256 key"));
  return k;
}

void addExtension(X509* x, X509* issuer, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, issuer, x, nullptr, nullptr, 0);
  X509_EXTENSION* ext = X509V3_EXT_conf_nid(nullptr, &ctx, nid, value);
  if (!ext || !X509_add_ext(x, ext, -1)) throw std::runtime_error(sslError(std::string("extension ") + value));
  X509_EXTENSION_free(ext);
}

// issuer == nullptr: self-signed (the CA).
Cert newCertificate(EVP_PKEY* key, const std::string& cn, X509* issuer, EVP_PKEY* issuer_key, long serial, int days) {
  Cert x(X509_new());
  if (!x) throw std::runtime_error(sslError("certificate"));
  X509_set_version(x.get(), 2);
  ASN1_INTEGER_set(X509_get_serialNumber(x.get()), serial);
  X509_gmtime_adj(X509_getm_notBefore(x.get()), -3600);
  X509_gmtime_adj(X509_getm_notAfter(x.get()), static_cast<long>(days) * 86400L);
  X509_set_pubkey(x.get(), key);
  X509_NAME* name = X509_get_subject_name(x.get());
  X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_ASC, reinterpret_cast<const unsigned char*>(cn.c_str()), -1, -1, 0);
  X509_set_issuer_name(x.get(), issuer ? X509_get_subject_name(issuer) : name);
  X509* by = issuer ? issuer : x.get();
  if (!issuer) {
    addExtension(x.get(), by, NID_basic_constraints, "critical,CA:TRUE");
    addExtension(x.get(), by, NID_key_usage, "critical,keyCertSign,cRLSign,digitalSignature");
  } else {
    addExtension(x.get(), by, NID_basic_constraints, "critical,CA:FALSE");
    addExtension(x.get(), by, NID_key_usage, "critical,digitalSignature,keyAgreement");
  }
  addExtension(x.get(), by, NID_subject_key_identifier, "hash");
  if (!X509_sign(x.get(), issuer_key ? issuer_key : key, EVP_sha256())) throw std::runtime_error(sslError("signing " + cn));
  return x;
}

void writeFile(const fs::path& p, const std::string& text, std::vector<std::string>& written, bool secret = false) {
  // A private key is created 0600 (never readable by others, not even between create and chmod);
  // an existing file (init --force) is truncated and set to 0600 before it is written.
  const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, secret ? 0600 : 0644);
  if (fd < 0) throw std::runtime_error(p.string() + ": cannot write (" + std::strerror(errno) + ")");
  bool ok = !secret || ::fchmod(fd, 0600) == 0;
  for (std::size_t done = 0; ok && done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    ok = n > 0;
    if (ok) done += static_cast<std::size_t>(n);
  }
  ok = ::close(fd) == 0 && ok;
  if (!ok) throw std::runtime_error(p.string() + ": cannot write");
  written.push_back(p.string());
}

std::string pemOf(X509* x) {
  Bio b(BIO_new(BIO_s_mem()));
  if (!PEM_write_bio_X509(b.get(), x)) throw std::runtime_error(sslError("PEM certificate"));
  char* data = nullptr;
  const long n = BIO_get_mem_data(b.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

std::string pemOf(EVP_PKEY* k) {
  Bio b(BIO_new(BIO_s_mem()));
  if (!PEM_write_bio_PrivateKey(b.get(), k, nullptr, nullptr, 0, nullptr, nullptr))
    throw std::runtime_error(sslError("PEM key"));
  char* data = nullptr;
  const long n = BIO_get_mem_data(b.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

// Clear-signed S/MIME (multipart/signed, text/plain content), as `openssl smime -sign -text` writes.
std::string smimeSign(const std::string& doc, X509* ca, EVP_PKEY* ca_key) {
  const int flags = PKCS7_DETACHED | PKCS7_TEXT | PKCS7_STREAM;
  Bio in(BIO_new_mem_buf(doc.data(), static_cast<int>(doc.size())));
  std::unique_ptr<PKCS7, P7Free> p7(PKCS7_sign(ca, ca_key, nullptr, in.get(), flags));
  if (!p7) throw std::runtime_error(sslError("S/MIME signature"));
  Bio out(BIO_new(BIO_s_mem()));
  if (!SMIME_write_PKCS7(out.get(), p7.get(), in.get(), flags)) throw std::runtime_error(sslError("S/MIME output"));
  char* data = nullptr;
  const long n = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

std::string isoUtc(std::chrono::system_clock::time_point t) {
  const std::time_t tt = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&tt, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

const char* kDomains = "<domains><id_range><min>0</min><max>232</max></id_range></domains>";
}  // namespace

std::string governanceXml(bool encrypt) {
  // Each DATA submessage, its payload included, is signed (GMAC) or encrypted (AES-GCM) at the
  // submessage level (metadata_protection_kind). Payload protection on top (data_protection_kind)
  // is off: Fast DDS 2.9 failed to decode it for most topics ("Error decoding encoded payload" at
  // every sample of phri/base/ves_state, phri/health, phri/arm/status), and the submessage's
  // protection covers the payload already.
  const std::string meta = encrypt ? "ENCRYPT" : "SIGN";
  return std::string("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                     "<!-- phri's DDS Security governance (made by `phri security init`): only authenticated\n"
                     "     participants join; every topic's readers and writers need a grant; every sample\n"
                     "     ") + (encrypt ? "encrypted" : "signed") + " (submessage protection). -->\n"
         "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\">\n"
         "  <domain_access_rules>\n"
         "    <domain_rule>\n"
         "      " + kDomains + "\n"
         "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
         "      <enable_join_access_control>true</enable_join_access_control>\n"
         "      <discovery_protection_kind>SIGN</discovery_protection_kind>\n"
         "      <liveliness_protection_kind>SIGN</liveliness_protection_kind>\n"
         "      <rtps_protection_kind>NONE</rtps_protection_kind>\n"
         "      <topic_access_rules>\n"
         "        <topic_rule>\n"
         "          <topic_expression>*</topic_expression>\n"
         "          <enable_discovery_protection>true</enable_discovery_protection>\n"
         "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
         "          <enable_read_access_control>true</enable_read_access_control>\n"
         "          <enable_write_access_control>true</enable_write_access_control>\n"
         "          <metadata_protection_kind>" + meta + "</metadata_protection_kind>\n"
         "          <data_protection_kind>NONE</data_protection_kind>\n"
         "        </topic_rule>\n"
         "      </topic_access_rules>\n"
         "    </domain_rule>\n"
         "  </domain_access_rules>\n"
         "</dds>\n";
}

std::string permissionsXml(const std::vector<std::string>& identities, const std::string& not_before,
                           const std::string& not_after) {
  std::string x =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<!-- phri's DDS Security permissions (made by `phri security init` from the topic table's publishers):\n"
      "     each identity publishes only its own topics, subscribes to all; anything else is denied. -->\n"
      "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\">\n"
      "  <permissions>\n";
  for (const auto& id : identities) {
    x += "    <grant name=\"" + id + "\">\n";
    x += "      <subject_name>CN=" + id + "</subject_name>\n";
    x += "      <validity><not_before>" + not_before + "</not_before><not_after>" + not_after + "</not_after></validity>\n";
    x += "      <allow_rule>\n        " + std::string(kDomains) + "\n";
    const auto topics = id == "phri-monitor" ? std::vector<std::string>{} : publishableTopics(id);
    if (!topics.empty()) {
      x += "        <publish>\n          <topics>\n";
      for (const auto& t : topics) x += "            <topic>" + wireName(t) + "</topic>\n";
      x += "          </topics>\n        </publish>\n";
    }
    x += "        <subscribe>\n          <topics>\n            <topic>*</topic>\n          </topics>\n        </subscribe>\n";
    x += "      </allow_rule>\n      <default>DENY</default>\n    </grant>\n";
  }
  x += "  </permissions>\n</dds>\n";
  return x;
}

std::vector<std::string> initSecurityDirectory(const std::string& dir, const SecurityInitOptions& o) {
  if (o.validity_days < 1 || o.validity_days > 36500)
    throw std::invalid_argument("--validity-days: expected a value in [1, 36500], got " + std::to_string(o.validity_days));
  const std::vector<std::string>& ids = o.identities.empty() ? securityIdentities() : o.identities;
  const fs::path root(dir);
  if (fs::exists(caCertificatePath(dir)) && !o.force)
    throw std::invalid_argument(caCertificatePath(dir) + ": exists (a CA is not replaced without --force)");
  fs::create_directories(root / "identities");
  std::vector<std::string> written;
  Key ca_key = newKey();
  Cert ca = newCertificate(ca_key.get(), "phri CA", nullptr, nullptr, 1, o.validity_days);
  writeFile(caCertificatePath(dir), pemOf(ca.get()), written);
  writeFile(root / "ca.key.pem", pemOf(ca_key.get()), written, true);
  long serial = 2;
  for (const auto& id : ids) {
    fs::create_directories(root / "identities" / id);
    Key k = newKey();
    Cert c = newCertificate(k.get(), id, ca.get(), ca_key.get(), serial++, o.validity_days);
    writeFile(identityCertificatePath(dir, id), pemOf(c.get()), written);
    writeFile(identityKeyPath(dir, id), pemOf(k.get()), written, true);
  }
  const auto now = std::chrono::system_clock::now();
  const std::string gov = governanceXml(o.encrypt);
  const std::string perm = permissionsXml(ids, isoUtc(now - std::chrono::hours(1)),
                                          isoUtc(now + std::chrono::hours(24L * o.validity_days)));
  writeFile(root / "governance.xml", gov, written);
  writeFile(governancePath(dir), smimeSign(gov, ca.get(), ca_key.get()), written);
  writeFile(root / "permissions.xml", perm, written);
  writeFile(permissionsPath(dir), smimeSign(perm, ca.get(), ca_key.get()), written);
  return written;
}

}  // namespace phri::dds

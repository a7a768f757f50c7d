// The run's PKI with OpenSSL 3: P-256 keys, X.509 v3 certificates, S/MIME signed documents.
#include "transport/dds/security.hpp"

#include <openssl/bio.h>
#include <openssl/bn.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/rand.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>

#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace swarm::transport::dds {

namespace {

constexpr const char* kCyclonePluginDir = SWARM_CYCLONE_PLUGIN_DIR;  // found by CMake

template <class T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
using Key = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using Cert = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using Bio = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using Pkcs7 = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;

// OpenSSL's reason for the last failure, after `what`.
[[noreturn]] void fail(const std::string& what) {
  char reason[256] = "unknown";
  if (const unsigned long e = ERR_get_error()) ERR_error_string_n(e, reason, sizeof reason);
  throw std::runtime_error(what + ": " + reason);
}

Key new_key() {
  Key k(EVP_EC_gen("P-256"));
  if (!k) fail("cannot make a P-256 key");
  return k;
}

Bio write_bio(const std::string& path) {
  Bio b(BIO_new_file(path.c_str(), "w"));
  if (!b) fail("cannot write " + path);
  return b;
}

void add_extension(X509* cert, X509* issuer, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx(&ctx, issuer, cert, nullptr, nullptr, 0);
  X509_EXTENSION* e = X509V3_EXT_conf_nid(nullptr, &ctx, nid, value);
  if (e == nullptr || X509_add_ext(cert, e, -1) != 1) fail("cannot add a certificate extension");
  X509_EXTENSION_free(e);
}

long seconds_from_now(std::chrono::system_clock::time_point t) {
  return static_cast<long>(
      std::chrono::duration_cast<std::chrono::seconds>(t - std::chrono::system_clock::now())
          .count());
}

// A certificate for `subject`'s key, signed by `issuer_key` (`issuer` null: self-signed).
Cert make_certificate(const std::string& subject, EVP_PKEY* key, X509* issuer, EVP_PKEY* issuer_key,
                      std::chrono::system_clock::time_point from, std::chrono::hours validity,
                      bool authority) {
  Cert c(X509_new());
  if (!c) fail("cannot make a certificate");
  X509_set_version(c.get(), 2);
  unsigned char serial[8];
  RAND_bytes(serial, sizeof serial);
  serial[0] &= 0x7f;  // a positive serial number
  BIGNUM* bn = BN_bin2bn(serial, sizeof serial, nullptr);
  BN_to_ASN1_INTEGER(bn, X509_get_serialNumber(c.get()));
  BN_free(bn);
  const long start = seconds_from_now(from);
  const long end = start + static_cast<long>(validity.count()) * 3600;
  X509_time_adj_ex(X509_getm_notBefore(c.get()), 0, start, nullptr);
  X509_time_adj_ex(X509_getm_notAfter(c.get()), 0, end, nullptr);
  X509_set_pubkey(c.get(), key);
  X509_NAME_add_entry_by_txt(X509_get_subject_name(c.get()), "CN", MBSTRING_ASC,
                             reinterpret_cast<const unsigned char*>(subject.c_str()), -1, -1, 0);
  X509* signer = issuer != nullptr ? issuer : c.get();
  X509_set_issuer_name(c.get(), X509_get_subject_name(signer));
  add_extension(c.get(), signer, NID_basic_constraints,
                authority ? "critical,CA:TRUE" : "CA:FALSE");
  add_extension(c.get(), signer, NID_key_usage,
                authority ? "critical,keyCertSign,cRLSign,digitalSignature"
                          : "critical,digitalSignature,keyAgreement");
  if (X509_sign(c.get(), issuer_key, EVP_sha256()) == 0) fail("cannot sign a certificate");
  return c;
}

void write_certificate(X509* cert, const std::string& path) {
  Bio out = write_bio(path);
  if (PEM_write_bio_X509(out.get(), cert) != 1) fail("cannot write " + path);
}

void write_key(EVP_PKEY* key, const std::string& path) {
  Bio out = write_bio(path);
  if (PEM_write_bio_PrivateKey(out.get(), key, nullptr, nullptr, 0, nullptr, nullptr) != 1)
    fail("cannot write " + path);
  fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write);
}

std::string iso_utc(std::chrono::system_clock::time_point t) {
  const std::time_t s = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&s, &tm);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%S", &tm);
  return b;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  if (!out || !(out << text)) throw std::runtime_error("cannot write " + path);
}

const char* kDocumentHead = R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation=")";

void topic_rule(std::ostringstream& x, const std::string& expression, Protection data) {
  x << "        <topic_rule>\n"
    << "          <topic_expression>" << expression << "</topic_expression>\n"
    << "          <enable_discovery_protection>true</enable_discovery_protection>\n"
    << "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
    << "          <enable_read_access_control>true</enable_read_access_control>\n"
    << "          <enable_write_access_control>true</enable_write_access_control>\n"
    << "          <metadata_protection_kind>" << protection_name(data)
    << "</metadata_protection_kind>\n"
    << "          <data_protection_kind>" << protection_name(data) << "</data_protection_kind>\n"
    << "        </topic_rule>\n";
}

void topic_list(std::ostringstream& x, const char* action, const std::vector<std::string>& topics) {
  if (topics.empty()) return;
  x << "        <" << action << ">\n          <topics>\n";
  for (const auto& t : topics) x << "            <topic>" << t << "</topic>\n";
  x << "          </topics>\n        </" << action << ">\n";
}

}  // namespace

SecurityFiles security_files_in(const std::string& dir) {
  const std::string d = fs::absolute(dir).string() + "/";
  return {d + "identity_ca.pem", d + "permissions_ca.pem", d + "governance.p7s", d + "cert.pem",
          d + "key.pem",         d + "permissions.p7s"};
}

Properties fast_security_properties(const SecurityFiles& f) {
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.",
                    access = "dds.sec.access.builtin.Access-Permissions.";
  return {{"dds.sec.auth.plugin", "builtin.PKI-DH"},
          {auth + "identity_ca", "file://" + f.identity_ca},
          {auth + "identity_certificate", "file://" + f.certificate},
          {auth + "private_key", "file://" + f.private_key},
          {"dds.sec.access.plugin", "builtin.Access-Permissions"},
          {access + "permissions_ca", "file://" + f.permissions_ca},
          {access + "governance", "file://" + f.governance},
          {access + "permissions", "file://" + f.permissions},
          {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"}};
}

Properties cyclone_security_properties(const SecurityFiles& f) {
  // Debian installs the plugins beside the library, not on the loader's path.
  const std::string lib = std::string(kCyclonePluginDir) + "/libdds_security_";
  return {{"dds.sec.auth.library.path", lib + "auth.so"},
          {"dds.sec.auth.library.init", "init_authentication"},
          {"dds.sec.auth.library.finalize", "finalize_authentication"},
          {"dds.sec.auth.identity_ca", "file://" + f.identity_ca},
          {"dds.sec.auth.identity_certificate", "file://" + f.certificate},
          {"dds.sec.auth.private_key", "file://" + f.private_key},
          {"dds.sec.access.library.path", lib + "ac.so"},
          {"dds.sec.access.library.init", "init_access_control"},
          {"dds.sec.access.library.finalize", "finalize_access_control"},
          {"dds.sec.access.permissions_ca", "file://" + f.permissions_ca},
          {"dds.sec.access.governance", "file://" + f.governance},
          {"dds.sec.access.permissions", "file://" + f.permissions},
          {"dds.sec.crypto.library.path", lib + "crypto.so"},
          {"dds.sec.crypto.library.init", "init_crypto"},
          {"dds.sec.crypto.library.finalize", "finalize_crypto"}};
}

const char* protection_name(Protection p) {
  switch (p) {
    case Protection::kNone:
      return "NONE";
    case Protection::kSign:
      return "SIGN";
    case Protection::kEncrypt:
      return "ENCRYPT";
  }
  return "ENCRYPT";
}

std::string governance_xml(const GovernanceRules& rules) {
  std::ostringstream x;
  x << kDocumentHead
    << R"(http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id>)"
    << rules.domain << R"(</id></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
)";
  for (const auto& [topic, p] : rules.topics) topic_rule(x, topic, p);  // the first match applies
  topic_rule(x, "*", rules.data);
  x << "      </topic_access_rules>\n    </domain_rule>\n  </domain_access_rules>\n</dds>\n";
  return x.str();
}

std::string permissions_xml(const std::string& subject, int domain, const Grants& grants,
                            std::chrono::system_clock::time_point not_before,
                            std::chrono::system_clock::time_point not_after) {
  std::ostringstream x;
  x << kDocumentHead
    << R"(http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name=")"
    << subject << R"(">
      <subject_name>)"
    << subject << R"(</subject_name>
      <validity>
        <not_before>)"
    << iso_utc(not_before) << "</not_before>\n        <not_after>" << iso_utc(not_after)
    << R"(</not_after>
      </validity>
      <allow_rule>
        <domains><id>)"
    << domain << "</id></domains>\n";
  topic_list(x, "publish", grants.publish);
  topic_list(x, "subscribe", grants.subscribe);
  x << "      </allow_rule>\n      <default>DENY</default>\n    </grant>\n  "
       "</permissions>\n</dds>\n";
  return x.str();
}

struct Authority::Keys {
  Key key;
  Cert cert;
};

Authority::Authority(const std::string& dir, const std::string& name, std::chrono::hours validity)
    : keys_(std::make_unique<Keys>()), path_(fs::absolute(dir).string() + "/" + name + ".pem") {
  keys_->key = new_key();
  const auto now = std::chrono::system_clock::now();
  keys_->cert = make_certificate(name, keys_->key.get(), nullptr, keys_->key.get(),
                                 now - std::chrono::hours(1), validity, true);
  write_certificate(keys_->cert.get(), path_);
}

Authority::~Authority() = default;

void Authority::issue(const std::string& subject, const std::string& cert, const std::string& key,
                      std::chrono::system_clock::time_point from,
                      std::chrono::hours validity) const {
  Key k = new_key();
  Cert c = make_certificate(subject, k.get(), keys_->cert.get(), keys_->key.get(), from, validity,
                            false);
  write_certificate(c.get(), cert);
  write_key(k.get(), key);
}

void Authority::sign(const std::string& text, const std::string& path) const {
  const int flags = PKCS7_DETACHED | PKCS7_TEXT | PKCS7_STREAM;
  Bio in(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
  Pkcs7 p7(PKCS7_sign(keys_->cert.get(), keys_->key.get(), nullptr, in.get(), flags));
  if (!p7) fail("cannot sign " + path);
  Bio out = write_bio(path);
  if (SMIME_write_PKCS7(out.get(), p7.get(), in.get(), flags) != 1) fail("cannot write " + path);
}

namespace {

constexpr std::chrono::hours kValidity(24 * 30);  // a run's files: a month

// The first byte of SHA-256 over the DER form of the subject "CN=`cn`": both vendors derive a
// secure participant's GUID prefix from it (0x80 | digest >> 1), and the lower prefix begins the
// authentication handshake.
unsigned char subject_digest_byte(const std::string& cn) {
  std::unique_ptr<X509_NAME, Deleter<X509_NAME, X509_NAME_free>> n(X509_NAME_new());
  X509_NAME_add_entry_by_txt(n.get(), "CN", MBSTRING_ASC,
                             reinterpret_cast<const unsigned char*>(cn.c_str()), -1, -1, 0);
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  if (X509_NAME_digest(n.get(), EVP_sha256(), md, &len) != 1) fail("cannot digest " + cn);
  return md[0];
}

}  // namespace

std::string initiator_subject(const std::string& name, Vendor vendor) {
  // A handshake Fast DDS 2.9.1 begins fails with Cyclone 0.10 (Fast sends its DH key raw where
  // Cyclone expects an ASN.1 integer): a Cyclone participant's prefix must be the lower one.
  const bool want_high = vendor == Vendor::kFast;
  for (int k = 0;; ++k) {
    const std::string cn = k == 0 ? name : name + "." + std::to_string(k);
    if (((subject_digest_byte(cn) & 0x80) != 0) == want_high) return cn;
  }
}

Pki::Pki(const std::string& dir, const GovernanceRules& rules)
    : dir_((fs::create_directories(dir), fs::absolute(dir).string())),
      rules_(rules),
      identity_(dir_, "identity_ca", kValidity),
      permissions_(dir_, "permissions_ca", kValidity),
      governance_(dir_ + "/governance.p7s") {
  permissions_.sign(governance_xml(rules_), governance_);
}

SecurityFiles Pki::issue(const std::string& name, Vendor vendor, const Grants& grants) const {
  const std::string sub = dir_ + "/" + name;
  fs::create_directories(sub);
  fs::copy_file(identity_.certificate_path(), sub + "/identity_ca.pem",
                fs::copy_options::overwrite_existing);
  fs::copy_file(permissions_.certificate_path(), sub + "/permissions_ca.pem",
                fs::copy_options::overwrite_existing);
  fs::copy_file(governance_, sub + "/governance.p7s", fs::copy_options::overwrite_existing);
  SecurityFiles f = security_files_in(sub);
  const auto now = std::chrono::system_clock::now();
  const std::string subject = initiator_subject(name, vendor);
  identity_.issue(subject, f.certificate, f.private_key, now - std::chrono::hours(1), kValidity);
  // Fast DDS reads the permissions' dates as local time: two days' margin for any time zone.
  const std::string text = permissions_xml("CN=" + subject, rules_.domain, grants,
                                           now - std::chrono::hours(48), now + kValidity);
  write_text(sub + "/permissions.xml", text);  // readable beside its signed form
  permissions_.sign(text, f.permissions);
  return f;
}

}  // namespace swarm::transport::dds

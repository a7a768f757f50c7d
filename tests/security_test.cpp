// DDS Security's files (transport/dds/security.hpp), checked with OpenSSL, and what each vendor's
// builtin plugins make of them: a participant with valid files starts, one with an expired
// certificate, a forged permissions document or an endpoint it was not granted does not.
#include "transport/dds/security.hpp"

#include <gtest/gtest.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "transport/dds/config.hpp"
#include "transport/dds/links.hpp"
#include "transport/dds/port.hpp"

using namespace swarm;
using namespace swarm::transport::dds;
namespace fs = std::filesystem;

namespace {

constexpr int kDomain = 21;  // below the ephemeral range, as every test's (docs/distributed.md)

// A folder of the test's own; a parameterised test's name ("StartsWithValidFiles/fast") would
// otherwise make a parent folder that remove_all leaves behind.
struct TempDir {
  static std::string flat(std::string name) {
    for (char& c : name)
      if (c == '/') c = '-';
    return name;
  }
  fs::path path = fs::temp_directory_path() /
                  ("swarm-security-test-" + std::to_string(::getpid()) + "-" +
                   flat(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

X509* load_cert(const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "r");
  X509* x = f != nullptr ? PEM_read_X509(f, nullptr, nullptr, nullptr) : nullptr;
  if (f != nullptr) std::fclose(f);
  return x;
}

// X509_V_OK, or why `cert` does not verify against `ca`.
int verify(const std::string& cert, const std::string& ca) {
  X509* c = load_cert(cert);
  X509* a = load_cert(ca);
  X509_STORE* store = X509_STORE_new();
  X509_STORE_add_cert(store, a);
  X509_STORE_CTX* ctx = X509_STORE_CTX_new();
  X509_STORE_CTX_init(ctx, store, c, nullptr);
  const int ok = X509_verify_cert(ctx);
  const int err = ok == 1 ? X509_V_OK : X509_STORE_CTX_get_error(ctx);
  X509_STORE_CTX_free(ctx);
  X509_STORE_free(store);
  X509_free(a);
  X509_free(c);
  return err;
}

// The signed content of an S/MIME document, when its signature verifies against `ca`.
std::optional<std::string> verified_content(const std::string& p7s, const std::string& ca) {
  BIO* in = BIO_new_file(p7s.c_str(), "r");
  BIO* content = nullptr;
  PKCS7* p7 = SMIME_read_PKCS7(in, &content);
  X509* a = load_cert(ca);
  X509_STORE* store = X509_STORE_new();
  X509_STORE_add_cert(store, a);
  BIO* out = BIO_new(BIO_s_mem());
  std::optional<std::string> text;
  if (p7 != nullptr && PKCS7_verify(p7, nullptr, store, content, out, PKCS7_TEXT) == 1) {
    char* data = nullptr;
    const long n = BIO_get_mem_data(out, &data);
    text = std::string(data, static_cast<std::size_t>(n));
  }
  BIO_free(out);
  X509_STORE_free(store);
  X509_free(a);
  PKCS7_free(p7);
  BIO_free(content);
  BIO_free(in);
  return text;
}

unsigned char first_digest_byte(const std::string& cn) {
  X509_NAME* n = X509_NAME_new();
  X509_NAME_add_entry_by_txt(n, "CN", MBSTRING_ASC,
                             reinterpret_cast<const unsigned char*>(cn.c_str()), -1, -1, 0);
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  X509_NAME_digest(n, EVP_sha256(), md, &len);
  X509_NAME_free(n);
  return md[0];
}

std::string normalised(std::string s) {  // S/MIME text content has CRLF line ends
  std::string out;
  for (char c : s)
    if (c != '\r') out += c;
  return out;
}

LinkConfig link(Vendor v) {
  LinkConfig c;
  c.vendor = v;
  c.domain = kDomain;
  return c;
}

}  // namespace

TEST(Security, ARobotIsGrantedItsOwnSenseAndItsRolesTopicsOnly) {
  const Grants g = grants_of(body_port_spec(robot_key(3), link(Vendor::kCyclone)));
  EXPECT_EQ(g.publish,
            (std::vector<std::string>{kCommandTopic, kVisitTopic, kPoseTopic, kAliveTopic}));
  EXPECT_EQ(g.subscribe, (std::vector<std::string>{"swarm_sense_robot_3", kReplyTopic,
                                                   kDepotStatusTopic, kClockTopic}));
  const Grants d = grants_of(body_port_spec(depot_key(1), link(Vendor::kFast)));
  EXPECT_EQ(d.publish, (std::vector<std::string>{kCommandTopic, kReplyTopic, kDepotStatusTopic,
                                                 kPoseTopic, kAliveTopic}));
  EXPECT_EQ(d.subscribe,
            (std::vector<std::string>{"swarm_sense_depot_1", kVisitTopic, kClockTopic}));
  const Grants w = grants_of(world_port_spec(link(Vendor::kFast), {robot_key(0), depot_key(0)}));
  EXPECT_EQ(w.publish,
            (std::vector<std::string>{"swarm_sense_robot_0", "swarm_sense_depot_0", kClockTopic}));
  EXPECT_EQ(w.subscribe, (std::vector<std::string>{kCommandTopic, kPoseTopic, kAliveTopic}));
}

TEST(Security, ThePkisFilesVerifyAgainstTheirOwnAuthorityOnly) {
  TempDir tmp;
  GovernanceRules rules;
  rules.domain = kDomain;
  const Pki pki(tmp.path.string(), rules);
  const Grants grants{{kCommandTopic}, {"swarm_sense_robot_3"}};
  const SecurityFiles f = pki.issue("robot-3", Vendor::kCyclone, grants);
  EXPECT_EQ(f, security_files_in((tmp.path / "robot-3").string()));
  EXPECT_EQ(verify(f.certificate, f.identity_ca), X509_V_OK);
  EXPECT_NE(verify(f.certificate, f.permissions_ca), X509_V_OK);  // the other authority
  const auto perms = verified_content(f.permissions, f.permissions_ca);
  ASSERT_TRUE(perms.has_value());
  EXPECT_EQ(normalised(*perms), read((tmp.path / "robot-3/permissions.xml").string()));
  EXPECT_NE(perms->find("<subject_name>CN=robot-3</subject_name>"), std::string::npos);
  EXPECT_NE(perms->find("<topic>swarm_sense_robot_3</topic>"), std::string::npos);
  EXPECT_FALSE(verified_content(f.permissions, f.identity_ca).has_value());
  const auto gov = verified_content(f.governance, f.permissions_ca);
  ASSERT_TRUE(gov.has_value());
  EXPECT_EQ(normalised(*gov), governance_xml(rules));
  // One bit changed in the signed text: the signature no longer verifies.
  std::string p7s = read(f.permissions);
  p7s[p7s.find("swarm_sense_robot_3")] = 'S';
  std::ofstream(f.permissions) << p7s;
  EXPECT_FALSE(verified_content(f.permissions, f.permissions_ca).has_value());
}

TEST(Security, AnExpiredCertificateDoesNotVerify) {
  TempDir tmp;
  const Authority ca(tmp.path.string(), "ca", std::chrono::hours(24));
  const auto cert = (tmp.path / "old.pem").string(), key = (tmp.path / "old.key").string();
  ca.issue("robot-0", cert, key, std::chrono::system_clock::now() - std::chrono::hours(3),
           std::chrono::hours(1));
  EXPECT_EQ(verify(cert, ca.certificate_path()), X509_V_ERR_CERT_HAS_EXPIRED);
}

// Both vendors derive a secure participant's GUID prefix from the subject's digest, and the lower
// one begins the handshake: Cyclone's subjects digest below 0x80, Fast DDS's at or above.
TEST(Security, SubjectsLetCycloneBeginEveryMixedHandshake) {
  for (int i = 0; i < 40; ++i) {
    const std::string name = "robot-" + std::to_string(i);
    const std::string c = initiator_subject(name, Vendor::kCyclone);
    const std::string f = initiator_subject(name, Vendor::kFast);
    EXPECT_LT(first_digest_byte(c), 0x80) << c;
    EXPECT_GE(first_digest_byte(f), 0x80) << f;
    EXPECT_EQ(c.rfind(name, 0), 0u) << c;  // still names the body
    EXPECT_EQ(f.rfind(name, 0), 0u) << f;
  }
}

// A secure Fast DDS writer and Cyclone reader whose certificates were issued as for `fast_as`
// and `cyclone_as` (which decides who begins the handshake): whether a Clock arrives in 8 s.
bool mixed_pair_delivers(Pki& pki, const std::string& tag, Vendor fast_as, Vendor cyclone_as) {
  PortSpec writer, reader;
  writer.vendor = Vendor::kFast;
  reader.vendor = Vendor::kCyclone;
  writer.domain = reader.domain = kDomain;
  writer.name = "writer-" + tag;
  reader.name = "reader-" + tag;
  writer.write_clock = true;
  reader.read_clock = true;
  writer.security = pki.issue(writer.name, fast_as, grants_of(writer));
  reader.security = pki.issue(reader.name, cyclone_as, grants_of(reader));
  auto w = make_port(writer);
  auto r = make_port(reader);
  Arrivals in;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(8);
  while (std::chrono::steady_clock::now() < end) {
    w->write(Clock{7, 0.25, RunPhase::kRunning});
    r->wait(std::chrono::milliseconds(100));
    r->drain(in);
    if (!in.clocks.empty()) return true;
  }
  return false;
}

// The smallest reproduction of why initiator_subject exists: Fast DDS 2.9.1 cannot begin a
// handshake with Cyclone 0.10.2 (its DH public key goes raw where Cyclone expects an ASN.1
// integer; docs/security.md). Subjects that make Fast DDS begin: nothing ever arrives. The
// launcher's subjects, which make Cyclone begin: the same pair delivers. Should the first half
// fail, the vendors have fixed it and initiator_subject is no longer needed.
TEST(Security, AMixedPairAuthenticatesOnlyWhenCycloneBeginsTheHandshake) {
  TempDir tmp;
  NetworkConfig net;
  net.secure = true;
  export_config(write_config_files(tmp.path.string(), net));
  GovernanceRules rules;
  rules.domain = kDomain;
  Pki pki((tmp.path / "pki").string(), rules);
  EXPECT_FALSE(mixed_pair_delivers(pki, "fast-begins", Vendor::kCyclone, Vendor::kFast))
      << "a handshake begun by Fast DDS worked: initiator_subject may no longer be needed";
  EXPECT_TRUE(mixed_pair_delivers(pki, "cyclone-begins", Vendor::kFast, Vendor::kCyclone));
}

// Real participants of each vendor with the PKI's files.
class SecurePort : public ::testing::TestWithParam<Vendor> {
 protected:
  SecurePort() {
    export_config(write_config_files(tmp.path.string(), NetworkConfig{}));
    rules.domain = kDomain;
    pki = std::make_unique<Pki>((tmp.path / "pki").string(), rules);
    spec.vendor = GetParam();
    spec.domain = kDomain;
    spec.name = "robot-3";
    spec.sense_readers = {robot_key(3)};
    spec.write_commands = true;
  }
  TempDir tmp;
  GovernanceRules rules;
  std::unique_ptr<Pki> pki;
  PortSpec spec;
};

// What make_port(spec) does: "started", "participant refused" or "entity refused".
std::string outcome(const PortSpec& spec) {
  try {
    make_port(spec);
    return "started";
  } catch (const EntityRefused&) {
    return "entity refused";
  } catch (const std::runtime_error&) {
    return "participant refused";
  }
}

TEST_P(SecurePort, StartsWithValidFiles) {
  spec.security = pki->issue("robot-3", GetParam(), grants_of(spec));
  EXPECT_EQ(outcome(spec), "started");
}

TEST_P(SecurePort, RefusesAnExpiredCertificate) {
  spec.security = pki->issue("robot-3", GetParam(), grants_of(spec));
  pki->identity().issue("robot-3", spec.security->certificate, spec.security->private_key,
                        std::chrono::system_clock::now() - std::chrono::hours(3),
                        std::chrono::hours(1));
  EXPECT_EQ(outcome(spec), "participant refused");
}

TEST_P(SecurePort, RefusesPermissionsSignedByAnotherAuthority) {
  spec.security = pki->issue("robot-3", GetParam(), grants_of(spec));
  const Authority other((tmp.path / "pki").string(), "other_ca", std::chrono::hours(24));
  other.sign(read((tmp.path / "pki/robot-3/permissions.xml").string()), spec.security->permissions);
  EXPECT_EQ(outcome(spec), "participant refused");
}

// Robot-3's genuine files, and what its permissions do not grant.
TEST_P(SecurePort, RefusesAnEndpointItWasNotGranted) {
  spec.security = pki->issue("robot-3", GetParam(), grants_of(spec));
  PortSpec read_other = spec, write_sense = spec, write_status = spec;
  read_other.sense_readers = {robot_key(5)};
  EXPECT_EQ(outcome(read_other), "entity refused") << "robot-5's Sense read";
  write_sense.sense_writers = {robot_key(5)};
  EXPECT_EQ(outcome(write_sense), "entity refused") << "a Sense written to robot-5";
  write_status.write_depot_status = true;
  EXPECT_EQ(outcome(write_status), "entity refused") << "a depot status written";
}

INSTANTIATE_TEST_SUITE_P(BothVendors, SecurePort,
                         ::testing::Values(Vendor::kFast, Vendor::kCyclone),
                         [](const auto& info) { return std::string(vendor_name(info.param)); });

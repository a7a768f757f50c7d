// DDS Security (OMG DDS Security 1.1, the builtin plugins of both vendors): the files a secure
// participant reads, and the public key infrastructure the launcher creates for a run: an
// identity CA and a permissions CA, one certificate, key and signed permissions document per
// process, and one signed governance document. Made with OpenSSL's library.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "transport/dds/vendor.hpp"

namespace swarm::transport::dds {

// The files of one participant (absolute paths). Both vendors read the same ones.
struct SecurityFiles {
  std::string identity_ca, permissions_ca, governance;  // shared by the swarm
  std::string certificate, private_key, permissions;    // this participant's own
  bool operator==(const SecurityFiles&) const = default;
};
// The files in `dir` under their fixed names (what `Pki::issue` writes there).
SecurityFiles security_files_in(const std::string& dir);

// The participant properties that turn each vendor's builtin plugins on for `f` (Fast DDS 2.9:
// dds.sec.*.plugin and builtin.*; Cyclone 0.10: dds.sec.*.library.* and the same file names).
using Properties = std::vector<std::pair<std::string, std::string>>;
Properties fast_security_properties(const SecurityFiles& f);
Properties cyclone_security_properties(const SecurityFiles& f);

// What a participant's permissions grant: the topics it may publish and subscribe to.
struct Grants {
  std::vector<std::string> publish, subscribe;
};

// How the governance protects a topic's data: encrypted, signed only, or not at all.
enum class Protection { kNone, kSign, kEncrypt };
const char* protection_name(Protection p);  // "NONE", "SIGN", "ENCRYPT" as the XML spells them

struct GovernanceRules {
  int domain = 0;
  Protection data = Protection::kEncrypt;                  // every topic's data, unless named below
  std::vector<std::pair<std::string, Protection>> topics;  // topic name: its data protection
};
std::string governance_xml(const GovernanceRules& rules);
// One grant: `subject` (the certificate's subject, "CN=robot-3") may do `grants` in `domain`
// between `not_before` and `not_after`; everything else is denied.
std::string permissions_xml(const std::string& subject, int domain, const Grants& grants,
                            std::chrono::system_clock::time_point not_before,
                            std::chrono::system_clock::time_point not_after);

// The common name of `name`'s certificate for a participant of `vendor`: `name`, or `name`.k
// for the first k that puts every Cyclone participant's GUID prefix below every Fast DDS
// participant's, so that Cyclone begins each mixed handshake (docs/security.md says why).
std::string initiator_subject(const std::string& name, Vendor vendor);

// A certificate authority: a P-256 key and a self-signed certificate, in memory and on disk.
class Authority {
 public:
  // Creates one named `name` (its subject "CN=name") and writes `dir`/`name`.pem.
  Authority(const std::string& dir, const std::string& name, std::chrono::hours validity);
  ~Authority();
  Authority(const Authority&) = delete;
  Authority& operator=(const Authority&) = delete;
  const std::string& certificate_path() const { return path_; }
  // Writes `cert` and `key` (PEM) for `subject`, valid from `from` for `validity` (a `from` in
  // the past and a short validity give an expired certificate).
  void issue(const std::string& subject, const std::string& cert, const std::string& key,
             std::chrono::system_clock::time_point from, std::chrono::hours validity) const;
  // Writes `text` signed as S/MIME (what `openssl smime -sign -text` writes) to `path`.
  void sign(const std::string& text, const std::string& path) const;

 private:
  struct Keys;
  std::unique_ptr<Keys> keys_;
  std::string path_;
};

// A run's PKI in `dir`: the two authorities and the governance, made once; then one folder per
// participant with its files.
class Pki {
 public:
  Pki(const std::string& dir, const GovernanceRules& rules);
  // `dir`/`name`/: cert.pem, key.pem (subject "CN=" + initiator_subject(name, vendor)) and
  // permissions.p7s granting `grants`.
  SecurityFiles issue(const std::string& name, Vendor vendor, const Grants& grants) const;
  const Authority& identity() const { return identity_; }

 private:
  std::string dir_;
  GovernanceRules rules_;
  Authority identity_, permissions_;
  std::string governance_;
};

}  // namespace swarm::transport::dds

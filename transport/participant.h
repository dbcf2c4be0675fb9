// One DDS domain participant per process, created from a Fast DDS XML profile file.
//
// Readers and writers keep the participant's core alive (shared ownership), so entities can be
// destroyed in any order; the last owner deletes every contained entity and the participant,
// which also removes its shared-memory files from /dev/shm.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace coopnav::transport {

// DDS Security (OMG DDS Security 1.1 builtin plugins): PKI-DH authentication, access control
// with signed governance and permissions, AES-GCM-GMAC crypto. Paths are absolute (the daemon
// resolves them against its config file's directory). See docs/security.md.
struct SecurityOptions {
  bool enabled = false;
  std::string identity_ca;     // PEM certificate of the CA that signs participant identities
  std::string certificate;     // PEM identity certificate of this participant
  std::string private_key;     // PEM private key of that certificate
  std::string permissions_ca;  // PEM certificate of the CA that signs governance/permissions
  std::string governance;      // S/MIME signed governance document (.p7s)
  std::string permissions;     // S/MIME signed permissions document (.p7s)
};

struct ParticipantOptions {
  // Fast DDS XML profiles file; empty = built-in defaults (UDP + shared memory).
  std::string profiles_file;
  // Participant profile inside that file; empty = the file's default profile.
  std::string profile_name;
  int domain_id = 0;  // 0..232 (Fast DDS aborts above 232)
  std::string name = "coopnav";
  SecurityOptions security;
};

// Checks the security files before Fast DDS sees them, so a start-up error names the file and
// the problem (Fast DDS only logs "authentication failed"): every file exists and parses, the
// certificate is within its validity period, is signed by identity_ca and matches the private
// key, governance and permissions are S/MIME signed by permissions_ca. Returns "" when all
// is well. Also fails if this Fast DDS build has no security plugins.
std::string CheckSecurityFiles(const SecurityOptions& security);

// The Fast DDS participant properties (dds.sec.*) that enable the builtin plugins with these
// files, as name/value pairs.
std::vector<std::pair<std::string, std::string>> SecurityProperties(const SecurityOptions& security);

namespace internal {
class ParticipantCore;
}

class Participant {
 public:
  // Returns null and sets *error on failure (bad file, unknown profile, bad domain id, bad
  // security files: see CheckSecurityFiles).
  static std::unique_ptr<Participant> Create(const ParticipantOptions& options, std::string* error);

  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  int domain_id() const;
  const std::shared_ptr<internal::ParticipantCore>& core() const { return core_; }

 private:
  explicit Participant(std::shared_ptr<internal::ParticipantCore> core);
  std::shared_ptr<internal::ParticipantCore> core_;
};

}  // namespace coopnav::transport

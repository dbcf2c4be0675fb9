// One DDS domain participant per process, created from a Fast DDS XML profile file.
//
// Readers and writers keep the participant's core alive (shared ownership), so entities can be
// destroyed in any order; the last owner deletes every contained entity and the participant,
// which also removes its shared-memory files from /dev/shm.
#pragma once

#include <memory>
#include <string>

namespace coopnav::transport {

struct ParticipantOptions {
  // Fast DDS XML profiles file; empty = built-in defaults (UDP + shared memory).
  std::string profiles_file;
  // Participant profile inside that file; empty = the file's default profile.
  std::string profile_name;
  int domain_id = 0;  // 0..232 (Fast DDS aborts above 232)
  std::string name = "coopnav";
};

namespace internal {
class ParticipantCore;
}

class Participant {
 public:
  // Returns null and sets *error on failure (bad file, unknown profile, bad domain id).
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

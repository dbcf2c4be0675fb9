// A DDS Security test PKI (scripts/make-test-pki) made once per test binary in a temporary
// directory, and coopnavd configurations that use it.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "transport/participant.h"

namespace coopnav::testing {

class TestPki {
 public:
  // Generates the PKI on first use (ECDSA: about a second; more on a loaded machine).
  static const TestPki& Get() {
    static const TestPki pki;
    return pki;
  }
  const std::string& dir() const { return dir_; }
  std::string File(const std::string& name) const { return dir_ + "/" + name; }

  // Security options of participant `who` (daemon, client, intruder, expired, rogue): its own
  // certificate and key, the shared CA, governance and permissions.
  transport::SecurityOptions For(const std::string& who) const {
    transport::SecurityOptions s;
    s.enabled = true;
    s.identity_ca = File("ca.pem");
    s.certificate = File(who + ".pem");
    s.private_key = File(who + ".key");
    s.permissions_ca = File("ca.pem");
    s.governance = File("governance.p7s");
    s.permissions = File("permissions.p7s");
    return s;
  }

  ~TestPki() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }

 private:
  TestPki() {
    dir_ = (std::filesystem::temp_directory_path() /
            ("coopnav_pki_" + std::to_string(::getpid())))
               .string();
    const std::string cmd = std::string(COOPNAV_SOURCE_DIR) + "/scripts/make-test-pki '" + dir_ +
                            "' >/dev/null";
    if (std::system(cmd.c_str()) != 0) {
      ADD_FAILURE() << "scripts/make-test-pki failed";
    }
  }
  std::string dir_;
};

// Writes a coopnavd config: the shipped one with absolute paths and dds.security set from `s`
// (keys of `override_security` replace single entries, e.g. {"certificate", "/missing.pem"}).
inline std::string WriteDaemonConfig(const std::string& path, const transport::SecurityOptions& s,
                                     const std::map<std::string, std::string>& override_security = {}) {
  const std::string config_dir = std::string(COOPNAV_SOURCE_DIR) + "/config";
  YAML::Node root = YAML::LoadFile(config_dir + "/coopnavd.yaml");
  root["dds"]["profiles_file"] = config_dir + "/dds/coopnav_profiles.xml";
  root["robot"]["profiles_dir"] = config_dir + "/robots";
  YAML::Node sec = root["dds"]["security"];
  sec["enabled"] = s.enabled;
  sec["identity_ca"] = s.identity_ca;
  sec["certificate"] = s.certificate;
  sec["private_key"] = s.private_key;
  sec["permissions_ca"] = s.permissions_ca;
  sec["governance"] = s.governance;
  sec["permissions"] = s.permissions;
  for (const auto& [key, value] : override_security) sec[key] = value;
  std::ofstream(path) << root << "\n";
  return path;
}

}  // namespace coopnav::testing

// The start-up checks of the DDS Security files (transport::CheckSecurityFiles), the
// participant properties they turn into, and the dds.security config section.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include "common/options.h"
#include "daemon/daemon_options.h"
#include "tests/security/pki_fixture.h"
#include "transport/participant.h"

namespace coopnav {
namespace {

using testing::TestPki;

TEST(SecurityFiles, TheGeneratedPkiPassesForEveryAuthorisedIdentity) {
  for (const char* who : {"daemon", "client", "intruder"}) {
    EXPECT_EQ(transport::CheckSecurityFiles(TestPki::Get().For(who)), "") << who;
  }
}

TEST(SecurityFiles, AMissingCertificateIsNamed) {
  auto s = TestPki::Get().For("daemon");
  s.certificate = TestPki::Get().File("nobody.pem");
  const std::string e = transport::CheckSecurityFiles(s);
  EXPECT_NE(e.find("dds.security.certificate " + s.certificate + ": does not exist"),
            std::string::npos)
      << e;
}

TEST(SecurityFiles, AnExpiredCertificateIsRejectedWithItsEndDate) {
  auto s = TestPki::Get().For("expired");
  const std::string e = transport::CheckSecurityFiles(s);
  EXPECT_NE(e.find(s.certificate + ": has expired (not after Feb  1 00:00:00 2020 GMT)"),
            std::string::npos)
      << e;
}

TEST(SecurityFiles, ACertificateOfAnotherCaIsRejected) {
  auto s = TestPki::Get().For("rogue");
  const std::string e = transport::CheckSecurityFiles(s);
  EXPECT_NE(e.find(s.certificate + ": is not signed by the identity CA " + s.identity_ca),
            std::string::npos)
      << e;
}

TEST(SecurityFiles, AKeyOfAnotherCertificateIsRejected) {
  auto s = TestPki::Get().For("daemon");
  s.private_key = TestPki::Get().File("client.key");
  const std::string e = transport::CheckSecurityFiles(s);
  EXPECT_NE(e.find(s.private_key + ": does not match certificate " + s.certificate),
            std::string::npos)
      << e;
}

TEST(SecurityFiles, PermissionsSignedByAnotherCaAreRejected) {
  auto s = TestPki::Get().For("intruder");
  s.permissions = TestPki::Get().File("rogue_permissions.p7s");
  const std::string e = transport::CheckSecurityFiles(s);
  EXPECT_NE(e.find("dds.security.permissions " + s.permissions +
                   ": is not signed by the permissions CA " + s.permissions_ca),
            std::string::npos)
      << e;
}

TEST(SecurityFiles, AnUnsignedGovernanceIsRejected) {
  auto s = TestPki::Get().For("daemon");
  s.governance = TestPki::Get().File("governance.xml");  // the plain XML, not the .p7s
  const std::string e = transport::CheckSecurityFiles(s);
  EXPECT_NE(e.find("dds.security.governance " + s.governance +
                   ": is not an S/MIME signed document"),
            std::string::npos)
      << e;
}

TEST(SecurityFiles, ACertificateThatIsNoCertificateIsNamed) {
  auto s = TestPki::Get().For("daemon");
  s.certificate = TestPki::Get().File("permissions.xml");
  const std::string e = transport::CheckSecurityFiles(s);
  EXPECT_NE(e.find(s.certificate + ": is not a PEM certificate"), std::string::npos) << e;
}

TEST(SecurityProperties, EnableTheThreeBuiltinPluginsWithFileUris) {
  const auto s = TestPki::Get().For("daemon");
  std::map<std::string, std::string> p;
  for (const auto& [k, v] : transport::SecurityProperties(s)) p[k] = v;
  EXPECT_EQ(p.size(), 9u);
  EXPECT_EQ(p["dds.sec.auth.plugin"], "builtin.PKI-DH");
  EXPECT_EQ(p["dds.sec.access.plugin"], "builtin.Access-Permissions");
  EXPECT_EQ(p["dds.sec.crypto.plugin"], "builtin.AES-GCM-GMAC");
  EXPECT_EQ(p["dds.sec.auth.builtin.PKI-DH.identity_certificate"], "file://" + s.certificate);
  EXPECT_EQ(p["dds.sec.auth.builtin.PKI-DH.private_key"], "file://" + s.private_key);
  EXPECT_EQ(p["dds.sec.access.builtin.Access-Permissions.permissions"], "file://" + s.permissions);
}

const std::string kConfigDir = std::string(COOPNAV_SOURCE_DIR) + "/config";

std::string ShippedWithSecurity(const std::string& security_block) {
  std::ifstream in(std::string(COOPNAV_SOURCE_DIR) + "/config/coopnavd.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const size_t from = text.find("  security:");
  const size_t to = text.find("\ntopics:");
  EXPECT_NE(from, std::string::npos);
  text.replace(from, to - from, security_block);
  return text;
}

daemon::DaemonOptions Read(const std::string& text, std::string* error) {
  daemon::DaemonOptions o;
  try {
    // Only the daemon's own sections; the library sections are read by their own tests.
    OptionsReader full = OptionsReader::FromString(text, "test.yaml");
    o = daemon::ReadDaemonOptions(full, kConfigDir);
    for (const char* s : {"perception", "global_planner", "planner"}) full.Skip(s);
    full.Finish();
  } catch (const ConfigError& e) {
    *error = e.what();
  }
  return o;
}

TEST(SecurityConfig, ShippedDefaultIsDisabled) {
  std::string error;
  std::ifstream in(std::string(COOPNAV_SOURCE_DIR) + "/config/coopnavd.yaml");
  const daemon::DaemonOptions o = Read(std::string((std::istreambuf_iterator<char>(in)), {}), &error);
  EXPECT_EQ(error, "");
  EXPECT_FALSE(o.dds.security.enabled);
}

TEST(SecurityConfig, RelativePathsResolveAgainstTheConfigDirectory) {
  std::string error;
  const daemon::DaemonOptions o = Read(ShippedWithSecurity(R"(  security:
    enabled: true
    identity_ca: pki/ca.pem
    certificate: pki/coopnavd.pem
    private_key: /var/lib/coopnav/coopnavd.key
    permissions_ca: ../ca.pem
    governance: pki/governance.p7s
    permissions: pki/permissions.p7s
)"),
                                       &error);
  EXPECT_EQ(error, "");
  EXPECT_TRUE(o.dds.security.enabled);
  EXPECT_EQ(o.dds.security.identity_ca, kConfigDir + "/pki/ca.pem");
  EXPECT_EQ(o.dds.security.certificate, kConfigDir + "/pki/coopnavd.pem");
  EXPECT_EQ(o.dds.security.private_key, "/var/lib/coopnav/coopnavd.key");
  EXPECT_EQ(o.dds.security.permissions_ca, std::string(COOPNAV_SOURCE_DIR) + "/ca.pem");
  EXPECT_EQ(o.dds.security.governance, kConfigDir + "/pki/governance.p7s");
  EXPECT_EQ(o.dds.security.permissions, kConfigDir + "/pki/permissions.p7s");
}

TEST(SecurityConfig, EnabledWithoutAFileNamesTheKey) {
  std::string error;
  Read(ShippedWithSecurity(R"(  security:
    enabled: true
    identity_ca: ca.pem
    certificate: ""
    private_key: k.pem
    permissions_ca: ca.pem
    governance: g.p7s
    permissions: p.p7s
)"),
       &error);
  EXPECT_NE(error.find("dds.security.certificate: must be set when security is enabled"),
            std::string::npos)
      << error;
}

TEST(SecurityConfig, UnknownAndMissingKeysAreErrors) {
  std::string error;
  Read(ShippedWithSecurity(R"(  security:
    enabled: false
    identity_ca: ""
    certificate: ""
    private_key: ""
    permissions_ca: ""
    governance: ""
    permission: ""
)"),
       &error);
  EXPECT_NE(error.find("dds.security.permissions: missing required key"), std::string::npos)
      << error;
  EXPECT_NE(error.find("dds.security.permission: unknown key"), std::string::npos) << error;
}

}  // namespace
}  // namespace coopnav

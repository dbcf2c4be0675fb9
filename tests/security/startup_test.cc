// coopnavd refuses to start with DDS Security enabled and a bad certificate: missing, expired,
// or signed by another CA. It exits non-zero, names the file, and never tells systemd READY=1
// (checked on a notify socket of our own; a good configuration does send READY=1 on it).
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <fcntl.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "tests/security/pki_fixture.h"

extern char** environ;

namespace coopnav {
namespace {

using testing::TestPki;

int TestDomain() {
  const char* env = std::getenv("COOPNAV_TEST_DOMAIN_ID");
  return env != nullptr ? std::atoi(env) : 122;
}

// A datagram socket standing in for systemd's notify socket.
class NotifySocket {
 public:
  NotifySocket() {
    path_ = TestPki::Get().File("notify.sock");
    ::unlink(path_.c_str());
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_NONBLOCK, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::snprintf(addr.sun_path, sizeof(addr.sun_path), "%s", path_.c_str());
    EXPECT_EQ(::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)), 0) << path_;
  }
  ~NotifySocket() {
    ::close(fd_);
    ::unlink(path_.c_str());
  }
  const std::string& path() const { return path_; }
  // Everything received so far.
  std::string Drain() {
    char buf[4096];
    std::string all;
    ssize_t n;
    while ((n = ::recv(fd_, buf, sizeof(buf), 0)) > 0) all.append(buf, static_cast<size_t>(n)).append("\n");
    return all;
  }

 private:
  std::string path_;
  int fd_ = -1;
};

struct Outcome {
  int exit_code = -1;  // -1: still running after the wait (killed by the test)
  std::string stderr_text;
  std::string notifications;
};

// Runs coopnavd for at most `seconds`, with NOTIFY_SOCKET pointing at our socket.
Outcome RunDaemon(const std::string& config, double seconds) {
  NotifySocket notify;
  const std::string err_file = config + ".stderr";
  std::vector<std::string> args = {std::string(COOPNAV_BIN_DIR) + "/coopnavd", "--config", config,
                                   "--domain", std::to_string(TestDomain())};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_storage;
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::string(*e).rfind("NOTIFY_SOCKET=", 0) != 0) env_storage.emplace_back(*e);
  }
  env_storage.push_back("NOTIFY_SOCKET=" + notify.path());
  std::vector<char*> envp;
  for (auto& e : env_storage) envp.push_back(e.data());
  envp.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data()), 0);
  posix_spawn_file_actions_destroy(&actions);

  Outcome out;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int status = 0;
  bool exited = false;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid) {
      exited = true;
      break;
    }
    out.notifications += notify.Drain();
    if (out.notifications.find("READY=1") != std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (!exited) {
    kill(pid, SIGTERM);
    waitpid(pid, &status, 0);
  } else {
    out.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  out.notifications += notify.Drain();
  std::ifstream in(err_file);
  out.stderr_text.assign(std::istreambuf_iterator<char>(in), {});
  std::remove(err_file.c_str());
  return out;
}

std::string Config(const std::string& name, const transport::SecurityOptions& s,
                   const std::map<std::string, std::string>& overrides = {}) {
  return testing::WriteDaemonConfig(TestPki::Get().File(name + ".yaml"), s, overrides);
}

TEST(SecureStartup, AGoodPkiStartsAndReportsReady) {
  const Outcome o = RunDaemon(Config("good", TestPki::Get().For("daemon")), 40.0);
  EXPECT_EQ(o.exit_code, -1) << o.stderr_text;  // still running when READY=1 arrived
  EXPECT_NE(o.notifications.find("READY=1"), std::string::npos) << o.stderr_text;
}

TEST(SecureStartup, AMissingCertificateIsNamedAndTheDaemonNeverGetsReady) {
  const std::string missing = TestPki::Get().File("no_such_cert.pem");
  const Outcome o =
      RunDaemon(Config("missing", TestPki::Get().For("daemon"), {{"certificate", missing}}), 30.0);
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(o.exit_code, -1) << "still running";
  EXPECT_NE(o.stderr_text.find("dds.security.certificate " + missing + ": does not exist"),
            std::string::npos)
      << o.stderr_text;
  EXPECT_EQ(o.notifications.find("READY=1"), std::string::npos);
}

TEST(SecureStartup, AnExpiredCertificateIsNamedAndTheDaemonNeverGetsReady) {
  const auto s = TestPki::Get().For("expired");
  const Outcome o = RunDaemon(Config("expired", s), 30.0);
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(o.exit_code, -1) << "still running";
  EXPECT_NE(o.stderr_text.find(s.certificate + ": has expired"), std::string::npos)
      << o.stderr_text;
  EXPECT_EQ(o.notifications.find("READY=1"), std::string::npos);
}

TEST(SecureStartup, AWronglySignedCertificateIsNamedAndTheDaemonNeverGetsReady) {
  const auto s = TestPki::Get().For("rogue");
  const Outcome o = RunDaemon(Config("rogue", s), 30.0);
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(o.exit_code, -1) << "still running";
  EXPECT_NE(o.stderr_text.find(s.certificate + ": is not signed by the identity CA"),
            std::string::npos)
      << o.stderr_text;
  EXPECT_EQ(o.notifications.find("READY=1"), std::string::npos);
}

}  // namespace
}  // namespace coopnav

// Secure mode's preflight check (idl/dds_security.hpp) against PKIs made by scripts/ves-pki and
// then broken on purpose, one fault at a time: each must be refused with a sentence naming
// the file and the fault. Also: ves-pki is idempotent, and its folders pass the check.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "dds_security.hpp"

namespace ves::dds {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void run(const std::string& command) {
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
}

std::string ves_pki() {
  return std::string(VES_SOURCE_DIR) + "/scripts/ves-pki";
}

class DdsSecurity : public ::testing::Test {
 protected:
  // Two independent PKIs: `good` (the project's) and `other` (another CA, domains 5-9 only).
  // Made once for all test processes (ctest runs each test alone; ves-pki takes seconds):
  // under a lock, in a folder named after the script's modification time.
  static void SetUpTestSuite() {
    const auto stamp = fs::last_write_time(ves_pki()).time_since_epoch().count();
    pki_ = fs::temp_directory_path() /
           ("ves_security_test_pki_" + std::to_string(::getuid()) + "_" + std::to_string(stamp));
    const std::string good = (pki_ / "good").string(), other = (pki_ / "other").string();
    run("flock " + pki_.string() + ".lock sh -c '[ -e " + pki_.string() + "/done ] || { rm -rf " +
        pki_.string() + " && " + ves_pki() + " --partitions \"vesvision ves_test_*\" " + good +
        " && " + ves_pki() + " --domains 5-9 " + other + " && touch " + pki_.string() +
        "/done; } >/dev/null'");
    root_ = fs::temp_directory_path() / ("ves_security_test_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    fs::copy(pki_, root_, fs::copy_options::recursive);
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }

  // A fresh copy of a role folder of the good PKI, to break.
  fs::path copy_of(const std::string& role) {
    const fs::path dir = root_ / ("case_" + std::to_string(++cases_));
    fs::copy(root_ / "good" / role, dir);
    return dir;
  }
  // The message check_security() throws for `dir` ("" if it passes).
  static std::string problem(const fs::path& dir, const std::string& partition = "vesvision",
                             int domain = 0, std::time_t now = std::time(nullptr)) {
    try {
      check_security(dir.string(), partition, domain, now);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return {};
  }

  static fs::path pki_;   // the shared PKIs (never changed)
  static fs::path root_;  // this process's copy
  static int cases_;
};
fs::path DdsSecurity::pki_;
fs::path DdsSecurity::root_;
int DdsSecurity::cases_ = 0;

TEST_F(DdsSecurity, FoldersOfVesPkiPass) {
  for (const char* role : {"sim", "flight", "viewer"}) {
    EXPECT_EQ(problem(root_ / "good" / role), "") << role;
    EXPECT_EQ(problem(root_ / "good" / role, "ves_test_123", 125), "") << role;
  }
}

TEST_F(DdsSecurity, VesPkiIsIdempotent) {
  const fs::path flight = root_ / "good" / "flight";
  const std::string cert = slurp(flight / "cert.pem"), perms = slurp(flight / "permissions.p7s");
  const std::string ca = slurp(root_ / "good" / "identity_ca.pem");
  run(ves_pki() + " --partitions 'vesvision ves_test_*' " + (root_ / "good").string() +
      " >/dev/null");
  EXPECT_EQ(slurp(flight / "cert.pem"), cert);
  EXPECT_EQ(slurp(flight / "permissions.p7s"), perms);
  EXPECT_EQ(slurp(root_ / "good" / "identity_ca.pem"), ca);
}

TEST_F(DdsSecurity, MissingFile) {
  const fs::path dir = copy_of("flight");
  fs::remove(dir / "key.pem");
  EXPECT_NE(problem(dir).find("missing file key.pem"), std::string::npos) << problem(dir);
}

TEST_F(DdsSecurity, CertificateOfAnotherCa) {
  const fs::path dir = copy_of("flight");
  fs::copy_file(root_ / "other/flight/cert.pem", dir / "cert.pem",
                fs::copy_options::overwrite_existing);
  fs::copy_file(root_ / "other/flight/key.pem", dir / "key.pem",
                fs::copy_options::overwrite_existing);
  EXPECT_NE(problem(dir).find("cert.pem is not signed by the identity CA identity_ca.pem"),
            std::string::npos)
      << problem(dir);
}

TEST_F(DdsSecurity, KeyOfAnotherIdentity) {
  const fs::path dir = copy_of("flight");
  fs::copy_file(root_ / "good/sim/key.pem", dir / "key.pem", fs::copy_options::overwrite_existing);
  EXPECT_NE(problem(dir).find("key.pem does not match cert.pem"), std::string::npos)
      << problem(dir);
}

TEST_F(DdsSecurity, PermissionsCaEqualToIdentityCa) {
  const fs::path dir = copy_of("flight");
  fs::copy_file(dir / "identity_ca.pem", dir / "permissions_ca.pem",
                fs::copy_options::overwrite_existing);
  EXPECT_NE(problem(dir).find("permissions_ca.pem is the identity CA"), std::string::npos)
      << problem(dir);
}

TEST_F(DdsSecurity, PermissionsSignedByTheIdentityCa) {
  // What an insider with the identity CA's key (or one CA for both) would do.
  const fs::path dir = copy_of("flight");
  run("openssl smime -sign -text -in " + (dir / "permissions.p7s.xml").string() + " -signer " +
      (root_ / "good/identity_ca.pem").string() + " -inkey " +
      (root_ / "good/private/identity_ca.key").string() + " -out " +
      (dir / "permissions.p7s").string());
  EXPECT_NE(problem(dir).find("permissions.p7s is not signed by the permissions CA"),
            std::string::npos)
      << problem(dir);
}

TEST_F(DdsSecurity, GovernanceOfAnotherPki) {
  const fs::path dir = copy_of("flight");
  fs::copy_file(root_ / "other/governance.p7s", dir / "governance.p7s",
                fs::copy_options::overwrite_existing);
  EXPECT_NE(problem(dir).find("governance.p7s is not signed by the permissions CA"),
            std::string::npos)
      << problem(dir);
}

TEST_F(DdsSecurity, SubjectNotInPermissions) {
  const fs::path dir = copy_of("flight");
  fs::copy_file(root_ / "good/sim/permissions.p7s", dir / "permissions.p7s",
                fs::copy_options::overwrite_existing);
  const std::string why = problem(dir);
  EXPECT_NE(why.find("subject 'CN=vesvision flight,O=vesvision,C=FI' is in no grant"),
            std::string::npos)
      << why;
  EXPECT_NE(why.find("'CN=vesvision sim,O=vesvision,C=FI'"), std::string::npos) << why;
}

TEST_F(DdsSecurity, PartitionNotInPermissions) {
  const std::string why = problem(root_ / "good/flight", "elsewhere");
  EXPECT_NE(why.find("partition 'elsewhere' is not in the grant"), std::string::npos) << why;
  EXPECT_NE(why.find("it lists: vesvision ves_test_*"), std::string::npos) << why;
}

TEST_F(DdsSecurity, DomainNotInPermissions) {
  EXPECT_EQ(problem(root_ / "other/flight", "vesvision", 7), "");
  const std::string why = problem(root_ / "other/flight", "vesvision", 3);
  EXPECT_NE(why.find("domain 3 is not in the grant"), std::string::npos) << why;
}

TEST_F(DdsSecurity, ExpiredAndNotYetValid) {
  const std::time_t now = std::time(nullptr);
  const std::time_t in_20_years = now + std::time_t{20} * 365 * 86400;
  EXPECT_NE(problem(root_ / "good/flight", "vesvision", 0, in_20_years).find("has expired"),
            std::string::npos)
      << problem(root_ / "good/flight", "vesvision", 0, in_20_years);
  EXPECT_NE(problem(root_ / "good/flight", "vesvision", 0, now - 86400).find("is not valid yet"),
            std::string::npos)
      << problem(root_ / "good/flight", "vesvision", 0, now - 86400);
}

TEST_F(DdsSecurity, ErrorsNameTheFolderAndTheOption) {
  const fs::path dir = root_ / "no_such_folder";
  const std::string why = problem(dir);
  EXPECT_EQ(why.rfind("--security " + dir.string() + ": missing file identity_ca.pem", 0), 0u)
      << why;
}

}  // namespace
}  // namespace ves::dds

// Secure mode: files, preflight check with OpenSSL, Fast DDS properties (dds_security.hpp).
#include "dds_security.hpp"

#include <fnmatch.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>
#include <openssl/x509v3.h>

namespace ves::dds {

namespace {

// Owners of OpenSSL objects.
struct Free {
  void operator()(X509* p) const { X509_free(p); }
  void operator()(EVP_PKEY* p) const { EVP_PKEY_free(p); }
  void operator()(BIO* p) const { BIO_free(p); }
  void operator()(PKCS7* p) const { PKCS7_free(p); }
  void operator()(X509_STORE* p) const { X509_STORE_free(p); }
  void operator()(X509_STORE_CTX* p) const { X509_STORE_CTX_free(p); }
};
template <class T>
using Owned = std::unique_ptr<T, Free>;

[[noreturn]] void fail(const std::string& dir, const std::string& what) {
  throw std::invalid_argument("--security " + dir + ": " + what + " (docs/security.md)");
}

std::string base_name(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The last OpenSSL error as text (empty if none), clearing the queue.
std::string openssl_error() {
  const unsigned long code = ERR_get_error();
  ERR_clear_error();
  if (code == 0) return {};
  char text[256];
  ERR_error_string_n(code, text, sizeof text);
  return text;
}

std::string read_file(const std::string& dir, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(dir, "cannot read " + base_name(path) + " (" + path + ")");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

Owned<X509> load_certificate(const std::string& dir, const std::string& path) {
  const std::string pem = read_file(dir, path);
  Owned<BIO> bio(BIO_new_mem_buf(pem.data(), static_cast<int>(pem.size())));
  Owned<X509> cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!cert) fail(dir, base_name(path) + " is not a PEM certificate: " + openssl_error());
  return cert;
}

// A name as PKI-DH compares it: RFC 2253 order (most specific first), e.g. "CN=a,O=b,C=FI".
std::string rfc2253(const X509_NAME* name) {
  Owned<BIO> bio(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(bio.get(), name, 0, XN_FLAG_RFC2253);
  char* data = nullptr;
  const long n = BIO_get_mem_data(bio.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}
std::string subject_rfc2253(X509* cert) {
  return rfc2253(X509_get_subject_name(cert));
}
std::string issuer_rfc2253(X509* cert) {
  return rfc2253(X509_get_issuer_name(cert));
}

// A store trusting only `ca`, verifying at time `now`, for any purpose (a CA that signs
// documents need not be marked for S/MIME).
Owned<X509_STORE> store_of(X509* ca, std::time_t now) {
  Owned<X509_STORE> store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  X509_VERIFY_PARAM* param = X509_STORE_get0_param(store.get());
  X509_VERIFY_PARAM_set_time(param, now);
  X509_VERIFY_PARAM_set_purpose(param, X509_PURPOSE_ANY);
  return store;
}

// Verifies `cert` against the CA at time `now`; throws a sentence for a failure.
void verify_certificate(const std::string& dir, X509* cert, const std::string& cert_name, X509* ca,
                        const std::string& ca_name, std::time_t now) {
  auto store = store_of(ca, now);
  Owned<X509_STORE_CTX> ctx(X509_STORE_CTX_new());
  X509_STORE_CTX_init(ctx.get(), store.get(), cert, nullptr);
  if (X509_verify_cert(ctx.get()) == 1) return;
  const int error = X509_STORE_CTX_get_error(ctx.get());
  X509* at = X509_STORE_CTX_get_current_cert(ctx.get());
  const std::string which = (at != nullptr && X509_cmp(at, ca) == 0) ? ca_name : cert_name;
  switch (error) {
    case X509_V_ERR_CERT_HAS_EXPIRED:
      fail(dir, which + " has expired (validity is checked at start and at each handshake)");
    case X509_V_ERR_CERT_NOT_YET_VALID:
      fail(dir, which + " is not valid yet (check the clock of this host)");
    case X509_V_ERR_UNABLE_TO_GET_ISSUER_CERT_LOCALLY:
    case X509_V_ERR_UNABLE_TO_GET_ISSUER_CERT:
    case X509_V_ERR_CERT_SIGNATURE_FAILURE:
    case X509_V_ERR_UNABLE_TO_VERIFY_LEAF_SIGNATURE:
      fail(dir, cert_name + " is not signed by the identity CA " + ca_name + " (issuer '" +
                    issuer_rfc2253(cert) + "', CA '" + subject_rfc2253(ca) + "')");
    default:
      fail(dir, cert_name + " does not verify against " + ca_name + ": " +
                    X509_verify_cert_error_string(error));
  }
}

// The text of an S/MIME document signed by `ca`; throws a sentence if it is not.
std::string verified_document(const std::string& dir, const std::string& path, X509* ca,
                              const std::string& ca_name, std::time_t now) {
  const std::string smime = read_file(dir, path);
  Owned<BIO> in(BIO_new_mem_buf(smime.data(), static_cast<int>(smime.size())));
  BIO* content = nullptr;
  Owned<PKCS7> p7(SMIME_read_PKCS7(in.get(), &content));
  Owned<BIO> content_owner(content);
  if (!p7) fail(dir, base_name(path) + " is not an S/MIME signed document: " + openssl_error());
  auto store = store_of(ca, now);
  Owned<BIO> out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT) != 1) {
    const std::string why = openssl_error();
    fail(dir, base_name(path) + " is not signed by the permissions CA " + ca_name + " ('" +
                  subject_rfc2253(ca) + "'): " + why);
  }
  char* data = nullptr;
  const long n = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

// Every text between <tag> and </tag> in `xml` (the documents' simple layout: no attributes
// on these tags, no CDATA).
std::vector<std::string> elements(const std::string& xml, const std::string& tag) {
  std::vector<std::string> out;
  const std::string open = "<" + tag + ">", close = "</" + tag + ">";
  for (std::size_t at = xml.find(open); at != std::string::npos; at = xml.find(open, at)) {
    const std::size_t begin = at + open.size();
    const std::size_t end = xml.find(close, begin);
    if (end == std::string::npos) break;
    out.push_back(xml.substr(begin, end - begin));
    at = end + close.size();
  }
  return out;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

// "YYYY-MM-DDTHH:MM:SS" (UTC) -> time; false if malformed.
bool parse_utc(const std::string& text, std::time_t& out) {
  std::tm tm{};
  if (std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d", &tm.tm_year, &tm.tm_mon, &tm.tm_mday,
                  &tm.tm_hour, &tm.tm_min, &tm.tm_sec) != 6)
    return false;
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  out = timegm(&tm);
  return true;
}

// Checks the grant of `subject` in the permissions text: validity, domain and partition.
void check_grant(const std::string& dir, const std::string& permissions, const std::string& subject,
                 const std::string& partition, int domain_id, std::time_t now) {
  std::vector<std::string> subjects;
  // Grants carry a name attribute, so split on "<grant" (elements() takes bare tags).
  std::size_t at = permissions.find("<grant");
  while (at != std::string::npos) {
    const std::size_t end = permissions.find("</grant>", at);
    if (end == std::string::npos) break;
    const std::string grant = permissions.substr(at, end - at);
    at = permissions.find("<grant", end);
    const auto names = elements(grant, "subject_name");
    if (names.empty()) continue;
    const std::string name = trim(names.front());
    subjects.push_back(name);
    if (name != subject) continue;
    const auto before = elements(grant, "not_before"), after = elements(grant, "not_after");
    std::time_t t0 = 0, t1 = 0;
    if (before.empty() || after.empty() || !parse_utc(trim(before[0]), t0) ||
        !parse_utc(trim(after[0]), t1))
      fail(dir, "permissions.p7s: the grant of '" + subject + "' has no readable validity");
    if (now < t0) fail(dir, "permissions.p7s: the grant of '" + subject + "' begins " + before[0]);
    if (now > t1)
      fail(dir, "permissions.p7s: the grant of '" + subject + "' expired " + after[0] +
                    " (validity is checked at start and at each handshake)");
    bool domain_ok = false;
    const auto mins = elements(grant, "min"), maxs = elements(grant, "max");
    for (std::size_t k = 0; k < mins.size() && k < maxs.size(); ++k)
      domain_ok = domain_ok || (domain_id >= std::atoi(mins[k].c_str()) &&
                                domain_id <= std::atoi(maxs[k].c_str()));
    for (const std::string& id : elements(grant, "id"))
      domain_ok = domain_ok || std::atoi(id.c_str()) == domain_id;
    if (!domain_ok)
      fail(dir, "permissions.p7s: domain " + std::to_string(domain_id) +
                    " is not in the grant of '" + subject + "' (ves-pki --domains)");
    std::string listed;
    for (const std::string& pattern : elements(grant, "partition")) {
      if (fnmatch(trim(pattern).c_str(), partition.c_str(), 0) == 0) return;
      // Publish and subscribe usually list the same partitions: name each once.
      if ((" " + listed + " ").find(" " + trim(pattern) + " ") == std::string::npos)
        listed += (listed.empty() ? "" : " ") + trim(pattern);
    }
    fail(dir, "permissions.p7s: partition '" + partition + "' is not in the grant of '" + subject +
                  "' (it lists: " + (listed.empty() ? "none" : listed) + "; ves-pki --partitions)");
  }
  std::string known;
  for (const auto& s : subjects) known += (known.empty() ? "'" : ", '") + s + "'";
  fail(dir, "cert.pem: its subject '" + subject + "' is in no grant of permissions.p7s (grants: " +
                (known.empty() ? "none" : known) + "; subject names in RFC 2253 order)");
}

}  // namespace

SecurityFiles security_files(const std::string& dir) {
  const std::string d = dir.empty() || dir.back() == '/' ? dir : dir + "/";
  return {d + "identity_ca.pem",    d + "cert.pem",       d + "key.pem",
          d + "permissions_ca.pem", d + "governance.p7s", d + "permissions.p7s"};
}

void check_security(const std::string& dir, const std::string& partition, int domain_id,
                    std::time_t now) {
  const SecurityFiles f = security_files(dir);
  for (const std::string* path : {&f.identity_ca, &f.certificate, &f.private_key, &f.permissions_ca,
                                  &f.governance, &f.permissions}) {
    std::ifstream probe(*path);
    if (!probe)
      fail(dir, "missing file " + base_name(*path) + " (" + *path + "; made by scripts/ves-pki)");
  }
  auto identity_ca = load_certificate(dir, f.identity_ca);
  auto certificate = load_certificate(dir, f.certificate);
  auto permissions_ca = load_certificate(dir, f.permissions_ca);
  verify_certificate(dir, certificate.get(), "cert.pem", identity_ca.get(), "identity_ca.pem", now);

  const std::string key_pem = read_file(dir, f.private_key);
  Owned<BIO> key_bio(BIO_new_mem_buf(key_pem.data(), static_cast<int>(key_pem.size())));
  Owned<EVP_PKEY> key(PEM_read_bio_PrivateKey(key_bio.get(), nullptr, nullptr, nullptr));
  if (!key) fail(dir, "key.pem is not an unencrypted PEM private key: " + openssl_error());
  if (X509_check_private_key(certificate.get(), key.get()) != 1) {
    ERR_clear_error();
    fail(dir, "key.pem does not match cert.pem (the key of another identity?)");
  }

  // One CA for both would let any participant sign permissions for itself (issue 17).
  if (EVP_PKEY_eq(X509_get0_pubkey(identity_ca.get()), X509_get0_pubkey(permissions_ca.get())) == 1)
    fail(dir, "permissions_ca.pem is the identity CA: the permissions CA must be a separate CA");
  verify_certificate(dir, permissions_ca.get(), "permissions_ca.pem", permissions_ca.get(),
                     "permissions_ca.pem", now);

  const std::string governance =
      verified_document(dir, f.governance, permissions_ca.get(), "permissions_ca.pem", now);
  if (governance.find("<domain_access_rules>") == std::string::npos)
    fail(dir, "governance.p7s holds no <domain_access_rules>");
  const std::string permissions =
      verified_document(dir, f.permissions, permissions_ca.get(), "permissions_ca.pem", now);
  check_grant(dir, permissions, subject_rfc2253(certificate.get()), partition, domain_id, now);
}

void add_security_properties(const std::string& dir,
                             eprosima::fastdds::dds::DomainParticipantQos& qos) {
  // Absolute paths: Fast DDS opens them later, whatever the working directory is then.
  const SecurityFiles f = security_files(std::filesystem::absolute(dir).string());
  auto& props = qos.properties().properties();
  const auto add = [&props](const std::string& name, const std::string& value) {
    props.emplace_back(name, value);
  };
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  add("dds.sec.auth.plugin", "builtin.PKI-DH");
  add(auth + "identity_ca", "file://" + f.identity_ca);
  add(auth + "identity_certificate", "file://" + f.certificate);
  add(auth + "private_key", "file://" + f.private_key);
  add("dds.sec.access.plugin", "builtin.Access-Permissions");
  add(access + "permissions_ca", "file://" + f.permissions_ca);
  add(access + "governance", "file://" + f.governance);
  add(access + "permissions", "file://" + f.permissions);
  add("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace ves::dds

// DDS Security (secure mode, docs/security.md): the files of one participant's role, a preflight
// check that explains a bad setup in words, and the Fast DDS 2.9 properties that enable the
// builtin plugins (PKI-DH authentication, Access-Permissions, AES-GCM-GMAC).
//
// Fast DDS 2.9.1 reports most security failures only as "cannot create participant" or not at
// all (the peers simply never match), so every program runs check_security() before it creates
// its participant. The folder is one role's folder made by scripts/ves-pki.
#pragma once

#include <ctime>
#include <string>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

namespace ves::dds {

// The six files of a security folder (names as scripts/ves-pki writes them).
struct SecurityFiles {
  std::string identity_ca;     // identity CA certificate (PEM)
  std::string certificate;     // this participant's certificate, signed by the identity CA
  std::string private_key;     // its private key (PEM, unencrypted)
  std::string permissions_ca;  // permissions CA certificate: signs governance and permissions
  std::string governance;      // governance document, S/MIME signed
  std::string permissions;     // permissions document, S/MIME signed
};
SecurityFiles security_files(const std::string& dir);

// Checks the folder `dir` for a participant in `partition` on `domain_id` at time `now` and
// throws std::invalid_argument naming the file and the problem, for the first of: a missing or
// unreadable file; a certificate not signed by the identity CA, expired or not yet valid; a key
// that does not match the certificate; the permissions CA equal to the identity CA; governance
// or permissions not signed by the permissions CA; the certificate's subject in no grant of the
// permissions; the grant's validity over or not begun; the partition or domain not in the grant.
void check_security(const std::string& dir, const std::string& partition, int domain_id,
                    std::time_t now = std::time(nullptr));

// Adds the DDS Security plugin properties for the folder `dir` to `qos`.
void add_security_properties(const std::string& dir,
                             eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace ves::dds

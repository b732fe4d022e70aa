#pragma once
/// @file security.hpp
/// @brief DDS Security for escort's participants (issue 17): the key material scripts/escort-pki
/// makes, checked before a process joins a domain, turned into Fast DDS 2.9's built-in plugins'
/// properties (PKI-DH authentication, Access-Permissions, AES-GCM-GMAC), and the one rule DDS
/// Security cannot express: robot N's samples come from robot N's certificate.
#include <fastdds/rtps/common/Guid.h>

#include <filesystem>
#include <optional>
#include <string>

#include "escort/core/error.hpp"

namespace eprosima::fastrtps::rtps {
class PropertyPolicy;
}

namespace escort::wire {

/// @brief Key material that is missing, unreadable, expired, of another CA or badly signed (exit 2).
class SecurityError : public InputError {
 public:
  using InputError::InputError;
};

/// @brief The files of one identity in a directory made by escort-pki.
struct SecurityFiles {
  std::filesystem::path identity_ca;     ///< DIR/identity_ca.pem: the mission CA
  std::filesystem::path permissions_ca;  ///< DIR/permissions_ca.pem: signs governance and permissions
  std::filesystem::path governance;      ///< DIR/governance.p7s
  std::filesystem::path certificate;     ///< DIR/IDENTITY/cert.pem
  std::filesystem::path private_key;     ///< DIR/IDENTITY/key.pem
  std::filesystem::path permissions;     ///< DIR/IDENTITY/permissions.p7s
};

/// @brief The files of @p identity ("world", "convoy", "scout-3", "operator", "monitor") in @p dir.
SecurityFiles securityFiles(const std::filesystem::path& dir, const std::string& identity);

/// @brief The identity of robot @p robot_id: "convoy" for 0, "scout-N" for N.
std::string robotIdentity(int robot_id);

/// @brief Checks what Fast DDS would otherwise refuse without a clear message: every file exists
/// and is readable, the certificate is valid now and signed by the mission CA, the key is the
/// certificate's, governance and permissions are S/MIME-signed by the permissions CA.
/// @throws SecurityError naming the file and the reason.
void checkSecurityFiles(const SecurityFiles& files);

/// @brief Adds the properties that turn on Fast DDS's built-in security plugins with @p files.
void addSecurityProperties(const SecurityFiles& files, eprosima::fastrtps::rtps::PropertyPolicy& properties);

/// @brief Turns security on for every Participant this process creates from now on, as
/// @p identity of the directory @p cli (--security), else of $ESCORT_SECURITY; without either,
/// does nothing. Call it before the first Participant. @throws SecurityError (checkSecurityFiles).
void enableSecurity(const std::optional<std::string>& cli, const std::string& identity);

/// @brief enableSecurity() with files assembled by the caller (tests/security's outsiders).
/// @throws SecurityError (checkSecurityFiles).
void useSecurityFiles(SecurityFiles files);

/// @brief The files of enableSecurity(); nullopt when security is off.
const std::optional<SecurityFiles>& securityInUse();

/// @brief True when security is off, or when @p writer is a participant that authenticated with
/// robot @p robot_id's certificate. Fast DDS derives a secure participant's GUID prefix from its
/// certificate's subject (the first 47 bits are SHA-256 of the subject name, checked in the
/// handshake), so the prefix names the certificate; the subjects differ only in their CN.
bool mayBeRobot(int robot_id, const eprosima::fastrtps::rtps::GuidPrefix_t& writer);

}  // namespace escort::wire

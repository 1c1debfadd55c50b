// The team's shared key and the seal every message carries with it (docs/ARCHITECTURE.md
// "Authentication").
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace cov::net {

/// A key is 32 bytes; a key file holds them as 64 hex digits (whitespace around them allowed).
inline constexpr std::size_t kKeyBytes = 32;
/// The MAC: HMAC-SHA512-256 (libsodium crypto_auth).
inline constexpr std::size_t kMacBytes = 32;
/// What a sealed message has after its LCM encoding: "COV1" then the MAC.
inline constexpr std::size_t kSealBytes = 4 + kMacBytes;
/// The environment variable a robot's processes read their key file from (--key-file wins).
inline constexpr const char* kKeyFileVariable = "COV_KEY_FILE";

/// The team's shared key. Messages are sealed with a MAC over their channel and their LCM
/// encoding (which holds the mission, sender, seq and boot), so any holder of the key can
/// publish as any member of the team, and nobody else.
class TeamKey {
 public:
  explicit TeamKey(const std::array<std::uint8_t, kKeyBytes>& bytes);
  ~TeamKey();  // wipes the key
  TeamKey(const TeamKey&) = delete;
  TeamKey& operator=(const TeamKey&) = delete;

  /// Reads a key file. @throw std::runtime_error naming the file and what is wrong with it.
  static std::shared_ptr<const TeamKey> load(const std::string& path);
  /// 32 random bytes from the system's generator, as a key file's 64 hex digits.
  static std::string generateHex();

  /// Appends the seal to an encoded message: `buf` holds the encoding in its first `size`
  /// bytes and has room for kSealBytes more. No allocation.
  void seal(std::string_view channel, std::uint8_t* buf, std::size_t size) const;

  enum class Check { kSigned, kUnsigned, kForged };
  /// What `data` is to a holder of the key: kSigned (its first size − kSealBytes bytes are
  /// the encoding), kUnsigned (no seal at its end) or kForged (a seal that does not verify).
  Check check(std::string_view channel, const std::uint8_t* data, std::size_t size) const;

 private:
  void mac(std::string_view channel, const std::uint8_t* data, std::size_t size,
           std::uint8_t* out) const;
  struct Keyed;  // the HMAC state after the key: copied per message, not computed again
  std::unique_ptr<Keyed> keyed_;
};

/// The key file a process uses: `flag` (--key-file) when given, else $COV_KEY_FILE, else
/// none (an empty string).
std::string resolveKeyFile(const std::string& flag);
/// The key of `resolveKeyFile(flag)`, or none. @throw std::runtime_error as TeamKey::load
std::shared_ptr<const TeamKey> loadTeamKey(const std::string& flag);

}  // namespace cov::net

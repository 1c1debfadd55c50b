#include <cov/net/TeamKey.h>
#include <sodium.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace cov::net {

namespace {

constexpr std::uint8_t kMagic[4] = {'C', 'O', 'V', '1'};

void initSodium() {
  if (sodium_init() < 0) throw std::runtime_error("libsodium cannot be initialised");
}

bool isSpace(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }

}  // namespace

struct TeamKey::Keyed {
  crypto_auth_hmacsha512256_state state;
};

TeamKey::TeamKey(const std::array<std::uint8_t, kKeyBytes>& bytes)
    : keyed_(std::make_unique<Keyed>()) {
  initSodium();
  // HMAC's first step hashes the key's inner and outer pads: done once here, the state
  // copied for each message (it halves the cost of a small message's MAC).
  crypto_auth_hmacsha512256_init(&keyed_->state, bytes.data(), bytes.size());
}

TeamKey::~TeamKey() { sodium_memzero(&keyed_->state, sizeof keyed_->state); }

std::shared_ptr<const TeamKey> TeamKey::load(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw std::runtime_error("key file \"" + path + "\": " + std::strerror(errno));
  std::string text(4097, '\0');  // a key file is 64 digits and some whitespace
  text.resize(std::fread(text.data(), 1, text.size(), f));
  std::fclose(f);
  if (text.size() > 4096) throw std::runtime_error("key file \"" + path + "\": not a key file");
  std::size_t b = 0, e = text.size();
  while (b < e && isSpace(text[b])) ++b;
  while (e > b && isSpace(text[e - 1])) --e;
  const std::string_view hex(text.data() + b, e - b);
  std::array<std::uint8_t, kKeyBytes> key{};
  std::size_t bytes = 0;
  const char* end = nullptr;
  const bool ok =
      hex.size() == 2 * kKeyBytes &&
      sodium_hex2bin(key.data(), key.size(), hex.data(), hex.size(), nullptr, &bytes, &end) == 0 &&
      bytes == kKeyBytes && end == hex.data() + hex.size();
  sodium_memzero(text.data(), text.size());
  if (!ok) {
    sodium_memzero(key.data(), key.size());
    throw std::runtime_error(
        "key file \"" + path + "\": expected " + std::to_string(2 * kKeyBytes) + " hex digits (" +
        std::to_string(kKeyBytes) + " bytes), found " + std::to_string(hex.size()) + " characters" +
        (hex.size() == 2 * kKeyBytes ? " that are not all hex digits" : ""));
  }
  auto k = std::make_shared<const TeamKey>(key);
  sodium_memzero(key.data(), key.size());
  return k;
}

std::string TeamKey::generateHex() {
  initSodium();
  std::array<std::uint8_t, kKeyBytes> bytes{};
  randombytes_buf(bytes.data(), bytes.size());
  std::string hex(2 * kKeyBytes + 1, '\0');
  sodium_bin2hex(hex.data(), hex.size(), bytes.data(), bytes.size());
  sodium_memzero(bytes.data(), bytes.size());
  hex.pop_back();  // the NUL
  return hex;
}

void TeamKey::mac(std::string_view channel, const std::uint8_t* data, std::size_t size,
                  std::uint8_t* out) const {
  // HMAC-SHA512-256 over the channel's length (4 bytes, big-endian), the channel, the
  // encoding: the channel cannot be moved into the encoding or back.
  static_assert(crypto_auth_BYTES == kMacBytes && crypto_auth_KEYBYTES == kKeyBytes);
  const auto n = static_cast<std::uint32_t>(channel.size());
  const std::uint8_t len[4] = {static_cast<std::uint8_t>(n >> 24),
                               static_cast<std::uint8_t>(n >> 16),
                               static_cast<std::uint8_t>(n >> 8), static_cast<std::uint8_t>(n)};
  crypto_auth_hmacsha512256_state st = keyed_->state;
  crypto_auth_hmacsha512256_update(&st, len, sizeof len);
  crypto_auth_hmacsha512256_update(&st, reinterpret_cast<const unsigned char*>(channel.data()),
                                   channel.size());
  crypto_auth_hmacsha512256_update(&st, data, size);
  crypto_auth_hmacsha512256_final(&st, out);
  sodium_memzero(&st, sizeof st);
}

void TeamKey::seal(std::string_view channel, std::uint8_t* buf, std::size_t size) const {
  std::memcpy(buf + size, kMagic, sizeof kMagic);
  mac(channel, buf, size, buf + size + sizeof kMagic);
}

TeamKey::Check TeamKey::check(std::string_view channel, const std::uint8_t* data,
                              std::size_t size) const {
  if (size < kSealBytes || std::memcmp(data + size - kSealBytes, kMagic, sizeof kMagic) != 0)
    return Check::kUnsigned;
  const std::size_t payload = size - kSealBytes;
  std::uint8_t want[kMacBytes];
  mac(channel, data, payload, want);
  return crypto_verify_32(want, data + size - kMacBytes) == 0 ? Check::kSigned : Check::kForged;
}

std::string resolveKeyFile(const std::string& flag) {
  if (!flag.empty()) return flag;
  const char* env = std::getenv(kKeyFileVariable);
  return env ? std::string(env) : std::string();
}

std::shared_ptr<const TeamKey> loadTeamKey(const std::string& flag) {
  const std::string path = resolveKeyFile(flag);
  return path.empty() ? nullptr : TeamKey::load(path);
}

}  // namespace cov::net

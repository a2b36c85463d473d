// Byte encodings the client needs: base64 for image payloads, SHA-256 for cache keys.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace replan {

// Standard base64 (RFC 4648, with padding) of `bytes`.
std::string Base64Encode(std::string_view bytes);

// Decodes standard base64; throws std::invalid_argument on a character outside the alphabet.
std::string Base64Decode(std::string_view text);

// Incremental SHA-256 (FIPS 180-4).
class Sha256 {
 public:
  Sha256();

  // Feeds more bytes into the hash.
  void Update(std::string_view bytes);
  // Finishes and returns the 32-byte digest; the object must not be updated afterwards.
  std::array<uint8_t, 32> Digest();
  // Finishes and returns the digest as 64 lowercase hex digits.
  std::string HexDigest();

 private:
  // Compresses one 64-byte block into the state.
  void Block(const uint8_t* block);

  std::array<uint32_t, 8> state_;
  std::array<uint8_t, 64> buffer_{};
  size_t buffer_size_ = 0;
  uint64_t total_bytes_ = 0;
};

// SHA-256 of `bytes` as 64 lowercase hex digits.
std::string Sha256Hex(std::string_view bytes);

}  // namespace replan

// Content hashes for batch results: SHA-256 for result_hash, FNV-1a 64 for file checksums and the
// config hash. Hand-written (no dependency); both are byte-order independent.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace crowdsight::eval {

/// Incremental SHA-256 (FIPS 180-4).
class Sha256 {
 public:
  Sha256();
  void update(std::string_view bytes);
  /// Finish and return the 64-character lowercase hex digest. The object is reset afterwards.
  std::string hex_digest();

 private:
  void block(const unsigned char* p);
  std::array<std::uint32_t, 8> h_{};
  std::array<unsigned char, 64> buf_{};
  std::size_t buf_len_ = 0;
  std::uint64_t total_ = 0;
};

/// FNV-1a 64-bit of `bytes`, continuing from `h`.
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = 0xcbf29ce484222325ull);

/// 16 lowercase hex digits.
std::string hex64(std::uint64_t v);

}  // namespace crowdsight::eval

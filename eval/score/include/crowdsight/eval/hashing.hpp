// Content hashes for batch results and the report's encodings.
//   SHA-256 (result_hash) and base64 (report.html's data URIs): OpenSSL's libcrypto (EVP API).
//   FNV-1a 64 (seed-file checksums, scenario and config hashes): kept in-house on purpose. These only
//   detect truncated/corrupted files and changed settings — there is no adversary, so a cryptographic
//   hash buys nothing; FNV-1a is 8 lines, has no failure path, and changing it would invalidate every
//   existing seed file and manifest (their checksums and config hashes are FNV-1a).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

struct evp_md_ctx_st;  // OpenSSL's EVP_MD_CTX; libcrypto stays out of this header

namespace crowdsight::eval {

/// Incremental SHA-256 (FIPS 180-4) over OpenSSL's EVP_sha256(). Throws std::runtime_error if
/// libcrypto fails (it does not for SHA-256 short of running out of memory).
class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(Sha256&&) noexcept;
  Sha256& operator=(Sha256&&) noexcept;
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;

  void update(std::string_view bytes);
  /// Finish and return the 64-character lowercase hex digest. The object is reset afterwards.
  std::string hex_digest();

 private:
  struct CtxFree {
    void operator()(evp_md_ctx_st* c) const noexcept;
  };
  std::unique_ptr<evp_md_ctx_st, CtxFree> ctx_;
};

/// SHA-256 of `bytes` in one call (EVP_Digest), 64 lowercase hex digits.
std::string sha256_hex(std::string_view bytes);

/// Standard base64 (RFC 4648 section 4, with '=' padding, no line breaks) via EVP_EncodeBlock.
std::string base64(std::string_view bytes);

/// FNV-1a 64-bit of `bytes`, continuing from `h`.
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = 0xcbf29ce484222325ull);

/// 16 lowercase hex digits.
std::string hex64(std::uint64_t v);

/// Closes a seed or navigation file: appends "end <hex64(fnv1a64(s))>\n".
void append_checksum_line(std::string& s);
/// The text before a file's closing checksum line; nullopt when that line is missing or malformed, or
/// the bytes before it changed.
std::optional<std::string_view> checksummed_body(std::string_view text);

}  // namespace crowdsight::eval

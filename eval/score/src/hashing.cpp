#include <crowdsight/eval/hashing.hpp>

#include <openssl/evp.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace crowdsight::eval {

namespace {

std::string to_hex(const unsigned char* p, unsigned n) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out(2 * static_cast<std::size_t>(n), '0');
  for (unsigned i = 0; i < n; ++i) {
    out[2 * i] = kDigits[p[i] >> 4];
    out[2 * i + 1] = kDigits[p[i] & 15];
  }
  return out;
}

[[noreturn]] void fail(const char* what) {
  throw std::runtime_error(std::string("libcrypto: ") + what + " failed");
}

}  // namespace

void Sha256::CtxFree::operator()(evp_md_ctx_st* c) const noexcept {
  EVP_MD_CTX_free(c);
}

Sha256::Sha256() : ctx_(EVP_MD_CTX_new()) {
  if (!ctx_ || EVP_DigestInit_ex(ctx_.get(), EVP_sha256(), nullptr) != 1) fail("SHA-256 init");
}
Sha256::~Sha256() = default;
Sha256::Sha256(Sha256&&) noexcept = default;
Sha256& Sha256::operator=(Sha256&&) noexcept = default;

void Sha256::update(std::string_view bytes) {
  if (bytes.empty()) return;
  if (EVP_DigestUpdate(ctx_.get(), bytes.data(), bytes.size()) != 1) fail("SHA-256 update");
}

std::string Sha256::hex_digest() {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned n = 0;
  if (EVP_DigestFinal_ex(ctx_.get(), md, &n) != 1) fail("SHA-256 final");
  if (EVP_DigestInit_ex(ctx_.get(), EVP_sha256(), nullptr) != 1) fail("SHA-256 init");
  return to_hex(md, n);
}

std::string sha256_hex(std::string_view bytes) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned n = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), md, &n, EVP_sha256(), nullptr) != 1) fail("SHA-256");
  return to_hex(md, n);
}

std::string base64(std::string_view bytes) {
  // EVP_EncodeBlock takes an int length; encode in chunks that are a multiple of 3 bytes so that the
  // pieces concatenate to the encoding of the whole (padding only at the very end).
  constexpr std::size_t kChunk = 3u << 20;  // 3 MiB in, 4 MiB out
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::string buf;
  for (std::size_t pos = 0; pos < bytes.size(); pos += kChunk) {
    const std::size_t n = std::min(kChunk, bytes.size() - pos);
    buf.resize((n + 2) / 3 * 4 + 1);  // + the NUL EVP_EncodeBlock writes
    const int written =
        EVP_EncodeBlock(reinterpret_cast<unsigned char*>(buf.data()),
                        reinterpret_cast<const unsigned char*>(bytes.data() + pos), static_cast<int>(n));
    if (written < 0) fail("base64");
    out.append(buf.data(), static_cast<std::size_t>(written));
  }
  return out;
}

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

void append_checksum_line(std::string& s) {
  s += "end " + hex64(fnv1a64(s)) + "\n";
}

std::optional<std::string_view> checksummed_body(std::string_view text) {
  const auto pos = text.rfind("end ");
  if (pos == std::string_view::npos || text.size() < pos + 4 + 16 + 1 || text.back() != '\n')
    return std::nullopt;
  if (pos > 0 && text[pos - 1] != '\n') return std::nullopt;
  if (text.substr(pos + 4, 16) != hex64(fnv1a64(text.substr(0, pos)))) return std::nullopt;
  return text.substr(0, pos);
}

}  // namespace crowdsight::eval

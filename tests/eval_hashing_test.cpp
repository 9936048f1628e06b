// SHA-256 (OpenSSL libcrypto) against the FIPS 180-4 test vectors, base64 against RFC 4648's, FNV-1a 64
// against its reference values.
#include <crowdsight/eval/hashing.hpp>

#include <gtest/gtest.h>

#include <string>

using crowdsight::eval::base64;
using crowdsight::eval::Sha256;
using crowdsight::eval::sha256_hex;
using namespace std::string_literals;

namespace {
std::string sha(const std::string& s) {
  Sha256 h;
  h.update(s);
  return h.hex_digest();
}
}  // namespace

TEST(EvalHashing, Sha256Vectors) {
  EXPECT_EQ(sha(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  Sha256 h;  // incremental == one shot, a million 'a'
  const std::string chunk(1000, 'a');
  for (int i = 0; i < 1000; ++i) h.update(chunk);
  EXPECT_EQ(h.hex_digest(), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  // hex_digest() resets: the same object hashes the next message from scratch.
  h.update("abc");
  EXPECT_EQ(h.hex_digest(), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(h.hex_digest(), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(EvalHashing, Sha256OneShotEqualsIncremental) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  // Split at every position: the result hash of seed files concatenated does not depend on how
  // the bytes arrive.
  const std::string text = "seed 3\nframes 600\nend 0123456789abcdef\n\0binary\xff"s;
  for (std::size_t cut = 0; cut <= text.size(); ++cut) {
    Sha256 h;
    h.update(std::string_view(text).substr(0, cut));
    h.update(std::string_view(text).substr(cut));
    EXPECT_EQ(h.hex_digest(), sha256_hex(text)) << cut;
  }
}

TEST(EvalHashing, Base64Rfc4648Vectors) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  // Binary bytes (a PNG signature) use the standard alphabet: '+' and '/', not '-' and '_'.
  EXPECT_EQ(base64("\x89PNG\r\n\x1a\n"), "iVBORw0KGgo=");
  EXPECT_EQ(base64("\xfb\xff\xbf"), "+/+/");
  EXPECT_EQ(base64(std::string("\0\0\0\0", 4)), "AAAAAA==");
}

TEST(EvalHashing, Base64LargeInputHasNoLineBreaksAndPadsOnlyAtTheEnd) {
  // Larger than the 3 MiB chunk the encoder works in, length not a multiple of 3.
  const std::size_t n = (3u << 20) + 4;
  const std::string out = base64(std::string(n, '\0'));
  ASSERT_EQ(out.size(), (n + 2) / 3 * 4);
  EXPECT_EQ(out.find_first_not_of('A'), out.size() - 2);
  EXPECT_EQ(out.substr(out.size() - 4), "AA==");
}

TEST(EvalHashing, Fnv1a64) {
  EXPECT_EQ(crowdsight::eval::fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(crowdsight::eval::fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(crowdsight::eval::hex64(0xaf63dc4c8601ec8cull), "af63dc4c8601ec8c");
}

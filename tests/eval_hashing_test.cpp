// SHA-256 against the FIPS 180-4 test vectors; FNV-1a 64 against its reference values.
#include <crowdsight/eval/hashing.hpp>

#include <gtest/gtest.h>

using crowdsight::eval::Sha256;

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
}

TEST(EvalHashing, Fnv1a64) {
  EXPECT_EQ(crowdsight::eval::fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(crowdsight::eval::fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(crowdsight::eval::hex64(0xaf63dc4c8601ec8cull), "af63dc4c8601ec8c");
}

#include "replan/llm/encoding.h"

#include <gtest/gtest.h>

namespace replan {
namespace {

TEST(Sha256, MatchesTheFipsTestVectors) {
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(Sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, IncrementalUpdatesGiveTheSameDigest) {
  Sha256 h;
  std::string text = "The quick brown fox jumps over the lazy dog, many times over, past a block.";
  for (char c : text) h.Update(std::string(1, c));
  EXPECT_EQ(h.HexDigest(), Sha256Hex(text));
}

TEST(Base64, EncodesTheRfc4648VectorsAndRoundTripsBinary) {
  EXPECT_EQ(Base64Encode(""), "");
  EXPECT_EQ(Base64Encode("f"), "Zg==");
  EXPECT_EQ(Base64Encode("fo"), "Zm8=");
  EXPECT_EQ(Base64Encode("foo"), "Zm9v");
  EXPECT_EQ(Base64Encode("foobar"), "Zm9vYmFy");
  std::string binary;
  for (int i = 0; i < 256; ++i) binary += static_cast<char>(i);
  EXPECT_EQ(Base64Decode(Base64Encode(binary)), binary);
  EXPECT_THROW(Base64Decode("Zm9v!"), std::invalid_argument);
}

}  // namespace
}  // namespace replan

// SCIP 2.0 byte for byte: the expected strings written out by hand from the protocol's rules
// (docs/drivers.md: the encoding examples "CB" = 1234 and "1Dh" = 5432 of Hokuyo's specification,
// the status "00P"), never produced by the encoder under test.
#include "phri/drivers/scip_protocol.hpp"

#include <gtest/gtest.h>

#include <random>

namespace scip = phri::drivers::scip;

TEST(ScipProtocol, CommandsAreByteExact) {
  EXPECT_EQ(scip::singleScan(44, 725, 1), "GD0044072501\n");
  EXPECT_EQ(scip::continuousScans(44, 725, 1, 0, 0), "MD0044072501000\n");
  EXPECT_EQ(scip::continuousScans(128, 640, 3, 1, 12), "MD0128064003112\n");
  EXPECT_EQ(scip::laserOn(), "BM\n");
  EXPECT_EQ(scip::laserOff(), "QT\n");
  EXPECT_EQ(scip::versionRequest(), "VV\n");
  EXPECT_EQ(scip::parameterRequest(), "PP\n");
  EXPECT_EQ(scip::scip20(), "SCIP2.0\n");
}

TEST(ScipProtocol, ChecksumAndEncodingsFollowTheSpecificationsExamples) {
  EXPECT_EQ(scip::checksum("00"), 'P');   // 0x30 + 0x30 = 0x60; & 0x3F = 0x20; + 0x30 = 'P'
  EXPECT_EQ(scip::checksum("99"), 'b');   // 0x72 & 0x3F = 0x32; + 0x30 = 0x62
  std::uint32_t v = 0;
  ASSERT_TRUE(scip::decode("CB", 2, v));
  EXPECT_EQ(v, 1234u);
  ASSERT_TRUE(scip::decode("1Dh", 3, v));
  EXPECT_EQ(v, 5432u);
  EXPECT_EQ(scip::encode(1234, 2), "CB");
  EXPECT_EQ(scip::encode(5432, 3), "1Dh");
  EXPECT_EQ(scip::encode(1000, 3), "0?X");
  EXPECT_FALSE(scip::decode("1D", 3, v));      // too short
  EXPECT_FALSE(scip::decode("1D\x7f", 3, v));  // outside 0x30..0x6F
  EXPECT_FALSE(scip::decode("/00", 3, v));
}

TEST(ScipProtocol, AScanAnswerDecodesFromItsBytes) {
  // GD of steps 44..46: echo, status "00P", the timestamp "1234" (270532 ms) with its checksum ':',
  // the ranges 1000, 5432 and 0 ("0?X1Dh000", checksum 'd'), the empty line.
  const std::string block = "GD0044004601\n00P\n1234:\n0?X1Dh000d\n\n";
  scip::Response r;
  ASSERT_EQ(scip::parseResponse(block, r), scip::ParseResult::Ok);
  EXPECT_EQ(r.echo, "GD0044004601");
  EXPECT_EQ(r.status, "00");
  scip::Scan s;
  ASSERT_EQ(scip::decodeScan(r, 3, 3, s), scip::ParseResult::Ok);
  EXPECT_EQ(s.timestamp_ms, 270532u);
  EXPECT_EQ(s.ranges_mm, (std::vector<std::uint32_t>{1000, 5432, 0}));
  EXPECT_EQ(scip::decodeScan(r, 3, 4, s), scip::ParseResult::BadLength);
  // The same bytes from the formatter.
  EXPECT_EQ(scip::formatResponse("GD0044004601", "00", scip::scanLines(270532, {1000, 5432, 0}, 3)), block);
}

TEST(ScipProtocol, RefusesAGarbledAnswerAndSaysWhere) {
  scip::Response r;
  int line = -1;
  EXPECT_EQ(scip::parseResponse("GD0044004601\n00P\n1234:\n0?X1Dh001d\n\n", r, &line), scip::ParseResult::DataChecksum);
  EXPECT_EQ(line, 1);
  EXPECT_EQ(scip::parseResponse("GD0044004601\n00Q\n1234:\n\n", r), scip::ParseResult::StatusChecksum);
  EXPECT_EQ(scip::parseResponse("GD0044004601\n00P\n1234:\n", r), scip::ParseResult::Incomplete);
  EXPECT_EQ(scip::parseResponse("GD0044004601\n\n", r), scip::ParseResult::NoStatus);
  EXPECT_EQ(scip::parseResponse("GD0044004601\n0000P\n\n", r), scip::ParseResult::BadStatus);
  EXPECT_EQ(scip::parseResponse("GD\n00P\n" + std::string(70, '0') + "\n\n", r, &line), scip::ParseResult::LineTooLong);
  // A data line of characters outside the encoding, with a right checksum.
  const std::string bad = std::string("~~~");
  ASSERT_EQ(scip::parseResponse("GD0044004401\n00P\n1234:\n" + bad + scip::checksum(bad) + "\n\n", r), scip::ParseResult::Ok);
  scip::Scan s;
  EXPECT_EQ(scip::decodeScan(r, 3, 1, s), scip::ParseResult::BadCharacter);
}

TEST(ScipProtocol, KeyValueAnswersTakeTheChecksumWithoutTheSemicolon) {
  // "PROT:SCIP 2.0" sums to 0x3BF... its checksum is written out: 'P'+'R'+'O'+'T'+':'+'S'+'C'+'I'+'P'+' '+'2'+'.'+'0'.
  const std::string kv = "PROT:SCIP 2.0";
  unsigned sum = 0;
  for (char c : kv) sum += static_cast<unsigned char>(c);
  const char c = static_cast<char>((sum & 0x3F) + 0x30);
  scip::Response r;
  ASSERT_EQ(scip::parseResponse("VV\n00P\n" + kv + ";" + c + "\n\n", r), scip::ParseResult::Ok);
  std::vector<std::pair<std::string, std::string>> out;
  ASSERT_TRUE(scip::decodeKeyValues(r, out));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].first, "PROT");
  EXPECT_EQ(out[0].second, "SCIP 2.0");
  // The same rule does not apply to scan answers: a line ending in ';' keeps its own checksum.
  EXPECT_EQ(scip::parseResponse("MD0044004401000\n99b\n" + kv + ";" + c + "\n\n", r), scip::ParseResult::DataChecksum);
}

TEST(ScipProtocol, TheSplitterCutsAStreamIntoBlocksWhateverTheChunks) {
  const std::string a = "BM\n00P\n\n", b = "GD0044004601\n00P\n1234:\n0?X1Dh000d\n\n";
  const std::string stream = a + b + a;
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    scip::BlockSplitter s;
    std::vector<std::string> got;
    std::size_t at = 0;
    while (at < stream.size()) {
      const std::size_t n = std::min<std::size_t>(stream.size() - at, 1 + rng() % 9);
      s.push(std::string_view(stream).substr(at, n));
      at += n;
      std::string blk;
      while (s.next(blk)) got.push_back(blk);
    }
    ASSERT_EQ(got, (std::vector<std::string>{a, b, a}));
  }
  scip::BlockSplitter small(64);
  small.push(std::string(100, 'x'));
  EXPECT_EQ(small.overflows(), 1u);
}

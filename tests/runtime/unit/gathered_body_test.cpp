// A gathered body travels as its own bytes with the shared byte strings spliced in where
// put_shared_bytes was called: the receiver must read exactly what put_bytes would have written.
#include "wire/gathered_body.h"

#include <gtest/gtest.h>

#include "wire/protocol.h"

namespace mssp {
namespace {

std::shared_ptr<const Buffer> bytes_of(std::vector<std::uint8_t> bytes) {
  return std::make_shared<const Buffer>(std::move(bytes));
}

Buffer concatenated(const GatheredBody& body) {
  Buffer all;
  for (const auto& [data, size] : body.pieces()) all.write(data, size);
  return all;
}

TEST(GatheredBody, ReadsAsIfTheSharedBytesWereCopiedIn) {
  const auto geometry = bytes_of({1, 2, 3, 4, 5});
  const auto shares = bytes_of({9, 8});
  GatheredBody body;
  body.own().put<std::int32_t>(7);
  body.put_shared_bytes(geometry);
  body.own().put<std::int32_t>(-1);
  body.put_shared_bytes(shares);
  body.put_shared_bytes(bytes_of({}));

  Buffer copied;
  copied.put<std::int32_t>(7);
  put_bytes(copied, *geometry);
  copied.put<std::int32_t>(-1);
  put_bytes(copied, *shares);
  put_bytes(copied, Buffer());

  EXPECT_EQ(body.size(), copied.size());
  EXPECT_EQ(concatenated(body).bytes(), copied.bytes());
}

TEST(GatheredBody, SharedBytesAreNotCopied) {
  const auto geometry = bytes_of(std::vector<std::uint8_t>(1000, 42));
  GatheredBody first, second;
  first.put_shared_bytes(geometry);
  second.put_shared_bytes(geometry);
  // Each body's second piece is the one encoding itself.
  ASSERT_EQ(first.pieces().size(), 2u);
  EXPECT_EQ(first.pieces()[1].first, geometry->data());
  EXPECT_EQ(second.pieces()[1].first, geometry->data());
  EXPECT_EQ(geometry.use_count(), 3);
}

TEST(GatheredBody, PlainBodyIsOnePiece) {
  Buffer own;
  own.put<std::int64_t>(12);
  const GatheredBody body(std::move(own));
  ASSERT_EQ(body.pieces().size(), 1u);
  EXPECT_EQ(body.pieces()[0].second, sizeof(std::int64_t));
  EXPECT_TRUE(GatheredBody().pieces().empty());
}

}  // namespace
}  // namespace mssp

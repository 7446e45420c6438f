#include <gtest/gtest.h>

#include "scx/core/files.h"
#include "scx/experiments/file_digest.h"
#include "test_util.h"

using scx::experiments::sha256OfFile;

TEST(FileDigest, Sha256OfKnownContents) {
  const std::string abc = scx::test::tempPath("digest_abc.txt"), empty = scx::test::tempPath("digest_empty.txt");
  scx::core::writeTextAtomic(abc, "abc");
  scx::core::writeTextAtomic(empty, "");
  EXPECT_EQ(sha256OfFile(abc), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256OfFile(empty), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(scx::test::errorOf([] { sha256OfFile("/nonexistent/model.scxnet"); }),
            "/nonexistent/model.scxnet: cannot be read");
}

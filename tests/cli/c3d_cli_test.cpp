// `zmpkit info` and `zmpkit analyze` on a real C3D file, as a user runs them: info lists the plates
// and markers, analyze refuses the model-less trial with a clear message and the bad-input code.

#include <cstdlib>

#include <gtest/gtest.h>

#include "support/cli_runner.h"
#include "support/test_paths.h"

namespace zmpkit {
namespace {

TEST(C3dCli, InfoListsPlatesMarkersAndEvents) {
  ZMPKIT_SHARED_DATA_OR_SKIP(path, "c3d-samples/sample10/TYPE-4.C3D");
  const testing::CliRun run = testing::RunCli("info '" + path.string() + "' --plate-min-force 50");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("(format c3d)"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("foot_force:plate1: 3 components, 0 of 11940 values masked, frame W"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("other:marker:RD"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("DEC (VAX floats)"), std::string::npos) << run.out;  // the report's notes
  EXPECT_NE(run.out.find("where |Fz| < 50 N"), std::string::npos) << run.out;
}

TEST(C3dCli, AnalyzeRefusesATrialWithoutAModelWithAClearMessage) {
  ZMPKIT_SHARED_DATA_OR_SKIP(path, "c3d-samples/sample01/Eb015pi.c3d");
  const testing::CliRun run = testing::RunCli("analyze '" + path.string() + "'");
  EXPECT_EQ(run.exit_code, 3) << run.out << run.err;  // kBadInput
  EXPECT_NE(run.err.find("names no robot model"), std::string::npos) << run.err;
}

TEST(C3dCli, ATruncatedFileIsBadInputNamingTheByte) {
  ZMPKIT_SHARED_DATA_OR_SKIP(path, "c3d-samples/sample01/Eb015pr.c3d");
  const std::string dir = testing::FreshTempDir("c3d_cut");
  const std::string cut = dir + "/cut.c3d";
  ASSERT_EQ(std::system(("head -c 20000 '" + path.string() + "' > '" + cut + "'").c_str()), 0);
  const testing::CliRun run = testing::RunCli("info '" + cut + "'");
  EXPECT_EQ(run.exit_code, 3) << run.err;
  EXPECT_NE(run.err.find("error: byte 5120: the data section from byte 5120 should hold 450 frames"), std::string::npos)
      << run.err;
}

}  // namespace
}  // namespace zmpkit

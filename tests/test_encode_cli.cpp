// rbcvr encode, through the binary: reproduces the known-answer scene.rbc from
// its shaded pair, round-trips its own exports, and refuses bad inputs with a
// clear message and no output file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "host_sw/common/file_io.hpp"
#include "tests/nifti_fixtures.hpp"
#include "host_sw/formats/rbc_format.hpp"
#include "tests/support.hpp"

using namespace rbcvr;
namespace fs = std::filesystem;

namespace {

std::string cli() { return std::string(RBCVR_CLI); }

int encode(const std::string& args, std::string* log) { return test::run_command(cli() + " encode " + args, log); }

}  // namespace

TEST(EncodeCli, ShadedDirectoryReproducesSceneRbcByteForByte) {
  const std::string dir = test::temp_dir("cli_vectors");
  std::string log;
  ASSERT_EQ(encode("--shaded " + test::data_path("vectors") + " -o " + dir + "/a.rbc", &log), 0) << log;
  EXPECT_EQ(read_file(dir + "/a.rbc"), read_file(test::data_path("vectors/scene.rbc")));
  EXPECT_NE(log.find("dimensions  27x22x19"), std::string::npos) << log;
  ASSERT_EQ(encode("--shaded " + test::data_path("vectors/shaded.nii.gz") + " --tags " +
                       test::data_path("vectors/materials.nii.gz") + " -o " + dir + "/b.rbc",
                   &log),
            0)
      << log;
  EXPECT_EQ(read_file(dir + "/b.rbc"), read_file(test::data_path("vectors/scene.rbc")));
}

TEST(EncodeCli, SyntheticSceneExportsAPairThatEncodesAgainIdentically) {
  const std::string dir = test::temp_dir("cli_synth");
  std::string log;
  ASSERT_EQ(encode("synthetic:spheres:40 --rmax 5 --export-shaded " + dir + "/pair -o " + dir + "/s.rbc", &log), 0)
      << log;
  for (const char* want : {"dimensions  40x40x40", "address bits 6,6,6", "elements    32000", "empty", "memory",
                           "time [s]", "tag 0", "outer"})
    EXPECT_NE(log.find(want), std::string::npos) << want << "\n" << log;
  ASSERT_TRUE(fs::exists(dir + "/pair/shaded.nii.gz"));
  ASSERT_TRUE(fs::exists(dir + "/pair/materials.nii.gz"));
  ASSERT_EQ(encode("--shaded " + dir + "/pair --rmax 5 -o " + dir + "/again.rbc", &log), 0) << log;
  EXPECT_EQ(read_file(dir + "/again.rbc"), read_file(dir + "/s.rbc"));
  EXPECT_EQ(read_rbc(dir + "/s.rbc").rmax, 5);
}

TEST(EncodeCli, Ch2WithAalLabels) {
  if (test::ch2_path().empty() || test::aal_path().empty()) GTEST_SKIP() << "mricron templates not installed";
  const std::string dir = test::temp_dir("cli_ch2");
  std::string log;
  ASSERT_EQ(encode(test::ch2_path() + " --labels " + test::aal_path() +
                       " --materials cerebrum:labels=1-90:surface,head:range=40-255:surface:ramp=20 -o " + dir +
                       "/h.rbc",
                   &log),
            0)
      << log;
  EXPECT_NE(log.find("dimensions  181x217x181, address bits 8,8,8"), std::string::npos) << log;
  const RbcImage img = read_rbc(dir + "/h.rbc");
  EXPECT_EQ(img.bytes(), size_t(1) << 25);
}

TEST(EncodeCli, BadInputsFailClearlyAndWriteNothing) {
  const std::string dir = test::temp_dir("cli_errors");
  {
    std::ofstream(dir + "/text.nii") << "not a volume\n";
  }
  test::write_nifti_values(dir + "/f64.nii.gz", 4, 4, 4, DT_FLOAT64, std::vector<double>(64, 2.0));
  test::write_nifti_values(dir + "/i32.nii.gz", 4, 4, 4, DT_INT32, std::vector<int32_t>(64, 2));
  test::write_nifti_values(dir + "/big.nii.gz", 300, 4, 4, DT_UINT8, std::vector<uint8_t>(300 * 16, 50));
  test::write_nifti_values(dir + "/vol.nii.gz", 8, 8, 8, DT_UINT16, std::vector<uint16_t>(512, 1000));
  test::write_nifti_values(dir + "/lab.nii.gz", 8, 8, 7, DT_UINT8, std::vector<uint8_t>(448, 1));
  test::write_nifti_values(dir + "/sh8.nii.gz", 8, 8, 8, DT_UINT8, std::vector<uint8_t>(512, 9));
  test::write_nifti_values(dir + "/tags5.nii.gz", 8, 8, 8, DT_UINT8, std::vector<uint8_t>(512, 5));
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {dir + "/missing.nii.gz", dir + "/missing.nii.gz: no such file"},
      {dir + "/text.nii", "text.nii: not a readable NIfTI-1 file"},
      {dir + "/f64.nii.gz", "f64.nii.gz: unsupported voxel type 'FLOAT64'"},
      {dir + "/i32.nii.gz", "i32.nii.gz: unsupported voxel type 'INT32'"},
      {dir + "/big.nii.gz", "big.nii.gz: x dimension 300 exceeds the accelerator's limit of 256"},
      {dir + "/vol.nii.gz --materials skin:range=90-40", "--materials: material 0 'skin' field 'range': '90-40'"},
      {dir + "/vol.nii.gz --materials a:range=1-9:glossy", "unknown field 'glossy'"},
      {dir + "/vol.nii.gz --rmax 8", "--rmax: Value 8 not in range 0 to 7"},
      {dir + "/vol.nii.gz --rmax -1", "--rmax: Value -1 not in range 0 to 7"},
      {dir + "/vol.nii.gz --labels " + dir + "/lab.nii.gz",
       "lab.nii.gz: label grid 8x8x7 does not match volume " + dir + "/vol.nii.gz grid 8x8x8"},
      {"synthetic:cube", "unknown synthetic scene 'cube'"},
      {"--shaded " + dir + "/sh8.nii.gz --tags " + dir + "/tags5.nii.gz", "tags5.nii.gz: voxel 0 tag 5 out of range 0..3"},
      {"--shaded " + dir + "/vol.nii.gz --tags " + dir + "/sh8.nii.gz", "vol.nii.gz: voxel 0 value 1000"},
      {"--shaded " + dir + "/sh8.nii.gz", "needs --tags"},
      {"--shaded " + test::data_path("vectors") + " --smooth 14", "--smooth do not apply"},
  };
  for (const auto& c : cases) {
    const std::string out = dir + "/out.rbc", exp = dir + "/exp";
    std::string log;
    const int rc = encode(c.args + " --export-shaded " + exp + " -o " + out, &log);
    EXPECT_EQ(rc, 1) << c.args << "\n" << log;
    EXPECT_NE(log.find("rbcvr: error: "), std::string::npos) << log;
    EXPECT_NE(log.find(c.message), std::string::npos) << "want '" << c.message << "' in\n" << log;
    EXPECT_FALSE(fs::exists(out)) << c.args;
    EXPECT_FALSE(fs::exists(exp)) << c.args;
    for (const auto& e : fs::directory_iterator(dir))
      EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << "leftover " << e.path();
  }
  // The same big volume is accepted with --resample.
  std::string log;
  EXPECT_EQ(encode(dir + "/big.nii.gz --resample --materials all:range=0-255 -o " + dir + "/big.rbc", &log), 0) << log;
  EXPECT_NE(log.find("dimensions  256x3x3"), std::string::npos) << log;
}

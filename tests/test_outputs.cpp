// Outputs (docs/bad-input.md): never written onto an input, all of a run's outputs or
// none, temporaries gone after failures and signals, modes of replaced files
// kept, and exported NIfTI volumes keep the source's geometry.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nifti1_io.h>

#include "host_sw/common/error.hpp"
#include "host_sw/common/file_io.hpp"
#include "tests/nifti_fixtures.hpp"
#include "tests/support.hpp"

using namespace rbcvr;
namespace fs = std::filesystem;

namespace {
const std::string kCli = RBCVR_CLI;
int cli(const std::string& args, std::string* log = nullptr) { return test::run_command(kCli + " " + args, log); }

// The scene copied into the test's directory, so a bug cannot destroy the suite's data.
std::string scene_copy(const std::string& d) {
  fs::copy_file(test::data_path("vectors/scene.rbc"), d + "/x.rbc");
  return d + "/x.rbc";
}

void expect_no_temporaries(const std::string& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << "leftover " << e.path();
}

std::vector<std::string> listing(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

// Row 6: an output that is an input, by path or by inode, is refused first.
TEST(Outputs, NeverWrittenOntoAnInput) {
  const std::string d = test::temp_dir("out_input");
  const std::string rbc = scene_copy(d);
  const auto before = read_file(rbc);
  fs::create_hard_link(rbc, d + "/link.png");
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"render " + rbc + " --size 16 -o " + rbc, "x.rbc: is an input of this run"},
      {"render " + rbc + " --size 16 -o " + d + "/../" + fs::path(d).filename().string() + "/x.rbc",
       "is an input of this run"},
      {"render " + rbc + " --size 16 -o " + d + "/link.png", "link.png: is an input of this run"},
      {"render " + rbc + " --size 16 -o " + d + "/a.png --stats " + rbc, "x.rbc: is an input of this run"},
      {"render " + rbc + " --size 16 -o " + d + "/a.png --save-frames " + rbc, "is an input of this run"},
      {"render " + rbc + " --size 16 -o " + d + "/y.png --stats " + d + "/y.png", "y.png: is named as two outputs"},
  };
  for (const Case& c : cases) {
    std::string log;
    EXPECT_EQ(cli(c.args, &log), 1) << c.args;
    EXPECT_NE(log.find(c.message), std::string::npos) << "want '" << c.message << "' in\n" << log;
    EXPECT_EQ(read_file(rbc), before) << c.args;
    EXPECT_FALSE(fs::exists(d + "/a.png"));
    EXPECT_FALSE(fs::exists(d + "/y.png"));
  }
  // compose f -o f, and encode a.nii.gz --export-shaded onto its own pair.
  std::string log;
  ASSERT_EQ(cli("render " + rbc + " --size 16 -o " + d + "/a.png --save-frames " + d + "/f", &log), 0) << log;
  const auto frames = read_file(d + "/f");
  EXPECT_EQ(cli("compose " + d + "/f -o " + d + "/f", &log), 1);
  EXPECT_NE(log.find("f: is an input of this run"), std::string::npos) << log;
  EXPECT_EQ(read_file(d + "/f"), frames);
  test::write_nifti_values(d + "/v.nii.gz", 8, 8, 8, DT_UINT8, std::vector<uint8_t>(512, 100));
  ASSERT_EQ(cli("encode " + d + "/v.nii.gz --export-shaded " + d + "/p -o " + d + "/v.rbc", &log), 0) << log;
  const auto shaded = read_file(d + "/p/shaded.nii.gz");
  EXPECT_EQ(cli("encode --shaded " + d + "/p --export-shaded " + d + "/p -o " + d + "/w.rbc", &log), 1);
  EXPECT_NE(log.find("is an input of this run"), std::string::npos) << log;
  EXPECT_EQ(read_file(d + "/p/shaded.nii.gz"), shaded);
  EXPECT_EQ(cli("render " + d + "/v.nii.gz --size 16 -o " + d + "/v.nii.gz", &log), 1);
  expect_no_temporaries(d);
}

// Row 7: one bad output and the run leaves nothing new behind.
TEST(Outputs, AFailedRunLeavesNothingNew) {
  const std::string d = test::temp_dir("out_partial");
  const std::string rbc = scene_copy(d);
  const auto before = listing(d);
  std::string log;
  for (const std::string bad : {"--stats /nonexistent/x.json", "--save-frames /nonexistent/f",
                                "--export-vectors /proc/rbcvr_no/vec"}) {
    EXPECT_EQ(cli("render " + rbc + " --size 16 -o " + d + "/a.png " + bad, &log), 1) << bad;
    EXPECT_EQ(listing(d), before) << bad << "\n" << log;
  }
  test::write_nifti_values(d + "/v.nii.gz", 8, 8, 8, DT_UINT8, std::vector<uint8_t>(512, 100));
  const auto with_volume = listing(d);
  EXPECT_EQ(cli("encode " + d + "/v.nii.gz --export-shaded " + d + "/D -o /nonexistent/x.rbc", &log), 1);
  EXPECT_EQ(listing(d), with_volume) << log;  // no D, no D/*.nii.gz
  fs::create_directories(d + "/t.md");  // the .md cannot be written
  const auto with_md = listing(d);
  EXPECT_EQ(cli("table1 " + rbc + " --size 16 --sweep 2 -o " + d + "/t", &log), 1);
  EXPECT_NE(log.find("t.md: is a directory"), std::string::npos) << log;
  EXPECT_EQ(listing(d), with_md) << log;  // no t.json
}

TEST(Outputs, TransactionCommitsAllOrNothing) {
  const std::string d = test::temp_dir("out_txn");
  {
    OutputTransaction t({});
    write_file_atomic(d + "/a", std::string("a"));
    make_dirs(d + "/new/deeper");
    write_file_atomic(d + "/new/deeper/b", std::string("b"));
    EXPECT_FALSE(fs::exists(d + "/a"));  // not before the commit
  }
  EXPECT_FALSE(fs::exists(d + "/a"));
  EXPECT_FALSE(fs::exists(d + "/new"));
  expect_no_temporaries(d);
  {
    OutputTransaction t({d + "/in"});
    write_file_atomic(d + "/a", std::string("a"));
    EXPECT_NE(test::error_of([&] { write_file_atomic(d + "/in", std::string("x")); }).find("is an input"),
              std::string::npos);
    EXPECT_NE(test::error_of([&] { write_file_atomic(d + "/a", std::string("x")); }).find("two outputs"),
              std::string::npos);
    t.commit();
  }
  EXPECT_EQ(read_file(d + "/a"), std::vector<uint8_t>{'a'});
  EXPECT_FALSE(fs::exists(d + "/in"));
}

// Row 12: a replaced file keeps its mode.
TEST(Outputs, ReplacedFileKeepsItsMode) {
  const std::string d = test::temp_dir("out_mode");
  for (mode_t mode : {mode_t(0600), mode_t(0444), mode_t(0640)}) {
    const std::string p = d + "/m" + std::to_string(mode);
    write_file_atomic(p, std::string("old"));
    ASSERT_EQ(::chmod(p.c_str(), mode), 0);
    write_file_atomic(p, std::string("new"));
    struct stat st {};
    ASSERT_EQ(::stat(p.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, mode);
    EXPECT_EQ(read_file(p), (std::vector<uint8_t>{'n', 'e', 'w'}));
  }
}

// Row 12: SIGTERM (or SIGINT) in the middle of a run removes its temporaries.
TEST(Outputs, SignalRemovesTemporaries) {
  const std::string d = test::temp_dir("out_signal");
  for (int sig : {SIGTERM, SIGINT}) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      OutputTransaction t({});
      write_file_atomic(d + "/staged", std::string("staged"));  // a temporary waiting for the commit
      write_via_temp(d + "/open", [&](const std::string& tmp) {
        std::ofstream(tmp) << "half";
        ::raise(sig);  // killed while writing
      });
      ::_exit(0);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig);
    EXPECT_TRUE(fs::is_empty(d)) << "after signal " << sig;
  }
}

// Row 14: exported volumes keep the source's sform/qform, so they overlay it.
TEST(Outputs, ExportedVolumesKeepTheSourceGeometry) {
  const std::string d = test::temp_dir("out_geom");
  {
    int dims[8] = {3, 8, 8, 8, 1, 1, 1, 1};
    nifti_image* im = nifti_make_new_nim(dims, DT_UINT8, 1);
    for (int i = 0; i < 512; ++i) static_cast<uint8_t*>(im->data)[i] = uint8_t(i % 200 + 50);
    im->dx = im->pixdim[1] = 2;
    im->sform_code = NIFTI_XFORM_MNI_152;
    im->qform_code = NIFTI_XFORM_SCANNER_ANAT;
    im->sto_xyz.m[0][0] = -2;
    im->sto_xyz.m[1][1] = 1;
    im->sto_xyz.m[2][2] = 1;
    im->sto_xyz.m[0][3] = 90;
    im->sto_xyz.m[1][3] = -126;
    im->sto_xyz.m[2][3] = -72;
    im->qoffset_x = 90;
    im->xyz_units = NIFTI_UNITS_MM;
    nifti_set_filenames(im, (d + "/src.nii.gz").c_str(), 0, 1);
    nifti_image_write(im);
    nifti_image_free(im);
  }
  std::string log;
  // The source's voxels are 2 x 1 x 1 mm: --ignore-spacing keeps its grid, which
  // the affine describes (made isotropic, the grid is new and the affine dropped).
  ASSERT_EQ(cli("encode " + d + "/src.nii.gz --ignore-spacing --export-shaded " + d + "/D -o " + d + "/s.rbc", &log), 0)
      << log;
  for (const char* f : {"/D/shaded.nii.gz", "/D/materials.nii.gz"}) {
    nifti_image* im = nifti_image_read((d + f).c_str(), 0);
    ASSERT_NE(im, nullptr);
    EXPECT_EQ(im->sform_code, NIFTI_XFORM_MNI_152) << f;
    EXPECT_EQ(im->qform_code, NIFTI_XFORM_SCANNER_ANAT) << f;
    EXPECT_FLOAT_EQ(im->sto_xyz.m[0][0], -2) << f;
    EXPECT_FLOAT_EQ(im->sto_xyz.m[1][3], -126) << f;
    EXPECT_FLOAT_EQ(im->qoffset_x, 90) << f;
    EXPECT_FLOAT_EQ(im->dx, 2) << f;
    EXPECT_EQ(im->xyz_units, NIFTI_UNITS_MM) << f;
    nifti_image_free(im);
  }
}

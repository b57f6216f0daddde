// The matlab_v73 importer on the h5py-written fixtures of tests/data/matlab (make_fixtures.py): the
// YARP robot logger's layout without a manifest, plain MATLAB arrays through a manifest's
// `datasets:` (N x k, k x N, a square array, selections, units, a normal-force-only foot), and bad
// input: a missing timestamps dataset, time going back, corrupt, truncated and non-MAT files.

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "io/hdf5/hdf5_file.h"
#include "support/temp_dir.h"
#include "support/test_paths.h"
#include "zmpkit/io/importer.h"

namespace zmpkit {
namespace {

using testing::TestData;

std::string Text(const CollectingSink& sink) {
  std::string text;
  for (const Diagnostic& d : sink.diagnostics()) text += Format(d) + "\n";
  return text;
}

std::optional<ImportedTrial> Import(const std::filesystem::path& path, CollectingSink& sink) {
  return ImportTrial(path, ImportOptions{}, sink);
}

const std::filesystem::path kMatDir = TestData("matlab");

TEST(MatYarpLogger, SignalsInNestedGroupsAreFoundWithoutAManifest) {
  CollectingSink sink;
  std::optional<ImportedTrial> imported = Import(kMatDir / "yarp_logger.mat", sink);
  ASSERT_TRUE(imported) << Text(sink);
  EXPECT_EQ(sink.error_count(), 0u) << Text(sink);
  EXPECT_EQ(imported->report.format, "matlab_v73");
  const Trial& trial = imported->trial;
  // The joints' stream is the master: 6 stamps at 100 Hz, Unix time shifted to 0.
  ASSERT_EQ(trial.size(), 6u);
  EXPECT_EQ(trial.time().t[0], 0.0);
  EXPECT_NEAR(trial.time().t[5], 0.05, 1e-6);  // 1.7e9 s + 0.05 s holds ~2e-7 s of resolution
  const Channel* q = trial.Find(Role::kJointPositions);
  ASSERT_NE(q, nullptr);
  EXPECT_EQ(q->series.component_names(), (std::vector<std::string>{"hip", "knee", "ankle"}));
  // data k x 1 x N: component c of sample s is 0.1 (c + 1) s.
  for (std::size_t s = 0; s < 6; ++s) {
    for (std::size_t c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(q->series.value(c, s), 0.1 * static_cast<double>(c + 1) * static_cast<double>(s));
  }
  // No elements_names: the velocities are named by description_list (a cell of char arrays).
  const Channel* v = trial.Find(Role::kJointVelocities);
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->series.component_names(), (std::vector<std::string>{"hip", "knee", "ankle"}));
  EXPECT_DOUBLE_EQ(v->series.value(2, 4), 0.3);
  // elements_names as HDF5 strings; its own 50 Hz stamps, resampled onto the joints' (the last
  // joint stamp lies past the F/T's last one: masked, never extrapolated).
  const Channel* ft = trial.Find(Role::kOther, "robot_logger_device/FTs/l_foot_ft");
  ASSERT_NE(ft, nullptr);
  EXPECT_EQ(ft->series.component_names(), (std::vector<std::string>{"fx", "fy", "fz", "tx", "ty", "tz"}));
  EXPECT_NEAR(ft->series.value(2, 1), 2.0 + 1.0, 1e-5);  // halfway between fz = 2 + 0 and 2 + 2
  EXPECT_FALSE(ft->series.valid(0, 5));
  // Three levels down.
  const Channel* deep = trial.Find(Role::kOther, "robot_logger_device/cartesian/left/foot/position");
  ASSERT_NE(deep, nullptr);
  EXPECT_DOUBLE_EQ(deep->series.value(2, 3), 0.05);
  bool shifted = false;
  for (const std::string& note : imported->report.notes) shifted = shifted || note.starts_with("time: Unix stamps, shifted");
  EXPECT_TRUE(shifted);
}

TEST(MatYarpLogger, ASignalWithoutTimestampsIsAnErrorNamingItsGroup) {
  CollectingSink sink;
  EXPECT_FALSE(Import(kMatDir / "yarp_no_timestamps.mat", sink));
  ASSERT_EQ(sink.error_count(), 1u) << Text(sink);
  EXPECT_NE(Text(sink).find("yarp_no_timestamps.mat: error: '/robot_logger_device/joints_state/positions' has 'data' but no "
                            "'timestamps'"),
            std::string::npos)
      << Text(sink);
}

TEST(MatYarpLogger, TimeGoingBackIsAnErrorNamingTheDatasetAndTheSample) {
  CollectingSink sink;
  EXPECT_FALSE(Import(kMatDir / "yarp_time_back.mat", sink));
  EXPECT_NE(Text(sink).find("'/robot_logger_device/joints_state/positions/timestamps': time sample 4 (0.015) is not after "
                            "sample 3 (0.02)"),
            std::string::npos)
      << Text(sink);
}

// A manifest beside a copy of plain_arrays.mat, with the given channels.
std::filesystem::path PlainManifest(const testing::TempDir& dir, const std::string& channels,
                                    const std::string& extra = "  time_unit: ms\n") {
  std::filesystem::copy_file(kMatDir / "plain_arrays.mat", dir.path() / "plain_arrays.mat",
                             std::filesystem::copy_options::overwrite_existing);
  return dir.Write("trial.yaml", "zmpkit_trial: 1\nformat: matlab_v73\npath: plain_arrays.mat\ndatasets:\n  time: time_ms\n" + extra +
                                     "  channels:\n" + channels);
}

TEST(MatDatasets, SamplesInRowsAndInColumnsGiveTheSameChannel) {
  testing::TempDir dir;
  const auto manifest = PlainManifest(dir,
                                      "    - {dataset: p_rows, role: base_position}\n"
                                      "    - {dataset: p_cols, role: com_position}\n"
                                      "    - {dataset: square, role: other, qualifier: square, orientation: samples_in_rows}\n"
                                      "    - {dataset: p_cols, role: other, qualifier: yz, rows: [2, 3], unit: mm}\n");
  CollectingSink sink;
  std::optional<ImportedTrial> imported = Import(manifest, sink);
  ASSERT_TRUE(imported) << Text(sink);
  const Trial& trial = imported->trial;
  ASSERT_EQ(trial.size(), 5u);
  EXPECT_NEAR(trial.time().t[1], 1.010, 1e-12);  // ms: 1000, 1010, ... = 1 s on (not Unix time: not shifted)
  EXPECT_NEAR(trial.time().t[0], 1.0, 1e-12);
  const Channel* rows = trial.Find(Role::kBasePosition);
  const Channel* cols = trial.Find(Role::kComPosition);
  ASSERT_TRUE(rows && cols);
  EXPECT_EQ(rows->series.component_names(), (std::vector<std::string>{"x", "y", "z"}));
  for (std::size_t s = 0; s < 5; ++s) {
    for (std::size_t c = 0; c < 3; ++c) {
      EXPECT_EQ(rows->series.value(c, s), 10.0 * static_cast<double>(c) + static_cast<double>(s));
      EXPECT_EQ(cols->series.value(c, s), rows->series.value(c, s));
    }
  }
  // MATLAB 5 x 5 with row r = sample r: element (r, c) = 5 r + c (numpy's row-major arange).
  const Channel* square = trial.Find(Role::kOther, "square");
  ASSERT_NE(square, nullptr);
  EXPECT_EQ(square->series.value(3, 2), 5.0 * 2 + 3);
  const Channel* yz = trial.Find(Role::kOther, "yz");
  ASSERT_NE(yz, nullptr);
  ASSERT_EQ(yz->series.components(), 2u);
  EXPECT_DOUBLE_EQ(yz->series.value(1, 4), (20.0 + 4) * 1e-3);
  // What the section does not map is listed.
  EXPECT_NE(std::find(imported->report.unknown.begin(), imported->report.unknown.end(), "note"), imported->report.unknown.end());
}

TEST(MatDatasets, ASquareArrayNeedsAnOrientation) {
  testing::TempDir dir;
  const auto manifest = PlainManifest(dir, "    - {dataset: square, role: other, qualifier: square}\n");
  CollectingSink sink;
  EXPECT_FALSE(Import(manifest, sink));
  EXPECT_NE(Text(sink).find("trial.yaml:8: error:"), std::string::npos) << Text(sink);
  EXPECT_NE(Text(sink).find("'/square': a 5x5 array, both dimensions as long as the time (5 samples); say which holds the samples "
                            "with 'orientation: samples_in_rows'"),
            std::string::npos)
      << Text(sink);
}

TEST(MatDatasets, SelectingAlongTheSamplesIsAnError) {
  testing::TempDir dir;
  const auto manifest = PlainManifest(dir, "    - {dataset: p_rows, role: other, qualifier: a, rows: [1]}\n");
  CollectingSink sink;
  EXPECT_FALSE(Import(manifest, sink));
  EXPECT_NE(Text(sink).find("'rows' selects components, but here the samples are in rows (samples_in_rows): use 'columns'"),
            std::string::npos)
      << Text(sink);
}

TEST(MatDatasets, ANormalForceOnlyFootIsAForceAlongZAndAnAssumedZeroMoment) {
  testing::TempDir dir;
  const auto manifest = PlainManifest(dir, "    - {dataset: fz, role: foot_normal_force, qualifier: lf}\n");
  CollectingSink sink;
  std::optional<ImportedTrial> imported = Import(manifest, sink);
  ASSERT_TRUE(imported) << Text(sink);
  const Channel* f = imported->trial.Find(Role::kFootForce, "lf");
  const Channel* m = imported->trial.Find(Role::kFootMoment, "lf");
  ASSERT_TRUE(f && m);
  for (std::size_t s = 0; s < 5; ++s) {
    EXPECT_EQ(f->series.value(0, s), 0.0);
    EXPECT_EQ(f->series.value(1, s), 0.0);
    EXPECT_EQ(f->series.value(2, s), 100.0 + static_cast<double>(s));
    EXPECT_EQ(m->series.value(0, s), 0.0);
  }
  // Said where the channels are described, and as a warning on every verb.
  EXPECT_NE(m->source.find("assumed"), std::string::npos) << m->source;
  ASSERT_EQ(sink.warning_count(), 1u) << Text(sink);
  EXPECT_NE(Text(sink).find("its CoP is assumed at the origin of lf"), std::string::npos) << Text(sink);
  // More than one value per sample is not a normal force.
  testing::TempDir dir2;
  CollectingSink sink2;
  EXPECT_FALSE(Import(PlainManifest(dir2, "    - {dataset: p_rows, role: foot_normal_force, qualifier: lf}\n"), sink2));
  EXPECT_NE(Text(sink2).find("takes one value per sample (the normal force), the array holds 3"), std::string::npos) << Text(sink2);
}

TEST(MatDatasets, ManifestMistakesAreErrorsAtTheirLines) {
  testing::TempDir dir;
  CollectingSink sink;
  EXPECT_FALSE(Import(PlainManifest(dir, "    - {dataset: p_rows, role: base_position, colums: [1]}\n"
                                         "    - {dataset: nowhere, role: base_rpy}\n"
                                         "    - {dataset: p_rows, role: walking}\n"),
                      sink));
  const std::string text = Text(sink);
  EXPECT_NE(text.find("trial.yaml:8:"), std::string::npos) << text;
  EXPECT_NE(text.find("unknown key \"colums\" in a datasets channel (did you mean \"columns\"?)"), std::string::npos) << text;
  EXPECT_NE(text.find("trial.yaml:10:"), std::string::npos) << text;
  EXPECT_NE(text.find("unknown role \"walking\""), std::string::npos) << text;
  // Without a time, and a time unit that is not one.
  CollectingSink sink2;
  testing::TempDir dir2;
  EXPECT_FALSE(Import(PlainManifest(dir2, "    - {dataset: p_rows, role: base_position}\n", "  time_unit: furlong\n"), sink2));
  EXPECT_NE(Text(sink2).find("time unit \"furlong\", expected s, ms, us or ns"), std::string::npos) << Text(sink2);
  // A missing dataset names the file and the path.
  CollectingSink sink3;
  testing::TempDir dir3;
  EXPECT_FALSE(Import(PlainManifest(dir3, "    - {dataset: nowhere, role: base_position}\n"), sink3));
  EXPECT_NE(Text(sink3).find("plain_arrays.mat: no dataset or YARP signal '/nowhere'"), std::string::npos) << Text(sink3);
  // datasets: in a manifest of another format would be ignored: an error.
  CollectingSink sink4;
  const auto csv = dir.Write("csv.yaml", "zmpkit_trial: 1\nfiles: [{path: a.csv}]\ndatasets: {time: t}\n");
  EXPECT_FALSE(Import(csv, sink4));
  EXPECT_NE(Text(sink4).find("'datasets' maps MATLAB datasets and needs 'format: matlab_v73'"), std::string::npos) << Text(sink4);
}

TEST(MatDatasets, PlainArraysWithoutAManifestAreAnErrorListingTheDatasets) {
  CollectingSink sink;
  EXPECT_FALSE(Import(kMatDir / "plain_arrays.mat", sink));
  EXPECT_NE(Text(sink).find("map its datasets to roles with a trial manifest's 'datasets:' section"), std::string::npos) << Text(sink);
  EXPECT_NE(Text(sink).find("p_rows (5x3), square (5x5), time_ms (1x5)"), std::string::npos) << Text(sink);
}

TEST(MatBadInput, TruncatedCorruptAndOtherFilesAreErrorsNotCrashes) {
  testing::TempDir dir;
  std::ifstream in(kMatDir / "yarp_logger.mat", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 4096u);
  // Truncated at several lengths, and with bytes flipped after the superblock.
  for (std::size_t length : {std::size_t{600}, std::size_t{2048}, bytes.size() / 2, bytes.size() - 100}) {
    CollectingSink sink;
    const auto path = dir.Write("cut.mat", bytes.substr(0, length));
    EXPECT_FALSE(Import(path, sink)) << length;
    EXPECT_GE(sink.error_count(), 1u) << length;
  }
  // Flipped metadata can make libhdf5 itself malloc absurd sizes (its metadata cache trusts them):
  // glibc returns NULL and libhdf5 fails cleanly, but ASan aborts on the request (fuzz_matlab_v73 runs
  // with allocator_may_return_null). So only the release build flips bytes.
#ifndef __SANITIZE_ADDRESS__
  for (std::size_t at = 700; at < bytes.size(); at += 997) {
    std::string damaged = bytes;
    for (std::size_t i = at; i < std::min(at + 64, damaged.size()); ++i) damaged[i] = static_cast<char>(damaged[i] ^ 0x5A);
    CollectingSink sink;
    std::optional<ImportedTrial> imported = Import(dir.Write("damaged.mat", damaged), sink);
    // Either an error, or a trial (the flipped bytes hit only values): never a crash.
    EXPECT_TRUE(imported || sink.error_count() >= 1u) << at;
  }
#endif
  // A MATLAB v5 file: what to do about it.
  CollectingSink v5;
  EXPECT_FALSE(Import(dir.Write("old.mat", std::string("MATLAB 5.0 MAT-file, Platform: GLNXA64") + std::string(200, '\0')), v5));
  EXPECT_NE(Text(v5).find("a MATLAB v5/v7 MAT-file (not HDF5): zmpkit reads v7.3 files"), std::string::npos) << Text(v5);
  // The MAT header with no HDF5 behind it.
  CollectingSink fake;
  ImportOptions forced;
  forced.format = "matlab_v73";
  EXPECT_FALSE(ImportTrial(dir.Write("fake.mat", "MATLAB 7.3 MAT-file, but nothing else"), forced, fake));
  EXPECT_NE(Text(fake).find("not an HDF5 file"), std::string::npos) << Text(fake);
}

TEST(MatBadInput, DetectionByTheMatHeaderAndTheHdf5Signature) {
  const auto head = [](const std::string& s) { return reinterpret_cast<const unsigned char*>(s.data()); };
  const std::string mat = "MATLAB 7.3 MAT-file, Platform: GLNXA64";
  EXPECT_TRUE(io::hdf5::LooksLikeMat73(head(mat), mat.size()));
  std::string hdf5(1024, '\0');
  hdf5.replace(512, 8, "\x89HDF\r\n\x1a\n");
  EXPECT_TRUE(io::hdf5::LooksLikeHdf5(head(hdf5), hdf5.size()));
  EXPECT_FALSE(io::hdf5::LooksLikeHdf5(head(mat), mat.size()));
  EXPECT_FALSE(io::hdf5::LooksLikeMat73(head(hdf5), hdf5.size()));
}

}  // namespace
}  // namespace zmpkit

// `bcf archive FILE` lists a run archive's snapshot series (count, first and last time and step)
// beside its status and outputs, for a completed and for a failed co-simulation; a file that is
// not an archive is refused with its name and exit code 2.
#include "bcf_cli.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;
using bcf::test::TempDir;
using bcf::test::bcf_command;

// A 1 kg, 1 N/m oscillator stepped in 1 ms windows to 10 ms with a probe observing its motion.
fs::path write_network(const fs::path& dir, const std::string& extra) {
  const fs::path file = dir / "osc.yaml";
  bcf::test::write_file(file, "bcf_network: 1\nnodes:\n"
                              "  - {name: osc, component: testkit.Oscillator, parameters: {x0: 1 m, max_step: 1 ms" +
                                  extra +
                                  "}}\n"
                                  "  - {name: probe, component: testkit.Probe}\n"
                                  "connections:\n  - {from: osc.motion, to: probe.motion}\n"
                                  "coupling:\n  - {nodes: [osc], end_time: 10 ms, step: 1 ms, observers: [probe]}\n");
  return file;
}

TEST(CosimSnapshotsCli, ArchiveListsTheSeriesOfACompletedRun) {
  TempDir dir("cosim-snapshots-cli");
  auto r = bcf::test::run_command(bcf_command("run -q '" + write_network(dir.path(), "").string() + "' -o '" +
                                              (dir.path() / "out").string() + "'"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = bcf::test::run_command(bcf_command("archive '" + (dir.path() / "out" / "run.h5").string() + "'"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* expected : {"status: completed", "osc.motion", "InterfaceKinematics", "probe.samples", "TimeSeries",
                               "Snapshot series (data handed to co-simulation observers): 1",
                               // t = 0 and the ends of the 10 windows
                               "11 snapshots, t = 0 s to 0.01 s (steps 0 to 10)"})
    EXPECT_NE(r.output.find(expected), std::string::npos) << expected << "\n" << r.output;
}

TEST(CosimSnapshotsCli, ArchiveListsTheSeriesKeptByAFailedRun) {
  TempDir dir("cosim-snapshots-cli");
  // The oscillator throws in its advance of step 4: t = 0 and 4 completed windows are kept.
  auto r = bcf::test::run_command(bcf_command("run -q '" + write_network(dir.path(), ", fail_at_step: 4").string() +
                                              "' -o '" + (dir.path() / "out").string() + "'"));
  ASSERT_NE(r.exit_code, 0) << r.output;
  r = bcf::test::run_command(bcf_command("archive '" + (dir.path() / "out" / "run.h5").string() + "'"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("status: failed"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("5 snapshots, t = 0 s to 0.004 s (steps 0 to 4)"), std::string::npos) << r.output;
}

TEST(CosimSnapshotsCli, ArchiveRefusesWhatIsNotAnArchive) {
  TempDir dir("cosim-snapshots-cli");
  const fs::path text = dir.path() / "notes.h5";
  bcf::test::write_file(text, "not hdf5\n");
  auto r = bcf::test::run_command(bcf_command("archive '" + text.string() + "'"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("run archive '" + text.string() + "': not an HDF5 file"), std::string::npos) << r.output;
  r = bcf::test::run_command(bcf_command("archive '" + (dir.path() / "missing.h5").string() + "'"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("missing.h5': no such file"), std::string::npos) << r.output;
}

}  // namespace

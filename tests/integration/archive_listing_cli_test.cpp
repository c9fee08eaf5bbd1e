// `bcf archive FILE` and RunArchive::read_output_type list an output's type from its "type"
// attribute alone, without reading the payload. Checked by damaging the payload: the compressed
// chunks of a large output's dataset are overwritten in the file (at the addresses `h5ls -va` reports), so
// that reading the data fails; the type and the whole listing still come out, and the listing is
// the same as before the damage.
#include <bcf/framework/archive.hpp>
#include <bcf/sdk/error.hpp>

#include "bcf_cli.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using bcf::test::TempDir;
using bcf::test::bcf_command;

// Overwrites every stored chunk of a chunked dataset with 0xff bytes, so that inflating it fails.
// Returns how many chunks were damaged.
int damage_chunks(const fs::path& file, const std::string& dataset) {
  const auto r = bcf::test::run_command("HDF5_USE_FILE_LOCKING=FALSE h5ls -va '" + file.string() + "/" + dataset + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  // A chunk line: flags, bytes, address, logical offset, e.g. "0x00000000   185906       4528 [0, 0]".
  const std::regex chunk_line(R"(0x[0-9a-fA-F]+\s+(\d+)\s+(\d+)\s+\[)");
  std::fstream out(file, std::ios::in | std::ios::out | std::ios::binary);
  int chunks = 0;
  for (std::sregex_iterator it(r.output.begin(), r.output.end(), chunk_line), end; it != end; ++it) {
    const auto bytes = std::stoll((*it)[1].str()), address = std::stoll((*it)[2].str());
    out.seekp(address);
    const std::string junk(static_cast<std::size_t>(bytes), '\xff');
    out.write(junk.data(), static_cast<std::streamsize>(junk.size()));
    ++chunks;
  }
  EXPECT_TRUE(out.good());
  EXPECT_GT(chunks, 0) << "no chunk listed for " << dataset << ":\n" << r.output;
  return chunks;
}

TEST(ArchiveListingCli, ListsAnOutputWithoutReadingItsPayload) {
  ASSERT_EQ(bcf::test::run_command("command -v h5ls").exit_code, 0)
      << "h5ls not installed (Debian: hdf5-tools; scripts/install-deps.sh installs it)";
  TempDir dir("archive-listing");
  const fs::path file = dir.path() / "run.h5";
  {
    // 300 000 triangle corners (2.4 MB of int64): over the archive's 256 KiB threshold for integer
    // arrays, so stored in deflated chunks (doubles stay contiguous, and raw doubles would read
    // back, damaged or not).
    bcf::SurfaceMesh mesh;
    mesh.name = "hull";
    for (int i = 0; i < 300000; ++i) {
      mesh.vertices.push_back(std::sin(i * 1e-3));
      mesh.triangles.push_back(i % 1000);
    }
    bcf::TimeSeries probe;
    probe.time = {0.0, 1e-3};
    auto archive = bcf::RunArchive::create(file);
    archive->write_output("mesher", "surface", mesh);
    archive->write_output("probe", "samples", probe);
  }
  const auto before = bcf::test::run_command(bcf_command("archive '" + file.string() + "'"));
  ASSERT_EQ(before.exit_code, 0) << before.output;
  EXPECT_NE(before.output.find("  mesher.surface  SurfaceMesh\n"), std::string::npos) << before.output;
  EXPECT_NE(before.output.find("  probe.samples   TimeSeries\n"), std::string::npos) << before.output;

  ASSERT_GE(damage_chunks(file, "outputs/mesher/surface/triangles"), 2);
  const auto archive = bcf::RunArchive::open(file);
  // The payload is now unreadable: a listing that read it would fail.
  EXPECT_THROW(archive->read_output("mesher", "surface"), bcf::Error);
  EXPECT_EQ(archive->read_output_type("mesher", "surface"), bcf::DataType::SurfaceMesh);
  EXPECT_EQ(archive->read_output_type("probe", "samples"), bcf::DataType::TimeSeries);

  const auto after = bcf::test::run_command(bcf_command("archive '" + file.string() + "'"));
  EXPECT_EQ(after.exit_code, 0) << after.output;
  EXPECT_EQ(after.output, before.output);
}

TEST(ArchiveListingCli, OutputTypeOfAMissingOutputNamesIt) {
  TempDir dir("archive-listing");
  const fs::path file = dir.path() / "run.h5";
  auto archive = bcf::RunArchive::create(file);
  try {
    (void)archive->read_output_type("n", "p");
    FAIL() << "no error for a missing output";
  } catch (const bcf::Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("no output stored for n.p"), std::string::npos) << m;
    EXPECT_NE(m.find("/outputs/n/p"), std::string::npos) << m;
    EXPECT_NE(m.find(file.string()), std::string::npos) << m;
  }
}

}  // namespace

// RunReader against RunFile: what one writes the other reads back exactly, and a file that is
// not a run is refused with its name.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "stresswave/sim/run_file.hpp"
#include "stresswave/sim/run_reader.hpp"
#include "temp_path.hpp"

namespace sim = stresswave::sim;

namespace {

// A snapshot whose every field differs from every other, so a swapped dataset shows.
sim::Snapshot numbered_snapshot(double time, std::size_t n, double offset) {
  sim::Snapshot s;
  s.time = time;
  s.dimension = 2;
  s.n = n;
  for (std::size_t i = 0; i < n; ++i) {
    const double k = offset + static_cast<double>(i);
    s.position.insert(s.position.end(), {k + 0.1, k + 0.2});
    s.velocity.insert(s.velocity.end(), {k + 0.3, k + 0.4});
    s.density.push_back(k + 0.5);
    s.pressure.push_back(k + 0.6);
    s.specific_energy.push_back(k + 0.7);
    s.smoothing_length.push_back(k + 0.8);
    s.mass.push_back(k + 0.9);
    s.material.push_back(static_cast<int>(i % 2));
    s.spalled.push_back(static_cast<char>(i % 3 == 0));
    s.deviatoric_stress.insert(s.deviatoric_stress.end(), {k + 0.11, k + 0.12, k + 0.13, k + 0.14, k + 0.15, k + 0.16});
    s.plastic_strain.push_back(k + 0.17);
    s.damage.push_back(k + 0.95);
  }
  return s;
}

void expect_same(const sim::Snapshot& a, const sim::Snapshot& b) {
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.dimension, b.dimension);
  EXPECT_EQ(a.n, b.n);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.density, b.density);
  EXPECT_EQ(a.pressure, b.pressure);
  EXPECT_EQ(a.specific_energy, b.specific_energy);
  EXPECT_EQ(a.smoothing_length, b.smoothing_length);
  EXPECT_EQ(a.mass, b.mass);
  EXPECT_EQ(a.material, b.material);
  EXPECT_EQ(a.spalled, b.spalled);
  EXPECT_EQ(a.deviatoric_stress, b.deviatoric_stress);
  EXPECT_EQ(a.plastic_strain, b.plastic_strain);
  EXPECT_EQ(a.damage, b.damage);
}

}  // namespace

TEST(RunReader, ReadsBackWhatRunFileWrote) {
  const auto dir = stresswave::test::temp_path("run_reader_roundtrip");
  std::filesystem::create_directories(dir);
  const std::vector<sim::Snapshot> written{numbered_snapshot(1.0e-5, 7, 0.0), numbered_snapshot(2.5e-5, 5, 100.0)};
  const std::string scene = "[scene]\ndimension = 2\nt_end = 2.5e-5\n";
  {
    sim::RunFile file(dir.string(), scene, {"air", "pmma"});
    for (const auto& s : written) file.write_snapshot(s.view());
    file.commit();
  }
  const sim::RunReader run((dir / "run.h5").string());
  EXPECT_EQ(run.scene_text(), scene);
  EXPECT_EQ(run.materials(), (std::vector<std::string>{"air", "pmma"}));
  EXPECT_EQ(run.snapshot_times(), (std::vector<double>{1.0e-5, 2.5e-5}));
  for (std::size_t k = 0; k < written.size(); ++k) expect_same(run.snapshot(k), written[k]);
  EXPECT_THROW(run.snapshot(2), std::out_of_range);
  // ParaView finds the damage beside the other fields
  std::ifstream xdmf(dir / "run.xdmf");
  const std::string text((std::istreambuf_iterator<char>(xdmf)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("<Attribute Name=\"damage\""), std::string::npos);
}

TEST(RunReader, RefusesAFileThatIsNotARunNamingIt) {
  const auto path = stresswave::test::temp_path("not_a_run.h5");
  std::ofstream(path) << "plain text\n";
  try {
    sim::RunReader run(path.string());
    FAIL() << "a text file was read as a run";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(sim::RunReader((path.string() + ".missing")), std::invalid_argument);
}
